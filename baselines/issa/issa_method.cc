#include "baselines/issa/issa_method.h"

#include <chrono>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/option_checks.h"
#include "core/timer.h"

namespace lineseg {
namespace {

}  // namespace

bool IssaMethodOptions::Check(std::string* error) const {
  LINESEG_OPTION_NESTED(lines);
  LINESEG_OPTION_NESTED(polygons);
  return true;
}

IssaMethodResult SegmentIssa(const cv::Mat& grey, const cv::Mat& yuv,
                             const IssaMethodOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (grey.empty() || grey.type() != CV_8UC1)
    throw Error("issa: the grey image must be a non-empty CV_8UC1 image");
  if (yuv.size() != grey.size())
    throw Error("issa: the YUV image must have the grey image's size");
  IssaMethodResult result;
  auto t0 = SteadyClock::now();
  const cv::Mat edges = DetectEdges(grey, options.lines.edges);
  result.ms_edges = MsSince(t0);
  t0 = SteadyClock::now();
  result.lines = DetectIssaLinesFromEdges(edges, options.lines);
  result.ms_lines = MsSince(t0);
  std::vector<LineSegment> segments;
  segments.reserve(result.lines.size());
  for (const IssaLine& l : result.lines) segments.push_back(l.segment);
  result.polygons = SegmentFromLines(segments, yuv, options.polygons);
  return result;
}

}  // namespace lineseg
