#include "segmenter/lines/lines.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <Eigen/Geometry>
#include <random>

#include "core/error.h"

namespace lineseg {
namespace {

constexpr double kPi = std::numbers::pi;

// Undirected angle between two directions, in degrees.
double AngleDeg(const Vec2& a, const Vec2& b) {
  return AngleBetweenRad(std::atan2(a.y(), a.x()), std::atan2(b.y(), b.x())) * 180.0 / kPi;
}

PointChain DigitalSegment(const Vec2& a, const Vec2& b) {
  PointChain chain;
  const int steps = static_cast<int>(std::ceil((b - a).lpNorm<Eigen::Infinity>()));
  for (int k = 0; k <= steps; ++k) {
    const Vec2 p = a + (b - a) * k / steps;
    chain.points.emplace_back(static_cast<int>(std::lround(p.x())),
                              static_cast<int>(std::lround(p.y())));
  }
  return chain;
}

TEST(LineAccumulator, RangeSumsByPrefixDifferenceEqualDirectSums) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 640.0);
  std::vector<Vec2> points(50);
  for (Vec2& p : points) p = Vec2(u(rng), u(rng));
  LineAccumulator prefix_10, prefix_40, direct;
  for (int k = 0; k < 40; ++k) {
    if (k < 10) prefix_10.Add(points[k].x(), points[k].y());
    prefix_40.Add(points[k].x(), points[k].y());
    if (k >= 10) direct.Add(points[k].x(), points[k].y());
  }
  LineAccumulator range = prefix_40;
  range.Subtract(prefix_10);
  // Relative rounding of sums of up to 40 * 640^2: well under 1e-9.
  EXPECT_NEAR(range.n, direct.n, 0.0);
  EXPECT_NEAR((range.Scatter() - direct.Scatter()).norm(), 0.0, 1e-6);
  EXPECT_NEAR((range.Centroid() - direct.Centroid()).norm(), 0.0, 1e-9);
}

TEST(FitLine, ExactPointsGiveTheirLineWithBothMethods) {
  for (double angle_deg = 0.0; angle_deg < 180.0; angle_deg += 7.5) {
    const Vec2 d(std::cos(angle_deg * kPi / 180.0), std::sin(angle_deg * kPi / 180.0));
    LineAccumulator sums;
    for (int k = -20; k <= 20; ++k) {
      const Vec2 p = Vec2(300, 200) + 3.0 * k * d;
      sums.Add(p.x(), p.y());
    }
    for (const LineFitMethod method :
         {LineFitMethod::kTotalLeastSquares, LineFitMethod::kTwoForm}) {
      double ssd = 1.0;
      const InfiniteLine line = FitLine(sums, method, &ssd);
      EXPECT_LT(AngleDeg(line.direction, d), 1e-6) << angle_deg;
      EXPECT_NEAR(line.SignedDistance(Vec2(300, 200)), 0.0, 1e-6);
      EXPECT_NEAR(ssd, 0.0, 1e-6);
    }
  }
}

TEST(FitLine, TotalLeastSquaresIsRotationInvariantAndTwoFormIsNot) {
  // Noisy points along a 45° line, rotated by 30°: the TLS direction rotates by exactly
  // 30° (up to rounding); the two-form fit, which measures residuals along an axis,
  // changes its answer by a different amount.
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 2.0);
  std::vector<Vec2> points;
  for (int k = 0; k < 60; ++k) {
    points.push_back(Vec2(k, k) + Vec2(noise(rng), noise(rng)));
  }
  const double turn = 30.0 * kPi / 180.0;
  const Eigen::Matrix2d rot = Eigen::Rotation2Dd(turn).toRotationMatrix();
  LineAccumulator original, rotated;
  for (const Vec2& p : points) {
    original.Add(p.x(), p.y());
    const Vec2 q = rot * p;
    rotated.Add(q.x(), q.y());
  }
  const Vec2 d0 = FitLine(original, LineFitMethod::kTotalLeastSquares).direction;
  const Vec2 d1 = FitLine(rotated, LineFitMethod::kTotalLeastSquares).direction;
  EXPECT_LT(AngleDeg(rot * d0, d1), 1e-9);
  const Vec2 e0 = FitLine(original, LineFitMethod::kTwoForm).direction;
  const Vec2 e1 = FitLine(rotated, LineFitMethod::kTwoForm).direction;
  EXPECT_GT(AngleDeg(rot * e0, e1), 0.05);
}

TEST(FitChains, StraightChainGivesItsSegment) {
  const PointChain chain = DigitalSegment(Vec2(10, 20), Vec2(110, 57));
  const std::vector<FittedSegment> fits = FitChains({chain}, LineFitOptions());
  ASSERT_EQ(fits.size(), 1u);
  // Rounding to pixels moves points by at most 0.5 px, so ends and line stay within it.
  const LineSegment& s = fits[0].segment;
  const bool forward = (s.p0 - Vec2(10, 20)).norm() < (s.p1 - Vec2(10, 20)).norm();
  EXPECT_LT(((forward ? s.p0 : s.p1) - Vec2(10, 20)).norm(), 0.5);
  EXPECT_LT(((forward ? s.p1 : s.p0) - Vec2(110, 57)).norm(), 0.5);
  EXPECT_LT(fits[0].rms_px, 0.5);
}

TEST(FitChains, BentChainIsSplitAtItsBend) {
  // Two arms at 150° to each other in one chain (a bend the 5-point string height would
  // let through): split at the bend into two segments. Near a bend of 30° the points of
  // one arm stay within the split threshold (1.5 px) of the other arm's line for
  // 1.5 / sin(30°) = 3 px (with the split threshold set to 1.5 px here), so each segment
  // ends within 3 px of it, plus 0.5 px pixel rounding and 0.5 px for the fit tilting
  // towards the points it keeps: 4 px.
  PointChain chain = DigitalSegment(Vec2(10, 100), Vec2(100, 100));
  const PointChain second = DigitalSegment(Vec2(100, 100), Vec2(100 + 80 * std::cos(kPi / 6),
                                                                100 - 80 * std::sin(kPi / 6)));
  chain.points.insert(chain.points.end(), second.points.begin() + 1, second.points.end());
  LineFitOptions options;
  options.split_max_distance_px = 1.5;
  const std::vector<FittedSegment> fits = FitChains({chain}, options);
  ASSERT_EQ(fits.size(), 2u);
  for (const FittedSegment& f : fits) {
    const double near_bend =
        std::min((f.segment.p0 - Vec2(100, 100)).norm(), (f.segment.p1 - Vec2(100, 100)).norm());
    EXPECT_LT(near_bend, 4.0);
    EXPECT_LT(f.rms_px, 0.5);
  }
  options.split_chains = false;
  EXPECT_EQ(FitChains({chain}, options).size(), 1u);
}

TEST(MergeCollinear, MergesPiecesAcrossSmallGapsOnly) {
  LineFitOptions options;
  options.merge_max_gap_px = 10.0;
  options.merge_max_offset_px = 1.5;
  options.merge_max_angle_deg = 2.0;
  auto fit = [&](const Vec2& a, const Vec2& b) {
    return FitChains({DigitalSegment(a, b)}, options).at(0);
  };
  // Same line, 6 px gap: one segment spanning both.
  std::vector<FittedSegment> merged =
      MergeCollinear({fit(Vec2(10, 50), Vec2(100, 80)), fit(Vec2(106, 82), Vec2(200, 113.3))},
                     options);
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_NEAR(merged[0].segment.Length(), (Vec2(200, 113.3) - Vec2(10, 50)).norm(), 1.0);
  // Same line, 30 px gap: kept apart.
  EXPECT_EQ(MergeCollinear({fit(Vec2(10, 50), Vec2(100, 50)), fit(Vec2(130, 50), Vec2(200, 50))},
                           options)
                .size(),
            2u);
  // Parallel, 4 px apart and overlapping: kept apart.
  EXPECT_EQ(MergeCollinear({fit(Vec2(10, 50), Vec2(100, 50)), fit(Vec2(50, 54), Vec2(150, 54))},
                           options)
                .size(),
            2u);
  // Crossing at 10°: kept apart.
  EXPECT_EQ(MergeCollinear({fit(Vec2(10, 50), Vec2(100, 50)),
                            fit(Vec2(100, 50), Vec2(200, 50 + 100 * std::tan(kPi / 18)))},
                           options)
                .size(),
            2u);
  options.merge_collinear = false;
  EXPECT_EQ(MergeCollinear({fit(Vec2(10, 50), Vec2(100, 50)), fit(Vec2(104, 50), Vec2(200, 50))},
                           options)
                .size(),
            2u);
}

TEST(MergeCollinearPair, EachRuleRefusesOnItsOwn) {
  LineFitOptions options;  // 2 deg, 2 px offset, 25 px gap, 1 px rms, support 0.6
  auto fit = [&](const Vec2& a, const Vec2& b) {
    return FitChains({DigitalSegment(a, b)}, options).at(0);
  };
  const FittedSegment a = fit(Vec2(10, 50), Vec2(100, 50));
  FittedSegment merged;
  // Collinear, 10 px gap: merged, spanning both, refit from the summed sums.
  ASSERT_TRUE(MergeCollinearPair(a, fit(Vec2(110, 50), Vec2(150, 50)), options, &merged));
  EXPECT_NEAR(merged.segment.Length(), 140.0, 1e-9);
  EXPECT_EQ(merged.sums.n, a.sums.n + 41);
  EXPECT_LT(merged.rms_px, 1e-9);
  // Each rule alone: a 30 px gap, an offset of 3 px, an angle of 3 deg.
  EXPECT_FALSE(MergeCollinearPair(a, fit(Vec2(130, 50), Vec2(170, 50)), options, &merged));
  EXPECT_FALSE(MergeCollinearPair(a, fit(Vec2(20, 53), Vec2(90, 53)), options, &merged));
  EXPECT_FALSE(MergeCollinearPair(
      a, fit(Vec2(100, 50), Vec2(160, 50 + 60 * std::tan(3 * kPi / 180))), options, &merged));
  // Support: across a 24 px gap, 112 points over 135 px of extent (0.83): merged with the
  // default 0.6, refused when 0.99 is required.
  const FittedSegment far = fit(Vec2(124, 50), Vec2(144, 50));
  EXPECT_TRUE(MergeCollinearPair(a, far, options, &merged));
  options.merge_min_support = 0.99;
  EXPECT_FALSE(MergeCollinearPair(a, far, options, &merged));
}

TEST(MergeCollinear, PiecesOfOneEdgeMergeWhateverTheirOrder) {
  // Six 30 px pieces of one line with 5 px gaps, far apart on the grid's 32 px cells: each
  // pair of neighbours merges, and the passes repeat until the whole edge is one segment.
  LineFitOptions options;
  std::vector<FittedSegment> pieces;
  for (int k = 0; k < 6; ++k) {
    const double x0 = 10 + 35 * k;
    pieces.push_back(FitChains({DigitalSegment(Vec2(x0, 40 + 0.1 * x0),
                                               Vec2(x0 + 30, 40 + 0.1 * (x0 + 30)))},
                               options)
                         .at(0));
  }
  for (const bool reversed : {false, true}) {
    std::vector<FittedSegment> input = pieces;
    if (reversed) std::reverse(input.begin(), input.end());
    const std::vector<FittedSegment> merged = MergeCollinear(input, options);
    ASSERT_EQ(merged.size(), 1u) << (reversed ? "reversed" : "as given");
    EXPECT_NEAR(merged[0].segment.Length(), 205.0 * std::hypot(1.0, 0.1), 1.5);
  }
}

TEST(LineFitOptions, CheckNamesTheBadField) {
  LineFitOptions o;
  o.merge_max_angle_deg = 90.0;
  std::string error;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("merge_max_angle_deg"), std::string::npos);
  EXPECT_THROW(FitChains({}, o), Error);
}

}  // namespace
}  // namespace lineseg
