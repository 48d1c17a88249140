#include "scenegen/render/camera_effects.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/error.h"

namespace lineseg::scenegen {
namespace {

bool InRange(const char* field, double value, double lo, double hi, std::string* error) {
  if (std::isfinite(value) && value >= lo && value <= hi) return true;
  std::ostringstream s;
  s << "camera effects: " << field << " = " << value << " is out of range [" << lo << ", "
    << hi << "]";
  *error = s.str();
  return false;
}

// The 8-bit level of linear value x is round(255 * x^(1/gamma)) after clipping to [0, 1].
// Level k >= 1 starts at t_k = ((k - 0.5) / 255)^gamma, so the level is the number of
// thresholds <= x: exact, and much cheaper than a pow() per sample. To find it fast, a
// table gives the level at the start of each of kBins equal bins of [0, 1]; from there a
// few threshold comparisons finish (at most 2 for gamma <= 2.2: the narrowest level, level
// 1, is wider than a bin; more for larger gammas, still exact).
class GammaQuantizer {
 public:
  explicit GammaQuantizer(double gamma) {
    for (int k = 1; k <= 255; ++k) {
      thresholds_[k - 1] = static_cast<float>(std::pow((k - 0.5) / 255.0, gamma));
    }
    thresholds_[255] = std::numeric_limits<float>::infinity();
    int level = 0;
    for (int b = 0; b < kBins; ++b) {
      const float x = static_cast<float>(b) / kBins;
      while (x >= thresholds_[level]) ++level;
      bin_level_[b] = static_cast<uint8_t>(level);
    }
  }
  uint8_t operator()(float x) const {
    if (!(x > 0.0f)) return 0;  // also NaN
    if (x >= 1.0f) return 255;
    int level = bin_level_[static_cast<int>(x * kBins)];
    while (x >= thresholds_[level]) ++level;
    return static_cast<uint8_t>(level);
  }

 private:
  static constexpr int kBins = 1 << 16;
  std::array<float, 256> thresholds_;  // thresholds_[k] = start of level k + 1
  std::array<uint8_t, kBins> bin_level_;
};

}  // namespace

GaussianSource::GaussianSource(uint64_t seed) : rng_(seed) {}

uint64_t NoiseRowSeed(uint64_t noise_seed, int row) {
  // SplitMix64's finalizer over seed + (row + 1) * golden ratio: nearby seeds and rows give
  // unrelated Mersenne Twister states.
  uint64_t z = noise_seed + (static_cast<uint64_t>(row) + 1) * 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

float GaussianSource::Next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Box-Muller in float (a third of the double cost; a camera's noise needs no more): 24
  // random bits each, u1 in (0, 1] so log(u1) is finite (the largest |n| is then
  // sqrt(-2 ln 2^-24) = 5.8), u2 in [0, 1).
  constexpr float kTwoPowMinus24 = 1.0f / 16777216.0f;
  const uint64_t bits = rng_();
  const float u1 = (static_cast<float>(bits >> 40) + 1.0f) * kTwoPowMinus24;
  const float u2 = static_cast<float>((bits >> 16) & 0xffffff) * kTwoPowMinus24;
  const float r = std::sqrt(-2.0f * std::log(u1));
  const float phi = 2.0f * static_cast<float>(M_PI) * u2;
  spare_ = r * std::sin(phi);
  has_spare_ = true;
  return r * std::cos(phi);
}

bool CheckCameraEffects(const CameraEffects& e, std::string* error) {
  return InRange("exposure", e.exposure, 1e-6, 1e6, error) &&
         InRange("vignetting", e.vignetting, 0.0, 1.0, error) &&
         InRange("blur_sigma_px", e.blur_sigma_px, 0.0, 50.0, error) &&
         InRange("shot_noise", e.shot_noise, 0.0, 1.0, error) &&
         InRange("read_noise", e.read_noise, 0.0, 1.0, error) &&
         InRange("gamma", e.gamma, 0.1, 10.0, error) &&
         InRange("jpeg_quality", e.jpeg_quality, 0, 100, error);
}

cv::Mat ApplyCameraEffects(const cv::Mat& radiance_bgr32f, const CameraEffects& effects) {
  if (radiance_bgr32f.type() != CV_32FC3 || radiance_bgr32f.empty()) {
    throw Error("ApplyCameraEffects: expected a non-empty CV_32FC3 radiance image");
  }
  std::string error;
  if (!CheckCameraEffects(effects, &error)) throw Error(error);
  const int w = radiance_bgr32f.cols, h = radiance_bgr32f.rows;

  // Every step before the JPEG works row by row (the noise of row j has its own stream,
  // NoiseRowSeed), so rows run in parallel and the result does not depend on how they are
  // scheduled.
  const double cu = 0.5 * (w - 1), cv_ = 0.5 * (h - 1);
  const double r2_corner = std::max(cu * cu + cv_ * cv_, 1e-12);
  // 1 + 2: exposure and vignetting.
  cv::Mat x(h, w, CV_32FC3);
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
    for (int j = rows.start; j < rows.end; ++j) {
      const cv::Vec3f* in = radiance_bgr32f.ptr<cv::Vec3f>(j);
      cv::Vec3f* out = x.ptr<cv::Vec3f>(j);
      for (int i = 0; i < w; ++i) {
        const double r2 = (i - cu) * (i - cu) + (j - cv_) * (j - cv_);
        const float gain =
            static_cast<float>(effects.exposure * (1.0 - effects.vignetting * r2 / r2_corner));
        out[i] = in[i] * gain;
      }
    }
  });

  // 3: blur.
  if (effects.blur_sigma_px > 0.0f) {
    cv::GaussianBlur(x, x, cv::Size(0, 0), effects.blur_sigma_px, effects.blur_sigma_px,
                     cv::BORDER_REFLECT_101);
  }

  // 4: shot + read noise; 5 + 6: clip, gamma, quantization.
  const bool noise = effects.shot_noise > 0.0f || effects.read_noise > 0.0f;
  const float shot2 = effects.shot_noise * effects.shot_noise;
  const float read2 = effects.read_noise * effects.read_noise;
  // The quantizer's 64k-entry table, built once per thread and gamma (not per frame).
  thread_local std::unique_ptr<GammaQuantizer> cached;
  thread_local double cached_gamma = -1.0;
  if (!cached || cached_gamma != effects.gamma) {
    cached = std::make_unique<GammaQuantizer>(effects.gamma);
    cached_gamma = effects.gamma;
  }
  const GammaQuantizer* quantize = cached.get();
  cv::Mat image(h, w, CV_8UC3);
  cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
    for (int j = rows.start; j < rows.end; ++j) {
      float* p = x.ptr<float>(j);
      if (noise) {
        GaussianSource gauss(NoiseRowSeed(effects.noise_seed, j));
        for (int k = 0; k < 3 * w; ++k) {
          p[k] += std::sqrt(shot2 * std::max(0.0f, p[k]) + read2) * gauss.Next();
        }
      }
      uint8_t* q = image.ptr<uint8_t>(j);
      for (int k = 0; k < 3 * w; ++k) q[k] = (*quantize)(p[k]);
    }
  });

  // 7: JPEG round trip.
  if (effects.jpeg_quality > 0) {
    std::vector<uchar> bytes;
    cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, effects.jpeg_quality});
    image = cv::imdecode(bytes, cv::IMREAD_COLOR);
  }
  return image;
}

}  // namespace lineseg::scenegen
