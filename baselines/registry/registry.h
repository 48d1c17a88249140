#pragma once
// The one registry of methods and line sources: every name `lineseg segment --method` /
// `--lines`, `lineseg eval --methods`, `lineseg bench` and the report accept, what kind of
// method it is, its description and the options section it reads, and the call that runs it.
// Adding a method or a line source is one entry in registry.cc (MethodRegistry() /
// LineSourceRegistry()); `lineseg methods` lists both tables.
//
// Every method returns the paper pipeline's output type (segmenter/pipeline/pipeline.h), so
// each writes the same lineseg.segmentation/1 JSON:
//
//   method        kind    lines                  "method" written   what runs
//   paper         lines   paper (default)        "paper"            SegmentImage: stages 1-10
//   lines:<src>   lines   lsd|edlines|fld|houghp "lines:<src>"      stage 1, the detector, 6-10
//   issa          lines   issa                   "issa"             stage 1, Canny + ISSA
//                                                                   Hough, 6-10 (baselines/issa)
//   felzenszwalb  pixels  -                      "felzenszwalb"     stage 1 (YUV), graph
//                                                                   segmentation, pixel regions
//   meanshift     pixels  -                      "meanshift"        stage 1 (YUV), mean shift,
//                                                                   pixel regions
//
// `--method paper --lines lsd` names the same run as `--method lines:lsd` (and `--method
// paper --lines issa` the same as `--method issa`): a lines method with another line source
// is the registry's "lines:<src>" entry, whose name is what the output records.
//
// lines_only stops a lines method after its line stage (regions empty). Every method
// preprocesses with the paper's stage 1 (the same grey and YUV images), and downscales
// images over paper.max_megapixels like SegmentImage, with output in input coordinates.
//
// Timing (timing_ms): preprocess, edges, lines, intersections, polygons, homogeneity,
// merge, total as for the paper. The lsd/edlines/fld/houghp detectors compute their own
// gradients: their whole time is "lines" and "edges" is 0. The pixel methods report
// "segment" (the label image) and "regions" (outlines, means, neighbours) in
// Timing::extra, and 0 for the polygon stages they do not have.

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "baselines/issa/issa_lines.h"
#include "baselines/line_sources/line_sources.h"
#include "baselines/pixel_segmenters/felzenszwalb.h"
#include "baselines/pixel_segmenters/meanshift.h"
#include "baselines/pixel_segmenters/pixel_methods.h"
#include "segmenter/pipeline/pipeline.h"

namespace lineseg {

struct MethodOptions;

// What a line source's call returns: the segments of a preprocessed grey image (CV_8UC1)
// and its time split into edges and lines as described above.
struct TimedLines {
  std::vector<LineSegment> segments;
  double ms_edges = 0.0;
  double ms_lines = 0.0;
};

struct LineSourceEntry {
  std::string name;         // "paper", "issa", "lsd", "edlines", "fld", "houghp"
  std::string description;  // one line, for `lineseg methods` and --help
  // The params section of its own options ("" for paper: the pipeline's stages 1-5).
  std::string options_section;
  TimedLines (*detect)(const cv::Mat& grey, const MethodOptions& options);
};

enum class MethodKind {
  kLines,   // a line source through the paper's stages 6-10: regions from polygons, and lines
  kPixels,  // a pixel segmenter: regions from a label image, no lines
};

struct MethodEntry {
  std::string name;         // as written to "method" in every output
  MethodKind kind = MethodKind::kLines;
  std::string lines;        // kLines: its line source (a LineSourceEntry name); kPixels: ""
  std::string description;  // one line
  std::string options_section;  // the params section of its own options, or ""
  // kPixels: the segmenter, on the BGR image and stage 1's YUV image at the processed size.
  PixelRegionsResult (*segment_pixels)(const cv::Mat& bgr, const cv::Mat& yuv,
                                       const MethodOptions& options) = nullptr;
  // The method's own option values (a preset over the paper's defaults), applied by
  // MethodOptionsFor before any --params or --set; nullptr: the defaults.
  void (*preset)(MethodOptions* options) = nullptr;

  bool HasLines() const { return kind == MethodKind::kLines; }
};

// The tables, in the order `lineseg methods` prints them.
const std::vector<LineSourceEntry>& LineSourceRegistry();
const std::vector<MethodEntry>& MethodRegistry();
// nullptr when the name is not registered.
const LineSourceEntry* FindLineSource(const std::string& name);
const MethodEntry* FindMethod(const std::string& name);
// The registered names joined by `separator`, in table order.
std::string MethodNameList(const std::string& separator);
std::string LineSourceNameList(const std::string& separator);
// The registry as text (`lineseg methods`): name, kind, lines, options section, description.
std::string FormatRegistry();

struct MethodOptions {
  std::string method = "paper";  // a MethodRegistry() name
  std::string lines = "paper";   // a LineSourceRegistry() name; another than the method's own
                                 // selects the "lines:<src>" (or "issa") entry, see above
  bool lines_only = false;       // polygon methods: stop after the line stage
  PaperSegmenterOptions paper;   // stage 1 for all methods; stages 2-5 and 6-10
  IssaLineOptions issa;
  LineSourceOptions line_sources;  // lsd, edlines, fld, houghp (its `source` is ignored)
  FelzenszwalbOptions felzenszwalb;
  MeanShiftOptions meanshift;

  // Checks the names (a lines method with a line source other than its own or paper is
  // refused unless it is the paper method; pixel methods refuse --lines other than paper
  // and lines_only) and the options in use.
  bool Check(std::string* error) const;
  // The registry entry that runs (table above); nullptr when the names do not resolve.
  const MethodEntry* Entry() const;
  // The "method" string written to the JSON (the entry's name).
  std::string OutputName() const;
};

// The options of a registered method: defaults with `method` (and its line source) set, and
// the entry's preset applied.
// Throws Error naming the valid methods for an unknown name.
MethodOptions MethodOptionsFor(const std::string& method);

// The line stage alone on a preprocessed grey image (CV_8UC1): the segments of the line
// source of `options` (its entry's, or `options.lines`).
TimedLines DetectLinesWithSource(const cv::Mat& grey, const MethodOptions& options);

// The method on any image lineseg::ReadImage returns. Throws Error on bad options or an
// unsupported image.
Segmentation SegmentImageWithMethod(const cv::Mat& image, const MethodOptions& options);

// Every option in effect for the chosen method and line source: the paper pipeline's
// sections (segmenter/pipeline/options_io.h) plus {"method", "lines", "lines_only"} in a
// "run" section and the baseline's own section ("issa", "felzenszwalb", "meanshift",
// "lsd", "edlines", "fld" or "houghp").
nlohmann::json MethodOptionsToJson(const MethodOptions& options);
// Applies a params object: the baseline sections above to the baselines, every other
// section to the paper pipeline (ApplyOptionsJson, which refuses unknown sections/keys).
// A "run" section, as written by MethodOptionsToJson, is accepted and ignored (the command
// line chooses the method).
void ApplyMethodOptionsJson(const nlohmann::json& j, const std::string& where,
                            MethodOptions* options);
// One "section.option=value" assignment (value parsed as JSON, else a string): baseline
// sections as above, others by ApplyOptionAssignment of the paper pipeline.
void ApplyMethodOptionAssignment(const std::string& assignment, MethodOptions* options);

}  // namespace lineseg
