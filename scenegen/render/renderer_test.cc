#include "scenegen/render/renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/geometry.h"
#include "core/polygon_ops.h"
#include "scenegen/testing/test_worlds.h"

namespace lineseg::scenegen {
namespace {

using testing::MakeQuad;

// GL (llvmpipe) snaps window coordinates to 1/256 px and evaluates edge functions exactly,
// and our vertices come from double-precision maths rounded to float (1e-4 px at most
// inside the 16 px clip margin). So a GL pixel may only disagree with the analytic
// pixel-centre rasterization when its centre lies within ~0.006 px of a polygon edge;
// 0.05 px leaves ample room yet fails for any half-pixel convention error.
constexpr double kMaskEdgeTolPx = 0.05;

Renderer& SharedRenderer() {
  static Renderer renderer;
  return renderer;
}

// An off-centre, non-square camera (catches swapped or dropped terms) looking from `eye`.
Camera TestCamera(const glm::dvec3& eye, const glm::dvec3& target) {
  Camera c = testing::LookAtCamera(384, 288, 70.0, eye, target);
  c.fx = 271.3;
  c.fy = 283.9;
  c.cx = 197.6;
  c.cy = 131.2;
  return c;
}

// The world.h projection of a world polygon, clipped to z >= near in the camera frame
// (written here independently of the renderer's clipping).
Ring ProjectClipped(const std::vector<glm::dvec3>& polygon_in_world, const Camera& c) {
  std::vector<glm::dvec3> in;
  for (const glm::dvec3& p : polygon_in_world) {
    in.push_back(glm::dvec3(c.cam_from_world * glm::dvec4(p, 1.0)));
  }
  std::vector<glm::dvec3> out;
  for (size_t i = 0; i < in.size(); ++i) {
    const glm::dvec3& a = in[i];
    const glm::dvec3& b = in[(i + 1) % in.size()];
    if (a.z >= c.near_m) out.push_back(a);
    if ((a.z >= c.near_m) != (b.z >= c.near_m)) {
      out.push_back(a + (c.near_m - a.z) / (b.z - a.z) * (b - a));
    }
  }
  Ring ring;
  for (const glm::dvec3& p : out) {
    ring.emplace_back(c.fx * p.x / p.z + c.cx, c.fy * p.y / p.z + c.cy);
  }
  return ring;
}

void AddEdges(const Ring& ring, std::vector<LineSegment>* edges) {
  for (size_t i = 0; i < ring.size(); ++i) {
    edges->push_back({ring[i], ring[(i + 1) % ring.size()]});
  }
}

double MinDistance(const Vec2& p, const std::vector<LineSegment>& edges) {
  double d = std::numeric_limits<double>::infinity();
  for (const LineSegment& e : edges) d = std::min(d, DistancePointToSegment(p, e));
  return d;
}

// Every pixel where the masks differ must have its centre within tol_px of an edge, and
// each label's IoU must reach min_iou. Reports the first few offenders.
void ExpectMasksAgree(const cv::Mat& gl, const cv::Mat& analytic,
                      const std::vector<LineSegment>& edges, double tol_px,
                      const std::vector<int>& labels, double min_iou) {
  ASSERT_EQ(gl.type(), CV_16U);
  ASSERT_EQ(analytic.type(), CV_16U);
  int bad = 0;
  for (int j = 0; j < gl.rows; ++j) {
    for (int i = 0; i < gl.cols; ++i) {
      const int a = gl.at<uint16_t>(j, i), b = analytic.at<uint16_t>(j, i);
      if (a == b) continue;
      const double d = MinDistance(Vec2(i, j), edges);
      if (d > tol_px && ++bad <= 5) {
        ADD_FAILURE() << "pixel (" << i << ", " << j << "): GL id " << a << ", analytic " << b
                      << ", " << d << " px from the nearest edge";
      }
    }
  }
  EXPECT_EQ(bad, 0);
  for (int label : labels) {
    const cv::Mat ga = gl == label, aa = analytic == label;
    const double inter = cv::countNonZero(ga & aa), uni = cv::countNonZero(ga | aa);
    ASSERT_GT(uni, 0) << "label " << label << " is nowhere";
    EXPECT_GE(inter / uni, min_iou) << "label " << label;
  }
}

// Faces are one-sided (world.h): reverses the face if its front does not face the camera.
WorldFace FrontTowards(WorldFace face, const Camera& camera) {
  const glm::dvec3 eye(glm::inverse(camera.cam_from_world) * glm::dvec4(0, 0, 0, 1));
  const glm::dvec3& a = face.vertices[0];
  const glm::dvec3 n = glm::cross(face.vertices[1] - a, face.vertices[2] - a);
  if (glm::dot(n, eye - a) < 0.0) {
    std::reverse(face.vertices.begin(), face.vertices.end());
    std::reverse(face.uv.begin(), face.uv.end());
  }
  return face;
}

World OneMaterialWorld() {
  World w;
  w.materials.push_back(Material());
  w.ambient = glm::vec3(0.5f);
  w.background = glm::vec3(0.25f, 0.5f, 0.75f);
  return w;
}

// Renders the quads (ids 1, 2, ... in order) and compares the id mask with the analytic
// masks painted in the same order, the later ones on top (callers list far to near).
void CheckQuadsAgainstAnalytic(const std::vector<std::vector<glm::dvec3>>& quads,
                               const Camera& camera, const std::vector<int>& expect_labels) {
  World world = OneMaterialWorld();
  cv::Mat analytic(camera.height, camera.width, CV_16U, cv::Scalar(0));
  std::vector<LineSegment> edges;
  for (size_t k = 0; k < quads.size(); ++k) {
    const auto& q = quads[k];
    world.faces.push_back(FrontTowards(
        MakeQuad(q[0], q[1], q[2], q[3], static_cast<int>(k) + 1, 0), camera));
    const Ring ring = ProjectClipped(q, camera);
    if (ring.size() < 3) continue;
    RasterizeMultiPolygon(FromRings({ring}), static_cast<int>(k) + 1, &analytic);
    AddEdges(ring, &edges);
  }
  const RenderedView view = SharedRenderer().Render(world, camera, CameraEffects());
  ASSERT_EQ(view.ids.size(), analytic.size());
  ExpectMasksAgree(view.ids, analytic, edges, kMaskEdgeTolPx, expect_labels, 0.995);
}

TEST(Renderer, CreatesAContextAndReportsIt) {
  Renderer& r = SharedRenderer();
  EXPECT_FALSE(r.GlRenderer().empty());
  EXPECT_TRUE(r.GlRenderer().find("llvmpipe") != std::string::npos ||
              r.GlRenderer().find("softpipe") != std::string::npos)
      << r.GlRenderer();
  EXPECT_EQ(r.GlVersion().rfind("4.", 0), 0u) << r.GlVersion();
}

TEST(CheckGalliumDriver, RefusesDriversOtherThanLlvmpipeAndSoftpipe) {
  EXPECT_NO_THROW(CheckGalliumDriver(nullptr));
  EXPECT_NO_THROW(CheckGalliumDriver("llvmpipe"));
  EXPECT_NO_THROW(CheckGalliumDriver("softpipe"));
  for (const char* bad : {"bogus", "zink", "", "LLVMPIPE"}) {
    try {
      CheckGalliumDriver(bad);
      ADD_FAILURE() << "accepted GALLIUM_DRIVER=" << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("\"") + bad + "\""), std::string::npos)
          << e.what();
    }
  }
}

TEST(Renderer, IdMaskMatchesTheAnalyticProjectionOfATiltedQuad) {
  const Camera c = TestCamera({-1.0, 0.3, 1.4}, {3.0, -0.2, 1.0});
  CheckQuadsAgainstAnalytic({{{2.0, -0.8, 0.3}, {2.6, 0.9, 0.2}, {3.1, 0.7, 1.9}, {2.2, -0.6, 1.6}}},
                            c, {1});
}

TEST(Renderer, IdMaskMatchesAcrossTheImageBorder) {
  const Camera c = TestCamera({-1.0, 0.3, 1.4}, {3.0, -0.2, 1.0});
  // A wall running out of the left and top of the image.
  CheckQuadsAgainstAnalytic({{{0.5, 1.2, 0.4}, {4.0, 1.2, 0.4}, {4.0, 1.2, 4.0}, {0.5, 1.2, 4.0}}},
                            c, {1});
}

TEST(Renderer, IdMaskMatchesAQuadCrossingTheNearPlane) {
  const Camera c = TestCamera({0.0, 0.0, 1.2}, {5.0, 0.3, 0.8});
  // A floor patch from 2 m behind the camera to 6 m ahead: its near edge is cut by the
  // near plane (and the image border).
  CheckQuadsAgainstAnalytic(
      {{{-2.0, -0.9, 0.0}, {6.0, -0.9, 0.0}, {6.0, 1.1, 0.0}, {-2.0, 1.1, 0.0}}}, c, {1});
  // A wall whose edge passes beside the camera, 0.3 m to its left, from behind to ahead.
  CheckQuadsAgainstAnalytic(
      {{{6.0, 0.3, 0.0}, {-1.0, 0.3, 0.0}, {-1.0, 0.3, 2.5}, {6.0, 0.3, 2.5}}}, c, {1});
}

TEST(Renderer, NearerQuadOccludesFartherOneInTheIdMask) {
  const Camera c = TestCamera({-1.0, 0.0, 1.0}, {3.0, 0.0, 1.0});
  // id 1 far (x = 4), id 2 near (x = 2) covering its left part; painted far then near.
  CheckQuadsAgainstAnalytic({{{4.0, -1.0, 0.2}, {4.0, 1.0, 0.2}, {4.0, 1.0, 1.8}, {4.0, -1.0, 1.8}},
                             {{2.0, -0.2, 0.6}, {2.0, 0.8, 0.6}, {2.0, 0.8, 1.5}, {2.0, -0.2, 1.5}}},
                            c, {1, 2});
  // Listed in the other order (near first), depth testing must give the same mask.
  World world = OneMaterialWorld();
  world.faces.push_back(MakeQuad({2.0, 0.8, 0.6}, {2.0, -0.2, 0.6}, {2.0, -0.2, 1.5},
                                 {2.0, 0.8, 1.5}, 2, 0));
  world.faces.push_back(MakeQuad({4.0, 1.0, 0.2}, {4.0, -1.0, 0.2}, {4.0, -1.0, 1.8},
                                 {4.0, 1.0, 1.8}, 1, 0));
  const cv::Mat ids_near_first = SharedRenderer().Render(world, c, CameraEffects()).ids;
  std::swap(world.faces[0], world.faces[1]);
  const cv::Mat ids_far_first = SharedRenderer().Render(world, c, CameraEffects()).ids;
  EXPECT_EQ(cv::norm(ids_near_first, ids_far_first, cv::NORM_INF), 0.0);
}

// The scene program is compiled per texture kind and gloss (shaders.h, SceneVariant), and
// a frame is drawn in runs of one variant. The runs keep the faces' order: of two faces at
// exactly the same depth, the one listed first is seen, as in a single draw. (Drawing the
// variants one after another, flat before tiles, would show face 1 in both orders.)
TEST(Renderer, FacesOfDifferentShaderVariantsKeepTheirOrderAtEqualDepth) {
  const Camera c = TestCamera({0, 0, 1}, {1, 0, 1});
  World world = OneMaterialWorld();  // material 0: flat, matte
  Material tiles;
  tiles.texture = TextureKind::kTiles;
  tiles.gloss = 0.4f;
  world.materials.push_back(tiles);  // material 1
  world.lights.push_back({glm::dvec3(1.0, 0.0, 2.0), glm::vec3(1.0f), 2.0f, 3.0f});
  const WorldFace flat =
      MakeQuad({3, 0.5, 0.5}, {3, -0.5, 0.5}, {3, -0.5, 1.5}, {3, 0.5, 1.5}, 1, 0);
  WorldFace tiled = flat;
  tiled.object_id = 2;
  tiled.material = 1;
  for (const auto& [first, second] : {std::pair(tiled, flat), std::pair(flat, tiled)}) {
    world.faces = {first, second};
    const cv::Mat ids = SharedRenderer().Render(world, c, CameraEffects()).ids;
    EXPECT_GT(cv::countNonZero(ids == first.object_id), 1000) << "face listed first";
    EXPECT_EQ(cv::countNonZero(ids == second.object_id), 0) << "face listed second";
  }
}

// Every variant compiles and shades: one quad per texture kind and gloss, with and without
// the sun; each is seen, lit (brighter than the ambient term alone) and finite.
TEST(Renderer, EveryShaderVariantDrawsItsFaces) {
  const Camera c = TestCamera({0, 0, 1}, {1, 0, 1});
  for (const bool sun : {false, true}) {
    World world = OneMaterialWorld();
    world.materials.clear();
    world.ambient = glm::vec3(0.05f);
    world.lights.push_back({glm::dvec3(1.5, 0.0, 1.0), glm::vec3(1.0f), 3.0f, 3.0f});
    world.sun.enabled = sun;
    world.sun.direction = glm::normalize(glm::dvec3(1.0, 0.2, -0.5));
    world.sun.intensity = 1.0f;
    for (const TextureKind kind :
         {TextureKind::kFlat, TextureKind::kTiles, TextureKind::kWoodGrain}) {
      for (const float gloss : {0.0f, 0.5f}) {
        Material m;
        m.texture = kind;
        m.gloss = gloss;
        m.noise_amplitude = 0.1f;
        world.materials.push_back(m);
        const int k = static_cast<int>(world.materials.size()) - 1;  // 0 .. 5, left to right
        const double y0 = 1.2 - 0.4 * k;
        world.faces.push_back(MakeQuad({3, y0, 0.6}, {3, y0 - 0.35, 0.6}, {3, y0 - 0.35, 1.4},
                                       {3, y0, 1.4}, k + 1, k));
      }
    }
    const RenderedView view = SharedRenderer().Render(world, c, CameraEffects());
    for (int id = 1; id <= 6; ++id) {
      const cv::Mat mask = view.ids == id;
      ASSERT_GT(cv::countNonZero(mask), 500) << "face " << id << (sun ? ", sun" : "");
      const cv::Scalar mean = cv::mean(view.radiance, mask);
      EXPECT_GT(mean[1], 0.05 * 0.7 * 1.5) << "face " << id << (sun ? ", sun" : "");
      EXPECT_TRUE(cv::checkRange(view.radiance)) << "face " << id;
    }
  }
}

TEST(Renderer, BackFacesAreInvisible) {
  // world.h: faces are one-sided, counter-clockwise seen from the front. Seen from x < 3
  // the quad below runs counter-clockwise (+y is to the camera's left), so it is visible;
  // reversed, it shows its back and must vanish from the image and the id mask.
  const Camera c = TestCamera({0, 0, 1}, {1, 0, 1});
  World world = OneMaterialWorld();
  world.faces.push_back(MakeQuad({3, 0.5, 0.5}, {3, -0.5, 0.5}, {3, -0.5, 1.5}, {3, 0.5, 1.5}, 1, 0));
  EXPECT_GT(cv::countNonZero(SharedRenderer().Render(world, c, CameraEffects()).ids), 1000);
  std::reverse(world.faces[0].vertices.begin(), world.faces[0].vertices.end());
  EXPECT_EQ(cv::countNonZero(SharedRenderer().Render(world, c, CameraEffects()).ids), 0);
}

TEST(Renderer, ClosedCorridorHasNoCracks) {
  // Inside a closed box (the test corridor plus a wall closing its start at x = 0) every
  // pixel must hit a face: a background pixel is a crack between faces sharing an edge.
  // Shared edges run past the camera and behind it, so they are cut by the near plane
  // and the image border, which is where float clipping in GL used to open cracks.
  testing::CorridorOptions options;
  options.doors_per_side = 0;
  World world = testing::MakeCorridor(options);
  const int start = testing::AddObject(&world, ObjectClass::kWall, "wall_start");
  const double hw = 0.5 * options.width_m, h = options.height_m;
  world.faces.push_back(MakeQuad({0, -hw, 0}, {0, hw, 0}, {0, hw, h}, {0, -hw, h}, start, 1));
  for (const Camera& c :
       {testing::CorridorCamera(), testing::LookAtCamera(384, 288, 90.0, {0.2, 0.9, 2.5}, {3, -1, 0}),
        testing::LookAtCamera(320, 240, 100.0, {1.0, -0.95, 0.06}, {1.5, 0.5, 2.0})}) {
    const cv::Mat ids = SharedRenderer().Render(world, c, CameraEffects()).ids;
    EXPECT_EQ(cv::countNonZero(ids == 0), 0);
  }
}

TEST(Renderer, BackgroundWhereNothingIsHit) {
  World world = OneMaterialWorld();
  const Camera c = TestCamera({0, 0, 1}, {1, 0, 1});
  world.faces.push_back(MakeQuad({3, 0.5, 0.5}, {3, -0.5, 0.5}, {3, -0.5, 1.5}, {3, 0.5, 1.5}, 1, 0));
  const RenderedView v = SharedRenderer().Render(world, c, CameraEffects());
  int background_pixels = 0;
  for (int j = 0; j < v.ids.rows; ++j) {
    for (int i = 0; i < v.ids.cols; ++i) {
      if (v.ids.at<uint16_t>(j, i) != 0) continue;
      ++background_pixels;
      ASSERT_EQ(v.radiance.at<cv::Vec3f>(j, i), cv::Vec3f(0.75f, 0.5f, 0.25f));  // BGR
    }
  }
  EXPECT_GT(background_pixels, 1000);
}

// Blinn-Phong of world.h, evaluated in double at the surface point seen through pixel
// (i, j) of a matte plane z = z0 (normal +z) or x = x0 (normal -x).
struct PlaneHit {
  glm::dvec3 point;
  bool ok;
};

PlaneHit RayHit(const Camera& c, int i, int j, const glm::dvec3& plane_n, double plane_d) {
  const glm::dmat4 world_from_cam = glm::inverse(c.cam_from_world);
  const glm::dvec3 origin(world_from_cam * glm::dvec4(0, 0, 0, 1));
  const glm::dvec3 dir =
      glm::dvec3(world_from_cam * glm::dvec4((i - c.cx) / c.fx, (j - c.cy) / c.fy, 1.0, 0.0));
  const double denom = glm::dot(plane_n, dir);
  if (std::abs(denom) < 1e-12) return {origin, false};
  const double t = (plane_d - glm::dot(plane_n, origin)) / denom;
  return {origin + t * dir, t > 0};
}

TEST(Renderer, MatteRadianceFollowsTheShadingFormula) {
  World world;
  Material wall;
  wall.albedo = {0.6f, 0.5f, 0.4f};
  world.materials = {wall};
  world.ambient = glm::vec3(0.05f);
  // A wall x = 4 facing the camera (normal -x) and one lamp 0.5 m in front of it.
  world.faces.push_back(MakeQuad({4, 2, 0}, {4, -2, 0}, {4, -2, 3}, {4, 2, 3}, 1, 0));
  PointLight lamp;
  lamp.position = {3.5, 0.8, 2.0};
  lamp.color = {1.0f, 0.9f, 0.8f};
  lamp.intensity = 1.5f;
  lamp.falloff_m = 0.7f;
  world.lights = {lamp};
  const Camera c = TestCamera({0, 0, 1.5}, {4, 0, 1.5});
  const RenderedView v = SharedRenderer().Render(world, c, CameraEffects());
  int checked = 0;
  double near_lamp = 0, far_lamp = 1e9;
  for (int j = 5; j < c.height; j += 23) {
    for (int i = 5; i < c.width; i += 29) {
      if (v.ids.at<uint16_t>(j, i) != 1) continue;
      const PlaneHit hit = RayHit(c, i, j, {-1, 0, 0}, -4.0);
      ASSERT_TRUE(hit.ok);
      const glm::dvec3 d = lamp.position - hit.point;
      const double dist = glm::length(d);
      const double n_dot_l = std::max(0.0, glm::dot(glm::dvec3(-1, 0, 0), d / dist));
      const double att = 1.0 / (1.0 + (dist / lamp.falloff_m) * (dist / lamp.falloff_m));
      const cv::Vec3f got = v.radiance.at<cv::Vec3f>(j, i);
      for (int ch = 0; ch < 3; ++ch) {
        const int rgb = 2 - ch;
        const double expected =
            wall.albedo[rgb] * (0.05 + lamp.color[rgb] * lamp.intensity * att * n_dot_l);
        // Float shading of a float-interpolated position: 1e-4 relative, plus 1e-5.
        EXPECT_NEAR(got[ch], expected, 1e-4 * expected + 1e-5) << i << "," << j << " ch " << ch;
      }
      const double lum = got[0] + got[1] + got[2];
      if (dist < 1.0) near_lamp = std::max(near_lamp, lum);
      if (dist > 2.5) far_lamp = std::min(far_lamp, lum);
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
  EXPECT_GT(near_lamp, 3.0 * far_lamp);  // the wall is brighter near the lamp
}

TEST(Renderer, GlossyFloorShowsEachLampsHighlightAtItsMirrorPoint) {
  World world;
  Material floor;
  floor.albedo = glm::vec3(0.3f);
  floor.gloss = 0.5f;
  floor.shininess = 300.0f;
  world.materials = {floor};
  world.ambient = glm::vec3(0.05f);
  world.faces.push_back(MakeQuad({-1, -2, 0}, {12, -2, 0}, {12, 2, 0}, {-1, 2, 0}, 1, 0));
  const Camera c = TestCamera({0, 0, 1.2}, {6, 0, 0.6});
  const glm::dvec3 eye(glm::inverse(c.cam_from_world) * glm::dvec4(0, 0, 0, 1));
  for (double x : {6.0, 9.0}) {
    PointLight lamp;
    lamp.position = {x, 0.3, 2.0};
    lamp.intensity = 1.0f;
    world.lights = {lamp};
    world.materials[0].gloss = floor.gloss;
    const RenderedView glossy = SharedRenderer().Render(world, c, CameraEffects());
    world.materials[0].gloss = 0.0f;
    const RenderedView matte = SharedRenderer().Render(world, c, CameraEffects());
    // The mirror image of the lamp below the floor projects where the highlight is.
    const glm::dvec3 mirror(lamp.position.x, lamp.position.y, -lamp.position.z);
    const glm::dvec3 m = glm::dvec3(c.cam_from_world * glm::dvec4(mirror, 1.0));
    const int u = static_cast<int>(std::lround(c.fx * m.x / m.z + c.cx));
    const int v = static_cast<int>(std::lround(c.fy * m.y / m.z + c.cy));
    ASSERT_TRUE(u >= 20 && v >= 20 && u < c.width - 20 && v < c.height - 20) << u << " " << v;
    ASSERT_EQ(glossy.ids.at<uint16_t>(v, u), 1);
    const double g = glossy.radiance.at<cv::Vec3f>(v, u)[1];
    const double d = matte.radiance.at<cv::Vec3f>(v, u)[1];
    EXPECT_GT(g, 5.0 * d) << "no strong highlight at (" << u << ", " << v << ")";
    // Around it, the specular part (glossy - matte) follows the normalized Blinn-Phong lobe
    // gloss (s + 8) / 8 (n.h)^s (n.l) I / (1 + (d / falloff)^2) evaluated in double; the
    // lobe is elongated towards the horizon at this grazing view, so its peak is a few
    // pixels above the mirror point.
    double worst = 0.0, peak = 0.0;
    for (int j = v - 20; j <= v + 20; ++j) {
      for (int i = u - 20; i <= u + 20; ++i) {
        const PlaneHit hit = RayHit(c, i, j, {0, 0, 1}, 0.0);
        const glm::dvec3 to_light = lamp.position - hit.point;
        const double dist = glm::length(to_light);
        const glm::dvec3 l = to_light / dist;
        const glm::dvec3 h = glm::normalize(l + glm::normalize(eye - hit.point));
        const double expected = floor.gloss * (floor.shininess + 8.0) / 8.0 *
                                std::pow(h.z, floor.shininess) * l.z /
                                (1.0 + (dist / lamp.falloff_m) * (dist / lamp.falloff_m));
        const double got =
            glossy.radiance.at<cv::Vec3f>(j, i)[1] - matte.radiance.at<cv::Vec3f>(j, i)[1];
        worst = std::max(worst, std::abs(got - expected));
        peak = std::max(peak, expected);
      }
    }
    // float pow() of n.h near 1 at exponent 300 amplifies float rounding of h (~1e-7
    // relative) to ~3e-5 relative; 1e-3 of the peak is ample and still far below any
    // formula error.
    EXPECT_LT(worst, 1e-3 * peak) << "peak " << peak;
    EXPECT_GT(peak, 0.3);  // a strong highlight: the matte floor there is ~0.03
  }
}

TEST(Renderer, EmissionAddsToTheLitRadiance) {
  World world = OneMaterialWorld();
  world.ambient = glm::vec3(0.0f);
  Material lamp;
  lamp.emission = {2.0f, 3.0f, 4.0f};
  world.materials.push_back(lamp);
  world.faces.push_back(MakeQuad({3, 0.5, 0.5}, {3, -0.5, 0.5}, {3, -0.5, 1.5}, {3, 0.5, 1.5}, 1, 1));
  const Camera c = TestCamera({0, 0, 1}, {1, 0, 1});
  const RenderedView v = SharedRenderer().Render(world, c, CameraEffects());
  const glm::dvec3 centre(glm::dvec3(c.cam_from_world * glm::dvec4(3, 0, 1, 1)));
  const cv::Point p(std::lround(c.fx * centre.x / centre.z + c.cx),
                    std::lround(c.fy * centre.y / centre.z + c.cy));
  EXPECT_EQ(v.radiance.at<cv::Vec3f>(p), cv::Vec3f(4.0f, 3.0f, 2.0f));
  EXPECT_EQ(v.image.at<cv::Vec3b>(p), cv::Vec3b(255, 255, 255));
}

TEST(Renderer, SunShadowOfAnOccluderFallsWhereGeometryPredicts) {
  World world;
  Material floor;
  floor.albedo = glm::vec3(0.5f);
  world.materials = {floor};
  world.ambient = glm::vec3(0.1f);
  world.faces.push_back(MakeQuad({-2, -4, 0}, {8, -4, 0}, {8, 4, 0}, {-2, 4, 0}, 1, 0));
  // A 1 x 1.4 m horizontal slab 1.2 m above the floor.
  const std::vector<glm::dvec3> slab = {{2.5, -0.5, 1.2}, {3.5, -0.5, 1.2}, {3.5, 0.9, 1.2},
                                        {2.5, 0.9, 1.2}};
  world.faces.push_back(MakeQuad(slab[0], slab[1], slab[2], slab[3], 2, 0));
  world.sun.enabled = true;
  world.sun.direction = glm::normalize(glm::dvec3(0.5, 0.3, -1.0));
  world.sun.intensity = 2.0f;
  const Camera c = TestCamera({-1.5, 0.2, 3.0}, {4.0, 0.0, 0.0});
  const RenderedView v = SharedRenderer().Render(world, c, CameraEffects());

  // The shadow: the slab projected along the sun onto z = 0, then into the image.
  std::vector<glm::dvec3> shadow;
  for (const glm::dvec3& p : slab) {
    shadow.push_back(p - (p.z / world.sun.direction.z) * world.sun.direction);
  }
  const Ring ring = ProjectClipped(shadow, c);
  cv::Mat expected(c.height, c.width, CV_16U, cv::Scalar(0));
  RasterizeMultiPolygon(FromRings({ring}), 1, &expected);
  std::vector<LineSegment> edges;
  AddEdges(ring, &edges);
  const double lit = 0.5 * (0.1 + 2.0 * -world.sun.direction.z), dark = 0.5 * 0.1;
  // Tolerance 2 px: the map's texels are ~5 mm here (about 0.5 px at this distance) and
  // the normal offset moves the edge by under one texel.
  constexpr double kShadowEdgeTolPx = 2.0;
  int in_shadow = 0, bad = 0;
  for (int j = 0; j < c.height; ++j) {
    for (int i = 0; i < c.width; ++i) {
      if (v.ids.at<uint16_t>(j, i) != 1) continue;
      const float g = v.radiance.at<cv::Vec3f>(j, i)[1];
      const bool shadowed = g < 0.5 * (lit + dark);
      EXPECT_NEAR(g, shadowed ? dark : lit, 1e-4);
      in_shadow += shadowed;
      if (shadowed != (expected.at<uint16_t>(j, i) == 1) &&
          MinDistance(Vec2(i, j), edges) > kShadowEdgeTolPx && ++bad <= 5) {
        ADD_FAILURE() << "pixel (" << i << ", " << j << ") shadowed " << shadowed;
      }
    }
  }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(in_shadow, 500);
}

TEST(Renderer, RejectsBadInputNamingTheProblem) {
  World world = OneMaterialWorld();
  const Camera c = TestCamera({0, 0, 1}, {1, 0, 1});
  world.faces.push_back(MakeQuad({3, 0.5, 0.5}, {3, -0.5, 0.5}, {3, -0.5, 1.5}, {3, 0.5, 1.5}, 1, 3));
  auto message = [&](const World& w, const Camera& cam) {
    try {
      SharedRenderer().Render(w, cam, CameraEffects());
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(world, c).find("material 3"), std::string::npos) << message(world, c);
  world.faces[0].material = 0;
  world.faces[0].object_id = 70000;
  EXPECT_NE(message(world, c).find("object id 70000"), std::string::npos);
  world.faces[0].object_id = 1;
  world.faces[0].uv.pop_back();
  EXPECT_NE(message(world, c).find("uv"), std::string::npos);
  world.faces[0].uv.push_back({0, 0});
  Camera bad = c;
  bad.near_m = 0;
  EXPECT_NE(message(world, bad).find("near_m"), std::string::npos);
}

TEST(Renderer, SameInputsGiveIdenticalBytes) {
  testing::CorridorOptions options;
  options.sun = true;
  const World world = testing::MakeCorridor(options);
  CameraEffects effects;
  effects.read_noise = 0.01f;
  effects.noise_seed = 3;
  const RenderedView a = SharedRenderer().Render(world, testing::CorridorCamera(), effects);
  const RenderedView b = SharedRenderer().Render(world, testing::CorridorCamera(), effects);
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.ids, b.ids, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(a.radiance, b.radiance, cv::NORM_INF), 0.0);
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a shell command, returning its exit status, standard output and standard error
// (apart: sanitizer builds add reports to stderr).
int RunChild(const std::string& command, std::string* out, std::string* err) {
  // One log per test: ctest runs tests in parallel processes.
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string log = ::testing::TempDir() + "render_child_" + test->name();
  const int status =
      std::system((command + " > " + log + ".out 2> " + log + ".err").c_str());
  *out = ReadText(log + ".out");
  *err = ReadText(log + ".err");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Renderer, ImagesAreByteIdenticalWhateverLpNumThreads) {
  std::string one, two, err;
  ASSERT_EQ(RunChild("LP_NUM_THREADS=1 " RENDER_HASH_EXE, &one, &err), 0) << err;
  ASSERT_EQ(RunChild("LP_NUM_THREADS=2 " RENDER_HASH_EXE, &two, &err), 0) << err;
  EXPECT_EQ(one.size(), 3u * 17u) << one;
  EXPECT_EQ(one, two);
}

TEST(Renderer, BogusGalliumDriverIsAClearErrorNotACrash) {
  std::string out, err;
  EXPECT_EQ(RunChild("GALLIUM_DRIVER=bogus " RENDER_HASH_EXE, &out, &err), 1) << err;
  EXPECT_NE(err.find("GALLIUM_DRIVER=\"bogus\""), std::string::npos) << err;
  EXPECT_TRUE(out.empty()) << out;
}

}  // namespace
}  // namespace lineseg::scenegen
