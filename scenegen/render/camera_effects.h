#pragma once
// What a camera does to the linear radiance the renderer computes (CPU, pure functions).

#include <cstdint>
#include <opencv2/core.hpp>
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

// Standard normal deviates by the ziggurat method (Marsaglia & Tsang, J. Stat. Softw. 5(8),
// 2000; 128 layers) over SplitMix64 (Steele, Lea & Flood, OOPSLA 2014), not
// std::normal_distribution, whose algorithm differs between standard libraries.
//
// Definition. f(x) = exp(-x^2 / 2) on x >= 0 is covered by 128 layers of equal area v: layer
// 0 is the rectangle [0, r] x [0, f(r)] plus the tail x > r, layer i >= 1 the rectangle
// [0, x_i] x [f(x_i), f(x_{i+1})], with x_1 = r, x_{i+1} = f^-1(v / x_i + f(x_i)), x_128 = 0,
// x_0 = v / f(r) (r = 3.442619855899, v = 9.91256303526217e-3 make the top layer close).
// A draw takes 32 random bits: 7 pick the layer i, 1 the sign, 24 a uniform u in [0, 1);
// z = u x_i is returned when z < x_{i+1} (inside the layer's part under the curve: about
// 98.8% of draws, one table look-up and one comparison). Otherwise, layer 0 samples the
// tail (Marsaglia 1964: a = -ln(u1) / r, b = -ln(u2) until 2b > a^2, deviate r + a) and a
// layer i >= 1 accepts z when a uniform height between f(x_i) and f(x_{i+1}) lies below
// f(z); a rejected draw starts again with fresh bits. The result is N(0, 1) exactly up to
// the 24-bit resolution of z within a layer (the tail is unbounded). Each 64-bit SplitMix64
// output serves two draws (its low, then its high 32 bits; a rejected draw takes the low half
// of a fresh output). 0.75 ms for the 330 000 deviates of a 384 x 288 frame, against 3.7 ms
// for the float Box-Muller over a Mersenne Twister it replaced (2026-12-24, one thread).
class GaussianSource {
 public:
  explicit GaussianSource(uint64_t seed) : state_(seed) {}
  // Writes the next n deviates to out. A call with an odd n leaves the last half of its
  // last output unused, so the sequence depends on how it is split into calls: one call a
  // row, as ApplyCameraEffects does.
  void Fill(float* out, int n);

 private:
  uint64_t state_;
};

// The seed of row `row`'s noise stream (a SplitMix64 hash of noise_seed and row).
uint64_t NoiseRowSeed(uint64_t noise_seed, int row);

}  // namespace lineseg::scenegen
