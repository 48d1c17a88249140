#pragma once
// Scanning sparse binary images (edge maps: about 15% of the pixels of a York Urban photo
// are Canny edges, fewer after thinning).

#include <cstdint>
#include <cstring>
#include <opencv2/core.hpp>
#include <vector>

namespace lineseg {

// Appends make(x, y) for every non-zero pixel of a CV_8UC1 image to *out, in raster order
// (rows top to bottom, each left to right). The image may be a non-continuous view (ROI).
//
// Written for speed on edge maps, where the foreground pixels sit in no predictable
// pattern: eight pixels are read as one 64-bit word and all-zero words are skipped; in any
// other word every pixel's value is stored and the end of the list advances by one for
// each non-zero byte, so no branch depends on a single pixel (a loop visiting only the
// set bytes mispredicted its exit at almost every word and was twice as slow).
template <typename T, typename Make>
void AppendNonZero(const cv::Mat& image, Make&& make, std::vector<T>* out) {
  CV_Assert(image.type() == CV_8UC1);
  const size_t start = out->size();
  // Room for every foreground pixel plus the stores past the last one (at most 7).
  out->resize(start + static_cast<size_t>(cv::countNonZero(image)) + 8);
  T* end = out->data() + start;
  for (int y = 0; y < image.rows; ++y) {
    const uint8_t* row = image.ptr<uint8_t>(y);
    int x = 0;
    for (; x + 8 <= image.cols; x += 8) {
      uint64_t word;
      std::memcpy(&word, row + x, sizeof(word));
      if (word == 0) continue;
      for (int k = 0; k < 8; ++k) {
        *end = make(x + k, y);
        end += row[x + k] != 0;
      }
    }
    for (; x < image.cols; ++x) {
      *end = make(x, y);
      end += row[x] != 0;
    }
  }
  out->resize(static_cast<size_t>(end - out->data()));
}

}  // namespace lineseg
