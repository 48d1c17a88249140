#include "segmenter/objects/objects.h"

#include <gtest/gtest.h>

#include "segmenter/polygons/polygons.h"

namespace lineseg {
namespace {

constexpr int kWidth = 90;
constexpr int kHeight = 60;

// Pixel-boundary lines x = 29.5, 59.5 and y = 19.5, 39.5 cut a 90 x 60 image into a 3 x 3
// grid of 30 x 20 px faces.
struct Grid {
  Arrangement arrangement;
  std::vector<ConvexPolygon> faces;
  std::vector<FaceStats> stats;
  int centre = -1;  // the face holding the image centre
};

Grid MakeGrid() {
  Grid g;
  const std::vector<LineSegment> lines = {{Vec2(29.5, -0.5), Vec2(29.5, 59.5)},
                                          {Vec2(59.5, -0.5), Vec2(59.5, 59.5)},
                                          {Vec2(-0.5, 19.5), Vec2(89.5, 19.5)},
                                          {Vec2(-0.5, 39.5), Vec2(89.5, 39.5)}};
  g.arrangement = BuildArrangement(lines, kWidth, kHeight, ArrangementOptions{});
  g.faces = BuildFaces(&g.arrangement);
  for (const ConvexPolygon& p : g.faces) {
    FaceStats s;
    s.count = 600;
    s.mean = Eigen::Vector3d(100, 128, 128);
    s.sum = s.mean * 600.0;
    s.kept = true;
    g.stats.push_back(s);
    Vec2 mean = Vec2::Zero();
    for (const Vec2& v : p.ring) mean += v / static_cast<double>(p.ring.size());
    if ((mean - Vec2(44.5, 29.5)).norm() < 1e-9) g.centre = p.face.value;
  }
  return g;
}

MergeResult AllInOneRegionExcept(const Grid& g, int excluded) {
  MergeResult m;
  m.region_of_face.assign(g.faces.size(), 0);
  m.region_of_face[excluded] = 1;
  m.num_regions = 2;
  return m;
}

TEST(Objects, TheRingAroundTheCentreIsOneRegionWithAHole) {
  const Grid g = MakeGrid();
  ASSERT_EQ(g.faces.size(), 9u);
  ASSERT_GE(g.centre, 0);
  std::vector<std::vector<FaceId>> faces;
  const std::vector<Region> regions =
      BuildObjects(g.arrangement, g.faces, g.stats, AllInOneRegionExcept(g, g.centre),
                   ObjectsOptions{}, &faces);
  ASSERT_EQ(regions.size(), 2u);
  ASSERT_EQ(faces.size(), 2u);
  // Sorted by decreasing area: the ring first.
  const Region& ring = regions[0];
  const Region& centre = regions[1];
  EXPECT_DOUBLE_EQ(ring.area, 90.0 * 60.0 - 30.0 * 20.0);
  EXPECT_DOUBLE_EQ(centre.area, 30.0 * 20.0);
  EXPECT_EQ(ring.faces, 8);
  EXPECT_EQ(faces[ring.id].size(), 8u);
  EXPECT_EQ(faces[centre.id], std::vector<FaceId>{FaceId(g.centre)});
  EXPECT_EQ(ring.pixel_count, 8 * 600);
  // One outer ring and one hole; the lines crossing the outline leave collinear vertices
  // that are dropped, so both are rectangles of 4 vertices.
  ASSERT_EQ(ring.polygons.size(), 1u);
  EXPECT_EQ(ring.polygons[0].outer.size(), 4u);
  ASSERT_EQ(ring.polygons[0].holes.size(), 1u);
  EXPECT_EQ(ring.polygons[0].holes[0].size(), 4u);
  EXPECT_LT(SignedArea(ring.polygons[0].holes[0]), 0.0);
  EXPECT_NEAR(Area(ring.polygons), ring.area, 1e-9);
  EXPECT_EQ(ring.neighbours, std::vector<int>{centre.id});
  EXPECT_EQ(centre.neighbours, std::vector<int>{ring.id});
}

TEST(Objects, AFaceInNoRegionIsLeftOutOfEveryOutline) {
  const Grid g = MakeGrid();
  MergeResult m = AllInOneRegionExcept(g, g.centre);
  m.region_of_face[g.centre] = -1;  // failed the homogeneity test
  m.num_regions = 1;
  const std::vector<Region> regions =
      BuildObjects(g.arrangement, g.faces, g.stats, m, ObjectsOptions{});
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_DOUBLE_EQ(regions[0].area, 90.0 * 60.0 - 30.0 * 20.0);
  EXPECT_TRUE(regions[0].neighbours.empty());
}

TEST(Objects, RegionsBelowTheMinimumPixelCountAreDropped) {
  const Grid g = MakeGrid();
  ObjectsOptions o;
  o.min_region_pixels = 601;  // the centre region has 600 pixels
  const std::vector<Region> regions =
      BuildObjects(g.arrangement, g.faces, g.stats, AllInOneRegionExcept(g, g.centre), o);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_EQ(regions[0].faces, 8);
}

TEST(Objects, OptionsOutOfRangeAreRefused) {
  ObjectsOptions o;
  o.min_region_pixels = -1;
  std::string error;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("objects.min_region_pixels"), std::string::npos) << error;
}

}  // namespace
}  // namespace lineseg
