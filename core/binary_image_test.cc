#include "core/binary_image.h"

#include <gtest/gtest.h>

#include <vector>

namespace lineseg {
namespace {

std::vector<cv::Point> Listed(const cv::Mat& image) {
  std::vector<cv::Point> out = {cv::Point(-1, -1)};  // appended to, not replaced
  AppendNonZero(image, [](int x, int y) { return cv::Point(x, y); }, &out);
  EXPECT_EQ(out.front(), cv::Point(-1, -1));
  out.erase(out.begin());
  return out;
}

// Known answer: cv::findNonZero lists the same pixels in the same (raster) order.
std::vector<cv::Point> Reference(const cv::Mat& image) {
  std::vector<cv::Point> out;
  cv::findNonZero(image, out);
  return out;
}

TEST(AppendNonZero, MatchesFindNonZeroOnSparseRandomImages) {
  cv::RNG rng(/*seed=*/20261214);
  // Widths around multiples of 8 exercise the 8-byte words and the tail of each row;
  // densities from empty to full.
  for (const int cols : {1, 7, 8, 9, 15, 16, 17, 63, 64, 65, 384}) {
    for (const double density : {0.0, 0.01, 0.15, 0.5, 1.0}) {
      cv::Mat image(13, cols, CV_8UC1);
      for (int y = 0; y < image.rows; ++y) {
        for (int x = 0; x < cols; ++x) {
          image.at<uint8_t>(y, x) = rng.uniform(0.0, 1.0) < density ? rng.uniform(1, 256) : 0;
        }
      }
      EXPECT_EQ(Listed(image), Reference(image)) << cols << " cols, density " << density;
    }
  }
}

TEST(AppendNonZero, VisitsAViewInItsOwnCoordinates) {
  cv::Mat image(20, 40, CV_8UC1, cv::Scalar(0));
  image.at<uint8_t>(5, 10) = 255;   // inside the view at (7, 2)
  image.at<uint8_t>(5, 2) = 255;    // left of the view
  image.at<uint8_t>(15, 30) = 255;  // below the view
  const cv::Mat view = image(cv::Rect(3, 3, 20, 10));
  ASSERT_FALSE(view.isContinuous());
  EXPECT_EQ(Listed(view), std::vector<cv::Point>{cv::Point(7, 2)});
}

}  // namespace
}  // namespace lineseg
