#pragma once
// PNG encoding with libdeflate (issue 15: several times faster than libpng + zlib at level 1
// on rendered frames, for files of about the same size). Lossless: ReadImage gives back the
// same samples.

#include <opencv2/core.hpp>
#include <string>

namespace lineseg {

// The bytes of a PNG file of `image`: CV_8U or CV_16U with 1 (grey), 3 (BGR, stored as RGB)
// or 4 (BGRA, stored as RGBA, alpha unassociated) channels; no ancillary chunks. Every row
// but the first uses filter type Up; `level` is libdeflate's (0..12; 1 is the fastest that
// compresses). Throws Error on another type or level.
std::string EncodePng(const cv::Mat& image, int level = 1);

}  // namespace lineseg
