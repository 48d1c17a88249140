#include "core/noise.h"

#include <cstdint>
#include <cstdlib>
#include <string>
#include <utility>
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
  // N is the outer product of [1 -2 1] with itself, so I * N is the row filter
  // h = I(x-1) - 2 I(x) + I(x+1) of three rows combined as h(y-1) - 2 h(y) + h(y+1); the
  // rows of h roll through three buffers (int16: |h| <= 510, |I * N| <= 16 * 255 = 4080),
  // each computed once, in loops without branches. The same integers as the 3x3 sum.
  const int inner = width - 2;
  std::vector<uint8_t> gathered(cn == 1 ? 0 : static_cast<size_t>(width));
  std::vector<int16_t> rows(3 * static_cast<size_t>(inner));
  auto filter_row = [&](int y, int16_t* h) {
    const uint8_t* r = channel.ptr<uint8_t>(y);
    if (cn != 1) {
      for (int x = 0; x < width; ++x) gathered[x] = r[x * cn];
      r = gathered.data();
    }
    for (int x = 0; x < inner; ++x) h[x] = static_cast<int16_t>(r[x] + r[x + 2] - 2 * r[x + 1]);
  };
  int16_t* h[3] = {rows.data(), rows.data() + inner, rows.data() + 2 * inner};
  filter_row(0, h[0]);
  filter_row(1, h[1]);
  // A histogram of |I * N| gives the exact median in one pass. Four interleaved ones, summed
  // at the end: most responses of a clean image are 0, and increments of one counter in a
  // row wait for each other (a store-to-load chain); four counters per value break it.
  constexpr int kBins = 16 * 255 + 1;
  std::vector<uint32_t> partial(4 * static_cast<size_t>(kBins), 0);
  uint32_t* const h0 = partial.data();
  uint32_t* const h1 = h0 + kBins;
  uint32_t* const h2 = h1 + kBins;
  uint32_t* const h3 = h2 + kBins;
  std::vector<uint16_t> response(static_cast<size_t>(inner));
  for (int y = 1; y + 1 < height; ++y) {
    filter_row(y + 1, h[2]);
    const int16_t *above = h[0], *here = h[1], *below = h[2];
    for (int x = 0; x < inner; ++x) {
      const int v = above[x] + below[x] - 2 * here[x];
      response[x] = static_cast<uint16_t>(v < 0 ? -v : v);
    }
    int x = 0;
    for (; x + 4 <= inner; x += 4) {
      ++h0[response[x]];
      ++h1[response[x + 1]];
      ++h2[response[x + 2]];
      ++h3[response[x + 3]];
    }
    for (; x < inner; ++x) ++h0[response[x]];
    std::swap(h[0], h[1]);
    std::swap(h[1], h[2]);
  }
  const int64_t n = static_cast<int64_t>(width - 2) * (height - 2);
  // Median of the absolute responses: the smallest value with at least half of them below
  // or at it.
  int64_t seen = 0;
  int median = 0;
  for (int v = 0; v < kBins; ++v) {
    seen += int64_t{h0[v]} + h1[v] + h2[v] + h3[v];
    if (2 * seen >= n) {
      median = v;
      break;
    }
  }
  return median / (6.0 * 0.6745);
}

}  // namespace lineseg
