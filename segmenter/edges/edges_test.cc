#include "segmenter/edges/edges.h"

#include <gtest/gtest.h>

#include "core/error.h"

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
