#include "segmenter/chains/chains.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace lineseg {
namespace {

bool EightConnected(const PointChain& chain) {
  for (size_t k = 1; k < chain.points.size(); ++k) {
    const cv::Point d = chain.points[k] - chain.points[k - 1];
    if (std::max(std::abs(d.x), std::abs(d.y)) != 1) return false;
  }
  return true;
}

double MaxStringHeight(const PointChain& chain, int span) {
  double worst = 0.0;
  for (size_t k = 0; k + span <= chain.points.size(); ++k) {
    worst = std::max(worst, StringHeight(&chain.points[k], span));
  }
  return worst;
}

TEST(StringHeight, HandComputedCases) {
  // Straight: zero. Right angle at the middle of 5 points: the corner (2,0) lies
  // |cross((2,2), (2,0))| / |(2,2)| = 4 / sqrt(8) = 1.414 from the chord.
  const cv::Point straight[5] = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}};
  EXPECT_DOUBLE_EQ(StringHeight(straight, 5), 0.0);
  const cv::Point corner[5] = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}};
  EXPECT_NEAR(StringHeight(corner, 5), std::sqrt(2.0), 1e-12);
  // A hairpin: the chord is short, the segment distance (not the line's) measures it.
  const cv::Point hairpin[5] = {{0, 0}, {1, 0}, {2, 0}, {1, 1}, {0, 1}};
  EXPECT_NEAR(StringHeight(hairpin, 5), 2.0, 1e-12);
  EXPECT_EQ(StringHeight(straight, 2), 0.0);
}

TEST(StringHeight, DigitalStraightLinesStayLow) {
  // Every 5-point window of a Bresenham line lies within 0.75 px of its chord, so the
  // default threshold (1.0) never breaks a straight line.
  for (double angle_deg = 0.0; angle_deg < 180.0; angle_deg += 1.0) {
    cv::Mat image(200, 200, CV_8UC1, cv::Scalar(0));
    const double a = angle_deg * CV_PI / 180.0;
    const cv::Point d(static_cast<int>(std::lround(90 * std::cos(a))),
                      static_cast<int>(std::lround(90 * std::sin(a))));
    cv::line(image, cv::Point(100, 100) - d, cv::Point(100, 100) + d, 255, 1, cv::LINE_8);
    const std::vector<PointChain> chains = FindPointChains(image, ChainOptions());
    ASSERT_EQ(chains.size(), 1u) << angle_deg << " deg";
    EXPECT_LE(MaxStringHeight(chains[0], 5), 0.75) << angle_deg << " deg";
    EXPECT_EQ(static_cast<int>(chains[0].points.size()), cv::countNonZero(image));
    EXPECT_TRUE(EightConnected(chains[0]));
  }
}

TEST(Chains, LShapeSplitsAtTheCorner) {
  cv::Mat image(80, 80, CV_8UC1, cv::Scalar(0));
  const cv::Point corner(60, 10);
  cv::line(image, {10, 10}, corner, 255);  // horizontal arm
  cv::line(image, corner, {60, 70}, 255);  // vertical arm
  for (const bool transpose : {false, true}) {
    // Both orientations, so the chain meets the corner from either arm first.
    const cv::Mat input = transpose ? cv::Mat(image.t()) : image;
    const cv::Point c = transpose ? cv::Point(corner.y, corner.x) : corner;
    const std::vector<PointChain> chains = FindPointChains(input, ChainOptions());
    ASSERT_EQ(chains.size(), 2u);
    // The chains meet at the corner: one ends and the other starts within 2 px of it
    // (the 5-point window detects the bend one or two points after it).
    int near_corner_ends = 0;
    for (const PointChain& chain : chains) {
      EXPECT_TRUE(EightConnected(chain));
      for (const cv::Point& end : {chain.points.front(), chain.points.back()}) {
        near_corner_ends += cv::norm(end - c) <= 2.0;
      }
    }
    EXPECT_EQ(near_corner_ends, 2);
    EXPECT_EQ(static_cast<int>(chains[0].points.size() + chains[1].points.size()),
              cv::countNonZero(input));
  }
}

TEST(Chains, CircleChainsStayUnderTheThreshold) {
  for (const int r : {6, 10, 25, 60}) {
    cv::Mat image(150, 150, CV_8UC1, cv::Scalar(0));
    cv::circle(image, {75, 75}, r, 255, 1, cv::LINE_8);
    ChainOptions options;
    options.min_length_points = 2;
    const std::vector<PointChain> chains = FindPointChains(image, options);
    size_t total = 0;
    for (const PointChain& chain : chains) {
      EXPECT_LE(MaxStringHeight(chain, options.curvature_span_points),
                options.max_string_height_px)
          << "r " << r;
      EXPECT_TRUE(EightConnected(chain));
      total += chain.points.size();
    }
    // Every pixel of the circle is used once.
    EXPECT_EQ(static_cast<int>(total), cv::countNonZero(image)) << "r " << r;
    // A large circle (h about 2 / r plus digitisation) is one closed chain started on its
    // top row and grown both ways; it is not split where it started.
    if (r == 60) {
      EXPECT_EQ(chains.size(), 1u);
    }
  }
}

TEST(Chains, EveryWindowStaysUnderTheThresholdAtEverySpan) {
  // The break decision is cached per step sequence for spans up to 6 and computed for
  // longer spans (chains.cc); both must keep every window of every chain at or under the
  // threshold, at a tight threshold (many breaks) and the default one, on circles and a
  // wavy line (curvature of both signs), using every pixel once.
  cv::Mat image(200, 200, CV_8UC1, cv::Scalar(0));
  for (const int r : {5, 12, 30}) cv::circle(image, {60, 60}, r, 255, 1, cv::LINE_8);
  std::vector<cv::Point> wave;
  for (int x = 10; x < 190; ++x) {
    wave.emplace_back(x, static_cast<int>(std::lround(150 + 20 * std::sin(x / 9.0))));
  }
  cv::polylines(image, std::vector<std::vector<cv::Point>>{wave}, false, 255, 1, cv::LINE_8);
  for (const int span : {3, 5, 6, 7, 12}) {
    size_t chain_count[2] = {0, 0};
    for (const int t : {0, 1}) {
      const double threshold = t == 0 ? 0.3 : 1.0;
      ChainOptions options;
      options.curvature_span_points = span;
      options.max_string_height_px = threshold;
      options.min_length_points = 2;
      const std::vector<PointChain> chains = FindPointChains(image, options);
      chain_count[t] = chains.size();
      size_t total = 0;
      for (const PointChain& chain : chains) {
        EXPECT_LE(MaxStringHeight(chain, span), threshold) << "span " << span;
        EXPECT_TRUE(EightConnected(chain));
        total += chain.points.size();
      }
      // Every pixel is used once; a break may leave a single pixel, a dropped 1-point
      // chain (measured: at most 1 of the 535 pixels).
      EXPECT_LE(static_cast<int>(total), cv::countNonZero(image)) << "span " << span;
      EXPECT_GE(static_cast<int>(total), cv::countNonZero(image) - 2) << "span " << span;
    }
    // The tight threshold breaks more often, so both decisions are exercised.
    EXPECT_GT(chain_count[0], chain_count[1]) << "span " << span;
  }
}

TEST(Chains, ShortChainsAreDropped) {
  cv::Mat image(40, 80, CV_8UC1, cv::Scalar(0));
  cv::line(image, {5, 5}, {14, 5}, 255);    // 10 points
  cv::line(image, {5, 20}, {44, 20}, 255);  // 40 points
  ChainOptions options;
  options.min_length_points = 15;
  const std::vector<PointChain> chains = FindPointChains(image, options);
  ASSERT_EQ(chains.size(), 1u);
  EXPECT_EQ(chains[0].points.size(), 40u);
  options.min_length_points = 10;  // "at least": a 10-point chain is kept
  EXPECT_EQ(FindPointChains(image, options).size(), 2u);
}

TEST(Chains, BranchGoesStraightOn) {
  // A T: the bar's chain continues straight through the junction; the stem is its own
  // chain, ending one pixel below the (used) junction pixel.
  cv::Mat image(60, 60, CV_8UC1, cv::Scalar(0));
  cv::line(image, {5, 10}, {54, 10}, 255);
  cv::line(image, {30, 11}, {30, 50}, 255);
  const std::vector<PointChain> chains = FindPointChains(image, ChainOptions());
  ASSERT_EQ(chains.size(), 2u);
  int bar = chains[0].points.front().y == 10 && chains[0].points.back().y == 10 ? 0 : 1;
  EXPECT_EQ(chains[bar].points.size(), 50u);
  EXPECT_EQ(chains[1 - bar].points.size(), 40u);
}

TEST(Chains, CheckNamesTheBadField) {
  ChainOptions o;
  o.curvature_span_points = 2;
  std::string error;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("curvature_span_points"), std::string::npos);
  o = ChainOptions();
  o.max_string_height_px = 0.0;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("max_string_height_px"), std::string::npos);
  EXPECT_THROW(FindPointChains(cv::Mat(), ChainOptions()), Error);
}

}  // namespace
}  // namespace lineseg
