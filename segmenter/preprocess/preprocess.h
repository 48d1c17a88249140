#pragma once
// Stage 1 of the paper's pipeline: the images the later stages need.
//
//  * `grey` (CV_8UC1) feeds the edge detector (stage 2). It is the luma Y of BT.601,
//        Y = 0.299 R + 0.587 G + 0.114 B,
//    the same weights as cv::COLOR_BGR2GRAY, optionally Gaussian smoothed.
//  * `yuv` (CV_8UC3, channels Y, U, V) feeds the colour statistics (stages 8-9). It is
//    OpenCV's COLOR_BGR2YUV, i.e. analogue BT.601 YUV offset to 8 bit:
//        U = 0.492 (B - Y) + 128,   V = 0.877 (R - Y) + 128,
//    clamped to [0, 255]. A grey input has U = V = 128. `yuv` is never smoothed by
//    `smoothing_sigma_px` unless `smooth_yuv` is set, so colour statistics see the pixels.
//
// Input: any image from lineseg::ReadImage: 1, 3 (BGR) or 4 (BGRA, alpha dropped)
// channels, CV_8U or CV_16U (scaled by 255/65535 with rounding).

#include <opencv2/core.hpp>
#include <string>

namespace lineseg {

struct PreprocessOptions {
  // Standard deviation of the Gaussian applied to `grey` before edge detection, in
  // pixels; 0 disables smoothing. OpenCV's Canny does not smooth (its Sobel aperture is
  // the only low-pass), so without it sensor noise and JPEG blocking become edges.
  // Default 0.7 px: on the York Urban training photos 0.7 kept more faint edges than 1.0
  // (recall +0.06 at the same thresholds) while 0 and 0.5 let noise break the lines
  // (segmenter/README.md). Range [0, 10]. Kernel size 2*ceil(3 sigma)+1.
  double smoothing_sigma_px = 0.7;

  // Also smooth `yuv` with the same Gaussian. Off by default: the homogeneity test
  // measures the colour spread of the pixels themselves.
  bool smooth_yuv = false;

  // Compute `yuv` at all. The line detector alone needs only `grey`; switching this off
  // saves the colour conversion (about 1 ms at 640x480).
  bool compute_yuv = true;

  // Exposure normalisation (issue 11; off by default, the paper has none). With m the
  // median of the luma Y of the 8-bit input, every channel is multiplied by
  //     g = exposure_min_median / m   if m < exposure_min_median,
  //     g = exposure_max_median / m   if m > exposure_max_median,
  //     g = 1                          otherwise,
  // g clamped to [1 / exposure_max_gain, exposure_max_gain], with rounding and 8-bit
  // saturation, before grey and YUV are computed. A camera's exposure is a gain on the
  // linear signal, and a gain stays a gain through a power-law gamma, so this undoes a
  // wrong exposure up to the clipped and the quantised levels; frames whose median is
  // already in [min, max] are untouched. Both 0 / 255 (default) switch it off.
  // [8-bit levels], 0 <= min <= max <= 255.
  double exposure_min_median = 0.0;
  double exposure_max_median = 255.0;
  // Largest correction, either way (dimensionless, >= 1). Typical 4: a quarter of the
  // exposure still has about 6 bits of signal; beyond that the noise is amplified too.
  double exposure_max_gain = 4.0;
  // Apply the gain to `grey` too (true), or only to `yuv` (false: the lines of stages 2-5
  // are the paper's, only the colour statistics of stages 8-9 see the normalised image).
  bool exposure_for_lines = true;

  bool Check(std::string* error) const;
};

struct PreprocessedImage {
  cv::Mat grey;  // CV_8UC1, smoothed when smoothing_sigma_px > 0.
  cv::Mat yuv;   // CV_8UC3 (Y, U, V), empty when compute_yuv is false.
  double exposure_gain = 1.0;  // g of the exposure normalisation (1 when off)
};

// g of the exposure normalisation for an 8-bit luma image (the rule above).
double ExposureGain(const cv::Mat& luma, const PreprocessOptions& options);

// Throws lineseg::Error for an empty image or an unsupported type (depth other than
// 8/16 bit unsigned, or 2 / more than 4 channels), naming the type.
PreprocessedImage Preprocess(const cv::Mat& image, const PreprocessOptions& options);

// The Gaussian smoothing alone (a no-op copy for sigma 0), shared with tools that start
// from an already grey image.
cv::Mat SmoothGrey(const cv::Mat& grey, double sigma_px);

}  // namespace lineseg
