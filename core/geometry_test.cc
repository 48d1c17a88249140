#include "core/geometry.h"

#include <gtest/gtest.h>

#include <numbers>

namespace lineseg {
namespace {

TEST(Geometry, SignedAreaOfUnitSquareFollowsConvention) {
  // x right, y down: (0,0) -> (1,0) -> (1,1) -> (0,1) is the positive (outer) orientation.
  const Ring square = {Vec2(0, 0), Vec2(1, 0), Vec2(1, 1), Vec2(0, 1)};
  EXPECT_DOUBLE_EQ(SignedArea(square), 1.0);
  const Ring reversed(square.rbegin(), square.rend());
  EXPECT_DOUBLE_EQ(SignedArea(reversed), -1.0);
}

TEST(Geometry, AreaSubtractsHoles) {
  Polygon p;
  p.outer = {Vec2(0, 0), Vec2(10, 0), Vec2(10, 10), Vec2(0, 10)};
  p.holes.push_back({Vec2(2, 2), Vec2(2, 4), Vec2(4, 4), Vec2(4, 2)});
  EXPECT_DOUBLE_EQ(Area(p), 96.0);
  EXPECT_DOUBLE_EQ(Area(MultiPolygon{p, p}), 192.0);
}

TEST(Geometry, ImageRectangleCoversAllPixelCentresWithHalfPixelMargin) {
  const Ring r = ImageRectangle(384, 288);
  EXPECT_DOUBLE_EQ(SignedArea(r), 384.0 * 288.0);
  EXPECT_DOUBLE_EQ(r[0].x(), -0.5);
  EXPECT_DOUBLE_EQ(r[2].y(), 287.5);
}

TEST(Geometry, AnglesAreUndirected) {
  const LineSegment a{Vec2(0, 0), Vec2(1, 1)};
  const LineSegment b{Vec2(1, 1), Vec2(0, 0)};
  EXPECT_NEAR(a.AngleRad(), std::numbers::pi / 4, 1e-12);
  EXPECT_NEAR(b.AngleRad(), std::numbers::pi / 4, 1e-12);
  EXPECT_NEAR(AngleBetweenRad(0.01, std::numbers::pi - 0.01), 0.02, 1e-12);
}

TEST(Geometry, DistancePointToSegmentClampsToEndpoints) {
  const LineSegment s{Vec2(0, 0), Vec2(10, 0)};
  EXPECT_DOUBLE_EQ(DistancePointToSegment(Vec2(5, 3), s), 3.0);
  EXPECT_DOUBLE_EQ(DistancePointToSegment(Vec2(13, 4), s), 5.0);
}

}  // namespace
}  // namespace lineseg
