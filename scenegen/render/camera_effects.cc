#include "scenegen/render/camera_effects.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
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
// thresholds <= x: exact, and much cheaper than a pow() per sample.
std::array<float, 255> GammaThresholds(double gamma) {
  std::array<float, 255> t;
  for (int k = 1; k <= 255; ++k) {
    t[k - 1] = static_cast<float>(std::pow((k - 0.5) / 255.0, gamma));
  }
  return t;
}

}  // namespace

GaussianSource::GaussianSource(uint64_t seed) : rng_(seed) {}

double GaussianSource::Next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // 53 random bits each: u1 in (0, 1] (so log(u1) is finite), u2 in [0, 1).
  constexpr double kTwoPow53 = 9007199254740992.0;
  const double u1 = (static_cast<double>(rng_() >> 11) + 1.0) / kTwoPow53;
  const double u2 = static_cast<double>(rng_() >> 11) / kTwoPow53;
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double phi = 2.0 * M_PI * u2;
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

  // 1 + 2: exposure and vignetting in one pass.
  cv::Mat x(h, w, CV_32FC3);
  const double cu = 0.5 * (w - 1), cv_ = 0.5 * (h - 1);
  const double r2_corner = std::max(cu * cu + cv_ * cv_, 1e-12);
  for (int j = 0; j < h; ++j) {
    const cv::Vec3f* in = radiance_bgr32f.ptr<cv::Vec3f>(j);
    cv::Vec3f* out = x.ptr<cv::Vec3f>(j);
    for (int i = 0; i < w; ++i) {
      const double r2 = (i - cu) * (i - cu) + (j - cv_) * (j - cv_);
      const float gain =
          static_cast<float>(effects.exposure * (1.0 - effects.vignetting * r2 / r2_corner));
      out[i] = in[i] * gain;
    }
  }

  // 3: blur.
  if (effects.blur_sigma_px > 0.0f) {
    cv::GaussianBlur(x, x, cv::Size(0, 0), effects.blur_sigma_px, effects.blur_sigma_px,
                     cv::BORDER_REFLECT_101);
  }

  // 4: shot + read noise.
  if (effects.shot_noise > 0.0f || effects.read_noise > 0.0f) {
    GaussianSource gauss(effects.noise_seed);
    const double shot2 = double(effects.shot_noise) * effects.shot_noise;
    const double read2 = double(effects.read_noise) * effects.read_noise;
    for (int j = 0; j < h; ++j) {
      float* p = x.ptr<float>(j);
      for (int k = 0; k < 3 * w; ++k) {
        const double sigma = std::sqrt(shot2 * std::max(0.0, double(p[k])) + read2);
        p[k] = static_cast<float>(p[k] + sigma * gauss.Next());
      }
    }
  }

  // 5 + 6: clip, gamma, quantization.
  const std::array<float, 255> thresholds = GammaThresholds(effects.gamma);
  cv::Mat image(h, w, CV_8UC3);
  for (int j = 0; j < h; ++j) {
    const float* p = x.ptr<float>(j);
    uint8_t* q = image.ptr<uint8_t>(j);
    for (int k = 0; k < 3 * w; ++k) {
      q[k] = static_cast<uint8_t>(
          std::upper_bound(thresholds.begin(), thresholds.end(), p[k]) - thresholds.begin());
    }
  }

  // 7: JPEG round trip.
  if (effects.jpeg_quality > 0) {
    std::vector<uchar> bytes;
    cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, effects.jpeg_quality});
    image = cv::imdecode(bytes, cv::IMREAD_COLOR);
  }
  return image;
}

}  // namespace lineseg::scenegen
