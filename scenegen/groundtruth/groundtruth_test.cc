#include "scenegen/groundtruth/groundtruth.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "core/json_io.h"
#include "core/polygon_ops.h"
#include "scenegen/scene/scene.h"

namespace lineseg::scenegen {
namespace {

using glm::dvec3;

// Clipper rounds to 1/1024 px (core/polygon_ops.h); areas of shapes with perimeter P px are
// exact to about P/1024 px^2.
constexpr double kAreaTolPx2 = 0.5;

// A camera at the origin looking down +x (world z up), 384 x 288, fx = fy = 200.
Camera ForwardCamera() {
  Scene s = SceneFromJson(nlohmann::json::object(), "t", "t");
  Camera cam = MakeCamera(s);
  cam.fx = cam.fy = 200;
  // cam_from_world for centre (0, 0, 0): x_cam = -y, y_cam = -z, z_cam = x.
  glm::dmat4 m(0.0);
  m[1][0] = -1;  // column 1 (world y) -> row 0
  m[2][1] = -1;  // world z -> row 1
  m[0][2] = 1;   // world x -> row 2
  m[3][3] = 1;
  cam.cam_from_world = m;
  return cam;
}

// An axis-aligned rectangle at x = depth facing -x (towards the camera), y in [y0, y1],
// z in [z0, z1].
WorldFace FacingQuad(double depth, double y0, double y1, double z0, double z1, int id) {
  WorldFace f;
  f.object_id = id;
  // CCW seen from -x: looking along +x, +y is to the left.
  f.vertices = {{depth, y1, z0}, {depth, y0, z0}, {depth, y0, z1}, {depth, y1, z1}};
  f.uv.assign(4, glm::dvec2(0));
  return f;
}

TEST(Projection, PointStraightAheadLandsOnThePrincipalPoint) {
  const Scene s = SceneFromJson({{"camera", {{"x_m", 2.0}, {"height_m", 1.3}}}}, "t", "t");
  const Camera cam = MakeCamera(s);
  EXPECT_DOUBLE_EQ(cam.cx, 191.5);
  EXPECT_DOUBLE_EQ(cam.cy, 143.5);
  for (double d : {0.5, 3.0, 17.0}) {
    const dvec3 p = WorldToCamera(cam, {2.0 + d, 0.0, 1.3});
    EXPECT_NEAR(p.z, d, 1e-12);
    const Vec2 uv = ProjectToImage(cam, p);
    EXPECT_NEAR(uv.x(), cam.cx, 1e-9);
    EXPECT_NEAR(uv.y(), cam.cy, 1e-9);
  }
  // 70 degrees horizontal field of view: a point at 35 degrees to the left lands on the
  // left image border x = -0.5; a point above the axis lands above the centre (y down).
  const dvec3 edge = WorldToCamera(cam, {2.0 + 1.0, std::tan(35 * M_PI / 180), 1.3});
  EXPECT_NEAR(ProjectToImage(cam, edge).x(), -0.5, 1e-9);
  EXPECT_LT(ProjectToImage(cam, WorldToCamera(cam, {5.0, 0.0, 2.0})).y(), cam.cy);
}

TEST(Projection, YawPitchRollTurnTheCameraAsDocumented) {
  // Yaw 90: looking down +y; a point on +y projects to the centre.
  Camera cam = MakeCamera(SceneFromJson({{"camera", {{"x_m", 1.0}, {"yaw_deg", 90}}}}, "t", "t"));
  Vec2 uv = ProjectToImage(cam, WorldToCamera(cam, {1.0, 0.8, 1.0}));
  EXPECT_NEAR(uv.x(), cam.cx, 1e-9);
  EXPECT_NEAR(uv.y(), cam.cy, 1e-9);
  // Pitch 30 up: a point 30 degrees above the horizon projects to the centre.
  cam = MakeCamera(SceneFromJson({{"camera", {{"x_m", 1.0}, {"pitch_deg", 30}}}}, "t", "t"));
  uv = ProjectToImage(cam, WorldToCamera(cam, {2.0, 0.0, 1.0 + std::tan(M_PI / 6)}));
  EXPECT_NEAR(uv.x(), cam.cx, 1e-9);
  EXPECT_NEAR(uv.y(), cam.cy, 1e-9);
  // Roll +20: a point straight to the camera's right (world -y) appears below the row of
  // the centre (the scene turns anticlockwise on screen).
  cam = MakeCamera(SceneFromJson({{"camera", {{"x_m", 1.0}, {"roll_deg", 20}}}}, "t", "t"));
  uv = ProjectToImage(cam, WorldToCamera(cam, {3.0, -0.5, 1.0}));
  EXPECT_GT(uv.x(), cam.cx);
  EXPECT_LT(uv.y(), cam.cy);
  EXPECT_NEAR(std::atan2(cam.cy - uv.y(), uv.x() - cam.cx), 20 * M_PI / 180, 1e-9);
}

TEST(NearClip, FaceCrossingTheNearPlaneKeepsOnlyTheFrontPart) {
  // A square in the plane y = 1 spanning z in [-1, 3].
  const std::vector<dvec3> quad = {{-1, 1, -1}, {1, 1, -1}, {1, 1, 3}, {-1, 1, 3}};
  const auto clipped = ClipPolygonToNearPlane(quad, 0.1);
  ASSERT_EQ(clipped.size(), 4u);
  double min_z = 1e9, max_z = -1e9;
  for (const dvec3& p : clipped) min_z = std::min(min_z, p.z), max_z = std::max(max_z, p.z);
  EXPECT_GE(min_z, 0.1);
  EXPECT_DOUBLE_EQ(min_z, 0.1);
  EXPECT_DOUBLE_EQ(max_z, 3.0);
  EXPECT_TRUE(ClipPolygonToNearPlane({{0, 0, -2}, {1, 0, -2}, {0, 1, -1}}, 0.1).empty());
  // A triangle with one vertex behind becomes a quad.
  EXPECT_EQ(ClipPolygonToNearPlane({{0, 0, -1}, {1, 0, 2}, {0, 1, 2}}, 0.1).size(), 4u);
}

TEST(GroundTruth, FloorCrossingTheNearPlaneProjectsToItsAnalyticArea) {
  // A huge floor z = -1 from x = -50 (behind the camera) to x = 10: in the image it covers
  // everything below its far edge, v > cy + fy * 1 / 10, over the whole width.
  World w;
  w.objects = {{1, ObjectClass::kFloor, "floor"}};
  WorldFace f;
  f.object_id = 1;
  f.vertices = {{-50, -100, -1}, {10, -100, -1}, {10, 100, -1}, {-50, 100, -1}};  // CCW from +z
  f.uv.assign(4, glm::dvec2(0));
  w.faces = {f};
  const Camera cam = ForwardCamera();
  const GroundTruth gt = ComputeGroundTruth(w, cam);
  ASSERT_EQ(gt.objects.size(), 1u);
  const double top = cam.cy + cam.fy * 1.0 / 10.0;
  EXPECT_NEAR(gt.objects[0].area, 384.0 * (287.5 - top), kAreaTolPx2);
}

TEST(GroundTruth, DoorLeafInFrontOfAWallCutsAHole) {
  World w;
  w.objects = {{1, ObjectClass::kWall, "wall"}, {2, ObjectClass::kDoor, "door"}};
  // Wall at depth 10 covering the whole view; leaf 1 m x 1 m at depth 4, centred.
  const WorldFace wall = FacingQuad(10, -20, 20, -20, 20, 1);
  const WorldFace leaf = FacingQuad(4, -0.5, 0.5, -0.5, 0.5, 2);
  const Camera cam = ForwardCamera();
  for (bool leaf_first : {false, true}) {
    w.faces = leaf_first ? std::vector<WorldFace>{leaf, wall} : std::vector<WorldFace>{wall, leaf};
    const GroundTruth gt = ComputeGroundTruth(w, cam);
    ASSERT_EQ(gt.objects.size(), 2u);
    const GtObject& wall_gt = gt.objects[0];
    const GtObject& leaf_gt = gt.objects[1];
    EXPECT_EQ(wall_gt.id, 1);
    const double side = 200.0 * 1.0 / 4.0;  // fx * size / depth = 50 px
    EXPECT_NEAR(leaf_gt.area, side * side, kAreaTolPx2);
    EXPECT_NEAR(wall_gt.area, 384.0 * 288.0 - side * side, kAreaTolPx2);
    ASSERT_EQ(wall_gt.polygons.size(), 1u);
    ASSERT_EQ(wall_gt.polygons[0].holes.size(), 1u);
    EXPECT_NEAR(std::abs(SignedArea(wall_gt.polygons[0].holes[0])), side * side, kAreaTolPx2);
    EXPECT_NEAR(IoU({Polygon{wall_gt.polygons[0].holes[0], {}}}, leaf_gt.polygons), 1.0, 1e-3);
  }
}

// Faces are two-sided like in the renderer: a face seen from behind is visible and occludes.
TEST(GroundTruth, BackFacesAreVisibleAndOcclude) {
  World w;
  w.objects = {{1, ObjectClass::kWall, "wall"}, {2, ObjectClass::kOther, "back"}};
  WorldFace back = FacingQuad(5, -1, 1, -1, 1, 2);
  std::reverse(back.vertices.begin(), back.vertices.end());
  w.faces = {FacingQuad(10, -20, 20, -20, 20, 1), back};
  const GroundTruth gt = ComputeGroundTruth(w, ForwardCamera());
  ASSERT_EQ(gt.objects.size(), 2u);
  EXPECT_NEAR(gt.objects[1].area, 80.0 * 80.0, kAreaTolPx2);  // 200 * 2 / 5 = 80 px
  EXPECT_NEAR(gt.objects[0].area, 384.0 * 288.0 - 80.0 * 80.0, kAreaTolPx2);
}

TEST(GroundTruth, EdgeBehindAnOccluderIsSplit) {
  World w;
  w.objects = {{1, ObjectClass::kDoor, "door"}};
  w.faces = {FacingQuad(4, -0.5, 0.5, -0.5, 0.5, 1)};  // 50 px square around the centre
  // A horizontal edge at depth 8 across the view: hidden where the leaf covers it.
  w.edges = {{{8, 2, 0}, {8, -2, 0}, "wall-floor"}};
  // And one in front of the leaf: never hidden.
  w.edges.push_back({{3, 1, 0.1}, {3, -1, 0.1}, "door-frame"});
  const Camera cam = ForwardCamera();
  const GroundTruth gt = ComputeGroundTruth(w, cam);
  ASSERT_EQ(gt.lines.size(), 3u);
  // Behind: x from cx - 50 to cx - 25 and from cx + 25 to cx + 50 (200 * 2 / 8 = 50 px).
  EXPECT_NEAR(gt.lines[0].segment.p0.x(), cam.cx - 50, 1e-9);
  EXPECT_NEAR(gt.lines[0].segment.p1.x(), cam.cx - 25, 1e-9);
  EXPECT_NEAR(gt.lines[1].segment.p0.x(), cam.cx + 25, 1e-9);
  EXPECT_NEAR(gt.lines[1].segment.p1.x(), cam.cx + 50, 1e-9);
  EXPECT_NEAR(gt.lines[2].segment.Length(), 200.0 * 2 / 3, 1e-9);
}

TEST(GroundTruth, EdgeCrossingTheNearPlaneIsClipped) {
  World w;
  w.edges = {{{-5, -1, -1}, {10, -1, -1}, "wall-floor"}};
  const Camera cam = ForwardCamera();
  const GroundTruth gt = ComputeGroundTruth(w, cam);
  ASSERT_EQ(gt.lines.size(), 1u);
  // Far end: x = cx + 200 * 1/10, y = cy + 20; the near end is clipped by the image border.
  const LineSegment& s = gt.lines[0].segment;
  EXPECT_NEAR(s.p1.x(), cam.cx + 20, 1e-9);
  EXPECT_NEAR(s.p1.y(), cam.cy + 20, 1e-9);
  // Slope 1 from (211.5, 163.5): leaves through the bottom border y = 287.5 at x = 335.5.
  EXPECT_NEAR(s.p0.x(), 335.5, 1e-9);
  EXPECT_NEAR(s.p0.y(), 287.5, 1e-9);
}

// In a closed corridor every pixel sees exactly one object: the visible parts are disjoint
// and tile the image. Holds for any camera pose inside the corridor.
TEST(GroundTruth, ClosedCorridorTilesTheImage) {
  const std::vector<nlohmann::json> scenes = {
      {{"geometry",
        {{"doors",
          {{{"position_m", 3}},
           {{"wall", "right"}, {"position_m", 4}, {"open_angle_deg", 60}},
           {{"wall", "end"}, {"position_m", 0.3}, {"open_angle_deg", 30}, {"hinge", "far"}}}},
         {"openings", {{{"wall", "left"}, {"position_m", 8}}, {{"wall", "right"}, {"position_m", 19}}}},
         {"distractors", {{{"type", "extinguisher_box"}, {"position_m", 5}, {"depth_m", 0.15}}}}}}},
      {{"camera", {{"yaw_deg", 35}, {"pitch_deg", -20}, {"roll_deg", 10}, {"height_m", 0.3}}}},
      {{"camera", {{"yaw_deg", 179}, {"x_m", 10}}}},  // looking back at the start wall
  };
  for (const auto& raw : scenes) {
    const Scene s = SceneFromJson(raw, "t", "t");
    const Camera cam = MakeCamera(s);
    const GroundTruth gt = ComputeGroundTruth(BuildWorld(s), cam);
    double total = 0;
    std::vector<MultiPolygon> all;
    for (const GtObject& o : gt.objects) total += o.area, all.push_back(o.polygons);
    EXPECT_NEAR(total, 384.0 * 288.0, 1.0) << raw.dump();
    EXPECT_NEAR(Area(Union(all)), 384.0 * 288.0, 1.0) << raw.dump();
  }
}

TEST(GroundTruthIo, RoundTripAndSchemaCheck) {
  const Scene s = SceneFromJson({{"geometry", {{"doors", {{{"position_m", 3}}}}}}}, "t", "t");
  GroundTruth gt = ComputeGroundTruth(BuildWorld(s), MakeCamera(s));
  gt.lighting = EffectiveLighting(s);
  const auto dir = std::filesystem::path(LINESEG_BINARY_DIR) / "test_tmp" / "gt_io";
  std::filesystem::create_directories(dir);
  WriteGroundTruth(dir / "gt.json", gt);
  const GroundTruth back = ReadGroundTruth(dir / "gt.json");
  EXPECT_EQ(back.width, 384);
  ASSERT_EQ(back.objects.size(), gt.objects.size());
  for (size_t i = 0; i < gt.objects.size(); ++i) {
    EXPECT_EQ(back.objects[i].id, gt.objects[i].id);
    EXPECT_EQ(back.objects[i].object_class, gt.objects[i].object_class);
    EXPECT_NEAR(Area(back.objects[i].polygons), gt.objects[i].area, 1e-3);
  }
  EXPECT_EQ(back.lines.size(), gt.lines.size());
  EXPECT_TRUE((back.K - gt.K).norm() < 1e-12);
  nlohmann::json j = GroundTruthToJson(gt);
  j["schema"] = "lineseg.gt/0";
  WriteJsonFile(dir / "bad.json", j);
  try {
    ReadGroundTruth(dir / "bad.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("lineseg.gt/1"));
  }
  j = GroundTruthToJson(gt);
  j["lines"][0]["kind"] = "wall-door";
  WriteJsonFile(dir / "bad.json", j);
  EXPECT_THROW(ReadGroundTruth(dir / "bad.json"), Error);
}

}  // namespace
}  // namespace lineseg::scenegen

namespace lineseg::scenegen {
namespace {

std::vector<std::filesystem::path> DefaultSuite() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(LINESEG_SOURCE_DIR) + "/scenes")) {
    if (e.path().extension() == ".json") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Every default scene parses and yields disjoint visible parts (no pixel claimed twice) and
// lines; where nothing lets the background through (closed end, no windows) they tile
// the image.
TEST(DefaultSuite, VisiblePartsAreDisjointAndTileClosedCorridors) {
  const auto suite = DefaultSuite();
  ASSERT_GE(suite.size(), 12u);
  for (const auto& path : suite) {
    const Scene s = SceneFromJson(ReadJsonFile(path), path.stem().string(), path.string());
    const Camera cam = MakeCamera(s);
    const GroundTruth gt = ComputeGroundTruth(BuildWorld(s), cam);
    double total = 0;
    std::vector<MultiPolygon> all;
    for (const GtObject& o : gt.objects) total += o.area, all.push_back(o.polygons);
    const double covered = Area(Union(all));
    EXPECT_NEAR(total, covered, 1.0) << path;
    if (s.geometry.end_wall && s.geometry.windows.empty()) {
      EXPECT_NEAR(covered, 384.0 * 288.0, 1.0) << path;
    }
    EXPECT_GT(gt.lines.size(), 8u) << path;
    int walls = 0, doors = 0;
    for (const GtObject& o : gt.objects) {
      walls += o.object_class == ObjectClass::kWall;
      doors += o.object_class == ObjectClass::kDoor;
    }
    EXPECT_GE(walls, 2) << path;
    EXPECT_GE(doors, 1) << path;
  }
}

}  // namespace
}  // namespace lineseg::scenegen
