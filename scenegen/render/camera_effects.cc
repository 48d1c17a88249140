#include "scenegen/render/camera_effects.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <vector>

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

// The ziggurat's layers (camera_effects.h): x_0 .. x_128 and f(x_i), in double.
constexpr int kLayers = 128;
constexpr double kTailStart = 3.442619855899;       // r = x_1
constexpr double kLayerArea = 9.91256303526217e-3;  // v

struct Ziggurat {
  double x[kLayers + 1], f[kLayers + 1];
  float scale[kLayers], inner[kLayers];
  Ziggurat() {
    auto density = [](double t) { return std::exp(-0.5 * t * t); };
    x[0] = kLayerArea / density(kTailStart);
    x[1] = kTailStart;
    for (int i = 1; i < kLayers - 1; ++i) {
      x[i + 1] = std::sqrt(-2.0 * std::log(kLayerArea / x[i] + density(x[i])));
    }
    x[kLayers] = 0.0;
    for (int i = 0; i <= kLayers; ++i) f[i] = density(x[i]);
    for (int i = 0; i < kLayers; ++i) {
      scale[i] = static_cast<float>(x[i] / 16777216.0);
      // Rounded down, so that the fast test never accepts a z beyond the exact x_{i+1}.
      inner[i] = std::nextafter(static_cast<float>(x[i + 1]), 0.0f);
    }
  }
};

const Ziggurat& Layers() {
  static const Ziggurat z;
  return z;
}

uint64_t SplitMix64(uint64_t& state) {
  uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

double Uniform01Open(uint64_t& state) {  // in (0, 1), 53 bits
  return (static_cast<double>(SplitMix64(state) >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

// The rare paths of a draw whose fast test failed: the tail (layer 0) or the wedge test,
// then fresh draws until one is accepted. The state goes in and out by value, so the
// caller's stays in a register.
struct RareDraw {
  float value;
  uint64_t state;
};
RareDraw DrawRare(uint32_t bits, uint64_t state) {
  const Ziggurat& t = Layers();
  for (;;) {
    const int i = bits & 127;
    const double sign = (bits & 128) ? -1.0 : 1.0;
    const double z = static_cast<double>(bits >> 8) * (t.x[i] / 16777216.0);
    if (z < t.x[i + 1]) return {static_cast<float>(sign * z), state};
    if (i == 0) {  // the tail beyond r
      double a, b;
      do {
        a = -std::log(Uniform01Open(state)) / kTailStart;
        b = -std::log(Uniform01Open(state));
      } while (b + b < a * a);
      return {static_cast<float>(sign * (kTailStart + a)), state};
    }
    // The wedge between the inner rectangle and the curve.
    if (t.f[i] + Uniform01Open(state) * (t.f[i + 1] - t.f[i]) < std::exp(-0.5 * z * z)) {
      return {static_cast<float>(sign * z), state};
    }
    bits = static_cast<uint32_t>(SplitMix64(state));
  }
}

}  // namespace

void GaussianSource::Fill(float* out, int n) {
  const Ziggurat& t = Layers();
  uint64_t state = state_;
  auto draw = [&](uint32_t bits) -> float {
    const int layer = bits & 127;
    const float z = static_cast<float>(static_cast<int>(bits >> 8)) * t.scale[layer];
    if (__builtin_expect(z < t.inner[layer], 1)) {
      // The sign from bit 7 into the float's sign bit: a branch here would be mispredicted
      // half the time (it cost two thirds of the draw's time).
      uint32_t u;
      std::memcpy(&u, &z, sizeof u);
      u |= (bits & 128u) << 24;
      float signed_z;
      std::memcpy(&signed_z, &u, sizeof u);
      return signed_z;
    }
    const RareDraw r = DrawRare(bits, state);
    state = r.state;
    return r.value;
  };
  int k = 0;
  for (; k + 1 < n; k += 2) {
    const uint64_t both = SplitMix64(state);
    out[k] = draw(static_cast<uint32_t>(both));
    out[k + 1] = draw(static_cast<uint32_t>(both >> 32));
  }
  if (k < n) out[k] = draw(static_cast<uint32_t>(SplitMix64(state)));
  state_ = state;
}

uint64_t NoiseRowSeed(uint64_t noise_seed, int row) {
  // SplitMix64's output at state seed + row * golden ratio (the generator's own step, so
  // seed + (row + 1) * golden ratio, finalized): nearby seeds and rows give unrelated streams.
  uint64_t state = noise_seed + static_cast<uint64_t>(row) * 0x9e3779b97f4a7c15ull;
  return SplitMix64(state);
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
  // 1 + 2: exposure and vignetting of row j into out (3 w floats).
  auto scale_row = [&](int j, float* out) {
    const float* in = radiance_bgr32f.ptr<float>(j);
    const double dy2 = (j - cv_) * (j - cv_);
    for (int i = 0; i < w; ++i) {
      const double r2 = (i - cu) * (i - cu) + dy2;
      const float gain =
          static_cast<float>(effects.exposure * (1.0 - effects.vignetting * r2 / r2_corner));
      for (int c = 0; c < 3; ++c) out[3 * i + c] = in[3 * i + c] * gain;
    }
  };

  // 4: shot + read noise; 5 + 6: clip, gamma, quantization, of row j (p: 3 w floats, n:
  // room for as many deviates), into the image.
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
  auto finish_row = [&](int j, float* p, float* n) {
    if (noise) {
      // The deviates first (scalar), then the arithmetic in a loop the compiler vectorizes.
      GaussianSource(NoiseRowSeed(effects.noise_seed, j)).Fill(n, 3 * w);
      for (int k = 0; k < 3 * w; ++k) p[k] += std::sqrt(shot2 * std::max(0.0f, p[k]) + read2) * n[k];
    }
    uint8_t* q = image.ptr<uint8_t>(j);
    for (int k = 0; k < 3 * w; ++k) q[k] = (*quantize)(p[k]);
  };

  if (effects.blur_sigma_px > 0.0f) {
    // 3: the blur needs the whole scaled image.
    cv::Mat x(h, w, CV_32FC3);
    cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
      for (int j = rows.start; j < rows.end; ++j) scale_row(j, x.ptr<float>(j));
    });
    cv::GaussianBlur(x, x, cv::Size(0, 0), effects.blur_sigma_px, effects.blur_sigma_px,
                     cv::BORDER_REFLECT_101);
    cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
      std::vector<float> n(3 * static_cast<size_t>(w));
      for (int j = rows.start; j < rows.end; ++j) finish_row(j, x.ptr<float>(j), n.data());
    });
  } else {
    // Without a blur every step is per pixel: one pass a row through two row buffers
    // (the arithmetic of the blurred path, without its blur).
    cv::parallel_for_(cv::Range(0, h), [&](const cv::Range& rows) {
      std::vector<float> p(3 * static_cast<size_t>(w)), n(p.size());
      for (int j = rows.start; j < rows.end; ++j) {
        scale_row(j, p.data());
        finish_row(j, p.data(), n.data());
      }
    });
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
