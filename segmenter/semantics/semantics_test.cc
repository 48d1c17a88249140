#include "segmenter/semantics/semantics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace lineseg {
namespace {

constexpr int kW = 384, kH = 288;
const Vec2 kVp(191.5, 143.5);  // the depth vanishing point, at the principal point

// A camera looking straight down a corridor: f = 300, c = image centre.
ManhattanFrame CorridorFrame() {
  ManhattanFrame f;
  f.K << 300, 0, kVp.x(), 0, 300, kVp.y(), 0, 0, 1;
  f.directions = {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0)};
  f.image_points = {std::nullopt, kVp, std::nullopt};
  f.horizon = Eigen::Vector3d(0, 1, -kVp.y());
  f.focal_source = "given";
  return f;
}

MultiPolygon Quad(Vec2 a, Vec2 b, Vec2 c, Vec2 d) { return {Polygon{{a, b, c, d}, {}}}; }

// The point at parameter t from the vanishing point towards p.
Vec2 Toward(const Vec2& p, double t) { return kVp + t * (p - kVp); }

// y of the line from the vanishing point through (x0, y0), at x.
double LineY(double x0, double y0, double x) {
  return kVp.y() + (y0 - kVp.y()) / (x0 - kVp.x()) * (x - kVp.x());
}

struct Corridor {
  MultiPolygon floor, ceiling, left_wall, door, whole;
};

Corridor MakeCorridor() {
  const Vec2 bl(-0.5, kH - 0.5), br(kW - 0.5, kH - 0.5), tl(-0.5, -0.5), tr(kW - 0.5, -0.5);
  Corridor c;
  c.floor = Quad(bl, br, Toward(br, 0.5), Toward(bl, 0.5));
  c.ceiling = Quad(tl, Toward(tl, 0.5), Toward(tr, 0.5), tr);
  c.left_wall = Quad(tl, Toward(tl, 0.5), Toward(bl, 0.5), bl);
  // A door on the left wall: vertical sides at x = 20 and 80, top and bottom towards the
  // vanishing point.
  c.door = Quad(Vec2(20, LineY(-0.5, 20, 20)), Vec2(80, LineY(-0.5, 20, 80)),
                Vec2(80, LineY(-0.5, 270, 80)), Vec2(20, LineY(-0.5, 270, 20)));
  c.whole = {Polygon{ImageRectangle(kW, kH), {}}};
  return c;
}

// The outline a pixel method gives a straight boundary from a to b: unit steps along pixel
// borders (x, y at half-integers), one column at a time.
void AppendStaircase(const Vec2& a, const Vec2& b, Ring* ring) {
  const int steps = static_cast<int>(std::round(std::abs(b.x() - a.x())));
  const double dir = b.x() > a.x() ? 1.0 : -1.0;
  auto border = [](double y) { return std::round(y + 0.5) - 0.5; };
  double y = border(a.y());
  ring->push_back(Vec2(a.x(), y));
  for (int k = 1; k <= steps; ++k) {
    const double x = a.x() + dir * k;
    ring->push_back(Vec2(x, y));
    const double next = border(a.y() + (b.y() - a.y()) * k / steps);
    if (next != y) ring->push_back(Vec2(x, next));
    y = next;
  }
}

TEST(Semantics, APixelOutlineIsClassedLikeTheStraightOne) {
  // The corridor's floor as Felzenszwalb outlines it: its two slanted sides in unit steps.
  const Vec2 bl(-0.5, kH - 0.5), br(kW - 0.5, kH - 0.5);
  const Vec2 far_r(std::round(Toward(br, 0.5).x()) - 0.5, Toward(br, 0.5).y());
  const Vec2 far_l(std::round(Toward(bl, 0.5).x()) - 0.5, Toward(bl, 0.5).y());
  // bl -> br along the bottom border, up the right side to far_r, across the top edge to
  // far_l, down the left side back to bl (walked from bl and reversed).
  Ring ring{bl};
  AppendStaircase(br, far_r, &ring);
  Ring left;
  AppendStaircase(bl, far_l, &left);
  ring.insert(ring.end(), left.rbegin(), left.rend() - 1);
  ASSERT_GT(ring.size(), 200u);
  const MultiPolygon floor{Polygon{ring, {}}};
  SemanticsOptions pixel;
  pixel.outline_tolerance_px = kPixelOutlineTolerancePx;
  EXPECT_EQ(ClassifyRegions({floor}, kW, kH, CorridorFrame(), pixel)[0].region_class,
            RegionClass::kFloor);
  // Measured on the steps themselves (the default, for line methods), half the inner
  // boundary is vertical: a wall, were it not for the floor-in-front rule.
  SemanticsOptions steps;
  steps.front_floor_max_vertical = steps.wall_min_vertical;
  EXPECT_EQ(ClassifyRegions({floor}, kW, kH, CorridorFrame(), steps)[0].region_class,
            RegionClass::kWall);
}

TEST(Semantics, ClassesOfACorridorFromItsFrame) {
  const Corridor c = MakeCorridor();
  const std::vector<RegionLabel> labels =
      ClassifyRegions({c.floor, c.ceiling, c.left_wall, c.door, c.whole}, kW, kH,
                      CorridorFrame(), SemanticsOptions{});
  ASSERT_EQ(labels.size(), 5u);
  EXPECT_EQ(labels[0].region_class, RegionClass::kFloor);
  EXPECT_EQ(labels[1].region_class, RegionClass::kCeiling);
  EXPECT_EQ(labels[2].region_class, RegionClass::kWall);
  EXPECT_EQ(labels[3].region_class, RegionClass::kDoor);
  EXPECT_EQ(labels[4].region_class, RegionClass::kOther);  // no inner edge: no evidence
  for (const RegionLabel& l : labels) {
    EXPECT_GE(l.confidence, 0.0);
    EXPECT_LE(l.confidence, 1.0);
  }
  // Floor and ceiling are entirely on their side with no vertical edge: full confidence.
  EXPECT_NEAR(labels[0].confidence, 1.0, 1e-9);
  EXPECT_NEAR(labels[1].confidence, 1.0, 1e-9);
}

TEST(Semantics, TheFloorInFrontKeepsItsJambsVerticalEdges) {
  // The floor in front of the camera between two door jambs: its outline runs up each jamb
  // (two vertical edges of 80 px, 0.29 of the inner outline, above wall_min_vertical) to
  // y = top, and it reaches the bottom row. With top = 100 the same shape rises across the
  // horizon (y = 143.5), a quarter of it above: no longer on the floor side, a wall.
  auto between_jambs = [](double top) {
    const Ring r{{-0.5, kH - 0.5}, {kW - 0.5, kH - 0.5}, {kW - 0.5, 280}, {330, 280},
                 {330, top}, {50, top}, {50, 280}, {-0.5, 280}};
    Region region;
    region.polygons = MultiPolygon{Polygon{r, {}}};
    return region;
  };
  const std::vector<Region> regions = {between_jambs(200), between_jambs(100)};
  SemanticsOptions on, off;
  off.front_floor_max_vertical = off.wall_min_vertical;
  std::vector<RegionFeatures> features;
  const auto labels = ClassifyRegions(regions, kW, kH, CorridorFrame(), on, &features);
  ASSERT_EQ(features.size(), 2u);
  EXPECT_GT(features[0].vertical, on.wall_min_vertical);  // the jambs count as vertical
  EXPECT_GE(features[0].below, 1.0 - on.plane_tolerance);
  EXPECT_TRUE(features[0].touches_bottom);
  EXPECT_LT(features[1].below, 1.0 - on.plane_tolerance);
  EXPECT_EQ(labels[0].region_class, RegionClass::kFloor);
  EXPECT_EQ(labels[1].region_class, RegionClass::kWall);
  const auto labels_off = ClassifyRegions(regions, kW, kH, CorridorFrame(), off);
  EXPECT_EQ(labels_off[0].region_class, RegionClass::kWall);  // the rule before
  EXPECT_EQ(labels_off[1].region_class, RegionClass::kWall);
}

TEST(Semantics, TheHorizonDecidesFloorFromCeilingNotTheImageCentre) {
  // The camera pitched down: the horizon at y = 40. A flat region between y = 60 and 100
  // (above the image centre) lies below the horizon: floor.
  ManhattanFrame f = CorridorFrame();
  f.horizon = Eigen::Vector3d(0, -1, 40);  // the same line with the other sign
  // Slanted sides (towards vanishing points left and right), no vertical edge.
  const MultiPolygon slanted =
      Quad(Vec2(10, 100), Vec2(60, 60), Vec2(300, 60), Vec2(350, 100));
  EXPECT_EQ(ClassifyRegions({slanted}, kW, kH, f, SemanticsOptions{})[0].region_class,
            RegionClass::kFloor);
  // With the horizon through the image centre (y = 143.5) the same region is ceiling.
  EXPECT_EQ(ClassifyRegions({slanted}, kW, kH, CorridorFrame(), SemanticsOptions{})[0]
                .region_class,
            RegionClass::kCeiling);
}

TEST(Semantics, WithoutAFrameByPositionAtHalfConfidence) {
  const Corridor c = MakeCorridor();
  const auto labels =
      ClassifyRegions({c.floor, c.ceiling, c.left_wall}, kW, kH, std::nullopt, SemanticsOptions{});
  EXPECT_EQ(labels[0].region_class, RegionClass::kFloor);
  EXPECT_EQ(labels[1].region_class, RegionClass::kCeiling);
  EXPECT_EQ(labels[2].region_class, RegionClass::kWall);
  for (const RegionLabel& l : labels) EXPECT_LE(l.confidence, 0.5);
}

// The image of camera-frame point X under CorridorFrame's K (f = 300, c = centre).
Vec2 Project(const Eigen::Vector3d& x) {
  return Vec2(300 * x.x() / x.z() + kVp.x(), 300 * x.y() / x.z() + kVp.y());
}

// A 0.9 x 2.1 m door on the left wall x = -1 m, camera 1.5 m above the floor (y down):
// floor at y = 1.5, door top at y = -0.6, from z = 2 m to 2.9 m. A narrow trapezoid in the
// image (its box aspect is 3.3, its box fill below 0.75), a rectangle in its wall.
MultiPolygon MetricDoor(double z0 = 2.0, double width_m = 0.9, double height_m = 2.1) {
  const double top = 1.5 - height_m;
  return Quad(Project({-1, top, z0}), Project({-1, top, z0 + width_m}),
              Project({-1, 1.5, z0 + width_m}), Project({-1, 1.5, z0}));
}

TEST(Semantics, TheWallPlaneGivesADoorItsMetricProportions) {
  const std::vector<RegionFeatures> f =
      MeasureRegions({MetricDoor()}, kW, kH, CorridorFrame(), SemanticsOptions{});
  ASSERT_TRUE(f[0].rectified);
  EXPECT_EQ(f[0].wall_direction, 1);  // its top and bottom point at the depth vanishing point
  // Exact up to floating point: the rectification is a projective map of exact corners.
  EXPECT_NEAR(f[0].plane_aspect, 2.1 / 0.9, 1e-9);
  EXPECT_NEAR(f[0].plane_fill, 1.0, 1e-9);
  EXPECT_LT(f[0].box_fill, 0.9);  // the image box sees a trapezoid
  EXPECT_EQ(ClassifyRegions({MetricDoor()}, kW, kH, CorridorFrame(), SemanticsOptions{})[0]
                .region_class,
            RegionClass::kDoor);
}

TEST(Semantics, AThinWallStripFromFloorToCeilingIsNoDoor) {
  // 0.1 m of the left wall between the floor and a 2.8 m ceiling: tall, vertical sides,
  // straddling the horizon, a rectangle in its plane, but 13 times as tall as wide.
  const MultiPolygon strip = MetricDoor(2.0, 0.1, 2.8);
  const std::vector<RegionFeatures> f =
      MeasureRegions({strip}, kW, kH, CorridorFrame(), SemanticsOptions{});
  ASSERT_TRUE(f[0].rectified);
  EXPECT_NEAR(f[0].plane_aspect, 28.0, 1e-6);
  EXPECT_EQ(ClassifyRegions({strip}, kW, kH, CorridorFrame(), SemanticsOptions{})[0]
                .region_class,
            RegionClass::kWall);
  // A box mostly below the horizon (a 0.9 x 1.7 m cabinet, its top 0.2 m above the camera:
  // 88% of it below the horizon) is no door either.
  EXPECT_EQ(ClassifyRegions({MetricDoor(2.0, 0.9, 1.7)}, kW, kH, CorridorFrame(),
                            SemanticsOptions{})[0]
                .region_class,
            RegionClass::kWall);
}

TEST(Semantics, ADoorPaintedLikeItsWallIsPartOfTheWall) {
  const Corridor c = MakeCorridor();
  std::vector<Region> regions(2);
  regions[0].id = 0;
  regions[0].polygons = c.left_wall;
  regions[0].neighbours = {1};
  regions[0].mean_yuv = Eigen::Vector3d(150, 128, 128);
  regions[1].id = 1;
  regions[1].polygons = MetricDoor();
  regions[1].neighbours = {0};
  regions[1].mean_yuv = Eigen::Vector3d(90, 120, 140);  // 30 levels from the wall
  std::vector<RegionFeatures> f;
  EXPECT_EQ(ClassifyRegions(regions, kW, kH, CorridorFrame(), SemanticsOptions{}, &f)[1]
                .region_class,
            RegionClass::kDoor);
  EXPECT_NEAR(f[1].wall_contrast, std::sqrt(60 * 60 + 8 * 8 + 12 * 12), 1e-9);
  // The same outline 4 levels from the wall: a strip of the wall, not a door.
  regions[1].mean_yuv = Eigen::Vector3d(146, 128, 128);
  EXPECT_EQ(ClassifyRegions(regions, kW, kH, CorridorFrame(), SemanticsOptions{})[1]
                .region_class,
            RegionClass::kWall);
  // Without colours (mean_yuv all zero) the contrast is undefined and does not refuse.
  regions[0].mean_yuv = regions[1].mean_yuv = Eigen::Vector3d::Zero();
  EXPECT_EQ(ClassifyRegions(regions, kW, kH, CorridorFrame(), SemanticsOptions{}, &f)[1]
                .region_class,
            RegionClass::kDoor);
  EXPECT_TRUE(std::isnan(f[1].wall_contrast));
}

TEST(Semantics, NamesAndOptions) {
  EXPECT_STREQ(RegionClassName(RegionClass::kDoor), "door");
  EXPECT_EQ(RegionClassFromName("ceiling", "x"), RegionClass::kCeiling);
  EXPECT_THROW(RegionClassFromName("window", "x"), Error);
  SemanticsOptions o;
  std::string error;
  EXPECT_TRUE(o.Check(&error)) << error;
  o.door_max_aspect = 1.0;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("door_max_aspect"), std::string::npos) << error;
  o = SemanticsOptions{};
  o.door_max_plane_aspect = 1.0;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("door_max_plane_aspect"), std::string::npos) << error;
  o = SemanticsOptions{};
  o.door_min_contrast = -1;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("door_min_contrast"), std::string::npos) << error;
  o = SemanticsOptions{};
  o.edge_angle_deg = 0;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("edge_angle_deg"), std::string::npos) << error;
}

}  // namespace
}  // namespace lineseg
