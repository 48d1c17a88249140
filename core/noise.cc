#include "core/noise.h"

#include <cstdlib>
#include <string>
#include <vector>

#include "core/error.h"

namespace lineseg {

double EstimateNoiseSigma(const cv::Mat& channel) {
  if (channel.depth() != CV_8U || (channel.channels() != 1 && channel.channels() != 3)) {
    throw Error("EstimateNoiseSigma: expected CV_8UC1 or CV_8UC3, got type " +
                std::to_string(channel.type()));
  }
  const int width = channel.cols, height = channel.rows, cn = channel.channels();
  if (width < 3 || height < 3) return 0.0;
  // |I * N| <= 16 * 255 = 4080: a histogram gives the exact median in one pass.
  std::vector<int64_t> histogram(16 * 255 + 1, 0);
  for (int y = 1; y + 1 < height; ++y) {
    const uint8_t* r0 = channel.ptr<uint8_t>(y - 1);
    const uint8_t* r1 = channel.ptr<uint8_t>(y);
    const uint8_t* r2 = channel.ptr<uint8_t>(y + 1);
    for (int x = 1; x + 1 < width; ++x) {
      const int a = (x - 1) * cn, b = x * cn, c = (x + 1) * cn;
      const int v = (r0[a] + r0[c] + r2[a] + r2[c]) - 2 * (r0[b] + r1[a] + r1[c] + r2[b]) +
                    4 * r1[b];
      ++histogram[std::abs(v)];
    }
  }
  const int64_t n = static_cast<int64_t>(width - 2) * (height - 2);
  // Median of the absolute responses: the smallest value with at least half of them below
  // or at it.
  int64_t seen = 0;
  int median = 0;
  for (int v = 0; v < static_cast<int>(histogram.size()); ++v) {
    seen += histogram[v];
    if (2 * seen >= n) {
      median = v;
      break;
    }
  }
  return median / (6.0 * 0.6745);
}

}  // namespace lineseg
