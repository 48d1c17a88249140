#pragma once
// The methods of `lineseg segment --method` and the line sources of `--lines`, behind one
// call that returns the paper pipeline's output type (segmenter/pipeline/pipeline.h), so
// every method writes the same lineseg.segmentation/1 JSON:
//
//   method        lines                      "method" written   what runs
//   paper         paper (default)            "paper"            SegmentImage: stages 1-10
//   paper         lsd|edlines|fld|houghp     "lines:<source>"   stage 1, the detector, 6-10
//   paper|issa    issa                       "issa"             stage 1, Canny + ISSA Hough,
//                                                               6-10 (segmenter/issa)
//   felzenszwalb  -                          "felzenszwalb"     stage 1 (YUV), graph
//                                                               segmentation, pixel regions
//   meanshift     -                          "meanshift"        stage 1 (YUV), mean shift,
//                                                               pixel regions
//
// lines_only stops a polygon method after its line stage (regions empty). Every method
// preprocesses with the paper's stage 1 (the same grey and YUV images), and downscales
// images over paper.max_megapixels like SegmentImage, with output in input coordinates.
//
// Timing (timing_ms): preprocess, edges, lines, intersections, polygons, homogeneity,
// merge, total as for the paper. The lsd/edlines/fld/houghp detectors compute their own
// gradients: their whole time is "lines" and "edges" is 0. The region methods report
// "segment" (the label image) and "regions" (outlines, means, neighbours) in
// Timing::extra, and 0 for the polygon stages they do not have.

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "segmenter/issa/issa_lines.h"
#include "segmenter/linesources/line_sources.h"
#include "segmenter/pipeline/pipeline.h"
#include "segmenter/regions/felzenszwalb.h"
#include "segmenter/regions/meanshift.h"

namespace lineseg {

// "felzenszwalb", "issa", "meanshift", "paper".
const std::vector<std::string>& MethodNames();
// "edlines", "fld", "houghp", "issa", "lsd", "paper".
const std::vector<std::string>& PolygonLineSourceNames();

struct MethodOptions {
  std::string method = "paper";  // one of MethodNames()
  std::string lines = "paper";   // one of PolygonLineSourceNames(); "issa" for method issa
  bool lines_only = false;       // polygon methods: stop after the line stage
  PaperSegmenterOptions paper;   // stage 1 for all methods; stages 2-5 and 6-10
  IssaLineOptions issa;
  LineSourceOptions line_sources;  // lsd, edlines, fld, houghp (its `source` is ignored)
  FelzenszwalbOptions felzenszwalb;
  MeanShiftOptions meanshift;

  // Checks the names (method issa with lines other than issa/paper is refused; region
  // methods refuse --lines other than paper and lines_only) and the options in use.
  bool Check(std::string* error) const;
  // The "method" string written to the JSON (table above).
  std::string OutputName() const;
};

// The line stage alone on a preprocessed grey image (CV_8UC1): the segments of source
// `options.lines`, with its time split into edges and lines as described above.
struct TimedLines {
  std::vector<LineSegment> segments;
  double ms_edges = 0.0;
  double ms_lines = 0.0;
};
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
