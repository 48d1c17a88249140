#include "scenegen/render/camera_effects.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core/utility.hpp>
#include <vector>

#include "core/error.h"

namespace lineseg::scenegen {
namespace {

// Identity-like effects: no gain change, no noise, linear encoding.
CameraEffects Linear() {
  CameraEffects e;
  e.gamma = 1.0f;
  return e;
}

cv::Mat Constant(int w, int h, float value) {
  return cv::Mat(h, w, CV_32FC3, cv::Scalar::all(value));
}

TEST(ApplyCameraEffects, ExposureDoublesLinearValuesUntilTheyClip) {
  CameraEffects e = Linear();
  for (float x : {0.02f, 0.1f, 0.2f, 0.3f, 0.45f}) {
    const cv::Mat one = ApplyCameraEffects(Constant(4, 3, x), e);
    e.exposure = 2.0f;
    const cv::Mat two = ApplyCameraEffects(Constant(4, 3, x), e);
    e.exposure = 1.0f;
    EXPECT_EQ(one.at<cv::Vec3b>(1, 2)[0], std::lround(255 * x));
    EXPECT_EQ(two.at<cv::Vec3b>(1, 2)[0], std::lround(255 * 2 * x));
  }
  e.exposure = 2.0f;
  EXPECT_EQ(ApplyCameraEffects(Constant(4, 3, 0.7f), e).at<cv::Vec3b>(0, 0)[1], 255);
}

TEST(ApplyCameraEffects, GammaEncodesKnownValues) {
  CameraEffects e;
  e.gamma = 2.0f;
  // 0.04^(1/2) = 0.2 -> 51; 0.64^(1/2) = 0.8 -> 204; 0 -> 0; 1 -> 255; above 1 clips.
  const std::pair<float, int> cases[] = {{0.04f, 51}, {0.64f, 204}, {0.0f, 0}, {1.0f, 255},
                                         {3.0f, 255}, {-0.5f, 0}};
  for (const auto& [x, level] : cases) {
    EXPECT_EQ(ApplyCameraEffects(Constant(2, 2, x), e).at<cv::Vec3b>(0, 0)[2], level) << x;
  }
  // Gamma 2.2 against the formula, avoiding values whose level is within 1e-3 of a tie
  // (float rounding of the input may then decide either way).
  e.gamma = 2.2f;
  for (int k = 0; k <= 1000; ++k) {
    const float x = k / 1000.0f;
    const double y = 255.0 * std::pow(double(x), 1.0 / 2.2);
    if (std::abs(y - std::floor(y) - 0.5) < 1e-3) continue;
    EXPECT_EQ(ApplyCameraEffects(Constant(1, 1, x), e).at<cv::Vec3b>(0, 0)[0], std::lround(y))
        << x;
  }
}

TEST(ApplyCameraEffects, VignettingDarkensCornersByTheGivenFraction) {
  CameraEffects e = Linear();
  e.vignetting = 0.4f;
  // 0.8 * 255 = 204 at the centre pixel (odd size: a pixel sits exactly at the centre),
  // 0.8 * 0.6 * 255 = 122.4 -> 122 at each corner.
  const cv::Mat out = ApplyCameraEffects(Constant(41, 31, 0.8f), e);
  EXPECT_EQ(out.at<cv::Vec3b>(15, 20)[0], 204);
  EXPECT_EQ(out.at<cv::Vec3b>(0, 0)[0], 122);
  EXPECT_EQ(out.at<cv::Vec3b>(30, 40)[1], 122);
  EXPECT_EQ(out.at<cv::Vec3b>(0, 40)[2], 122);
}

TEST(ApplyCameraEffects, BlurOfAStepFollowsTheGaussianCdf) {
  CameraEffects e = Linear();
  e.blur_sigma_px = 2.0f;
  cv::Mat step = Constant(100, 5, 0.0f);
  step.colRange(51, 100).setTo(cv::Scalar::all(1.0));
  const cv::Mat out = ApplyCameraEffects(step, e);
  // Column i sums the kernel over m >= 51: Phi((i - 50.5) / sigma). Tolerance 1.5 levels:
  // 0.5 for quantization plus OpenCV's truncated, renormalized kernel (radius 3 sigma,
  // 0.3 % of the mass) and its fixed-point arithmetic.
  for (int i = 40; i < 62; ++i) {
    const double expected = 255.0 * 0.5 * std::erfc(-(i - 50.5) / (2.0 * std::sqrt(2.0)));
    EXPECT_NEAR(out.at<cv::Vec3b>(2, i)[0], expected, 1.5) << i;
  }
}

double Sigma(const cv::Mat& image8, double mean_expected) {
  double sum2 = 0;
  for (int j = 0; j < image8.rows; ++j) {
    for (int i = 0; i < image8.cols * 3; ++i) {
      const double d = image8.ptr<uint8_t>(j)[i] / 255.0 - mean_expected;
      sum2 += d * d;
    }
  }
  return std::sqrt(sum2 / (image8.total() * 3));
}

TEST(ApplyCameraEffects, NoiseIsSeededAndHasTheRequestedSigma) {
  CameraEffects e = Linear();
  e.read_noise = 0.02f;
  e.noise_seed = 11;
  const cv::Mat input = Constant(256, 256, 0.5f);
  const cv::Mat a = ApplyCameraEffects(input, e);
  const cv::Mat b = ApplyCameraEffects(input, e);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  e.noise_seed = 12;
  EXPECT_GT(cv::norm(a, ApplyCameraEffects(input, e), cv::NORM_L1), 0.0);
  // Quantization adds a variance of 1 / (12 * 255^2). With 196608 samples the sample sigma
  // has a relative standard error of 1 / sqrt(2 n) = 0.16 %: 2 % is > 10 standard errors,
  // yet a wrong scale (e.g. variance for sigma) is far outside it.
  const double q2 = 1.0 / (12.0 * 255.0 * 255.0);
  EXPECT_NEAR(Sigma(a, 0.5), std::sqrt(0.02 * 0.02 + q2), 0.02 * 0.02);
  // Shot noise: sigma = shot * sqrt(x) = 0.04 * sqrt(0.25) = 0.02 at x = 0.25.
  e.read_noise = 0.0f;
  e.shot_noise = 0.04f;
  const cv::Mat c = ApplyCameraEffects(Constant(256, 256, 0.25f), e);
  EXPECT_NEAR(Sigma(c, 0.25), std::sqrt(0.02 * 0.02 + q2), 0.02 * 0.02);
  // Zero-mean: the standard error of the mean is 0.02 / sqrt(n) = 5e-5 and the noise
  // dithers away the quantization bias, so 1e-3 (20 standard errors) catches any offset.
  EXPECT_NEAR(cv::mean(c)[0] / 255.0, 0.25, 1e-3);
}

TEST(ApplyCameraEffects, ResultDoesNotDependOnTheThreadCount) {
  cv::Mat input(97, 131, CV_32FC3);
  cv::randu(input, 0.0, 1.2);
  CameraEffects e;
  e.vignetting = 0.3f;
  e.blur_sigma_px = 1.1f;
  e.shot_noise = 0.03f;
  e.read_noise = 0.01f;
  e.noise_seed = 99;
  const int threads = cv::getNumThreads();
  cv::setNumThreads(1);
  const cv::Mat one = ApplyCameraEffects(input, e);
  cv::setNumThreads(2);
  const cv::Mat two = ApplyCameraEffects(input, e);
  cv::setNumThreads(threads);
  EXPECT_EQ(cv::norm(one, two, cv::NORM_INF), 0.0);
}

TEST(GaussianSource, HasUnitVarianceAndIsReproducible) {
  constexpr int kN = 200000;
  std::vector<float> a(kN), b(kN);
  GaussianSource(5).Fill(a.data(), kN);
  GaussianSource(5).Fill(b.data(), kN);
  EXPECT_EQ(a, b);
  double sum = 0, sum2 = 0;
  for (const float x : a) {
    sum += x;
    sum2 += static_cast<double>(x) * x;
  }
  // Standard errors: mean 1 / sqrt(n) = 0.0022, variance sqrt(2 / n) = 0.0032; 5 of each.
  EXPECT_NEAR(sum / kN, 0.0, 0.011);
  EXPECT_NEAR(sum2 / kN, 1.0, 0.016);
}

TEST(GaussianSource, FollowsTheNormalDistributionInTheBodyAndTheTail) {
  // P(|n| > t) = erfc(t / sqrt 2) at thresholds across the ziggurat's layers, its tail start
  // r = 3.4426 and beyond; a wrong layer table or tail sampler moves these by far more than
  // 5 standard errors sqrt(p (1 - p) / N). Also the sign is fair and the tail is unbounded.
  constexpr int kN = 4000000;
  std::vector<float> draws(kN);
  GaussianSource(2026).Fill(draws.data(), kN);
  const std::vector<double> thresholds = {0.1, 0.25, 0.5, 1.0, 1.5, 2.0,
                                          2.5, 3.0, 3.442619855899, 4.0};
  std::vector<int> beyond(thresholds.size(), 0);
  int positive = 0, past_4_5 = 0;
  for (const float x : draws) {
    positive += x > 0;
    past_4_5 += std::abs(x) > 4.5;
    for (size_t t = 0; t < thresholds.size(); ++t) beyond[t] += std::abs(x) > thresholds[t];
  }
  for (size_t t = 0; t < thresholds.size(); ++t) {
    const double p = std::erfc(thresholds[t] / std::sqrt(2.0));
    EXPECT_NEAR(static_cast<double>(beyond[t]) / kN, p, 5 * std::sqrt(p * (1 - p) / kN))
        << "P(|n| > " << thresholds[t] << ")";
  }
  EXPECT_NEAR(static_cast<double>(positive) / kN, 0.5, 5 * 0.5 / std::sqrt(kN));
  // Expected 4e6 * erfc(4.5 / sqrt 2) = 27 deviates beyond 4.5: a bounded tail gives none.
  EXPECT_GT(past_4_5, 5);
}

TEST(ApplyCameraEffects, JpegQualityChangesTheBytes) {
  // A smooth grey gradient with a faint 8 px checkerboard (so JPEG has work to do but
  // chroma subsampling does not dominate the error).
  cv::Mat input(64, 96, CV_32FC3);
  for (int j = 0; j < input.rows; ++j) {
    for (int i = 0; i < input.cols; ++i) {
      const float v = 0.1f + 0.5f * i / 96.0f + 0.1f * ((i / 8 + j / 8) % 2);
      input.at<cv::Vec3f>(j, i) = cv::Vec3f(v, v, v);
    }
  }
  CameraEffects e;
  const cv::Mat raw = ApplyCameraEffects(input, e);
  e.jpeg_quality = 95;
  const cv::Mat q95 = ApplyCameraEffects(input, e);
  e.jpeg_quality = 20;
  const cv::Mat q20 = ApplyCameraEffects(input, e);
  EXPECT_GT(cv::norm(raw, q95, cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(q95, q20, cv::NORM_L1), 0.0);
  // Lower quality loses more: mean absolute error grows.
  const double err95 = cv::norm(raw, q95, cv::NORM_L1) / raw.total();
  const double err20 = cv::norm(raw, q20, cv::NORM_L1) / raw.total();
  EXPECT_LT(err95, err20);
  // Still the same picture: mean error below 3 levels per channel at quality 95.
  EXPECT_LT(err95 / 3.0, 3.0);
}

TEST(ApplyCameraEffects, RejectsBadInputNamingTheField) {
  CameraEffects e;
  EXPECT_THROW(ApplyCameraEffects(cv::Mat(4, 4, CV_8UC3), e), Error);
  e.gamma = 0.0f;
  try {
    ApplyCameraEffects(Constant(2, 2, 0.5f), e);
    FAIL() << "expected an Error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("gamma"), std::string::npos) << error.what();
  }
  e = CameraEffects();
  e.jpeg_quality = 101;
  std::string message;
  EXPECT_FALSE(CheckCameraEffects(e, &message));
  EXPECT_NE(message.find("jpeg_quality"), std::string::npos);
}

}  // namespace
}  // namespace lineseg::scenegen
