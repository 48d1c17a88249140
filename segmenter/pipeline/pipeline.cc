#include "segmenter/pipeline/pipeline.h"

#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/error.h"
#include "core/option_checks.h"
#include "core/timer.h"
#include "segmenter/pipeline/options_io.h"

namespace lineseg {

bool PaperSegmenterOptions::Check(std::string* error) const {
  LINESEG_OPTION_NESTED(lines);
  LINESEG_OPTION_NESTED(polygons);
  LINESEG_OPTION_IN("pipeline", max_megapixels, 0.01, 100.0);
  LINESEG_OPTION_NESTED(manhattan);
  LINESEG_OPTION_NESTED(semantics);
  return true;
}

namespace {

using Clock = SteadyClock;

// Pixel-centre coordinates scaled per axis (the image rectangle's corner stays at -0.5).
Vec2 ScalePoint(const Vec2& p, const Vec2& s) {
  return (p + Vec2(0.5, 0.5)).cwiseProduct(s) - Vec2(0.5, 0.5);
}

void ScaleRing(const Vec2& s, Ring* ring) {
  for (Vec2& p : *ring) p = ScalePoint(p, s);
}

// The frame of a processed image in input coordinates: with A the pixel map of ScalePoint
// (x_in = s x + (s - 1) / 2 per axis), p_in = A p for image points, K_in = A K (the
// directions in the camera frame are unchanged), and a line l (l . p = 0) becomes A^-T l,
// renormalised so that a^2 + b^2 = 1.
void ScaleFrameToInput(const Vec2& s, ManhattanFrame* frame) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
  a(0, 0) = s.x(), a(1, 1) = s.y();
  a(0, 2) = 0.5 * (s.x() - 1.0), a(1, 2) = 0.5 * (s.y() - 1.0);
  frame->K = a * frame->K;
  for (std::optional<Vec2>& p : frame->image_points) {
    if (p) *p = ScalePoint(*p, s);
  }
  if (frame->horizon) {
    const Eigen::Vector3d& h = *frame->horizon;  // A^-T h, A^-1 = [1/s, -t/s] per axis
    const Eigen::Vector3d l(h[0] / s.x(), h[1] / s.y(),
                            h[2] - h[0] * a(0, 2) / s.x() - h[1] * a(1, 2) / s.y());
    *frame->horizon = l / l.head<2>().norm();
  }
}

void SetManhattanFrame(ManhattanResult m, Segmentation* s) {
  s->manhattan = std::move(m.frame);
  s->line_directions = std::move(m.segment_direction);
  s->manhattan_warning = std::move(m.warning);
  s->timing_ms.extra.emplace_back("manhattan", m.ms);
  s->timing_ms.total += m.ms;
}

// The frame on the processed image's lines, for the merge's depth split: the intrinsics
// (input pixels) mapped to the processed pixels, x_p = (x_in + 0.5) s - 0.5 per axis, the
// inverse of ScaleFrameToInput.
ManhattanResult EstimateProcessedFrame(const std::vector<LineSegment>& lines,
                                       const cv::Size& processed, const cv::Size& input,
                                       ManhattanOptions options) {
  const double sx = static_cast<double>(processed.width) / input.width;
  const double sy = static_cast<double>(processed.height) / input.height;
  options.fx *= sx, options.fy *= sy;
  if (options.cx != 0 || options.cy != 0 || options.fx > 0) {
    options.cx = (options.cx + 0.5) * sx - 0.5, options.cy = (options.cy + 0.5) * sy - 0.5;
  }
  return EstimateManhattanFrame(lines, processed.width, processed.height, options);
}

}  // namespace

std::optional<DepthAxes> FrameDepthAxes(const std::optional<ManhattanFrame>& frame) {
  if (!frame || !frame->horizon || !frame->image_points[1]) return std::nullopt;
  const Eigen::Vector3d& h = *frame->horizon;  // a x + b y + c = 0, a^2 + b^2 = 1
  const Eigen::Vector3d v0 = frame->K * frame->directions[0];
  DepthAxes axes;
  axes.origin = *frame->image_points[1];
  axes.horizon = Vec2(h[1], -h[0]).normalized();
  const Vec2 towards(v0[0] - v0[2] * axes.origin.x(), v0[1] - v0[2] * axes.origin.y());
  if (towards.norm() < 1e-12) return std::nullopt;
  axes.centre = towards.normalized();
  return axes;
}

void AddManhattanFrame(const ManhattanOptions& options, Segmentation* s) {
  if (!options.enabled) return;
  SetManhattanFrame(EstimateManhattanFrame(s->lines, s->width, s->height, options), s);
}

void ClassifySegmentedRegions(const SemanticsOptions& options, Segmentation* s) {
  const auto start = SteadyClock::now();
  const std::vector<RegionLabel> labels =
      ClassifyRegions(s->regions, s->width, s->height, s->manhattan, options);
  for (size_t i = 0; i < labels.size(); ++i) s->regions[i].label = labels[i];
  const double ms = MsSince(start);
  s->timing_ms.extra.emplace_back("semantics", ms);
  s->timing_ms.total += ms;
}

Segmentation SegmentWithLines(const std::vector<LineSegment>& lines,
                              const PreprocessedImage& preprocessed,
                              const PolygonStagesOptions& options, PolygonStagesResult* debug,
                              const DepthAxes* axes) {
  PolygonStagesResult r = SegmentFromLines(lines, preprocessed.yuv, options, axes);
  Segmentation s;
  s.width = preprocessed.yuv.cols;
  s.height = preprocessed.yuv.rows;
  s.lines = lines;
  s.regions = r.regions;
  s.timing_ms.intersections = r.ms_intersections;
  s.timing_ms.polygons = r.ms_polygons;
  s.timing_ms.homogeneity = r.ms_homogeneity;
  s.timing_ms.merge = r.ms_merge;
  s.validation_error = r.validation_error;
  if (r.arrangement_report.fell_back) {
    s.partition_warning = "full arrangement refused for " + std::to_string(lines.size()) +
                          " segments (> arrangement.full_max_segments = " +
                          std::to_string(options.arrangement.full_max_segments) +
                          "): built the kinetic partition, K = " +
                          std::to_string(r.arrangement_report.kinetic_hits);
  }
  if (r.arrangement_report.segments_left_out > 0) {
    if (!s.partition_warning.empty()) s.partition_warning += "; ";
    s.partition_warning +=
        "the partition took the " + std::to_string(r.arrangement_report.segment_cap) +
        " longest usable segments of " + std::to_string(lines.size()) + ", " +
        std::to_string(r.arrangement_report.segments_left_out) +
        " more left out (at most max(2000, arrangement.max_segments_per_megapixel = " +
        std::to_string(static_cast<int64_t>(options.arrangement.max_segments_per_megapixel)) +
        " per megapixel))";
  }
  if (debug) *debug = std::move(r);
  return s;
}

cv::Mat LimitImageSize(const cv::Mat& input, double max_megapixels, double* scale) {
  // Processed image = input downscaled to at most max_megapixels. Pixel centres map as
  // x_in + 0.5 = (x_proc + 0.5) / scale (the image rectangles correspond exactly).
  *scale = 1.0;
  const double pixels = static_cast<double>(input.cols) * input.rows;
  if (pixels <= max_megapixels * 1e6) return input;
  const double s = std::sqrt(max_megapixels * 1e6 / pixels);
  cv::Mat image;
  cv::resize(input, image,
             cv::Size(std::max(1, static_cast<int>(std::lround(input.cols * s))),
                      std::max(1, static_cast<int>(std::lround(input.rows * s)))),
             0, 0, cv::INTER_AREA);
  *scale = static_cast<double>(image.cols) / input.cols;
  return image;
}

void ScaleToInput(const cv::Size& processed, int input_width, int input_height, Segmentation* s) {
  s->width = input_width;
  s->height = input_height;
  if (processed.width == input_width && processed.height == input_height) return;
  // Each axis by its own factor: the rounded processed size makes them differ slightly, and
  // one factor for both left the bottom border up to half a pixel short.
  const Vec2 inv(static_cast<double>(input_width) / processed.width,
                 static_cast<double>(input_height) / processed.height);
  for (LineSegment& l : s->lines) {
    l.p0 = ScalePoint(l.p0, inv);
    l.p1 = ScalePoint(l.p1, inv);
  }
  for (Region& r : s->regions) {
    for (Polygon& p : r.polygons) {
      ScaleRing(inv, &p.outer);
      for (Ring& h : p.holes) ScaleRing(inv, &h);
    }
    r.area *= inv.x() * inv.y();
  }  if (s->manhattan) ScaleFrameToInput(inv, &*s->manhattan);
}

Segmentation SegmentImage(const cv::Mat& input, const PaperSegmenterOptions& options,
                          SegmentationDebug* debug) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (input.empty()) throw Error("SegmentImage: empty image");
  const auto t_total = Clock::now();

  double scale = 1.0;
  const cv::Mat image = LimitImageSize(input, options.max_megapixels, &scale);

  auto t = Clock::now();
  PreprocessOptions pre_options = options.lines.preprocess;
  pre_options.compute_yuv = true;
  PreprocessedImage pre = Preprocess(image, pre_options);
  const double ms_preprocess = MsSince(t);

  LineDetection detection = DetectPaperLines(pre.grey, options.lines, pre.yuv);
  // The merge's depth split needs the frame before stage 9: estimated on the processed
  // lines, and reused as the output's frame when the image was not downscaled (the same
  // lines, size and options give the same frame).
  std::optional<ManhattanResult> early;
  std::optional<DepthAxes> axes;
  if (options.polygons.merge.depth_split > 0 && options.manhattan.enabled) {
    early = EstimateProcessedFrame(detection.segments, image.size(), input.size(),
                                   options.manhattan);
    axes = FrameDepthAxes(early->frame);
  }
  PolygonStagesResult* polygons_debug = debug ? &debug->polygons : nullptr;
  Segmentation s = SegmentWithLines(detection.segments, pre, options.polygons, polygons_debug,
                                    axes ? &*axes : nullptr);
  s.timing_ms.preprocess = ms_preprocess;
  s.timing_ms.edges = detection.ms_edges;
  s.timing_ms.lines = detection.ms_thinning + detection.ms_chains + detection.ms_fit;

  ScaleToInput(image.size(), input.cols, input.rows, &s);
  if (early && image.size() == input.size()) {
    SetManhattanFrame(std::move(*early), &s);
  } else {
    AddManhattanFrame(options.manhattan, &s);
  }
  if (options.manhattan.enabled) ClassifySegmentedRegions(options.semantics, &s);
  s.params = OptionsToJson(options);
  if (debug) {
    debug->preprocessed = std::move(pre);
    debug->lines = std::move(detection);
    debug->scale = scale;
  }
  s.timing_ms.total = MsSince(t_total);
  return s;
}

}  // namespace lineseg
