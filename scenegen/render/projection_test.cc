#include "scenegen/render/projection.h"

#include <gtest/gtest.h>

#include <random>

namespace lineseg::scenegen {
namespace {

Camera TestCamera() {
  Camera c;
  c.width = 384;
  c.height = 288;
  c.fx = 300.0;
  c.fy = 310.0;  // non-square pixels and an off-centre principal point catch swapped terms
  c.cx = 190.25;
  c.cy = 140.75;
  c.near_m = 0.05;
  c.far_m = 100.0;
  return c;
}

// GL's viewport transform of clip coordinates (window origin bottom-left).
glm::dvec3 Window(const Camera& c, const glm::dvec4& clip) {
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  return {(ndc.x + 1.0) * 0.5 * c.width, (ndc.y + 1.0) * 0.5 * c.height, ndc.z};
}

TEST(ClipFromCam, PixelCentresLandOnGlSampleCentres) {
  // Double arithmetic only: 1e-9 px is far above its rounding (~1e-13 px here).
  constexpr double kTolPx = 1e-9;
  const Camera c = TestCamera();
  const glm::dmat4 m = ClipFromCam(c);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> xy(-3.0, 3.0), z(0.2, 50.0);
  for (int k = 0; k < 200; ++k) {
    const glm::dvec3 p(xy(rng), xy(rng), z(rng));
    const glm::dvec2 uv = ProjectCamPoint(c, p);
    const glm::dvec3 win = Window(c, m * glm::dvec4(p, 1.0));
    EXPECT_NEAR(win.x, uv.x + 0.5, kTolPx);
    EXPECT_NEAR(win.y, c.height - (uv.y + 0.5), kTolPx);
  }
  // Pixel (0, 0)'s centre is GL's first sample of the top framebuffer row.
  const glm::dvec3 p00((0.0 - c.cx) / c.fx * 2.0, (0.0 - c.cy) / c.fy * 2.0, 2.0);
  const glm::dvec3 win = Window(c, m * glm::dvec4(p00, 1.0));
  EXPECT_NEAR(win.x, 0.5, kTolPx);
  EXPECT_NEAR(win.y, c.height - 0.5, kTolPx);
}

TEST(ClipFromCam, DepthMapsNearAndFarToMinusOneAndOne) {
  const Camera c = TestCamera();
  const glm::dmat4 m = ClipFromCam(c);
  EXPECT_NEAR(Window(c, m * glm::dvec4(0.1, 0.2, c.near_m, 1.0)).z, -1.0, 1e-12);
  EXPECT_NEAR(Window(c, m * glm::dvec4(0.1, 0.2, c.far_m, 1.0)).z, 1.0, 1e-12);
  EXPECT_LT(Window(c, m * glm::dvec4(0, 0, 1.0, 1.0)).z, Window(c, m * glm::dvec4(0, 0, 2.0, 1.0)).z);
}

ClipVertex V(double x, double y, double z) { return {{x, y, z}, {x, y, z}, {x, z}}; }

TEST(ClipToViewVolume, QuadCrossingTheNearPlaneIsCutAtIt) {
  const Camera c = TestCamera();
  // A floor-like quad y = 1 from z = -1 (behind) to z = 4, |x| <= 0.5: inside the image
  // wherever z >= near (|u - cx| <= 300 * 0.5 / z only exceeds the image for small z, so
  // use no side clipping by a huge margin).
  const std::vector<ClipVertex> quad = {V(-0.5, 1, -1), V(0.5, 1, -1), V(0.5, 1, 4), V(-0.5, 1, 4)};
  const std::vector<ClipVertex> out = ClipToViewVolume(quad, c, 1e9);
  ASSERT_EQ(out.size(), 4u);
  int on_near = 0;
  for (const ClipVertex& v : out) {
    EXPECT_GE(v.point_in_cam.z, c.near_m - 1e-12);
    if (std::abs(v.point_in_cam.z - c.near_m) < 1e-12) {
      ++on_near;
      // Attributes follow the same parameter: world point == camera point here, uv = (x, z).
      EXPECT_NEAR(v.point_in_world.z, c.near_m, 1e-12);
      EXPECT_NEAR(v.uv.y, c.near_m, 1e-12);
    }
  }
  EXPECT_EQ(on_near, 2);
  // Entirely behind the camera: nothing left.
  EXPECT_TRUE(ClipToViewVolume({V(0, 0, -1), V(1, 0, -1), V(1, 1, -2)}, c, 16).empty());
}

TEST(ClipToViewVolume, SharedEdgeIsCutIdenticallyFromBothSides) {
  const Camera c = TestCamera();
  // Two triangles sharing the edge a-b that crosses the near plane, listed in opposite
  // directions: the cut points must be bitwise equal (watertight rasterization).
  const ClipVertex a = V(-0.37, 0.91, -0.73), b = V(0.29, 1.13, 3.71);
  const auto t1 = ClipToViewVolume({a, b, V(1.5, 1.0, 3.0)}, c, 1e9);
  const auto t2 = ClipToViewVolume({b, a, V(-1.5, 1.0, 3.0)}, c, 1e9);
  auto near_points = [&](const std::vector<ClipVertex>& poly) {
    std::vector<glm::dvec3> pts;
    for (const ClipVertex& v : poly) {
      if (std::abs(v.point_in_cam.z - c.near_m) < 1e-9) pts.push_back(v.point_in_cam);
    }
    return pts;
  };
  // The shared edge's cut is the point of each list nearest the segment a-b.
  bool found = false;
  for (const glm::dvec3& p : near_points(t1)) {
    for (const glm::dvec3& q : near_points(t2)) found = found || (p == q);
  }
  EXPECT_TRUE(found);
}

TEST(ClipToViewVolume, SidePlanesKeepTheImagePlusMargin) {
  const Camera c = TestCamera();
  const double margin = 16.0;
  // A big fronto-parallel square at z = 2 covering far more than the image.
  const auto out = ClipToViewVolume({V(-10, -10, 2), V(10, -10, 2), V(10, 10, 2), V(-10, 10, 2)},
                                    c, margin);
  ASSERT_EQ(out.size(), 4u);
  for (const ClipVertex& v : out) {
    const glm::dvec2 uv = ProjectCamPoint(c, v.point_in_cam);
    const bool on_u = std::abs(uv.x - (-0.5 - margin)) < 1e-9 ||
                      std::abs(uv.x - (c.width - 0.5 + margin)) < 1e-9;
    const bool on_v = std::abs(uv.y - (-0.5 - margin)) < 1e-9 ||
                      std::abs(uv.y - (c.height - 0.5 + margin)) < 1e-9;
    EXPECT_TRUE(on_u && on_v) << uv.x << " " << uv.y;
  }
}

}  // namespace
}  // namespace lineseg::scenegen
