#include "eval/suite/suite_eval.h"

#include "core/strings.h"
#include "core/option_checks.h"

#include <opencv2/core/version.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/json_io.h"
#include "eval/metrics/timing.h"
#include "scenegen/scene/scene.h"
#include "scenegen/scene/scene_facts.h"
#include "segmenter/pipeline/segmentation_io.h"

namespace lineseg::eval {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::map<std::string, double> TimingMap(const Timing& t) {
  return {{"preprocess", t.preprocess}, {"edges", t.edges},
          {"lines", t.lines},           {"intersections", t.intersections},
          {"polygons", t.polygons},     {"homogeneity", t.homogeneity},
          {"merge", t.merge},           {"total", t.total}};
}

std::string RelativeTo(const fs::path& p, const fs::path& base) {
  std::error_code ec;
  const fs::path r = fs::relative(fs::absolute(p), fs::absolute(base), ec);
  return ec || r.empty() ? fs::absolute(p).string() : r.string();
}

// gt.json's effective lighting plus the values the results rows carry that are scene
// fields rather than lighting: the lamp count (as scenegen builds them,
// scenegen/scene/scene_facts.h), the floor's gloss and the sensor noise.
Json FrameLighting(const PreparedFrame& frame) {
  Json l = frame.gt.lighting;
  const Json s = frame.spec.SceneJson();
  const scenegen::Scene scene = scenegen::SceneFromJson(s, frame.spec.scene, frame.spec.scene);
  l["lamp_count"] = static_cast<int>(scenegen::LampCentres(scene).size());
  // gt.json omits the sun's values when it is off; the rows carry the scene's setting.
  if (!l["sun"].contains("intensity")) l["sun"]["intensity"] = s["lighting"]["sun"]["intensity"];
  l["floor_gloss"] = s["materials"]["floor"]["gloss"];
  l["shot_noise"] = s["effects"]["shot_noise"];
  l["read_noise"] = s["effects"]["read_noise"];
  return l;
}

}  // namespace

bool EvalOptions::Check(std::string* error) const {
  auto fail = [&](const std::string& e) {
    if (error) *error = e;
    return false;
  };
  if (methods.empty()) return fail("no methods to evaluate");
  for (const std::string& m : methods) {
    if (!IsMethodName(m)) {
      return fail("unknown method '" + m + "' (valid: " + JoinStrings(EvalMethodNames(), ", ") + ")");
    }
  }
  if (repeats < 1) return fail("--repeats must be >= 1, got " + std::to_string(repeats));
  LINESEG_OPTION_NESTED(regions);
  LINESEG_OPTION_NESTED(semantic);
  LINESEG_OPTION_NESTED(lines);
  return true;
}

CameraIntrinsics FrameCamera(const scenegen::GroundTruth& gt) {
  return {gt.K(0, 0), gt.K(1, 1), gt.K(0, 2), gt.K(1, 2)};
}

Segmentation RunMethodOnFrame(const std::string& method, const cv::Mat& bgr,
                              const scenegen::GroundTruth& gt, const EvalOptions& options) {
  std::optional<CameraIntrinsics> camera;
  if (options.ground_truth_camera) camera = FrameCamera(gt);
  return RunMethod(method, bgr, options.params, camera);
}

MethodFrameResult ScoreSegmentation(const scenegen::GroundTruth& gt, const Segmentation& s,
                                    bool has_lines, const EvalOptions& options) {
  MethodFrameResult out;
  const std::vector<GroundTruthObject> objects = MetricObjects(gt);
  out.regions = ScoreRegions(objects, s.regions, options.regions);
  const RegionScores& rs = out.regions;

  for (const std::string& c : kResultClasses) {
    ClassScore m;
    if (c == "all") {
      m = rs.all;
    } else {
      const auto it = rs.classes.find(c);
      if (it != rs.classes.end()) m = it->second;
    }
    if (m.objects == 0) {
      m.mean_iou = m.covering = m.recall = m.mean_over_segmentation =
          m.mean_under_segmentation = kNaN;
    }
    out.classes[c] = m;
  }
  out.has_lines = has_lines;
  if (has_lines) {
    std::vector<LineSegment> truth;
    for (const scenegen::GtLine& l : gt.lines) truth.push_back(l.segment);
    out.lines = ScoreLines(truth, s.lines, options.lines);
  }
  const bool labelled = std::any_of(s.regions.begin(), s.regions.end(),
                                    [](const Region& r) { return r.label.has_value(); });
  if (labelled) {
    SemanticMetricOptions semantic = options.semantic;
    semantic.min_object_area_px2 = options.regions.min_object_area_px2;
    out.semantics = ScoreSemantics(objects, s.regions, semantic);
  }
  out.n_regions = static_cast<int>(s.regions.size());
  out.n_lines = static_cast<int>(s.lines.size());
  out.timing_ms = TimingMap(s.timing_ms);
  return out;
}

namespace {

// Thread CPU time in ms (CLOCK_THREAD_CPUTIME_ID): what one method cost its own thread,
// comparable across --jobs where wall time is not (workers share the cores).
double ThreadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

}  // namespace

FrameResult EvaluateFrame(FramePreparer& preparer, const FrameSpec& spec,
                          const std::vector<std::string>& methods, const EvalOptions& options,
                          const fs::path& out_dir) {
  const PreparedFrame frame = preparer.Prepare(spec);
  FrameResult fr;
  fr.spec = frame.spec;
  if (!frame.dir.empty()) {
    fr.image = RelativeTo(frame.dir / "image.png", out_dir);
    fr.gt = RelativeTo(frame.dir / "gt.json", out_dir);
  }
  fr.lighting = FrameLighting(frame);
  for (const std::string& m : methods) {
    std::vector<std::map<std::string, double>> runs;
    Segmentation s;
    for (int r = 0; r < options.repeats; ++r) {
      const double cpu0 = ThreadCpuMs();
      s = RunMethodOnFrame(m, frame.image, frame.gt, options);
      runs.push_back(TimingMap(s.timing_ms));
      runs.back()["cpu_total"] = ThreadCpuMs() - cpu0;
    }
    MethodFrameResult mr = ScoreSegmentation(frame.gt, s, MethodHasLines(m), options);
    mr.timing_ms["cpu_total"] = 0;
    if (options.oracle && (options.oracle_sweeps || frame.spec.sweep == SweepAxis::kNone)) {
      const MethodOptions method_options = MethodOptionsOf(m, options.params);
      mr.oracle = ComputeFrameOracle(frame.gt, frame.image, s, mr.regions,
                                     MethodHasLines(m) ? &method_options.paper : nullptr,
                                     options.regions);
    }
    for (auto& [stage, ms] : mr.timing_ms) {
      std::vector<double> samples;
      for (const auto& run : runs) samples.push_back(run.at(stage));
      ms = Median(samples);
    }
    if (options.write_segmentations) {
      const fs::path file = SegmentationFile(out_dir, frame.spec, m);
      fs::create_directories(file.parent_path());
      if (!frame.dir.empty()) s.image = fs::absolute(frame.dir / "image.png").string();
      WriteSegmentation(file, s);
      mr.segmentation_file = RelativeTo(file, out_dir);
    }
    fr.methods[m] = std::move(mr);
  }
  return fr;
}

fs::path SegmentationFile(const fs::path& out_dir, const FrameSpec& frame,
                          const std::string& method) {
  std::string file_name = method;
  for (char& c : file_name)
    if (c == ':') c = '_';
  return out_dir / "segmentations" / FrameDirName(frame) / (file_name + ".json");
}

SuiteResult EvaluateFrames(const std::vector<FrameSpec>& frames, const fs::path& frames_dir,
                           const fs::path& out_dir, const EvalOptions& options,
                           const std::function<void(int, int)>& progress) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (frames.empty()) throw Error("no frames to evaluate");
  SuiteResult result;
  result.methods = options.methods;
  result.oracle = options.oracle;
  for (const std::string& m : options.methods)
    result.params[m] = MethodParamsJson(m, options.params);  // bad parameters fail first
  FramePreparer preparer(frames_dir);
  for (size_t i = 0; i < frames.size(); ++i) {
    result.frames.push_back(EvaluateFrame(preparer, frames[i], options.methods, options, out_dir));
    if (progress) progress(static_cast<int>(i + 1), static_cast<int>(frames.size()));
  }
  result.software = {{"opencv", CV_VERSION}, {"gl_renderer", preparer.GlRenderer()}};
  return result;
}

}  // namespace lineseg::eval
