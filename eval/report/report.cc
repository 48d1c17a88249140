#include "eval/report/report.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <tuple>
#include <ctime>
#include <fstream>

#include "core/error.h"
#include "core/file_io.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/process.h"
#include "core/progress.h"
#include "core/strings.h"
#include "core/version.h"
#include "baselines/registry/registry.h"
#include "eval/datasets/line_dataset.h"
#include "eval/line_eval/line_eval.h"
#include "eval/suite/frames.h"
#include "eval/suite/stream_eval.h"
#include "eval/suite/suite_eval.h"
#include "segmenter/pipeline/segmentation_io.h"
#include "scenegen/render/renderer.h"
#include "segmenter/pipeline/panels.h"
#include "segmenter/pipeline/pipeline.h"
#include "segmenter/pipeline/segmentation_export.h"

namespace lineseg::eval {
namespace {

namespace fs = std::filesystem;

// The panels make_report.py takes in order: edges, thinned+chains, lines, intersections,
// faces, objects (reports/README.md, --panels).
const std::vector<std::string>& ReportPanelNames() {
  static const std::vector<std::string> names = {"edges", "chains", "lines",
                                                 "intersections", "faces", "objects"};
  return names;
}

// Runs the paper's method on `image_path` and writes its Fig. 6 panels to
// panels_dir/<name>.png; returns the six files in make_report.py's order.
std::vector<fs::path> WritePanels(const fs::path& image_path, const fs::path& panels_dir) {
  const cv::Mat image = ReadImage(image_path);
  SegmentationDebug debug;
  SegmentImage(image, PaperSegmenterOptions{}, &debug);
  fs::create_directories(panels_dir);
  std::vector<fs::path> files;
  const auto panels = RenderStagePanels(debug);
  for (const std::string& name : ReportPanelNames()) {
    bool found = false;
    for (const auto& [panel_name, panel] : panels) {
      if (panel_name != name) continue;
      files.push_back(panels_dir / (name + ".png"));
      WriteImage(files.back(), panel);
      found = true;
    }
    if (!found) throw Error("RenderStagePanels gave no '" + name + "' panel");
  }
  return files;
}

// A folder's own name ("scenes" for /a/b/scenes/): what the page shows instead of a path.
std::string FolderName(const fs::path& dir) {
  fs::path p = fs::absolute(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

// The CPU of this machine as /proc/cpuinfo names it ("model name"), or "not recorded".
std::string CpuModel() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const size_t colon = line.find(':');
    if (colon == std::string::npos) break;
    const size_t begin = line.find_first_not_of(" \t", colon + 1);
    if (begin != std::string::npos) return line.substr(begin);
  }
  return "not recorded";
}

// Now in UTC, ISO 8601 to the second.
std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

// The real-photograph section (reports/README.md, "York"): `lineseg eval lines` on the
// dataset (every line source, one thread, one call per image) and overlays of
// york_gallery photographs, spread evenly over the dataset's sorted names, segmented by
// the first two methods of the report. Writes DIR/york/lines_results.{json,csv},
// DIR/york/gallery/NAME.METHOD.png and DIR/york/york.json (written last: the section's
// index). The dataset is named by its folder's name only (no machine path in the page).
void WriteYorkSection(const ReportOptions& args, const fs::path& out, bool progress) {
  const fs::path york = out / "york";
  EnsureWritableDirectory(york / "gallery");
  const std::vector<LineDatasetImage> dataset = ReadLineDataset(args.york_dir);
  const std::string name = FolderName(args.york_dir);
  LineEvalOptions line_options;
  line_options.sources = {"paper", "issa", "lsd", "edlines", "fld", "houghp"};
  std::string error;
  if (!line_options.Check(&error)) throw Error("york line table: " + error);
  cv::setNumThreads(1);
  Progress line_progress("York image (lines)", static_cast<int>(dataset.size()), progress);
  const LineEvalResult lines = EvaluateLineSources(
      dataset, line_options, [&](int done, int) { line_progress.Set(done); });
  line_progress.Finish();
  const nlohmann::json lines_json = LineEvalToJson(lines, line_options, name);
  WriteJsonFile(york / "lines_results.json", lines_json);
  WriteFileAtomic(york / "lines_results.csv", LineEvalToCsv(lines));

  std::vector<std::string> methods(args.methods.begin(),
                                   args.methods.begin() + std::min<size_t>(2, args.methods.size()));
  const int count = std::min<int>(args.york_gallery, static_cast<int>(dataset.size()));
  nlohmann::json gallery = nlohmann::json::array();
  Progress gallery_progress("York photograph", count * static_cast<int>(methods.size()), progress);
  for (int k = 0; k < count; ++k) {
    const LineDatasetImage& image = dataset[static_cast<size_t>(k) * dataset.size() / count];
    const cv::Mat bgr = ReadImage(image.image_path);
    for (const std::string& method : methods) {
      const MethodOptions options = MethodOptionsOf(method, args.params);
      const Segmentation s = SegmentImageWithMethod(bgr, options);
      const std::string file = "gallery/" + image.name + "." + method + ".png";
      std::string safe = file;
      std::replace(safe.begin(), safe.end(), ':', '_');
      WriteImage(york / safe, DrawOverlay(bgr, s));
      size_t classified = 0;
      for (const Region& r : s.regions) classified += r.label.has_value();
      gallery.push_back({{"image", image.name},
                         {"method", method},
                         {"file", safe},
                         {"width", s.width},
                         {"height", s.height},
                         {"regions", s.regions.size()},
                         {"classified_regions", classified},
                         {"lines", s.lines.size()},
                         {"ms", RoundTo(s.timing_ms.total, 2)}});
      gallery_progress.Step(image.name);
    }
  }
  gallery_progress.Finish();
  cv::setNumThreads(-1);
  WriteJsonFile(york / "york.json", {{"schema", "lineseg.report_york/1"},
                                     {"dataset", name},
                                     {"images", dataset.size()},
                                     {"lines", lines_json["sources"]},
                                     {"line_match", lines_json["match"]},
                                     {"failed", lines.failures.size()},
                                     {"gallery", gallery}});
}

}  // namespace

bool ReportOptions::Check(std::string* error) const {
  std::string e;
  if (out_dir.empty()) e = "no report folder (--out)";
  else if (gallery < 0 || gallery > 12) e = "--gallery must be in 0..12, got " + std::to_string(gallery);
  else if (sweep_scenes < -1) e = "--sweep-scenes must be >= 0 (or -1 for all), got " + std::to_string(sweep_scenes);
  else if (python.empty() || report_script.empty()) e = "no interpreter or report script given";
  else if (york_gallery < 1 || york_gallery > 12) e = "--york-gallery must be in 1..12, got " + std::to_string(york_gallery);
  else if (!york_dir.empty() && !std::filesystem::is_directory(york_dir)) e = "--york " + york_dir.string() + ": not a folder";
  else if (!growth_file.empty() && !std::filesystem::is_regular_file(growth_file)) e = "--growth " + growth_file.string() + ": not a file";
  if (e.empty()) return true;
  if (error) *error = e;
  return false;
}

namespace {

// The frames of a report: the suite's plain frames, then every default sweep over the first
// suite scenes each axis changes (SweepBaseFrames: the sun axes need a window facing the
// sun, which the first scenes may lack). Notes the axes that no scene allows.
struct ReportFrames {
  std::string suite_name;
  std::vector<FrameSpec> frames;
  size_t plain = 0, swept_scenes = 0;
};

ReportFrames PlanReportFrames(const ReportOptions& args) {
  SuiteSpec suite;
  // Neither --suite nor --random: the default suite of this source tree.
  suite.scenes_dir = args.scenes_dir.empty() && args.random_count == 0
                         ? args.default_scenes_dir
                         : args.scenes_dir;
  suite.random_count = args.random_count;
  suite.random_seed = args.seed;
  suite.overrides = args.scene_overrides;
  const std::vector<FrameSpec> suite_frames = SuiteFrames(suite);
  ReportFrames out;
  out.frames = suite_frames;
  if (args.quick && out.frames.size() > 2) out.frames.resize(2);
  out.plain = out.frames.size();
  const int max_base = args.quick ? 2 : args.sweep_scenes;
  std::vector<std::string> swept_scenes, left_out;
  for (const Sweep& sweep : DefaultSweeps(args.quick)) {
    const std::vector<FrameSpec> base = SweepBaseFrames(sweep.axis, suite_frames, max_base);
    if (base.empty()) left_out.push_back(SweepAxisName(sweep.axis));
    for (const FrameSpec& b : base)
      if (std::find(swept_scenes.begin(), swept_scenes.end(), b.scene) == swept_scenes.end())
        swept_scenes.push_back(b.scene);
    for (FrameSpec& f : ExpandSweep(base, sweep)) out.frames.push_back(std::move(f));
  }
  out.swept_scenes = swept_scenes.size();
  if (!left_out.empty() && !args.quiet) {
    std::fprintf(stderr,
                 "lineseg report: note: no scene of the suite is changed by the %s sweep "
                 "(the sun needs a window in a wall facing it, lamp strength needs lamps), so "
                 "it is left out\n",
                 JoinStrings(left_out, ", ").c_str());
  }
  // The folder's name only: the page shows no machine path.
  out.suite_name = suite.scenes_dir.empty() ? "random" : FolderName(suite.scenes_dir) + "/";
  if (args.random_count > 0)
    out.suite_name += " + random " + std::to_string(args.random_count) + " seed " +
                      std::to_string(args.seed);
  if (args.quick) out.suite_name += " (--quick)";
  return out;
}

// What the page needs of the evaluation: the summary table and the first plain frame.
struct ReportEval {
  SummaryReducer summary;
  std::string first_scene;
  fs::path first_image;  // re-rendered into frames/ for the Fig. 6 panels
};

// The frames python's gallery shows (reports/summary.py worst_frames, the same rule): per
// method the `count` worst frames by the class-"all" mean IoU of their records (no objects
// counts as -1), at most one per scene, ties by scene, sweep, sweep value.
std::map<size_t, std::set<std::string>> GalleryFrames(const fs::path& records,
                                                      const std::vector<std::string>& methods,
                                                      int count) {
  struct Row {
    double iou;
    std::string scene, sweep;
    double value;
    size_t index;
  };
  std::map<std::string, std::vector<Row>> rows;
  ForEachRecord(records, [&](const nlohmann::json& r, uint64_t, uint64_t) {
    const nlohmann::json& iou = r["result"]["classes"]["all"]["mean_iou"];
    rows[r["method"].get<std::string>()].push_back(
        {iou.is_number() ? iou.get<double>() : -1.0, r["scene"].get<std::string>(),
         r["sweep"].get<std::string>(), r["sweep_value"].get<double>(), r["index"].get<size_t>()});
  });
  std::map<size_t, std::set<std::string>> chosen;
  for (const std::string& m : methods) {
    std::vector<Row>& v = rows[m];
    std::sort(v.begin(), v.end(), [](const Row& a, const Row& b) {
      return std::tie(a.iou, a.scene, a.sweep, a.value) < std::tie(b.iou, b.scene, b.sweep, b.value);
    });
    std::set<std::string> scenes;
    int n = 0;
    for (const Row& r : v) {
      if (n == count) break;
      if (!scenes.insert(r.scene).second) continue;
      chosen[r.index].insert(m);
      ++n;
    }
  }
  return chosen;
}

// Evaluates the frames (streamed: eval/run.json, eval/records.jsonl), re-renders the frames
// the page shows (the gallery's and the first one, for the panels) into frames/ with their
// segmentations, and writes eval/results.{json,csv} naming those files.
ReportEval EvaluateReportFrames(const ReportOptions& args, const ReportFrames& plan,
                                const fs::path& out, bool progress) {
  EvalOptions options;
  options.methods = args.methods;
  options.params = args.params;
  options.write_segmentations = false;
  // Where the IoU is lost, on the plain suite (the sweeps would multiply its cost).
  options.oracle = true;
  options.oracle_sweeps = false;
  std::string error;
  if (!options.Check(&error)) throw Error("--methods: " + error);
  const fs::path eval_dir = out / "eval";
  EnsureWritableDirectory(out);
  EnsureWritableDirectory(eval_dir);
  if (progress)
    std::fprintf(stderr, "lineseg report: %zu frames (%zu plain, %zu scenes swept) x %zu methods\n",
                 plan.frames.size(), plan.plain, plan.swept_scenes, options.methods.size());
  cv::setNumThreads(1);  // timings compare methods, not how well each one parallelises
  StreamedRunOptions run;
  run.out_dir = eval_dir;
  run.frames_dir = args.keep_frames ? out / "frames" : fs::path();
  run.suite = plan.suite_name;
  run.jobs = args.jobs;
  scenegen::PreferOneRasterThreadPerContext(run.jobs);
  run.resume = args.resume;
  Progress frame_progress("frame", static_cast<int>(plan.frames.size()), progress);
  run.progress = [&](int done, int) { frame_progress.Set(done); };
  StreamedRun streamed = RunStreamedEvaluation(plan.frames, options, run);
  frame_progress.Finish();
  // The Software section: the CPU and the date beside the renderer (not part of the run's
  // identity: RunDifference ignores the software).
  streamed.run.software["cpu"] = CpuModel();
  streamed.run.software["date"] = UtcNow();

  // The frames shown: rendering is deterministic, so they are rendered again here.
  std::map<size_t, std::set<std::string>> shown =
      args.gallery > 0 ? GalleryFrames(eval_dir / "records.jsonl", args.methods, args.gallery)
                       : std::map<size_t, std::set<std::string>>{};
  shown[0];  // the first frame, for the Fig. 6 panels
  FramePreparer preparer(out / "frames");
  std::map<size_t, FrameFiles> files;
  ReportEval result{SummaryReducer(args.methods), plan.frames[0].scene, {}};
  for (const auto& [index, methods] : shown) {
    const PreparedFrame frame = preparer.Prepare(plan.frames[index]);
    FrameFiles& f = files[index];
    f.image = fs::relative(fs::absolute(frame.dir / "image.png"), fs::absolute(eval_dir)).string();
    f.gt = fs::relative(fs::absolute(frame.dir / "gt.json"), fs::absolute(eval_dir)).string();
    if (index == 0) result.first_image = frame.dir / "image.png";
    for (const std::string& m : methods) {
      Segmentation s = RunMethodOnFrame(m, frame.image, frame.gt, options);
      s.image = fs::absolute(frame.dir / "image.png").string();
      const fs::path file = SegmentationFile(eval_dir, frame.spec, m);
      fs::create_directories(file.parent_path());
      WriteSegmentation(file, s);
      f.segmentations[m] = fs::relative(fs::absolute(file), fs::absolute(eval_dir)).string();
    }
  }
  cv::setNumThreads(-1);
  result.summary = WriteResultsFromRecords(streamed.run, streamed.indices,
                                           {{eval_dir / "records.jsonl", eval_dir}}, eval_dir, files);
  return result;
}

// The Fig. 6 panels of the first frame, then reports/make_report.py for the plots and
// index.html. Returns the script's exit code (0 on success), having said what failed.
int WritePlotsAndPage(const ReportOptions& args, const ReportEval& result, const fs::path& out,
                      bool progress) {
  const fs::path eval_dir = out / "eval";
  if (progress) std::fprintf(stderr, "  Fig. 6 panels of %s\n", result.first_scene.c_str());
  const std::vector<fs::path> panels = WritePanels(result.first_image, out / "panels");

  std::vector<std::string> argv = {args.python, args.report_script.string(),
                                   "--results", eval_dir.string(),
                                   "--out", out.string(),
                                   "--frames-root", eval_dir.string(),
                                   "--gallery", std::to_string(args.gallery),
                                   "--methods", JoinStrings(args.methods, ","),
                                   "--panels-title", "Fig. 6 stages: " + result.first_scene,
                                   "--quiet"};
  if (!args.york_dir.empty()) {
    argv.push_back("--york");
    argv.push_back((out / "york").string());
  }
  if (!args.growth_file.empty()) {
    argv.push_back("--growth");
    argv.push_back(fs::absolute(args.growth_file).string());
  }
  argv.push_back("--panels");
  for (const fs::path& p : panels) argv.push_back(p.string());
  if (progress) std::fprintf(stderr, "  plots and index.html (reports/make_report.py)\n");
  const int code = RunProcess(argv, {"MPLCONFIGDIR=" + (out / ".mplconfig").string()});
  if (code != 0) {
    std::fprintf(stderr,
                 "lineseg report: error: %s %s failed with exit code %d%s; results are in %s\n",
                 argv[0].c_str(), argv[1].c_str(), code,
                 code == 3 ? " (the interpreter lacks matplotlib/numpy/jinja2)"
                 : code == 2 ? " (bad input, see its message above)"
                             : "",
                 eval_dir.c_str());
  }
  return code;
}

}  // namespace

int MakeReport(const ReportOptions& args, fs::path* index_html) {
  std::string error;
  if (!args.Check(&error)) throw Error(error);
  const ReportFrames plan = PlanReportFrames(args);
  const fs::path out(args.out_dir);
  const bool progress = !args.quiet && ProgressWanted();
  const ReportEval result = EvaluateReportFrames(args, plan, out, progress);
  if (!args.quiet) std::printf("%s", result.summary.FormatTable().c_str());
  if (!args.york_dir.empty()) WriteYorkSection(args, out, progress);
  const int code = WritePlotsAndPage(args, result, out, progress);
  if (code != 0) return code;
  if (index_html) *index_html = fs::absolute(out / "index.html").lexically_normal();
  return 0;
}


}  // namespace lineseg::eval
