#include "eval/suite/methods.h"

#include <chrono>

#include "core/error.h"
#include "segmenter/baselines/baseline_params.h"
#include "segmenter/baselines/issa_method.h"
#include "segmenter/baselines/region_methods.h"
#include "segmenter/linesources/line_sources.h"
#include "segmenter/pipeline/options_io.h"
#include "segmenter/preprocess/preprocess.h"

namespace lineseg::eval {
namespace {

using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

const std::string kLinesPrefix = "lines:";

bool IsLinesMethod(const std::string& name) { return name.rfind(kLinesPrefix, 0) == 0; }

std::vector<std::string> Overrides(const MethodParams& params, const std::string& method) {
  const auto it = params.overrides.find(method);
  return it == params.overrides.end() ? std::vector<std::string>{} : it->second;
}

// "key=value" -> {key, JSON value (a string when it does not parse)}.
std::pair<std::string, Json> SplitAssignment(const std::string& method, const std::string& a) {
  const size_t eq = a.find('=');
  if (eq == std::string::npos || eq == 0)
    throw Error(method + " parameter '" + a + "': expected key=value");
  const std::string text = a.substr(eq + 1);
  Json value = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (value.is_discarded()) value = text;
  return {a.substr(0, eq), value};
}

// The paper's options with the assignments that are not for `skip_prefix`.
PaperSegmenterOptions PaperOptions(const std::vector<std::string>& assignments,
                                   const std::string& skip_prefix = "") {
  PaperSegmenterOptions options;
  for (const std::string& a : assignments) {
    if (!skip_prefix.empty() && a.rfind(skip_prefix, 0) == 0) continue;
    ApplyOptionAssignment(a, &options);
  }
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  return options;
}

IssaMethodOptions IssaOptions(const std::vector<std::string>& assignments,
                              PaperSegmenterOptions* paper) {
  *paper = PaperOptions(assignments, "lines.");
  IssaMethodOptions options;
  options.polygons = paper->polygons;
  for (const std::string& a : assignments) {
    if (a.rfind("lines.", 0) != 0) continue;
    const auto [key, value] = SplitAssignment("issa", a.substr(6));
    UpdateFromJson(Json{{key, value}}, "issa.lines", &options.lines);
  }
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  return options;
}

template <typename Options>
Options RegionOptions(const std::string& method, const std::vector<std::string>& assignments) {
  Options options;
  for (const std::string& a : assignments) {
    const auto [key, value] = SplitAssignment(method, a);
    UpdateFromJson(Json{{key, value}}, method, &options);
  }
  std::string error;
  if (!options.Check(&error)) throw Error(method + ": " + error);
  return options;
}

LineSourceOptions LineSource(const std::string& method) {
  LineSourceOptions options;
  options.source = method.substr(kLinesPrefix.size());
  std::string error;
  if (!options.Check(&error)) throw Error(method + ": " + error);
  return options;
}

std::vector<SegmentedRegion> FromLabelRegions(const std::vector<LabelRegion>& regions) {
  std::vector<SegmentedRegion> out;
  out.reserve(regions.size());
  for (size_t i = 0; i < regions.size(); ++i) {
    SegmentedRegion r;
    r.id = static_cast<int>(i);
    r.polygons = regions[i].outline;
    r.mean_yuv = regions[i].mean_yuv;
    r.area = static_cast<double>(regions[i].area);
    r.faces = 0;
    r.neighbours = regions[i].neighbours;
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

std::vector<std::string> MethodNames() {
  std::vector<std::string> names = {"paper", "issa", "felzenszwalb", "meanshift"};
  for (const std::string& s : LineSourceNames()) names.push_back(kLinesPrefix + s);
  return names;
}

bool IsMethodName(const std::string& name) {
  for (const std::string& n : MethodNames())
    if (n == name) return true;
  return false;
}

bool MethodHasLines(const std::string& name) {
  return name != "felzenszwalb" && name != "meanshift";
}

void AddMethodParam(const std::string& argument, MethodParams* params) {
  const size_t colon = argument.rfind(':', argument.find('='));
  if (colon == std::string::npos || argument.find('=') == std::string::npos)
    throw Error("--param '" + argument +
                "': expected method:key=value, e.g. paper:edges.high_threshold=400");
  const std::string method = argument.substr(0, colon);
  if (!IsMethodName(method))
    throw Error("--param '" + argument + "': unknown method '" + method + "'");
  params->overrides[method].push_back(argument.substr(colon + 1));
}

Json MethodParamsJson(const std::string& method, const MethodParams& params) {
  const std::vector<std::string> a = Overrides(params, method);
  if (method == "paper") return OptionsToJson(PaperOptions(a));
  if (method == "issa") {
    PaperSegmenterOptions paper;
    const IssaMethodOptions issa = IssaOptions(a, &paper);
    Json j = OptionsToJson(paper);
    j["issa_lines"] = ToJson(issa.lines);
    for (const char* s : {"edges", "thinning", "chains", "fit"}) j.erase(s);
    return j;
  }
  if (method == "felzenszwalb") return ToJson(RegionOptions<FelzenszwalbOptions>(method, a));
  if (method == "meanshift") return ToJson(RegionOptions<MeanShiftOptions>(method, a));
  if (IsLinesMethod(method)) {
    Json j = OptionsToJson(PaperOptions(a));
    j["line_source"] = ToJson(LineSource(method));
    for (const char* s : {"edges", "thinning", "chains", "fit"}) j.erase(s);
    return j;
  }
  throw Error("unknown method '" + method + "'");
}

Segmentation RunMethod(const std::string& method, const cv::Mat& bgr, const MethodParams& params) {
  const std::vector<std::string> a = Overrides(params, method);
  if (method == "paper") {
    Segmentation s = SegmentImage(bgr, PaperOptions(a));
    s.method = method;
    return s;
  }
  if (!IsMethodName(method)) throw Error("unknown method '" + method + "'");
  PaperSegmenterOptions paper;
  IssaMethodOptions issa;
  FelzenszwalbOptions felzenszwalb;
  MeanShiftOptions meanshift;
  LineSourceOptions source;
  // Options first, so that parsing takes no part in the timing.
  if (method == "issa") {
    issa = IssaOptions(a, &paper);
  } else if (method == "felzenszwalb") {
    felzenszwalb = RegionOptions<FelzenszwalbOptions>(method, a);
  } else if (method == "meanshift") {
    meanshift = RegionOptions<MeanShiftOptions>(method, a);
  } else {
    paper = PaperOptions(a);
    source = LineSource(method);
  }
  const auto t_total = Clock::now();
  auto t0 = Clock::now();
  const PreprocessedImage pre = Preprocess(bgr, paper.lines.preprocess);
  const double ms_preprocess = MsSince(t0);
  Segmentation s;
  if (method == "issa") {
    const IssaMethodResult r = SegmentIssa(pre.grey, pre.yuv, issa);
    for (const IssaLine& l : r.lines) s.lines.push_back(l.segment);
    s.regions = ToSegmentedRegions(r.polygons.regions);
    s.timing_ms.edges = r.ms_edges;
    s.timing_ms.lines = r.ms_lines;
    s.timing_ms.intersections = r.polygons.ms_intersections;
    s.timing_ms.polygons = r.polygons.ms_polygons;
    s.timing_ms.homogeneity = r.polygons.ms_homogeneity;
    s.timing_ms.merge = r.polygons.ms_merge;
  } else if (method == "felzenszwalb" || method == "meanshift") {
    const PixelRegionsResult r = method == "felzenszwalb"
                                     ? SegmentFelzenszwalb(bgr, pre.yuv, felzenszwalb)
                                     : SegmentMeanShift(bgr, pre.yuv, meanshift);
    s.regions = FromLabelRegions(r.regions);
  } else {
    t0 = Clock::now();
    const std::vector<LineSegment> lines = DetectLines(pre.grey, source);
    const double ms_lines = MsSince(t0);
    s = SegmentWithLines(lines, pre, paper.polygons);
    s.timing_ms.lines = ms_lines;
  }
  s.timing_ms.preprocess = ms_preprocess;
  s.timing_ms.total = MsSince(t_total);
  s.width = bgr.cols;
  s.height = bgr.rows;
  s.method = method;
  s.params = MethodParamsJson(method, params);
  return s;
}

}  // namespace lineseg::eval
