#pragma once
// lineseg's public C++ API: the one header a user includes (installed as <lineseg/lineseg.h>;
// find_package(lineseg CONFIG REQUIRED) + target lineseg::segmenter, or pkg-config
// lineseg-segmenter). Everything else in the install tree is included by this header and
// is not part of the API.
//
//   #include <lineseg/lineseg.h>
//   cv::Mat image = cv::imread("room.jpg");              // 8-bit grey/BGR/BGRA or 16-bit
//   lineseg::Segmentation s = lineseg::SegmentImage(image, lineseg::SegmenterOptions{});
//   for (const lineseg::Region& r : s.regions) { /* r.polygons, r.area, ... */ }
//
// The image: a cv::Mat of depth CV_8U or CV_16U with 1 (grey), 3 (BGR) or 4 (BGRA) channels,
// in OpenCV's channel order. Images over SegmenterOptions::max_megapixels (16 MP) are
// downscaled for processing; every coordinate of the result is in input pixels.
//
// The result, lineseg::Segmentation (segmenter/pipeline/pipeline.h):
//   regions    the objects found (stage 10): each a Region with `id`, `polygons`
//              (a MultiPolygon: outer rings and holes, core/geometry.h for the
//              orientation and pixel-centre conventions), `mean_yuv` (mean colour, Y U V in
//              0..255), `area` (px^2), `faces` (convex faces merged), `neighbours` (ids);
//   lines      the detected straight segments (LineSegment p0, p1; pixel coordinates);
//   timing_ms  wall-clock milliseconds per stage and in total;
//   width, height, params (every option in effect, as JSON), validation_error (empty
//   unless the arrangement failed its check; the regions are still given).
// Bad options or an unsupported image throw lineseg::Error (a std::runtime_error) whose
// message names the option or the problem.
//
// The options: SegmenterOptions{} is the improved method `lineseg` (the default of
// `lineseg segment`: exposure normalisation and the evidence merge,
// segmenter/pipeline/presets.h); SegmenterOptions::Paper() is the paper's published method
// (`--method paper`). Fields are grouped per stage (`options.lines.edges.high_threshold`,
// `options.polygons.merge.rule`, ...) and listed with their units, defaults and ranges by
// `lineseg segment --list-params`; the same "section.option" names work in JSON files
// (LoadSegmenterOptions / SaveSegmenterOptions) and in SetOption. Check() validates them.

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/version.h"
#include "segmenter/pipeline/options_io.h"
#include "segmenter/pipeline/pipeline.h"
#include "segmenter/pipeline/presets.h"

namespace lineseg {

// The options of SegmentImage, by default those of the improved method `lineseg`. A
// PaperSegmenterOptions underneath, so every field, Check() and the JSON functions of
// segmenter/pipeline/options_io.h apply unchanged.
struct SegmenterOptions : PaperSegmenterOptions {
  SegmenterOptions() : PaperSegmenterOptions(ImprovedSegmenterOptions()) {}
  explicit SegmenterOptions(const PaperSegmenterOptions& options)
      : PaperSegmenterOptions(options) {}
  // The paper's method as published (`lineseg segment --method paper`).
  static SegmenterOptions Paper() { return SegmenterOptions(PaperSegmenterOptions{}); }
};

// SegmentImage(const cv::Mat& image, const SegmenterOptions& options) is the pipeline's
// (segmenter/pipeline/pipeline.h): SegmenterOptions is-a PaperSegmenterOptions.

// One option by its "section.option" name, e.g. SetOption("merge.rule", "paper", &o) or
// SetOption("edges.high_threshold", "900", &o): the text is read as JSON (numbers, true,
// false) or else as a string, exactly as `lineseg segment --set section.option=value`.
// Throws Error naming the option for an unknown name, a wrong type or a value out of range.
void SetOption(const std::string& name, const std::string& value, SegmenterOptions* options);

// Options from a JSON file of the shape OptionsToJson writes ({"edges": {...}, ...}; a
// subset is enough), applied over `defaults` (the improved method unless given), checked.
// Throws Error naming the file and key. A lineseg.segmentation/1 file (`lineseg segment`'s
// output) works too: its "params" block is read.
SegmenterOptions LoadSegmenterOptions(const std::filesystem::path& path,
                                      const SegmenterOptions& defaults = SegmenterOptions{});
// Every option, written atomically (temporary name, then rename) as indented JSON.
void SaveSegmenterOptions(const std::filesystem::path& path, const PaperSegmenterOptions& options);

// Stages 1-5 alone: the straight segments SegmentImage would find in `image` (the same
// image types, the same downscaling, input pixel coordinates). Throws Error like SegmentImage.
std::vector<LineSegment> DetectLines(const cv::Mat& image,
                                     const SegmenterOptions& options = SegmenterOptions{});

// A label image of the segmentation at its width x height: CV_32S, each pixel the id of
// the region whose polygons cover its centre, -1 where none does.
cv::Mat LabelImage(const Segmentation& segmentation);

}  // namespace lineseg
