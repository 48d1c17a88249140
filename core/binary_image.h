#pragma once
// Scanning sparse binary images (edge maps: about 15% of the pixels of a York Urban photo
// are Canny edges, fewer after thinning).

#include <bit>
#include <cstdint>
#include <cstring>
#include <opencv2/core.hpp>

namespace lineseg {

static_assert(std::endian::native == std::endian::little,
              "ForEachNonZero reads bytes as little endian words");

// Calls visit(x, y) for every non-zero pixel of a CV_8UC1 image, in raster order (rows top
// to bottom, each left to right). Eight pixels are read as one 64-bit word and only its
// non-zero bytes are visited, so the cost is about one load per 8 pixels plus one call per
// foreground pixel. The image may be a non-continuous view (ROI).
template <typename Visit>
void ForEachNonZero(const cv::Mat& image, Visit&& visit) {
  CV_Assert(image.type() == CV_8UC1);
  for (int y = 0; y < image.rows; ++y) {
    const uint8_t* row = image.ptr<uint8_t>(y);
    int x = 0;
    for (; x + 8 <= image.cols; x += 8) {
      uint64_t word;
      std::memcpy(&word, row + x, sizeof(word));
      // Set bytes from the lowest address up: byte k is bits 8k..8k+7 (little endian).
      while (word != 0) {
        const int k = std::countr_zero(word) >> 3;
        visit(x + k, y);
        word &= ~(uint64_t{0xff} << (8 * k));
      }
    }
    for (; x < image.cols; ++x) {
      if (row[x]) visit(x, y);
    }
  }
}

}  // namespace lineseg
