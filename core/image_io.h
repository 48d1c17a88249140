#pragma once
// Image files through OpenImageIO: any format it reads (PNG, JPEG, TIFF, EXR, PNM, ...),
// 8 or 16 bit, grey or colour. In memory images are OpenCV matrices in OpenCV's channel
// order (BGR / BGRA).

#include <filesystem>
#include <opencv2/core.hpp>

namespace lineseg {

// Input limits of ReadImage, checked from the header before any pixel is allocated.
constexpr double kMaxImagePixels = 100e6;  // 100 megapixels (e.g. 12000 x 8333)
constexpr int kMaxImageChannels = 16;

// Reads an image as stored: 1, 3 or 4 channels (2 becomes 1, grey+alpha), depth CV_8U or
// CV_16U (floating-point files are scaled from [0,1] to CV_16U). Alpha is read unassociated
// (colours as stored, not premultiplied). Throws Error naming the file when it is missing, a
// folder, above the limits, or not a readable image (including a truncated one).
cv::Mat ReadImage(const std::filesystem::path& path);

// Converts any image from ReadImage to 8-bit BGR (grey is replicated, alpha dropped,
// 16 bit is scaled by 255/65535).
cv::Mat ToBgr8(const cv::Mat& image);

// Writes CV_8U or CV_16U, 1/3/4 channels, atomically (temporary name, then rename).
// The format follows the extension. `jpeg_quality` applies to JPEG files only.
void WriteImage(const std::filesystem::path& path, const cv::Mat& image, int jpeg_quality = 95);

}  // namespace lineseg
