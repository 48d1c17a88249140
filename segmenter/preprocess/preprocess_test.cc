#include "segmenter/preprocess/preprocess.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace lineseg {
namespace {

PreprocessOptions NoSmoothing() {
  PreprocessOptions o;
  o.smoothing_sigma_px = 0.0;
  return o;
}

TEST(Preprocess, BgrGivesBt601LumaAndYuv) {
  // Pure red, green and blue patches: Y = 0.299 R + 0.587 G + 0.114 B, and
  // U = 0.492 (B - Y) + 128, V = 0.877 (R - Y) + 128 (clamped), within 1 grey level of
  // OpenCV's fixed-point rounding.
  cv::Mat bgr(1, 3, CV_8UC3);
  bgr.at<cv::Vec3b>(0, 0) = {0, 0, 255};
  bgr.at<cv::Vec3b>(0, 1) = {0, 255, 0};
  bgr.at<cv::Vec3b>(0, 2) = {255, 0, 0};
  const PreprocessedImage out = Preprocess(bgr, NoSmoothing());
  ASSERT_EQ(out.grey.type(), CV_8UC1);
  ASSERT_EQ(out.yuv.type(), CV_8UC3);
  const double rgb[3][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}};
  for (int i = 0; i < 3; ++i) {
    const double y = 0.299 * rgb[i][0] + 0.587 * rgb[i][1] + 0.114 * rgb[i][2];
    const double u = std::clamp(0.492 * (rgb[i][2] - y) + 128.0, 0.0, 255.0);
    const double v = std::clamp(0.877 * (rgb[i][0] - y) + 128.0, 0.0, 255.0);
    EXPECT_NEAR(out.grey.at<uint8_t>(0, i), y, 1.0) << i;
    EXPECT_NEAR(out.yuv.at<cv::Vec3b>(0, i)[0], y, 1.0) << i;
    EXPECT_NEAR(out.yuv.at<cv::Vec3b>(0, i)[1], u, 1.0) << i;
    EXPECT_NEAR(out.yuv.at<cv::Vec3b>(0, i)[2], v, 1.0) << i;
  }
}

TEST(Preprocess, AcceptsGreyBgraAnd16Bit) {
  const cv::Mat grey8(4, 5, CV_8UC1, cv::Scalar(100));
  const cv::Mat grey16(4, 5, CV_16UC1, cv::Scalar(100 * 257));
  const cv::Mat bgra8(4, 5, CV_8UC4, cv::Scalar(100, 100, 100, 7));
  const cv::Mat bgr16(4, 5, CV_16UC3, cv::Scalar(100 * 257, 100 * 257, 100 * 257));
  for (const cv::Mat& image : {grey8, grey16, bgra8, bgr16}) {
    const PreprocessedImage out = Preprocess(image, NoSmoothing());
    ASSERT_EQ(out.grey.type(), CV_8UC1);
    ASSERT_EQ(out.grey.size(), image.size());
    ASSERT_EQ(out.yuv.type(), CV_8UC3);
    // A neutral grey of 100 stays 100 (16 bit: 100 * 257 / 257), chroma is neutral.
    EXPECT_EQ(out.grey.at<uint8_t>(2, 3), 100);
    EXPECT_EQ(out.yuv.at<cv::Vec3b>(2, 3), cv::Vec3b(100, 128, 128));
  }
}

TEST(Preprocess, SmoothingLowersAStepsSlopeAndLeavesYuvAlone) {
  cv::Mat image(20, 20, CV_8UC1, cv::Scalar(0));
  image.colRange(10, 20).setTo(200);
  PreprocessOptions o;
  o.smoothing_sigma_px = 1.0;
  const PreprocessedImage out = Preprocess(image, o);
  // Gaussian of sigma 1: at the pixel next to the step the value is 200 * Phi(0.5 / 1)
  // = 138 on the bright side and 200 * Phi(-0.5) = 62 on the dark side.
  EXPECT_NEAR(out.grey.at<uint8_t>(10, 10), 138, 2);
  EXPECT_NEAR(out.grey.at<uint8_t>(10, 9), 62, 2);
  EXPECT_EQ(out.yuv.at<cv::Vec3b>(10, 9)[0], 0);
}

TEST(Preprocess, ExposureNormalisationScalesTheMedianIntoTheBand) {
  // Median luma 30 (a grey image: luma = the value), band [80, 180], max gain 4.
  cv::Mat dim(20, 20, CV_8UC1, cv::Scalar(30));
  dim(cv::Rect(0, 0, 20, 5)).setTo(cv::Scalar(200));  // a quarter bright: median stays 30
  PreprocessOptions o;
  o.smoothing_sigma_px = 0;
  EXPECT_EQ(ExposureGain(dim, o), 1.0);  // off by default
  EXPECT_EQ(cv::norm(Preprocess(dim, o).grey, dim, cv::NORM_INF), 0.0);
  o.exposure_min_median = 80;
  o.exposure_max_median = 180;
  EXPECT_DOUBLE_EQ(ExposureGain(dim, o), 80.0 / 30.0);
  const PreprocessedImage p = Preprocess(dim, o);
  EXPECT_DOUBLE_EQ(p.exposure_gain, 80.0 / 30.0);
  EXPECT_EQ(p.grey.at<uint8_t>(10, 10), 80);   // 30 * 8/3
  EXPECT_EQ(p.grey.at<uint8_t>(0, 0), 255);    // 200 * 8/3 saturates
  EXPECT_EQ(p.yuv.at<cv::Vec3b>(10, 10), cv::Vec3b(80, 128, 128));
  // Inside the band: untouched; far below it: the largest gain.
  EXPECT_EQ(ExposureGain(cv::Mat(4, 4, CV_8UC1, cv::Scalar(120)), o), 1.0);
  EXPECT_EQ(ExposureGain(cv::Mat(4, 4, CV_8UC1, cv::Scalar(5)), o), 4.0);
  EXPECT_DOUBLE_EQ(ExposureGain(cv::Mat(4, 4, CV_8UC1, cv::Scalar(240)), o), 180.0 / 240.0);
  // Only the colour image: the grey (and so the lines) stays the paper's.
  o.exposure_for_lines = false;
  const PreprocessedImage colour_only = Preprocess(dim, o);
  EXPECT_EQ(cv::norm(colour_only.grey, dim, cv::NORM_INF), 0.0);
  EXPECT_EQ(colour_only.yuv.at<cv::Vec3b>(10, 10), cv::Vec3b(80, 128, 128));
  o.exposure_min_median = 200;  // min > max
  std::string error;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("preprocess.exposure"), std::string::npos) << error;
}

TEST(Preprocess, RefusesBadInputNamingIt) {
  EXPECT_THROW(Preprocess(cv::Mat(), PreprocessOptions()), Error);
  EXPECT_THROW(Preprocess(cv::Mat(3, 3, CV_32FC1, cv::Scalar(0)), PreprocessOptions()), Error);
  EXPECT_THROW(Preprocess(cv::Mat(3, 3, CV_8UC2, cv::Scalar(0)), PreprocessOptions()), Error);
  PreprocessOptions bad;
  bad.smoothing_sigma_px = -1.0;
  std::string error;
  EXPECT_FALSE(bad.Check(&error));
  EXPECT_NE(error.find("smoothing_sigma_px"), std::string::npos);
  EXPECT_THROW(Preprocess(cv::Mat(3, 3, CV_8UC1, cv::Scalar(0)), bad), Error);
}

}  // namespace
}  // namespace lineseg
