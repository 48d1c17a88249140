#include "segmenter/edges/edges.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/noise.h"
#include "core/option_checks.h"

namespace lineseg {

namespace {

// tan(22.5 deg) in 15-bit fixed point, rounded: 0.41421356 * 2^15 = 13573.0.
constexpr int kTan22Shift = 15;
constexpr int kTan22 = 13573;

// |v| without a branch (vectorises with SSE2).
inline int32_t Abs(int32_t v) { return (v ^ (v >> 31)) - (v >> 31); }

// The 3x3 Sobel derivatives of one row (BORDER_REPLICATE) and their magnitude. above,
// row and below are the rows y - 1, y, y + 1 (the edge row itself at the image border).
// mag has one zero entry on each side: mag[-1] = mag[cols] = 0.
void SobelRow(const uint8_t* above, const uint8_t* row, const uint8_t* below, int cols, bool l2,
              int16_t* dx, int16_t* dy, int32_t* mag) {
  auto derivatives = [&](int x, int l, int r) {
    dx[x] =
        static_cast<int16_t>((above[r] - above[l]) + 2 * (row[r] - row[l]) + (below[r] - below[l]));
    dy[x] = static_cast<int16_t>((below[l] + 2 * below[x] + below[r]) -
                                 (above[l] + 2 * above[x] + above[r]));
  };
  derivatives(0, 0, std::min(1, cols - 1));
  // Interior: the same formula with unclamped neighbours (vectorised by the compiler).
  for (int x = 1; x + 1 < cols; ++x) {
    dx[x] = static_cast<int16_t>((above[x + 1] - above[x - 1]) + 2 * (row[x + 1] - row[x - 1]) +
                                 (below[x + 1] - below[x - 1]));
    dy[x] = static_cast<int16_t>((below[x - 1] + 2 * below[x] + below[x + 1]) -
                                 (above[x - 1] + 2 * above[x] + above[x + 1]));
  }
  if (cols > 1) derivatives(cols - 1, cols - 2, cols - 1);
  if (l2) {
    for (int x = 0; x < cols; ++x) mag[x] = int32_t{dx[x]} * dx[x] + int32_t{dy[x]} * dy[x];
  } else {
    for (int x = 0; x < cols; ++x) mag[x] = Abs(dx[x]) + Abs(dy[x]);
  }
  mag[-1] = mag[cols] = 0;
}

// Canny with a 3x3 Sobel aperture, the same edge map as cv::Canny(grey, edges, low, high,
// 3, l2) (tested pixel for pixel in edges_test.cc), in one pass over three rolling rows:
//  1. gradient: 3x3 Sobel dx, dy (BORDER_REPLICATE), magnitude dx^2 + dy^2 (L2; the
//     thresholds are squared) or |dx| + |dy|, 0 outside the image;
//  2. non-maximum suppression along the gradient direction quantised to 0, 45, 90, 135
//     degrees: with tan 22.5 deg = kTan22 / 2^15, the direction is horizontal when
//     |dy| 2^15 < kTan22 |dx|, vertical when |dy| 2^15 > (kTan22 + 2^16) |dx| (tan 67.5 deg
//     = 2 + tan 22.5 deg), else diagonal. A pixel with magnitude m > low survives when m
//     beats both neighbours across the edge: strictly the near one (left, above) and not
//     less than the far one for the axis directions, strictly both on the diagonals (up-
//     left and down-right when dx and dy have the same sign, else up-right, down-left);
//  3. hysteresis: every survivor 8-connected through survivors to one with m > high.
// Integer arithmetic throughout (the products stay below 2^27). Step 2 is written without
// branches so that the compiler vectorises it: about half the pixels of a York photo pass
// the low threshold, in no predictable pattern.
cv::Mat CannyAperture3(const cv::Mat& grey, double low_threshold, double high_threshold, bool l2) {
  if (low_threshold > high_threshold) std::swap(low_threshold, high_threshold);
  if (l2) {
    low_threshold = std::min(32767.0, low_threshold);
    high_threshold = std::min(32767.0, high_threshold);
    if (low_threshold > 0) low_threshold *= low_threshold;
    if (high_threshold > 0) high_threshold *= high_threshold;
  }
  const int low = cvFloor(low_threshold), high = cvFloor(high_threshold);
  const int rows = grey.rows, cols = grey.cols;
  // Working map with a one-pixel frame: 0 = not an edge, 1 = survivor (weak), 2 = edge.
  const int stride = cols + 2;
  std::vector<uint8_t> map(static_cast<size_t>(stride) * (rows + 2), 0);
  std::vector<uint8_t*> stack;
  // Three rolling rows of derivatives and magnitudes (magnitudes with a zero frame).
  std::vector<int16_t> dx(3 * static_cast<size_t>(cols)), dy(3 * static_cast<size_t>(cols));
  std::vector<int32_t> mag(3 * static_cast<size_t>(stride), 0);
  auto slot = [](int y) { return (y + 3) % 3; };  // y >= -1
  auto compute = [&](int y) {  // row y into its slot; rows outside the image are 0
    const int k = slot(y);
    int32_t* m = mag.data() + k * stride + 1;
    if (y < 0 || y >= rows) {
      std::fill(m - 1, m + cols + 1, 0);
      return;
    }
    SobelRow(grey.ptr<uint8_t>(std::max(y - 1, 0)), grey.ptr<uint8_t>(y),
             grey.ptr<uint8_t>(std::min(y + 1, rows - 1)), cols, l2, dx.data() + k * cols,
             dy.data() + k * cols, m);
  };
  compute(-1);
  compute(0);
  for (int y = 0; y < rows; ++y) {
    compute(y + 1);
    const int32_t* above = mag.data() + slot(y - 1) * stride + 1;
    const int32_t* here = mag.data() + slot(y) * stride + 1;
    const int32_t* below = mag.data() + slot(y + 1) * stride + 1;
    const int16_t* gx = dx.data() + slot(y) * cols;
    const int16_t* gy = dy.data() + slot(y) * cols;
    uint8_t* out = map.data() + (y + 1) * stride + 1;
    for (int x = 0; x < cols; ++x) {
      // Conditions as 0 / 1 and selections as masks (0 or all ones), so the loop has no
      // branch to keep it from being vectorised.
      const int32_t m = here[x];
      // ay > tan22_ax + (ax << 16) written as (|dy| - 2 |dx|) 2^15 > tan22_ax, so that
      // the only product is int16 x int16 (one SIMD multiply).
      const int16_t ax = static_cast<int16_t>(Abs(gx[x]));
      const int16_t ay = static_cast<int16_t>(Abs(gy[x]));
      const int32_t tan22_ax = int32_t{ax} * int16_t{kTan22};
      const int32_t horizontal = -static_cast<int32_t>((int32_t{ay} << kTan22Shift) < tan22_ax);
      const int32_t vertical =
          -static_cast<int32_t>((int32_t{ay} - 2 * int32_t{ax}) * (1 << kTan22Shift) > tan22_ax);
      const int32_t same_sign = ~((gx[x] ^ gy[x]) >> 31);
      const int32_t peak_h = (m > here[x - 1]) & (m >= here[x + 1]);
      const int32_t peak_v = (m > above[x]) & (m >= below[x]);
      const int32_t peak_d = (same_sign & ((m > above[x - 1]) & (m > below[x + 1]))) |
                             (~same_sign & ((m > above[x + 1]) & (m > below[x - 1])));
      const int32_t peak =
          (horizontal & peak_h) | (~horizontal & ((vertical & peak_v) | (~vertical & peak_d)));
      out[x] = static_cast<uint8_t>(((m > low) & peak) + ((m > high) & peak));
    }
    // Push the strong pixels (value 2: bit 1 of the byte), eight bytes at a time.
    int x = 0;
    for (; x + 8 <= cols; x += 8) {
      uint64_t word;
      std::memcpy(&word, out + x, sizeof(word));
      word &= 0x0202020202020202ull;
      while (word != 0) {
        stack.push_back(out + x + (std::countr_zero(word) >> 3));
        word &= word - 1;
      }
    }
    for (; x < cols; ++x) {
      if (out[x] == 2) stack.push_back(out + x);
    }
  }
  while (!stack.empty()) {
    uint8_t* p = stack.back();
    stack.pop_back();
    auto grow = [&stack](uint8_t* q) {
      if (*q == 1) {
        *q = 2;
        stack.push_back(q);
      }
    };
    grow(p - stride - 1);
    grow(p - stride);
    grow(p - stride + 1);
    grow(p - 1);
    grow(p + 1);
    grow(p + stride - 1);
    grow(p + stride);
    grow(p + stride + 1);
  }
  cv::Mat edges(rows, cols, CV_8UC1);
  for (int y = 0; y < rows; ++y) {
    const uint8_t* in = map.data() + (y + 1) * stride + 1;
    uint8_t* out = edges.ptr<uint8_t>(y);
    for (int x = 0; x < cols; ++x) out[x] = static_cast<uint8_t>(in[x] >> 1) * 255;
  }
  return edges;
}

}  // namespace

bool EdgeOptions::Check(std::string* error) const {
  LINESEG_OPTION_GE("edges", low_threshold, 0.0);
  LINESEG_OPTION_GE("edges", high_threshold, low_threshold);
  LINESEG_OPTION_GT("edges", low_ratio, 0.0);
  LINESEG_OPTION_GE("edges", high_ratio, low_ratio);
  LINESEG_OPTION_GE("edges", min_low_threshold, 0.0);
  LINESEG_OPTION_ONE_OF("edges", aperture_size, 3, 5, 7);
  LINESEG_OPTION_IN("edges", noise_free_sigma, 0.0, 255.0);
  LINESEG_OPTION_IN("edges", noise_low_factor, 0.0, 1000.0);
  LINESEG_OPTION_IN("edges", noise_high_factor, 0.0, 1000.0);
  LINESEG_OPTION_IN("edges", chroma_gain, 0.0, 20.0);
  LINESEG_OPTION_IN("edges", chroma_noise_low_factor, 0.0, 1000.0);
  LINESEG_OPTION_IN("edges", chroma_noise_high_factor, 0.0, 1000.0);
  return true;
}

namespace {

EdgeThresholds ModeThresholds(const cv::Mat& grey, const EdgeOptions& options);

}  // namespace

EdgeThresholds ChooseEdgeThresholds(const cv::Mat& grey, const EdgeOptions& options) {
  EdgeThresholds t = ModeThresholds(grey, options);
  if (options.noise_low_factor > 0 || options.noise_high_factor > 0) {
    const double sigma_n = std::max(0.0, EstimateNoiseSigma(grey) - options.noise_free_sigma);
    t.low = std::max(t.low, options.noise_low_factor * sigma_n);
    t.high = std::max({t.high, t.low, options.noise_high_factor * sigma_n});
  }
  return t;
}

namespace {

EdgeThresholds ModeThresholds(const cv::Mat& grey, const EdgeOptions& options) {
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

}  // namespace

cv::Mat DetectEdges(const cv::Mat& grey, const EdgeOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (grey.empty() || grey.type() != CV_8UC1) {
    throw Error("edges: expected a non-empty CV_8UC1 grey image, got type " +
                std::to_string(grey.type()));
  }
  const EdgeThresholds t = ChooseEdgeThresholds(grey, options);
  if (options.aperture_size == 3) return CannyAperture3(grey, t.low, t.high, options.l2_gradient);
  cv::Mat edges;
  cv::Canny(grey, edges, t.low, t.high, options.aperture_size, options.l2_gradient);
  return edges;
}

}  // namespace lineseg
