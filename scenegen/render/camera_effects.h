#pragma once
// What a camera does to the linear radiance the renderer computes (CPU, pure functions).

#include <cstdint>
#include <opencv2/core.hpp>
#include <random>
#include <string>

#include "scenegen/world/world.h"

namespace lineseg::scenegen {

// Checks every CameraEffects field against its valid range; on failure writes a message
// naming the field, its value and the range to *error and returns false.
bool CheckCameraEffects(const CameraEffects& effects, std::string* error);

// Turns linear radiance (CV_32FC3, BGR, 1.0 = full scale of the sensor) into the CV_8UC3
// BGR image a camera would deliver. Steps, in this order (x is one channel of one pixel):
//  1. exposure:   x *= exposure.
//  2. vignetting: x *= 1 - vignetting * (r / r_corner)^2, r the distance of the pixel
//                 centre from the image centre ((W-1)/2, (H-1)/2), r_corner that of pixel
//                 (0, 0); so the corners lose the fraction `vignetting`.
//  3. blur:       Gaussian, sigma = blur_sigma_px, kernel radius ceil(3 sigma) (OpenCV's
//                 default size for float images), reflected borders; skipped when 0.
//  4. noise:      x += sigma * n with sigma^2 = shot_noise^2 * max(x, 0) + read_noise^2 and
//                 n ~ N(0, 1); row j draws from GaussianSource(NoiseRowSeed(noise_seed,
//                 j)) in column, channel (B, G, R) order; skipped when both are 0.
//  5. gamma:      clip to [0, 1], encode y = x^(1 / gamma).
//  6. quantize:   round(255 y) to 8 bits.
//  7. JPEG:       when jpeg_quality > 0, encode and decode at that quality (libjpeg via
//                 OpenCV) so blocking and ringing are those a JPEG camera would deliver.
// Deterministic: the same input and effects give the same bytes (rows are processed in
// parallel, each independently of the others and of the thread count).
// Throws lineseg::Error when the input is not CV_32FC3 or CheckCameraEffects fails.
cv::Mat ApplyCameraEffects(const cv::Mat& radiance_bgr32f, const CameraEffects& effects);

// Standard normal deviates by the Box-Muller transform (float, one 64-bit draw per pair)
// over a 64-bit Mersenne Twister (not std::normal_distribution, whose algorithm differs
// between standard libraries). Deviates are bounded by 5.8 (24-bit uniforms).
class GaussianSource {
 public:
  explicit GaussianSource(uint64_t seed);
  float Next();

 private:
  std::mt19937_64 rng_;
  float spare_ = 0.0f;
  bool has_spare_ = false;
};

// The seed of row `row`'s noise stream (a SplitMix64 hash of noise_seed and row).
uint64_t NoiseRowSeed(uint64_t noise_seed, int row);

}  // namespace lineseg::scenegen
