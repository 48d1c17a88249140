#include "core/polygon_ops.h"

#include <gtest/gtest.h>

namespace lineseg {
namespace {

// Clipper rounds to 1/1024 px; areas of unit-size shapes are exact to ~1e-3 px^2.
constexpr double kAreaTolerance = 1e-3;

Polygon Rect(double x0, double y0, double x1, double y1) {
  return Polygon{{Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)}, {}};
}

TEST(PolygonOps, IntersectionAndUnionOfOverlappingSquares) {
  const MultiPolygon a{Rect(0, 0, 10, 10)};
  const MultiPolygon b{Rect(5, 5, 15, 15)};
  EXPECT_NEAR(Area(Intersection(a, b)), 25.0, kAreaTolerance);
  EXPECT_NEAR(Area(Union(a, b)), 175.0, kAreaTolerance);
  EXPECT_NEAR(IoU(a, b), 25.0 / 175.0, 1e-6);
  EXPECT_NEAR(IoU(a, a), 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(IoU({}, {}), 0.0);
}

TEST(PolygonOps, BoundsOfTwoPartsAndOfNothing) {
  const MultiPolygon two = {Polygon{{Vec2(0, 0), Vec2(2, 0), Vec2(2, 1)}, {}},
                            Polygon{{Vec2(5, -3), Vec2(6, -3), Vec2(6, 4)}, {}}};
  const BoundingBox b = BoundsOf(two);
  EXPECT_EQ(b.x0, 0);
  EXPECT_EQ(b.y0, -3);
  EXPECT_EQ(b.x1, 6);
  EXPECT_EQ(b.y1, 4);
  EXPECT_TRUE(b.Overlaps(BoundsOf({Polygon{{Vec2(6, 4), Vec2(7, 4), Vec2(7, 5)}, {}}})))
      << "a shared corner counts";
  EXPECT_FALSE(b.Overlaps(BoundsOf({Polygon{{Vec2(6.5, 0), Vec2(7, 0), Vec2(7, 1)}, {}}})));
  EXPECT_FALSE(BoundsOf({}).Overlaps(b)) << "the empty box overlaps nothing";
  EXPECT_FALSE(b.Overlaps(BoundsOf({})));
}

TEST(PolygonOps, DifferenceMakesAHoleWithNegativeOrientation) {
  const MultiPolygon wall{Rect(0, 0, 10, 10)};
  const MultiPolygon door{Rect(3, 3, 6, 7)};
  const MultiPolygon d = Difference(wall, door);
  ASSERT_EQ(d.size(), 1u);
  ASSERT_EQ(d[0].holes.size(), 1u);
  EXPECT_GT(SignedArea(d[0].outer), 0.0);
  EXPECT_LT(SignedArea(d[0].holes[0]), 0.0);
  EXPECT_NEAR(Area(d), 100.0 - 12.0, kAreaTolerance);
}

TEST(PolygonOps, HandlesEitherInputOrientation) {
  Polygon reversed = Rect(0, 0, 4, 4);
  std::reverse(reversed.outer.begin(), reversed.outer.end());
  EXPECT_NEAR(Area(Intersection({reversed}, {Rect(2, 0, 6, 4)})), 8.0, kAreaTolerance);
}

TEST(PolygonOps, ClipSegmentsInsideAndOutside) {
  const MultiPolygon box{Rect(0, 0, 10, 10)};
  const std::vector<LineSegment> s{{Vec2(-5, 5), Vec2(15, 5)}};
  const auto inside = ClipSegments(s, box, /*keep_inside=*/true);
  ASSERT_EQ(inside.size(), 1u);
  EXPECT_NEAR(inside[0].Length(), 10.0, 1e-3);
  const auto outside = ClipSegments(s, box, /*keep_inside=*/false);
  double total = 0;
  for (const auto& o : outside) total += o.Length();
  EXPECT_EQ(outside.size(), 2u);
  EXPECT_NEAR(total, 10.0, 1e-3);
}

TEST(PolygonOps, RasterizeCountsPixelCentresAndPunchesHoles) {
  // The rectangle [-0.5, 9.5] x [-0.5, 9.5] holds exactly the centres 0..9 in x and y;
  // a hole [1.5, 4.5]^2 removes the centres 2..4, i.e. 9 pixels.
  Polygon p = Rect(-0.5, -0.5, 9.5, 9.5);
  p.holes.push_back({Vec2(1.5, 1.5), Vec2(1.5, 4.5), Vec2(4.5, 4.5), Vec2(4.5, 1.5)});
  cv::Mat label = cv::Mat::zeros(20, 20, CV_16U);
  RasterizeMultiPolygon({p}, 7, &label);
  EXPECT_EQ(cv::countNonZero(label), 100 - 9);
  EXPECT_EQ(label.at<uint16_t>(3, 3), 0);
  EXPECT_EQ(label.at<uint16_t>(8, 8), 7);
  EXPECT_EQ(label.at<uint16_t>(15, 15), 0);
}

TEST(PolygonOps, RasterizeTilesTheImageWithoutGapsOrOverlaps) {
  // Two triangles splitting the image along a diagonal through pixel centres: every pixel
  // must be labelled exactly once (the half-open rule), whatever side it falls on.
  const Ring r = ImageRectangle(13, 9);
  const MultiPolygon lower{Polygon{{r[0], r[2], r[3]}, {}}};
  const MultiPolygon upper{Polygon{{r[0], r[1], r[2]}, {}}};
  cv::Mat a = cv::Mat::zeros(9, 13, CV_32S), b = cv::Mat::zeros(9, 13, CV_32S);
  RasterizeMultiPolygon(lower, 1, &a);
  RasterizeMultiPolygon(upper, 1, &b);
  EXPECT_EQ(cv::countNonZero(a + b), 13 * 9);
  EXPECT_EQ(cv::countNonZero(a & b), 0);
}

TEST(PolygonOps, RingProblemNamesBowTiesAndDegenerateRings) {
  EXPECT_EQ(RingProblem({Vec2(0, 0), Vec2(4, 0), Vec2(4, 3)}), "");
  EXPECT_EQ(RingProblem({Vec2(0, 0), Vec2(4, 0), Vec2(0, 3), Vec2(4, 3)}), "edges 1 and 3 cross");
  EXPECT_EQ(RingProblem({Vec2(0, 0), Vec2(1, 1), Vec2(2, 2)}), "zero area (its points are collinear)");
  EXPECT_EQ(RingProblem({Vec2(0, 0), Vec2(1, 1), Vec2(1, 1)}), "fewer than 3 distinct points");
  // Two squares touching at one vertex (as Clipper may write them): allowed.
  EXPECT_EQ(RingProblem({Vec2(0, 0), Vec2(2, 0), Vec2(2, 2), Vec2(4, 2), Vec2(4, 4), Vec2(2, 4),
                         Vec2(2, 2), Vec2(0, 2)}),
            "");
}

}  // namespace
}  // namespace lineseg
