#include "core/noise.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <vector>

#include "core/error.h"

namespace lineseg {
namespace {

constexpr uint64_t kSeed = 5;

cv::Mat NoisyPlane(double level, double sigma, int width = 384, int height = 288) {
  cv::Mat plane(height, width, CV_16SC1, cv::Scalar(level));
  cv::Mat noise(height, width, CV_16SC1);
  cv::RNG rng(kSeed);
  rng.fill(noise, cv::RNG::NORMAL, 0, sigma);
  cv::Mat out;
  cv::add(plane, noise, out, cv::noArray(), CV_8UC1);
  return out;
}

TEST(Noise, ConstantImageHasNoNoise) {
  EXPECT_EQ(EstimateNoiseSigma(cv::Mat(50, 60, CV_8UC1, cv::Scalar(77))), 0.0);
  EXPECT_EQ(EstimateNoiseSigma(cv::Mat(2, 60, CV_8UC1, cv::Scalar(77))), 0.0);  // too small
}

TEST(Noise, GaussianNoiseIsMeasuredWithinTenPercent) {
  // 110 000 responses: the median's sampling error is well under 1%; the 1-level
  // quantisation of the response's median adds at most 1 / (6 * 0.6745) = 0.25 levels.
  for (const double sigma : {2.0, 5.0, 10.0}) {
    EXPECT_NEAR(EstimateNoiseSigma(NoisyPlane(128, sigma)), sigma, 0.1 * sigma + 0.25)
        << "sigma " << sigma;
  }
}

TEST(Noise, EdgesDoNotCount) {
  // A plane of noise 4 with 38 sharp vertical steps of 100 levels (a band of 10 columns
  // raised every 20; 2 columns in 10 are next to a step): the median ignores them, the
  // mean of |I * N| would not.
  cv::Mat image = NoisyPlane(80, 4.0);
  for (int x = 0; x + 10 <= image.cols; x += 20) image.colRange(x, x + 10) += 100;
  EXPECT_NEAR(EstimateNoiseSigma(image), 4.0, 0.4 + 0.25 + 0.5);
}

TEST(Noise, UsesTheFirstChannelAndRefusesOtherTypes) {
  const cv::Mat grey = NoisyPlane(128, 5.0, 100, 80);
  const cv::Mat planes[3] = {grey, cv::Mat(grey.size(), CV_8UC1, cv::Scalar(128)),
                             cv::Mat(grey.size(), CV_8UC1, cv::Scalar(128))};
  cv::Mat yuv;
  cv::merge(planes, 3, yuv);
  EXPECT_EQ(EstimateNoiseSigma(yuv), EstimateNoiseSigma(grey));
  EXPECT_THROW(EstimateNoiseSigma(cv::Mat(10, 10, CV_32FC1)), Error);
}

// The estimate from the 3x3 operator summed directly (the definition in noise.h).
double DirectSigma(const cv::Mat& plane) {
  std::vector<int> responses;
  for (int y = 1; y + 1 < plane.rows; ++y) {
    for (int x = 1; x + 1 < plane.cols; ++x) {
      int v = 0;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int weight = (dx == 0 ? -2 : 1) * (dy == 0 ? -2 : 1);
          v += weight * plane.at<uint8_t>(y + dy, x + dx);
        }
      }
      responses.push_back(std::abs(v));
    }
  }
  std::sort(responses.begin(), responses.end());
  // The smallest value with at least half of the responses at or below it.
  return responses[(responses.size() + 1) / 2 - 1] / (6.0 * 0.6745);
}

TEST(Noise, IsTheDirectSumOfTheOperator) {
  // Extreme contrasts too (|I * N| up to 16 * 255): a random mix of 0, 255 and noise.
  cv::RNG rng(kSeed);
  for (const cv::Size size : {cv::Size(3, 3), cv::Size(4, 7), cv::Size(61, 37), cv::Size(200, 9)}) {
    for (const double sigma : {2.0, 30.0, 200.0}) {
      cv::Mat plane = NoisyPlane(128, sigma, size.width, size.height);
      for (int i = 0; i < plane.rows * plane.cols / 5; ++i) {
        plane.at<uint8_t>(rng.uniform(0, plane.rows), rng.uniform(0, plane.cols)) =
            rng.uniform(0, 2) * 255;
      }
      EXPECT_EQ(EstimateNoiseSigma(plane), DirectSigma(plane)) << size << " sigma " << sigma;
    }
  }
}

}  // namespace
}  // namespace lineseg
