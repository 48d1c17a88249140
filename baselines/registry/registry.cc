#include "baselines/registry/registry.h"

#include <iomanip>
#include <sstream>
#include <opencv2/imgproc.hpp>

#include "baselines/pixel_segmenters/pixel_methods.h"
#include "baselines/registry/baseline_params.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "core/timer.h"
#include "segmenter/lines/paper_lines.h"
#include "segmenter/pipeline/options_io.h"
#include "segmenter/pipeline/presets.h"
#include "segmenter/preprocess/preprocess.h"

namespace lineseg {
namespace {

TimedLines DetectPaperSource(const cv::Mat& grey, const MethodOptions& options) {
  const LineDetection d = DetectPaperLines(grey, options.paper.lines);
  return {d.segments, d.ms_edges, d.ms_thinning + d.ms_chains + d.ms_fit};
}

TimedLines DetectIssaSource(const cv::Mat& grey, const MethodOptions& options) {
  TimedLines out;
  LapTimer timer;
  // The paper's stage 2, so both methods start from the same edge map.
  const cv::Mat edges = DetectEdges(grey, options.paper.lines.edges);
  out.ms_edges = timer.Lap();
  for (const IssaLine& l : DetectIssaLinesFromEdges(edges, options.issa))
    out.segments.push_back(l.segment);
  out.ms_lines = timer.Lap();
  return out;
}

// LSD, EDLines, FLD, HoughP (baselines/line_sources): they compute their own gradients.
template <const char* kSource>
TimedLines DetectOpenCvSource(const cv::Mat& grey, const MethodOptions& options) {
  LineSourceOptions ls = options.line_sources;
  ls.source = kSource;
  TimedLines out;
  LapTimer timer;
  out.segments = DetectLines(grey, ls);
  out.ms_lines = timer.Lap();
  return out;
}
constexpr char kLsd[] = "lsd", kEdLines[] = "edlines", kFld[] = "fld", kHoughP[] = "houghp";

// The improved method: the paper's stages with issue 11's options (segmenter/pipeline/
// presets.h).
void ImprovedPreset(MethodOptions* options) { options->paper = ImprovedSegmenterOptions(); }

PixelRegionsResult RunFelzenszwalb(const cv::Mat& bgr, const cv::Mat& yuv,
                                   const MethodOptions& options) {
  return SegmentFelzenszwalb(bgr, yuv, options.felzenszwalb);
}
PixelRegionsResult RunMeanShift(const cv::Mat& bgr, const cv::Mat& yuv,
                                const MethodOptions& options) {
  return SegmentMeanShift(bgr, yuv, options.meanshift);
}

template <typename Entry>
const Entry* FindIn(const std::vector<Entry>& table, const std::string& name) {
  for (const Entry& e : table)
    if (e.name == name) return &e;
  return nullptr;
}

template <typename Entry>
std::string NameList(const std::vector<Entry>& table, const std::string& separator) {
  std::string s;
  for (const Entry& e : table) s += (s.empty() ? "" : separator) + e.name;
  return s;
}

}  // namespace

const std::vector<LineSourceEntry>& LineSourceRegistry() {
  static const std::vector<LineSourceEntry> table = {
      {"paper", "the paper's stages 2-5: Canny, Golay-L thinning, point chains, least squares",
       "", DetectPaperSource},
      {"issa", "ISSA: Canny, then an orientation-selective Hough transform (the paper's "
               "predecessor)", "issa", DetectIssaSource},
      {"lsd", "LSD, the line segment detector (OpenCV imgproc)", "lsd",
       DetectOpenCvSource<kLsd>},
      {"edlines", "EDLines: Edge Drawing's line segments (OpenCV ximgproc)", "edlines",
       DetectOpenCvSource<kEdLines>},
      {"fld", "FLD, the fast line detector (OpenCV ximgproc)", "fld",
       DetectOpenCvSource<kFld>},
      {"houghp", "Canny + the probabilistic Hough transform (cv::HoughLinesP)", "houghp",
       DetectOpenCvSource<kHoughP>},
  };
  return table;
}

const std::vector<MethodEntry>& MethodRegistry() {
  static const std::vector<MethodEntry> table = [] {
    std::vector<MethodEntry> t = {
        {"lineseg", MethodKind::kLines, "paper",
         "the paper's stages with exposure normalisation and the evidence merge "
         "(segmenter/pipeline/presets.h; lineseg segment's default)",
         "", nullptr, ImprovedPreset},
        {"paper", MethodKind::kLines, "paper",
         "the paper: its lines, the arrangement, convex faces, homogeneity, merge", ""},
        {"issa", MethodKind::kLines, "issa",
         "ISSA's Hough lines through the paper's stages 6-10", "issa"},
        {"felzenszwalb", MethodKind::kPixels, "",
         "Felzenszwalb-Huttenlocher graph segmentation of the pixels (ximgproc)",
         "felzenszwalb", RunFelzenszwalb},
        {"meanshift", MethodKind::kPixels, "",
         "mean-shift filtering, then connected regions of similar colour", "meanshift",
         RunMeanShift},
    };
    // One "lines:<src>" method per further line source: that detector + stages 6-10.
    for (const LineSourceEntry& l : LineSourceRegistry()) {
      if (FindIn(t, l.name) || l.name == "paper") continue;
      t.push_back({"lines:" + l.name, MethodKind::kLines, l.name,
                   l.name + " lines through the paper's stages 6-10", l.options_section});
    }
    return t;
  }();
  return table;
}

const LineSourceEntry* FindLineSource(const std::string& name) {
  return FindIn(LineSourceRegistry(), name);
}
const MethodEntry* FindMethod(const std::string& name) { return FindIn(MethodRegistry(), name); }
std::string MethodNameList(const std::string& separator) {
  return NameList(MethodRegistry(), separator);
}
std::string LineSourceNameList(const std::string& separator) {
  return NameList(LineSourceRegistry(), separator);
}

std::string FormatRegistry() {
  std::ostringstream o;
  o << "methods (lineseg segment --method, lineseg eval --methods, lineseg bench --methods):\n";
  for (const MethodEntry& m : MethodRegistry()) {
    o << "  " << std::left << std::setw(15) << m.name << std::setw(7)
      << (m.HasLines() ? "lines" : "pixels") << std::setw(9)
      << (m.HasLines() ? m.lines : std::string("-")) << m.description;
    if (!m.options_section.empty()) o << " [options: " << m.options_section << ".*]";
    o << "\n";
  }
  o << "line sources (lineseg segment --lines, lineseg eval lines --lines, lineseg bench "
       "--lines):\n";
  for (const LineSourceEntry& l : LineSourceRegistry()) {
    o << "  " << std::left << std::setw(15) << l.name << l.description;
    if (!l.options_section.empty()) o << " [options: " << l.options_section << ".*]";
    o << "\n";
  }
  return o.str();
}

const MethodEntry* MethodOptions::Entry() const {
  const MethodEntry* m = FindMethod(method);
  if (!m || !FindLineSource(lines)) return nullptr;
  if (!m->HasLines() || lines == "paper" || lines == m->lines) return m;
  // The paper method with another line source is that source's entry.
  if (m->name == "paper") {
    for (const MethodEntry& e : MethodRegistry())
      if (e.HasLines() && e.lines == lines && e.name != "paper") return &e;
  }
  return nullptr;
}

bool MethodOptions::Check(std::string* error) const {
  std::string e;
  const MethodEntry* m = FindMethod(method);
  if (!m) {
    e = "method '" + method + "' is not one of " + MethodNameList("|");
  } else if (!FindLineSource(lines)) {
    e = "lines '" + lines + "' is not one of " + LineSourceNameList("|");
  } else if (!m->HasLines() && (lines != "paper" || lines_only)) {
    e = "method " + method + " has no line stage (--lines / --lines-only do not apply)";
  } else if (!Entry()) {
    e = "method " + method + " uses the " + m->lines + " lines; --lines " + lines +
        " contradicts it";
  }
  if (!e.empty()) {
    if (error) *error = e;
    return false;
  }
  if (!paper.Check(error)) return false;
  const MethodEntry& entry = *Entry();
  if (entry.lines == "issa" && !issa.Check(error)) return false;
  if (entry.HasLines() && entry.lines != "issa" && entry.lines != "paper") {
    LineSourceOptions ls = line_sources;
    ls.source = entry.lines;
    if (!ls.Check(error)) return false;
  }
  if (entry.name == "felzenszwalb") return felzenszwalb.Check(error);
  if (entry.name == "meanshift") return meanshift.Check(error);
  return true;
}

std::string MethodOptions::OutputName() const {
  const MethodEntry* m = Entry();
  return m ? m->name : method;
}

MethodOptions MethodOptionsFor(const std::string& method) {
  const MethodEntry* m = FindMethod(method);
  if (!m) throw Error("unknown method '" + method + "' (valid: " + MethodNameList(", ") + ")");
  MethodOptions o;
  o.method = m->name;
  o.lines = m->HasLines() ? m->lines : "paper";
  if (m->preset) m->preset(&o);
  return o;
}

TimedLines DetectLinesWithSource(const cv::Mat& grey, const MethodOptions& options) {
  const MethodEntry* m = options.Entry();
  if (!m || !m->HasLines()) throw Error("method " + options.method + " has no line source");
  return FindLineSource(m->lines)->detect(grey, options);
}

Segmentation SegmentImageWithMethod(const cv::Mat& input, const MethodOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  const MethodEntry& entry = *options.Entry();
  if (entry.HasLines() && entry.lines == "paper" && !options.lines_only) {
    // The paper's stages 1-10 (with this entry's option values).
    Segmentation s = SegmentImage(input, options.paper);
    s.method = entry.name;
    s.params = MethodOptionsToJson(options);
    return s;
  }
  if (input.empty()) throw Error("segment: empty image");
  const SteadyClock::time_point t_total = SteadyClock::now();
  double scale = 1.0;
  const cv::Mat image = LimitImageSize(input, options.paper.max_megapixels, &scale);

  LapTimer timer;
  PreprocessOptions pre_options = options.paper.lines.preprocess;
  pre_options.compute_yuv = true;
  const PreprocessedImage pre = Preprocess(image, pre_options);
  const double ms_preprocess = timer.Lap();

  Segmentation s;
  if (!entry.HasLines()) {
    // The pixel methods segment colour: the (unsmoothed) BGR image at the processed size.
    const PixelRegionsResult r = entry.segment_pixels(ToBgr8(image), pre.yuv, options);
    s.regions = r.regions;  // ids are positions, ordered by label (RegionsFromLabels)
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
  s.method = entry.name;
  ScaleToInput(image.size(), input.cols, input.rows, &s);
  if (entry.HasLines()) AddManhattanFrame(options.paper.manhattan, &s);
  // Classes for every method's regions; the pixel methods have no lines, so no frame, and
  // are classed by position alone, their outlines (pixel staircases) straightened first.
  if (options.paper.manhattan.enabled && !options.lines_only) {
    SemanticsOptions semantics = options.paper.semantics;
    if (!entry.HasLines()) semantics.outline_tolerance_px = semantics.pixel_outline_tolerance_px;
    ClassifySegmentedRegions(semantics, &s);
  }
  s.params = MethodOptionsToJson(options);
  s.timing_ms.total = MsSince(t_total);
  return s;
}

nlohmann::json MethodOptionsToJson(const MethodOptions& options) {
  nlohmann::json j = OptionsToJson(options.paper);
  const MethodEntry* entry = options.Entry();
  const std::string source = entry && entry->HasLines() ? entry->lines : options.lines;
  // "run" records the method as given (paper with --lines lsd stays "paper" here; the
  // output's "method" names the entry) so that old params blocks stay byte-identical.
  j["run"] = {{"method", options.method}, {"lines", source}, {"lines_only", options.lines_only}};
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

namespace {

// The section names of baseline options (an entry's options_section), as opposed to the
// paper pipeline's sections.
bool IsBaselineSection(const std::string& section) {
  if (section.empty()) return false;
  for (const MethodEntry& m : MethodRegistry())
    if (m.options_section == section) return true;
  for (const LineSourceEntry& l : LineSourceRegistry())
    if (l.options_section == section) return true;
  return false;
}

}  // namespace

void ApplyMethodOptionsJson(const nlohmann::json& j, const std::string& where,
                            MethodOptions* options) {
  if (!j.is_object()) throw Error(where + ": expected an object of option sections");
  nlohmann::json paper_sections = nlohmann::json::object();
  for (const auto& [section, value] : j.items()) {
    if (section == "run") continue;
    if (section == "issa") {
      UpdateFromJson(value, where, &options->issa);
    } else if (section == "felzenszwalb") {
      UpdateFromJson(value, where, &options->felzenszwalb);
    } else if (section == "meanshift") {
      UpdateFromJson(value, where, &options->meanshift);
    } else if (IsBaselineSection(section)) {
      UpdateFromJson(value, where, section, &options->line_sources);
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
  if (!IsBaselineSection(section) || eq == std::string::npos || dot > eq) {
    ApplyOptionAssignment(assignment, &options->paper);  // also reports malformed ones
    return;
  }
  const std::string key = assignment.substr(dot + 1, eq - dot - 1);
  const std::string text = assignment.substr(eq + 1);
  nlohmann::json value;
  if (!TryParseJson(text, "--set " + section + "." + key, &value)) value = text;
  ApplyMethodOptionsJson({{section, {{key, value}}}}, "--set", options);
}

}  // namespace lineseg
