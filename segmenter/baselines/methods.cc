#include "segmenter/baselines/methods.h"

#include <algorithm>
#include <chrono>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/image_io.h"
#include "segmenter/baselines/baseline_params.h"
#include "segmenter/baselines/region_methods.h"
#include "segmenter/lines/paper_lines.h"
#include "segmenter/pipeline/options_io.h"
#include "segmenter/preprocess/preprocess.h"

namespace lineseg {
namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string Joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : "|") + n;
  return s;
}

bool IsRegionMethod(const std::string& method) {
  return method == "felzenszwalb" || method == "meanshift";
}

// The line source that actually runs: method issa means lines issa.
std::string EffectiveLines(const MethodOptions& o) {
  return o.method == "issa" ? "issa" : o.lines;
}

// LabelRegion (pixel methods) -> the output region; ids are positions, as for the paper's
// regions, but ordered by label (pixel regions have no convex faces: faces = 0).
std::vector<SegmentedRegion> ToSegmentedRegions(const std::vector<LabelRegion>& regions) {
  std::vector<SegmentedRegion> out;
  out.reserve(regions.size());
  for (size_t i = 0; i < regions.size(); ++i) {
    const LabelRegion& r = regions[i];
    out.push_back({static_cast<int>(i), r.outline, r.mean_yuv, static_cast<double>(r.area), 0,
                   r.neighbours});
  }
  return out;
}

}  // namespace

const std::vector<std::string>& MethodNames() {
  static const std::vector<std::string> names = {"felzenszwalb", "issa", "meanshift", "paper"};
  return names;
}

const std::vector<std::string>& PolygonLineSourceNames() {
  static const std::vector<std::string> names = {"edlines", "fld", "houghp",
                                                 "issa",    "lsd", "paper"};
  return names;
}

bool MethodOptions::Check(std::string* error) const {
  std::string e;
  if (!Contains(MethodNames(), method)) {
    e = "method '" + method + "' is not one of " + Joined(MethodNames());
  } else if (!Contains(PolygonLineSourceNames(), lines)) {
    e = "lines '" + lines + "' is not one of " + Joined(PolygonLineSourceNames());
  } else if (method == "issa" && lines != "paper" && lines != "issa") {
    e = "method issa uses the ISSA lines; --lines " + lines + " contradicts it";
  } else if (IsRegionMethod(method) && (lines != "paper" || lines_only)) {
    e = "method " + method + " has no line stage (--lines / --lines-only do not apply)";
  }
  if (!e.empty()) {
    if (error) *error = e;
    return false;
  }
  if (!paper.Check(error)) return false;
  const std::string source = EffectiveLines(*this);
  if (source == "issa" && !issa.Check(&e)) {
    if (error) *error = "issa." + e;
    return false;
  }
  if (source != "issa" && source != "paper" && !IsRegionMethod(method)) {
    LineSourceOptions ls = line_sources;
    ls.source = source;
    if (!ls.Check(error)) return false;
  }
  if (method == "felzenszwalb") return felzenszwalb.Check(error);
  if (method == "meanshift") return meanshift.Check(error);
  return true;
}

std::string MethodOptions::OutputName() const {
  if (IsRegionMethod(method)) return method;
  const std::string source = EffectiveLines(*this);
  if (source == "paper") return "paper";
  if (source == "issa") return "issa";
  return "lines:" + source;
}

TimedLines DetectLinesWithSource(const cv::Mat& grey, const MethodOptions& options) {
  TimedLines out;
  const std::string source = EffectiveLines(options);
  if (source == "paper") {
    const LineDetection d = DetectPaperLines(grey, options.paper.lines);
    out.segments = d.segments;
    out.ms_edges = d.ms_edges;
    out.ms_lines = d.ms_thinning + d.ms_chains + d.ms_fit;
  } else if (source == "issa") {
    auto t = Clock::now();
    // The paper's stage 2, so both methods start from the same edge map.
    const cv::Mat edges = DetectEdges(grey, options.paper.lines.edges);
    out.ms_edges = MsSince(t);
    t = Clock::now();
    for (const IssaLine& l : DetectIssaLinesFromEdges(edges, options.issa))
      out.segments.push_back(l.segment);
    out.ms_lines = MsSince(t);
  } else {
    LineSourceOptions ls = options.line_sources;
    ls.source = source;
    const auto t = Clock::now();
    out.segments = DetectLines(grey, ls);
    out.ms_lines = MsSince(t);
  }
  return out;
}

Segmentation SegmentImageWithMethod(const cv::Mat& input, const MethodOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (options.method == "paper" && options.lines == "paper" && !options.lines_only) {
    Segmentation s = SegmentImage(input, options.paper);
    s.params = MethodOptionsToJson(options);
    return s;
  }
  if (input.empty()) throw Error("segment: empty image");
  const auto t_total = Clock::now();
  double scale = 1.0;
  const cv::Mat image = LimitImageSize(input, options.paper.max_megapixels, &scale);

  auto t = Clock::now();
  PreprocessOptions pre_options = options.paper.lines.preprocess;
  pre_options.compute_yuv = true;
  const PreprocessedImage pre = Preprocess(image, pre_options);
  const double ms_preprocess = MsSince(t);

  Segmentation s;
  if (IsRegionMethod(options.method)) {
    // The region methods segment colour: the (unsmoothed) BGR image at the processed size.
    const cv::Mat bgr = ToBgr8(image);
    const PixelRegionsResult r =
        options.method == "felzenszwalb"
            ? SegmentFelzenszwalb(bgr, pre.yuv, options.felzenszwalb)
            : SegmentMeanShift(bgr, pre.yuv, options.meanshift);
    s.regions = ToSegmentedRegions(r.regions);
    s.timing_ms.extra = {{"segment", r.ms_segment}, {"regions", r.ms_regions}};
  } else {
    const TimedLines lines = DetectLinesWithSource(pre.grey, options);
    if (options.lines_only) {
      s.lines = lines.segments;
    } else {
      s = SegmentWithLines(lines.segments, pre, options.paper.polygons);
    }
    s.timing_ms.edges = lines.ms_edges;
    s.timing_ms.lines = lines.ms_lines;
  }
  s.timing_ms.preprocess = ms_preprocess;
  s.method = options.OutputName();
  ScaleToInput(scale, input.cols, input.rows, &s);
  s.params = MethodOptionsToJson(options);
  s.timing_ms.total = MsSince(t_total);
  return s;
}

nlohmann::json MethodOptionsToJson(const MethodOptions& options) {
  nlohmann::json j = OptionsToJson(options.paper);
  j["run"] = {{"method", options.method},
              {"lines", EffectiveLines(options)},
              {"lines_only", options.lines_only}};
  const std::string source = EffectiveLines(options);
  if (options.method == "felzenszwalb") {
    j["felzenszwalb"] = ToJson(options.felzenszwalb);
  } else if (options.method == "meanshift") {
    j["meanshift"] = ToJson(options.meanshift);
  } else if (source == "issa") {
    j["issa"] = ToJson(options.issa);
  } else if (source != "paper") {
    j[source] = ToJson(options.line_sources)[source];
  }
  return j;
}

void ApplyMethodOptionsJson(const nlohmann::json& j, const std::string& where,
                            MethodOptions* options) {
  if (!j.is_object()) throw Error(where + ": expected an object of option sections");
  nlohmann::json paper_sections = nlohmann::json::object();
  for (const auto& [section, value] : j.items()) {
    const std::string w = where + "." + section;
    if (section == "run") continue;
    if (section == "issa") {
      UpdateFromJson(value, w, &options->issa);
    } else if (section == "felzenszwalb") {
      UpdateFromJson(value, w, &options->felzenszwalb);
    } else if (section == "meanshift") {
      UpdateFromJson(value, w, &options->meanshift);
    } else if (Contains(LineSourceNames(), section)) {
      UpdateFromJson(value, w, section, &options->line_sources);
    } else {
      paper_sections[section] = value;
    }
  }
  ApplyOptionsJson(paper_sections, where, &options->paper);
}

void ApplyMethodOptionAssignment(const std::string& assignment, MethodOptions* options) {
  const size_t eq = assignment.find('=');
  const size_t dot = assignment.find('.');
  const std::string section = dot == std::string::npos ? "" : assignment.substr(0, dot);
  const bool baseline = section == "issa" || section == "felzenszwalb" ||
                        section == "meanshift" || Contains(LineSourceNames(), section);
  if (!baseline || eq == std::string::npos || dot > eq) {
    ApplyOptionAssignment(assignment, &options->paper);  // also reports malformed ones
    return;
  }
  const std::string key = assignment.substr(dot + 1, eq - dot - 1);
  const std::string text = assignment.substr(eq + 1);
  nlohmann::json value = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (value.is_discarded()) value = text;
  ApplyMethodOptionsJson({{section, {{key, value}}}}, "--set", options);
}

}  // namespace lineseg
