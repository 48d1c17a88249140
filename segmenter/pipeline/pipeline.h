#pragma once
// The paper's whole pipeline (Figure 4): preprocess -> Canny -> Golay-L thinning -> point
// link chains -> least-squares lines (segmenter/lines/paper_lines.h, stages 1-5) ->
// arrangement -> convex faces -> homogeneity -> merge -> objects
// (segmenter/pipeline/polygon_stages.h, stages 6-10).
//
// The line source is pluggable: SegmentWithLines runs stages 6-10 on any segments (a
// baseline detector's, ground truth) with the same output type.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "segmenter/lines/paper_lines.h"
#include "segmenter/manhattan/manhattan.h"
#include "segmenter/semantics/semantics.h"
#include "segmenter/pipeline/polygon_stages.h"
#include "segmenter/preprocess/preprocess.h"

namespace lineseg {

struct PaperSegmenterOptions {
  PaperLineOptions lines;         // stages 1-5: preprocess, edges, thinning, chains, fit
  PolygonStagesOptions polygons;  // stages 6-10: arrangement, homogeneity, merge, objects
  ManhattanOptions manhattan;     // after the lines: the Manhattan frame (never changes regions)
  SemanticsOptions semantics;     // after the frame: a class per region (never changes regions)
  // Images with more pixels are downscaled (cv::INTER_AREA) to this many megapixels before
  // segmenting; all output coordinates are scaled back to the input image. The method is
  // designed for 384x288 (0.1 MP); 16 MP keeps a run under a few seconds and its memory
  // (a few 32-bit images) under a gigabyte. Range [0.01, 100].
  double max_megapixels = 16.0;

  bool Check(std::string* error) const;
};

struct Timing {  // milliseconds, wall clock
  double preprocess = 0, edges = 0, lines = 0, intersections = 0, polygons = 0,
         homogeneity = 0, merge = 0, total = 0;
  // Stages of other methods (the region baselines' "segment", "regions"), written after the
  // standard keys in this order (baselines/registry/registry.h).
  std::vector<std::pair<std::string, double>> extra;
};

// The result of one image, exactly the content of lineseg.segmentation/1
// (segmenter/pipeline/segmentation_io.h).
struct Segmentation {
  std::string image;  // file name (set by the caller)
  int width = 0, height = 0;
  std::string method = "paper";
  nlohmann::json params;            // every option in effect
  std::vector<LineSegment> lines;   // the line source's segments
  std::vector<Region> regions;       // core/region.h
  Timing timing_ms;
  // Empty when the arrangement passed Validate() (stage 7; or validation is off), else its
  // message, e.g. a face bent past the convexity tolerance (segmenter/README.md, stage 7).
  // The regions are still written; the message says where they may be off.
  std::string validation_error;
  // Empty unless stage 6 built another partition than asked: the full arrangement past
  // arrangement.full_max_segments segments falls back to the kinetic one, and says so here.
  std::string partition_warning;
  // The Manhattan frame of `lines` (segmenter/manhattan/manhattan.h), in input coordinates;
  // nullopt when the stage is off, the method has no lines, or there were too few lines
  // (manhattan_warning says why). line_directions: per line 0, 1, 2 or -1 (none), empty when
  // the stage did not run.
  std::optional<ManhattanFrame> manhattan;
  std::vector<int> line_directions;
  std::string manhattan_warning;
};

// Intermediates for the Fig. 6 panels and for tests (at the processed scale).
struct SegmentationDebug {
  PreprocessedImage preprocessed;
  LineDetection lines;
  PolygonStagesResult polygons;
  double scale = 1.0;  // processed = input * scale
};

// The whole pipeline on any image lineseg::ReadImage returns. Throws Error on bad options or
// an unsupported image.
Segmentation SegmentImage(const cv::Mat& image, const PaperSegmenterOptions& options,
                          SegmentationDebug* debug = nullptr);

// Stages 6-10 on given segments and a preprocessed image (the pluggable line source).
// timing_ms.preprocess/edges/lines are left 0 for the caller to fill.
Segmentation SegmentWithLines(const std::vector<LineSegment>& lines,
                              const PreprocessedImage& preprocessed,
                              const PolygonStagesOptions& options,
                              PolygonStagesResult* debug = nullptr,
                              const DepthAxes* axes = nullptr);

// The image a method processes: `input` itself, or downscaled (cv::INTER_AREA) to at most
// max_megapixels, with *scale = processed width / input width (1 when not downscaled).
cv::Mat LimitImageSize(const cv::Mat& input, double max_megapixels, double* scale);
// Maps a segmentation computed on the `processed` image back to input coordinates, each
// axis by its own factor so that the image rectangles correspond exactly (pixel centres:
// x_in + 0.5 = (x_proc + 0.5) * input_width / processed.width, likewise y), and sets its
// width and height to the input's.
void ScaleToInput(const cv::Size& processed, int input_width, int input_height, Segmentation* s);

// Runs the Manhattan-frame stage on s->lines (s->width x s->height, input coordinates) when
// options.enabled: sets manhattan, line_directions and manhattan_warning, and adds its time
// as timing_ms.extra "manhattan" (and to total). Throws Error on bad options.
void AddManhattanFrame(const ManhattanOptions& options, Segmentation* s);

// The axes of the merge's depth split (polygon_stages.h, DepthAxes) from a frame: the
// depth vanishing point v1 (direction 1), the horizon, and the line from v1 towards the
// vertical vanishing point K d0 (finite or not); none without a finite v1 or a horizon.
std::optional<DepthAxes> FrameDepthAxes(const std::optional<ManhattanFrame>& frame);
// Gives every region of *s a class from s->manhattan (segmenter/semantics; position alone
// when there is no frame) and adds its time as timing_ms.extra "semantics" (and to total).
void ClassifySegmentedRegions(const SemanticsOptions& options, Segmentation* s);

}  // namespace lineseg
