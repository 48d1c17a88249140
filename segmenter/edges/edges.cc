#include "segmenter/edges/edges.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace lineseg {

namespace {

bool Fail(std::string* error, const std::string& message) {
  if (error) *error = message;
  return false;
}

}  // namespace

bool EdgeOptions::Check(std::string* error) const {
  std::ostringstream s;
  if (!(low_threshold >= 0.0)) {
    s << "edges.low_threshold = " << low_threshold << " must be >= 0";
    return Fail(error, s.str());
  }
  if (!(high_threshold >= low_threshold)) {
    s << "edges.high_threshold = " << high_threshold << " must be >= edges.low_threshold ("
      << low_threshold << ")";
    return Fail(error, s.str());
  }
  if (!(low_ratio > 0.0)) {
    s << "edges.low_ratio = " << low_ratio << " must be > 0";
    return Fail(error, s.str());
  }
  if (!(high_ratio >= low_ratio)) {
    s << "edges.high_ratio = " << high_ratio << " must be >= edges.low_ratio (" << low_ratio
      << ")";
    return Fail(error, s.str());
  }
  if (!(min_low_threshold >= 0.0)) {
    s << "edges.min_low_threshold = " << min_low_threshold << " must be >= 0";
    return Fail(error, s.str());
  }
  if (aperture_size != 3 && aperture_size != 5 && aperture_size != 7) {
    s << "edges.aperture_size = " << aperture_size << " must be 3, 5 or 7";
    return Fail(error, s.str());
  }
  return true;
}

EdgeThresholds ChooseEdgeThresholds(const cv::Mat& grey, const EdgeOptions& options) {
  if (options.mode == CannyThresholdMode::kAbsolute) {
    return {options.low_threshold, options.high_threshold};
  }
  cv::Mat gx, gy;
  cv::Sobel(grey, gx, CV_16S, 1, 0, options.aperture_size, 1, 0, cv::BORDER_REPLICATE);
  cv::Sobel(grey, gy, CV_16S, 0, 1, options.aperture_size, 1, 0, cv::BORDER_REPLICATE);
  // Histogram of the (rounded) magnitude; the median is read from it in O(pixels).
  std::vector<int> histogram;
  int pixels = 0;
  for (int y = 0; y < grey.rows; ++y) {
    const int16_t* px = gx.ptr<int16_t>(y);
    const int16_t* py = gy.ptr<int16_t>(y);
    for (int x = 0; x < grey.cols; ++x) {
      const int ax = std::abs(px[x]), ay = std::abs(py[x]);
      const int m = options.l2_gradient
                        ? static_cast<int>(std::lround(std::sqrt(double(ax * ax + ay * ay))))
                        : ax + ay;
      if (m >= static_cast<int>(histogram.size())) histogram.resize(m + 1, 0);
      ++histogram[m];
      ++pixels;
    }
  }
  double median = 0.0;
  int seen = 0;
  for (size_t m = 0; m < histogram.size(); ++m) {
    seen += histogram[m];
    if (2 * seen >= pixels) {
      median = static_cast<double>(m);
      break;
    }
  }
  EdgeThresholds t;
  t.low = std::max(options.min_low_threshold, options.low_ratio * median);
  t.high = std::max(options.min_low_threshold * options.high_ratio / options.low_ratio,
                    options.high_ratio * median);
  return t;
}

cv::Mat DetectEdges(const cv::Mat& grey, const EdgeOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (grey.empty() || grey.type() != CV_8UC1) {
    throw Error("edges: expected a non-empty CV_8UC1 grey image, got type " +
                std::to_string(grey.type()));
  }
  const EdgeThresholds t = ChooseEdgeThresholds(grey, options);
  cv::Mat edges;
  cv::Canny(grey, edges, t.low, t.high, options.aperture_size, options.l2_gradient);
  return edges;
}

}  // namespace lineseg
