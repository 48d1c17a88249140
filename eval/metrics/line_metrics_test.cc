#include "eval/metrics/line_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace lineseg {
namespace {

// The computation is analytic; only floating-point rounding separates it from the exact
// value (lengths ~100 px, so ~1e-13 px). 1e-9 leaves room without hiding a wrong formula.
constexpr double kExact = 1e-9;

LineSegment Seg(double x0, double y0, double x1, double y1) {
  return {Vec2(x0, y0), Vec2(x1, y1)};
}

LineSegment Rotated(const LineSegment& s, double deg) {
  const Vec2 c = 0.5 * (s.p0 + s.p1);
  const double a = deg * std::numbers::pi / 180.0;
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return {c + r * (s.p0 - c), c + r * (s.p1 - c)};
}

TEST(LineMetrics, IdenticalSegmentsAreFullyRecalled) {
  const std::vector<LineSegment> gt{Seg(10, 10, 110, 40)};
  const LineScores s = ScoreLines(gt, gt, LineMatchOptions());
  EXPECT_NEAR(s.Recall(), 1.0, kExact);
  EXPECT_NEAR(s.Precision(), 1.0, kExact);
  EXPECT_NEAR(s.F(), 1.0, kExact);
}

TEST(LineMetrics, ShiftBy1PxIsRecalledBy3PxNot) {
  const std::vector<LineSegment> gt{Seg(0, 50, 100, 50)};
  EXPECT_NEAR(ScoreLines(gt, {Seg(0, 51, 100, 51)}, LineMatchOptions()).Recall(), 1.0, kExact);
  EXPECT_NEAR(ScoreLines(gt, {Seg(0, 48, 100, 48)}, LineMatchOptions()).Recall(), 1.0, kExact)
      << "exactly 2 px is within the (closed) tolerance";
  EXPECT_DOUBLE_EQ(ScoreLines(gt, {Seg(0, 53, 100, 53)}, LineMatchOptions()).Recall(), 0.0);
  LineMatchOptions wide;
  wide.max_distance_px = 3.5;
  EXPECT_NEAR(ScoreLines(gt, {Seg(0, 53, 100, 53)}, wide).Recall(), 1.0, kExact);
}

TEST(LineMetrics, RotationBeyondTheAngleToleranceIsNotRecalled) {
  const LineSegment g = Seg(0, 50, 100, 50);
  // Rotated about its midpoint by 10 deg: the middle part stays within 2 px, but the
  // directions differ by 10 > 5 deg.
  EXPECT_DOUBLE_EQ(ScoreLines({g}, {Rotated(g, 10.0)}, LineMatchOptions()).Recall(), 0.0);
  // By 1 deg about the midpoint: the ends are 50 sin(1 deg) = 0.87 px off, all within 2 px.
  EXPECT_NEAR(ScoreLines({g}, {Rotated(g, 1.0)}, LineMatchOptions()).Recall(), 1.0, kExact);
  LineMatchOptions lax;
  lax.max_angle_deg = 15.0;
  // At 10 deg about the midpoint, the point (x, 50) of g is |x - 50| sin(10 deg) from the
  // rotated segment (its foot stays inside it), so it is covered when
  // |x - 50| <= 2 / sin(10 deg) = 11.5 px.
  const double half = 2.0 / std::sin(10.0 * std::numbers::pi / 180.0);
  EXPECT_NEAR(ScoreLines({g}, {Rotated(g, 10.0)}, lax).Recall(), 2.0 * half / 100.0, 1e-9);
}

TEST(LineMetrics, PartialOverlapGivesTheExactFraction) {
  const std::vector<LineSegment> gt{Seg(0, 0, 100, 0)};
  // Collinear detection over x in [50, 150]: g is covered on [50 - 2, 100] (the end cap
  // of radius 2 reaches 2 px beyond the detection's end).
  LineScores s = ScoreLines(gt, {Seg(50, 0, 150, 0)}, LineMatchOptions());
  EXPECT_NEAR(s.Recall(), 52.0 / 100.0, kExact);
  EXPECT_NEAR(s.Precision(), 52.0 / 100.0, kExact);
  // Offset by 1 px: the end cap reaches sqrt(2^2 - 1^2) = sqrt(3) beyond x = 50.
  s = ScoreLines(gt, {Seg(50, 1, 150, 1)}, LineMatchOptions());
  EXPECT_NEAR(s.Recall(), (50.0 + std::sqrt(3.0)) / 100.0, kExact);
  // Precision: the detection (length 100) is covered on [50, 100 + sqrt(3)] in x.
  EXPECT_NEAR(s.Precision(), (50.0 + std::sqrt(3.0)) / 100.0, kExact);
  EXPECT_NEAR(s.F(), (50.0 + std::sqrt(3.0)) / 100.0, kExact);
}

TEST(LineMetrics, OverlappingDetectionsAreCountedOnce) {
  const std::vector<LineSegment> gt{Seg(0, 0, 100, 0)};
  const std::vector<LineSegment> det{Seg(10, 0, 40, 0), Seg(20, 0.5, 60, 0.5),
                                     Seg(80, -1, 90, -1)};
  // Covered: [10 - 2, 60 + sqrt(2^2 - 0.5^2)] from the first two (merged), and
  // [80 - sqrt(3), 90 + sqrt(3)] from the third.
  const double expected = (60.0 + std::sqrt(3.75) - 8.0) + (10.0 + 2.0 * std::sqrt(3.0));
  EXPECT_NEAR(CoveredLength(gt[0], det, LineMatchOptions()), expected, kExact);
  // Precision: every detection lies within 1 px of g along its whole length.
  EXPECT_NEAR(ScoreLines(gt, det, LineMatchOptions()).Precision(), 1.0, kExact);
}

TEST(LineMetrics, DirectionIsUndirectedAndDegenerateSegmentsCoverNothing) {
  const std::vector<LineSegment> gt{Seg(0, 0, 100, 0)};
  EXPECT_NEAR(ScoreLines(gt, {Seg(100, 1, 0, 1)}, LineMatchOptions()).Recall(), 1.0, kExact);
  EXPECT_DOUBLE_EQ(ScoreLines(gt, {Seg(50, 0, 50, 0)}, LineMatchOptions()).Recall(), 0.0);
  const LineScores none = ScoreLines(gt, {}, LineMatchOptions());
  EXPECT_DOUBLE_EQ(none.Recall(), 0.0);
  EXPECT_DOUBLE_EQ(none.Precision(), 0.0);
  EXPECT_DOUBLE_EQ(none.F(), 0.0);
}

TEST(LineMetrics, AgreesWithDenseSamplingOnRandomSegments) {
  // An independent check of the closed form: sample g every 1e-3 px and test each point
  // with DistancePointToSegment. The sampled length is within one step per interval end.
  constexpr unsigned kSeed = 7;
  std::srand(kSeed);
  auto rnd = [](double lo, double hi) { return lo + (hi - lo) * (std::rand() / (RAND_MAX + 1.0)); };
  const LineMatchOptions options;
  const double max_angle = options.max_angle_deg * std::numbers::pi / 180.0;
  for (int trial = 0; trial < 50; ++trial) {
    const LineSegment g = Seg(rnd(0, 20), rnd(0, 20), rnd(30, 60), rnd(0, 20));
    std::vector<LineSegment> det;
    for (int k = 0; k < 4; ++k) {
      const LineSegment d = Rotated(g, rnd(-6, 6));
      const Vec2 shift(rnd(-3, 3), rnd(-3, 3));
      const double t0 = rnd(-0.2, 0.6), t1 = rnd(0.4, 1.2);
      det.push_back({d.p0 + t0 * (d.p1 - d.p0) + shift, d.p0 + t1 * (d.p1 - d.p0) + shift});
    }
    constexpr double kStep = 1e-3;
    const int steps = static_cast<int>(g.Length() / kStep);
    int inside = 0;
    for (int i = 0; i < steps; ++i) {
      const Vec2 x = g.p0 + ((i + 0.5) * kStep / g.Length()) * (g.p1 - g.p0);
      for (const LineSegment& d : det) {
        if (AngleBetweenRad(g.AngleRad(), d.AngleRad()) <= max_angle &&
            DistancePointToSegment(x, d) <= options.max_distance_px) {
          ++inside;
          break;
        }
      }
    }
    // Up to 4 detections give at most 8 interval ends, each off by at most one step.
    EXPECT_NEAR(CoveredLength(g, det, options), inside * kStep, 9 * kStep) << "trial " << trial;
  }
}

TEST(LineMetrics, ScoresAddUpLengthWeighted) {
  LineScores a = ScoreLines({Seg(0, 0, 100, 0)}, {Seg(0, 0, 100, 0)}, LineMatchOptions());
  const LineScores b = ScoreLines({Seg(0, 0, 300, 0)}, {}, LineMatchOptions());
  a += b;
  EXPECT_NEAR(a.Recall(), 100.0 / 400.0, kExact);  // not the mean of 1 and 0
  EXPECT_NEAR(a.Precision(), 1.0, kExact);
  EXPECT_EQ(a.gt_segments, 2);
}

TEST(LineMetrics, OptionsAreChecked) {
  LineMatchOptions o;
  o.max_angle_deg = 95.0;
  std::string error;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("max_angle_deg"), std::string::npos);
  EXPECT_THROW(ScoreLines({}, {}, o), Error);
  o = LineMatchOptions();
  o.max_distance_px = -1.0;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("max_distance_px"), std::string::npos);
}

}  // namespace
}  // namespace lineseg
