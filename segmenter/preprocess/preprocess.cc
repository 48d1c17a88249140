#include "segmenter/preprocess/preprocess.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/error.h"
#include "core/option_checks.h"

namespace lineseg {

bool PreprocessOptions::Check(std::string* error) const {
  LINESEG_OPTION_IN("preprocess", smoothing_sigma_px, 0.0, 10.0);
  LINESEG_OPTION_IN("preprocess", exposure_min_median, 0.0, exposure_max_median);
  LINESEG_OPTION_LE("preprocess", exposure_max_median, 255.0);
  LINESEG_OPTION_IN("preprocess", exposure_max_gain, 1.0, 64.0);
  return true;
}

double ExposureGain(const cv::Mat& luma, const PreprocessOptions& options) {
  if (options.exposure_min_median <= 0 && options.exposure_max_median >= 255) return 1.0;
  int histogram[256] = {0};
  for (int y = 0; y < luma.rows; ++y) {
    const uint8_t* p = luma.ptr<uint8_t>(y);
    for (int x = 0; x < luma.cols; ++x) ++histogram[p[x]];
  }
  const int64_t n = static_cast<int64_t>(luma.rows) * luma.cols;
  int64_t seen = 0;
  int median = 0;
  for (; median < 256; ++median) {
    seen += histogram[median];
    if (2 * seen >= n) break;
  }
  // The median of a frame is at least 0.5 so that a black frame gets the largest gain.
  const double m = std::max(0.5, static_cast<double>(median));
  double g = 1.0;
  if (m < options.exposure_min_median) g = options.exposure_min_median / m;
  if (m > options.exposure_max_median) g = options.exposure_max_median / m;
  return std::clamp(g, 1.0 / options.exposure_max_gain, options.exposure_max_gain);
}

cv::Mat SmoothGrey(const cv::Mat& image, double sigma_px) {
  if (sigma_px <= 0.0) return image.clone();
  const int radius = static_cast<int>(std::ceil(3.0 * sigma_px));
  cv::Mat out;
  cv::GaussianBlur(image, out, cv::Size(2 * radius + 1, 2 * radius + 1), sigma_px, sigma_px,
                   cv::BORDER_REPLICATE);
  return out;
}

namespace {

// 8-bit BGR or grey view of `image` (alpha dropped, 16 bit scaled).
cv::Mat To8Bit(const cv::Mat& image) {
  if (image.empty()) throw Error("preprocess: the image is empty");
  const int depth = image.depth();
  const int channels = image.channels();
  if ((depth != CV_8U && depth != CV_16U) ||
      !(channels == 1 || channels == 3 || channels == 4)) {
    std::ostringstream s;
    s << "preprocess: unsupported image type (depth " << depth << ", " << channels
      << " channels); expected 8 or 16 bit unsigned with 1, 3 or 4 channels";
    throw Error(s.str());
  }
  cv::Mat eight;
  if (depth == CV_16U) {
    image.convertTo(eight, CV_8U, 255.0 / 65535.0);
  } else {
    eight = image;
  }
  if (channels == 4) {
    cv::Mat bgr;
    cv::cvtColor(eight, bgr, cv::COLOR_BGRA2BGR);
    return bgr;
  }
  return eight;
}

}  // namespace

PreprocessedImage Preprocess(const cv::Mat& image, const PreprocessOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  const cv::Mat original = To8Bit(image);
  cv::Mat eight = original;
  PreprocessedImage out;
  if (options.exposure_min_median > 0 || options.exposure_max_median < 255) {
    cv::Mat luma;
    if (eight.channels() == 1) luma = eight;
    else cv::cvtColor(eight, luma, cv::COLOR_BGR2GRAY);
    out.exposure_gain = ExposureGain(luma, options);
    if (out.exposure_gain != 1.0) {
      cv::Mat scaled;
      eight.convertTo(scaled, CV_8U, out.exposure_gain);
      eight = scaled;
    }
  }
  cv::Mat grey;
  if (eight.channels() == 1) {
    grey = eight;
    if (options.compute_yuv) {
      const cv::Mat planes[3] = {grey, cv::Mat(grey.size(), CV_8UC1, cv::Scalar(128)),
                                 cv::Mat(grey.size(), CV_8UC1, cv::Scalar(128))};
      cv::merge(planes, 3, out.yuv);
    }
  } else if (!options.compute_yuv) {
    cv::cvtColor(eight, grey, cv::COLOR_BGR2GRAY);
  } else {
    cv::Mat yuv;
    cv::cvtColor(eight, yuv, cv::COLOR_BGR2YUV);
    cv::extractChannel(yuv, grey, 0);
    if (options.compute_yuv) out.yuv = yuv;
  }
  if (out.exposure_gain != 1.0 && !options.exposure_for_lines) {
    // The grey of the paper's path, from the unscaled image (the luma of COLOR_BGR2YUV when
    // YUV is computed, as above, so the lines are bit-identical to the paper's).
    if (original.channels() == 1) {
      grey = original;
    } else if (options.compute_yuv) {
      cv::Mat yuv;
      cv::cvtColor(original, yuv, cv::COLOR_BGR2YUV);
      cv::extractChannel(yuv, grey, 0);
    } else {
      cv::cvtColor(original, grey, cv::COLOR_BGR2GRAY);
    }
  }
  out.grey = SmoothGrey(grey, options.smoothing_sigma_px);
  if (options.compute_yuv && options.smooth_yuv) {
    out.yuv = SmoothGrey(out.yuv, options.smoothing_sigma_px);
  }
  return out;
}

}  // namespace lineseg
