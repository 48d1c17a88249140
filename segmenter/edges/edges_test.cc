#include "segmenter/edges/edges.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/noise.h"

namespace lineseg {
namespace {

TEST(Edges, ConstantImageHasNoEdges) {
  const cv::Mat flat(48, 64, CV_8UC1, cv::Scalar(90));
  for (const CannyThresholdMode mode :
       {CannyThresholdMode::kAbsolute, CannyThresholdMode::kMedianRelative}) {
    EdgeOptions o;
    o.mode = mode;
    EXPECT_EQ(cv::countNonZero(DetectEdges(flat, o)), 0);
  }
}

TEST(Edges, VerticalStepGivesOneColumnOfEdges) {
  // A step of 100 grey levels between columns 29 and 30: magnitude 4 * 100 = 400 at
  // both columns, far above the thresholds; non-maximum suppression keeps one column.
  cv::Mat image(40, 60, CV_8UC1, cv::Scalar(50));
  image.colRange(30, 60).setTo(150);
  for (const CannyThresholdMode mode :
       {CannyThresholdMode::kAbsolute, CannyThresholdMode::kMedianRelative}) {
    EdgeOptions o;
    o.mode = mode;
    const cv::Mat edges = DetectEdges(image, o);
    for (int y = 2; y < 38; ++y) {
      int count = 0;
      for (int x = 0; x < 60; ++x) {
        if (edges.at<uint8_t>(y, x)) {
          ++count;
          EXPECT_TRUE(x == 29 || x == 30) << "x " << x;
        }
      }
      EXPECT_EQ(count, 1) << "row " << y;
    }
  }
}

TEST(Edges, RelativeThresholdsFollowContrast) {
  // A weak step of 8 grey levels (magnitude 32 < the absolute low threshold 40) on a
  // texture of uniform noise in [98, 102] (fixed seed): absolute thresholds lose the
  // step, median-relative ones scale with the texture's gradient and keep it.
  cv::Mat image(40, 60, CV_8UC1);
  cv::RNG rng(99);
  rng.fill(image, cv::RNG::UNIFORM, 98, 103);
  image.colRange(30, 60) += 8;
  auto step_rows = [](const cv::Mat& edges) {
    int rows = 0;
    for (int y = 3; y < 37; ++y) rows += cv::countNonZero(edges.row(y).colRange(29, 31)) > 0;
    return rows;
  };
  EdgeOptions absolute;
  EXPECT_EQ(step_rows(DetectEdges(image, absolute)), 0);
  EdgeOptions relative;
  relative.mode = CannyThresholdMode::kMedianRelative;
  relative.min_low_threshold = 1.0;
  const EdgeThresholds t = ChooseEdgeThresholds(image, relative);
  EXPECT_LT(t.high, 32.0);
  EXPECT_GT(t.low, 1.0);  // the median, not the floor, decided
  EXPECT_GE(step_rows(DetectEdges(image, relative)), 30);
}

// Known answer: DetectEdges computes Canny itself for aperture 3 (edges.cc); OpenCV's
// cv::Canny is the reference it must reproduce pixel for pixel, with either norm, on
// images that exercise every direction of the non-maximum suppression (smoothed noise,
// a drawn disc and lines at many angles), ties (flat plateaus, repeated values), the
// image border, and sizes down to one row or column.
TEST(Edges, NoiseFloorRaisesTheThresholdsOfANoisyImageOnly) {
  const cv::Mat level(120, 160, CV_16SC1, cv::Scalar(100));
  cv::Mat noise(level.size(), CV_16SC1);
  cv::RNG rng(3);
  rng.fill(noise, cv::RNG::NORMAL, 0, 6.0);
  cv::Mat noisy;
  cv::add(level, noise, noisy, cv::noArray(), CV_8UC1);
  const cv::Mat clean(120, 160, CV_8UC1, cv::Scalar(100));
  EdgeOptions o;
  EXPECT_EQ(ChooseEdgeThresholds(noisy, o).low, 20.0);  // off by default
  // Unsmoothed noise of sigma: each Sobel response has sd sqrt(12) sigma, so the magnitude
  // exceeds 20 sigma with probability exp(-400 / 24) ~ 6e-8: no pixel starts an edge.
  o.noise_low_factor = 10;
  o.noise_high_factor = 20;
  const double sigma_n = EstimateNoiseSigma(noisy);
  ASSERT_NEAR(sigma_n, 6.0, 1.0);
  const EdgeThresholds t = ChooseEdgeThresholds(noisy, o);
  EXPECT_DOUBLE_EQ(t.low, 10 * sigma_n);
  EXPECT_DOUBLE_EQ(t.high, 20 * sigma_n);
  o.noise_free_sigma = 1.0;  // only the noise above 1 level counts
  EXPECT_DOUBLE_EQ(ChooseEdgeThresholds(noisy, o).low, 10 * (sigma_n - 1.0));
  o.noise_free_sigma = 0.0;
  EXPECT_EQ(ChooseEdgeThresholds(clean, o).low, 20.0);
  EXPECT_EQ(ChooseEdgeThresholds(clean, o).high, 60.0);
  // The default thresholds find edges in this noise; the floor removes them.
  EdgeOptions plain;
  EXPECT_GT(cv::countNonZero(DetectEdges(noisy, plain)), 100);
  EXPECT_LT(cv::countNonZero(DetectEdges(noisy, o)), 10);
}

TEST(Edges, Aperture3IsCvCannyPixelForPixel) {
  cv::RNG rng(/*seed=*/4242);
  std::vector<cv::Mat> images;
  for (const cv::Size size : {cv::Size(97, 61), cv::Size(64, 48), cv::Size(1, 17), cv::Size(23, 1),
                              cv::Size(2, 2), cv::Size(9, 3)}) {
    cv::Mat noise(size, CV_8UC1);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
    images.push_back(noise);
    cv::Mat smooth;
    cv::GaussianBlur(noise, smooth, cv::Size(5, 5), 1.2);
    images.push_back(smooth);
    cv::Mat quantised = smooth / 32 * 32;  // plateaus: many equal magnitudes
    images.push_back(quantised);
  }
  cv::Mat drawing(120, 160, CV_8UC1, cv::Scalar(60));
  cv::circle(drawing, cv::Point(80, 60), 35, cv::Scalar(200), cv::FILLED, cv::LINE_AA);
  for (int k = 0; k < 12; ++k) {
    const double a = k * CV_PI / 12;
    cv::line(drawing, cv::Point(80, 60),
             cv::Point(80 + int(90 * std::cos(a)), 60 + int(90 * std::sin(a))), cv::Scalar(20 * k),
             1 + k % 3, k % 2 ? cv::LINE_AA : cv::LINE_8);
  }
  images.push_back(drawing);
  for (const cv::Mat& image : images) {
    for (const bool l2 : {true, false}) {
      for (const auto [low, high] : {std::pair{20.0, 60.0}, std::pair{0.0, 0.0},
                                     std::pair{35.5, 90.25}, std::pair{100.0, 300.0}}) {
        EdgeOptions o;
        o.low_threshold = low;
        o.high_threshold = high;
        o.l2_gradient = l2;
        cv::Mat expected;
        cv::Canny(image, expected, low, high, 3, l2);
        const cv::Mat edges = DetectEdges(image, o);
        ASSERT_EQ(edges.size(), image.size());
        EXPECT_EQ(cv::countNonZero(edges != expected), 0)
            << image.cols << "x" << image.rows << " l2 " << l2 << " thresholds " << low << "/"
            << high << ": " << cv::countNonZero(expected) << " reference edge pixels";
      }
    }
  }
}

TEST(Edges, CheckNamesTheBadField) {
  EdgeOptions o;
  o.high_threshold = 10.0;
  o.low_threshold = 20.0;
  std::string error;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("high_threshold"), std::string::npos);
  o = EdgeOptions();
  o.aperture_size = 4;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("aperture_size"), std::string::npos);
  EXPECT_THROW(DetectEdges(cv::Mat(4, 4, CV_8UC3, cv::Scalar(0)), EdgeOptions()), Error);
}

}  // namespace
}  // namespace lineseg
