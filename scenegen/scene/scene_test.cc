#include "scenegen/scene/scene.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/file_io.h"

namespace lineseg::scenegen {
namespace {

using Json = nlohmann::json;
using ::testing::HasSubstr;

std::string ErrorOf(const Json& raw) {
  try {
    SceneFromJson(raw, "t", "test.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Scene, EmptySceneTakesEveryDefaultFromTheRegistry) {
  const Json n = NormalizeSceneJson(Json::object(), "empty");
  for (const FieldSpec& f : SceneFields()) {
    if (f.path.find("[]") != std::string::npos) continue;
    const Json::json_pointer ptr("/" + [&] {
      std::string p = f.path;
      std::replace(p.begin(), p.end(), '.', '/');
      return p;
    }());
    ASSERT_TRUE(n.contains(ptr)) << f.path;
    EXPECT_EQ(n[ptr], f.default_value) << f.path;
  }
  const Scene s = SceneFromJson(Json::object(), "empty", "empty");
  EXPECT_EQ(s.camera.width, 384);
  EXPECT_EQ(s.camera.height, 288);
  EXPECT_DOUBLE_EQ(s.geometry.width_m, 2.0);
}

// scenes/README.md carries the registry's table verbatim between the field markers, so the
// documentation cannot drift from the parser's defaults and ranges.
TEST(Scene, ReadmeFieldTableMatchesTheRegistry) {
  const std::string readme = ReadFile(std::string(LINESEG_SOURCE_DIR) + "/scenes/README.md");
  const std::string begin = "<!-- fields:begin -->\n", end = "<!-- fields:end -->";
  const size_t b = readme.find(begin), e = readme.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(readme.substr(b + begin.size(), e - b - begin.size()), FieldTableMarkdown())
      << "regenerate the table with: lineseg render --list-fields";
}

TEST(Scene, UnknownFieldNamesItsPathAndTheNearestKey) {
  const std::string msg = ErrorOf({{"geometry", {{"widht_m", 2.0}}}});
  EXPECT_THAT(msg, HasSubstr("test.json"));
  EXPECT_THAT(msg, HasSubstr("unknown field 'geometry.widht_m'"));
  EXPECT_THAT(msg, HasSubstr("did you mean 'geometry.width_m'"));
  const std::string in_list =
      ErrorOf({{"geometry", {{"doors", {{{"position_m", 3.0}, {"open_angel_deg", 30}}}}}}});
  EXPECT_THAT(in_list, HasSubstr("geometry.doors[0].open_angel_deg"));
  EXPECT_THAT(in_list, HasSubstr("geometry.doors[0].open_angle_deg"));
  EXPECT_THAT(ErrorOf({{"lightning", {}}}), HasSubstr("did you mean 'lighting'"));
}

TEST(Scene, OutOfRangeNamesFieldAndRange) {
  const std::string msg = ErrorOf({{"geometry", {{"width_m", 0.2}}}});
  EXPECT_THAT(msg, HasSubstr("geometry.width_m = 0.2 is out of range [1, 8] m"));
  EXPECT_THAT(ErrorOf({{"camera", {{"width", 100.5}}}}), HasSubstr("camera.width"));
  EXPECT_THAT(ErrorOf({{"lighting", {{"exposure", "bright"}}}}), HasSubstr("expected a number"));
  EXPECT_THAT(ErrorOf({{"geometry", {{"end", "maybe"}}}}), HasSubstr("one of wall, open"));
  EXPECT_THAT(ErrorOf({{"materials", {{"floor", {{"color", {0.5, 2.0, 0.1}}}}}}}),
              HasSubstr("materials.floor.color"));
  EXPECT_THAT(ErrorOf({{"geometry", {{"doors", {{{"width_m", 1.0}}}}}}}),
              HasSubstr("missing required field 'geometry.doors[0].position_m'"));
}

TEST(Scene, MoreLampsThanTheRendererCanLightAreRefusedByName) {
  // Both in range, but 100 m at 0.5 m spacing is about 200 lamps.
  EXPECT_THAT(ErrorOf({{"geometry", {{"length_m", 100.0}, {"lamps", {{"spacing_m", 0.5}}}}}}),
              HasSubstr("geometry.lamps.spacing_m = 0.5 puts 197 lamps along geometry.length_m"
                        " = 100; at most 64 (the renderer's light limit): use spacing_m >= 1.57"));
  // 64 lamps are fine.
  EXPECT_EQ(ErrorOf({{"geometry", {{"length_m", 100.0}, {"lamps", {{"spacing_m", 1.57}}}}}}),
            "(no error)");
}

TEST(Scene, ImpossibleGeometryIsExplained) {
  // A door wider than its wall: the end wall of a 2 m corridor.
  EXPECT_THAT(ErrorOf({{"geometry", {{"doors", {{{"wall", "end"}, {"position_m", 0}, {"width_m", 2.5}}}}}}}),
              HasSubstr("geometry.doors[0] is 2.62 m wide with its frame"));
  EXPECT_THAT(ErrorOf({{"geometry", {{"doors", {{{"position_m", 19.8}}}}}}}),
              HasSubstr("geometry.doors[0] spans s in"));
  EXPECT_THAT(ErrorOf({{"geometry", {{"height_m", 2.2}, {"doors", {{{"position_m", 5}, {"height_m", 2.2}}}}}}}),
              HasSubstr("tall with its frame"));
  EXPECT_THAT(ErrorOf({{"geometry", {{"doors", {{{"position_m", 5}}, {{"position_m", 5.5}}}}}}}),
              HasSubstr("geometry.doors[0] (s in [4.49, 5.51]) overlaps geometry.doors[1]"));
  EXPECT_THAT(ErrorOf({{"geometry", {{"end", "open"}, {"doors", {{{"wall", "end"}, {"position_m", 0}}}}}}}),
              HasSubstr("there is no end wall"));
  EXPECT_THAT(ErrorOf({{"camera", {{"x_m", 25}}}}), HasSubstr("camera.x_m = 25 is outside"));
  // Doors on opposite walls at the same x are fine.
  EXPECT_EQ(ErrorOf({{"geometry", {{"doors", {{{"position_m", 5}}, {{"wall", "right"}, {"position_m", 5}}}}}}}),
            "(no error)");
}

TEST(Scene, OverridesRequireExistingKeys) {
  Json n = NormalizeSceneJson({{"geometry", {{"doors", {{{"position_m", 4}}}}}}}, "t");
  ApplyOverride(&n, "lighting.exposure=0.3");
  EXPECT_DOUBLE_EQ(n["lighting"]["exposure"].get<double>(), 0.3);
  ApplyOverride(&n, "geometry.doors[0].hinge=far");  // not JSON: taken as a string
  EXPECT_EQ(n["geometry"]["doors"][0]["hinge"], "far");
  ApplyOverride(&n, "geometry.end=\"open\"");
  EXPECT_EQ(n["geometry"]["end"], "open");
  try {
    ApplyOverride(&n, "lighting.exposur=2");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown field 'lighting.exposur'; did you mean 'lighting.exposure'"));
  }
  EXPECT_THROW(ApplyOverride(&n, "geometry.doors[3].width_m=1"), Error);
  EXPECT_THROW(ApplyOverride(&n, "novalue"), Error);
  // Range checks happen when the overridden scene is normalized again.
  ApplyOverride(&n, "lighting.exposure=-1");
  EXPECT_THROW(NormalizeSceneJson(n, "t"), Error);
}

TEST(Scene, RandomScenesAreDeterministicAndValid) {
  EXPECT_EQ(RandomSceneJson(7, 3), RandomSceneJson(7, 3));
  EXPECT_NE(RandomSceneJson(7, 3), RandomSceneJson(7, 4));
  EXPECT_NE(RandomSceneJson(7, 3), RandomSceneJson(8, 3));
  int with_doors = 0, with_openings = 0, with_sun = 0;
  for (int i = 0; i < 200; ++i) {
    Scene s;
    ASSERT_NO_THROW(s = RandomScene(12345, i)) << RandomSceneJson(12345, i).dump();
    const World w = BuildWorld(s);
    EXPECT_GT(w.faces.size(), 8u);
    with_doors += !s.geometry.doors.empty();
    with_openings += !s.geometry.openings.empty();
    with_sun += s.lighting.sun;
  }
  // The documented probabilities (README): branches 0.35, sun 0.2; doors almost always.
  EXPECT_GT(with_doors, 180);
  EXPECT_NEAR(with_openings, 70, 30);
  EXPECT_NEAR(with_sun, 40, 25);
}

TEST(Scene, ColorTemperature) {
  const glm::vec3 white = ColorTemperatureToRgb(5500);
  EXPECT_NEAR(white.r, 1.0, 1e-6);
  EXPECT_NEAR(white.g, 1.0, 1e-6);
  EXPECT_NEAR(white.b, 1.0, 1e-6);
  const glm::vec3 warm = ColorTemperatureToRgb(2700), cool = ColorTemperatureToRgb(6500);
  EXPECT_GT(warm.r, warm.g);
  EXPECT_GT(warm.g, warm.b);
  EXPECT_GT(cool.b, cool.r);
  for (const glm::vec3& c : {warm, cool}) {
    EXPECT_NEAR(0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b, 1.0, 1e-5);
  }
}

// Every face is planar, convex, CCW around the normal its class implies.
TEST(Scene, WorldFacesAreConvexAndFaceTheCorridor) {
  const Scene s = SceneFromJson(
      {{"geometry",
        {{"doors", {{{"position_m", 4}}, {{"wall", "right"}, {"position_m", 6}, {"open_angle_deg", 40}}}},
         {"openings", {{{"wall", "left"}, {"position_m", 10}}}},
         {"windows", {{{"wall", "right"}, {"position_m", 12}}}}}}},
      "t", "t");
  const World w = BuildWorld(s);
  for (size_t i = 0; i < w.objects.size(); ++i) EXPECT_EQ(w.objects[i].id, static_cast<int>(i) + 1);
  double left_wall_area = 0;
  for (const WorldFace& f : w.faces) {
    ASSERT_GE(f.vertices.size(), 3u);
    const glm::dvec3 n = glm::normalize(glm::cross(f.vertices[1] - f.vertices[0], f.vertices[2] - f.vertices[0]));
    double area2 = 0;
    for (size_t k = 0; k < f.vertices.size(); ++k) {
      const glm::dvec3& a = f.vertices[k];
      const glm::dvec3& b = f.vertices[(k + 1) % f.vertices.size()];
      const glm::dvec3& c = f.vertices[(k + 2) % f.vertices.size()];
      EXPECT_NEAR(glm::dot(a - f.vertices[0], n), 0.0, 1e-9);     // planar
      EXPECT_GT(glm::dot(glm::cross(b - a, c - b), n), -1e-12);   // convex, CCW
      area2 += glm::dot(glm::cross(a, b), n);
    }
    const std::string& name = w.objects[f.object_id - 1].name;
    if (name == "floor") EXPECT_NEAR(n.z, 1.0, 1e-12);
    if (name == "ceiling") EXPECT_NEAR(n.z, -1.0, 1e-12);
    if (name == "wall_left") {
      EXPECT_NEAR(n.y, -1.0, 1e-12);
      left_wall_area += area2 / 2;
    }
  }
  // Left wall 20 x 2.6 minus the door with its frame (1.02 x 2.11) minus the 2 m branch gap.
  EXPECT_NEAR(left_wall_area, 20 * 2.6 - 1.02 * 2.11 - 2.0 * 2.6, 1e-9);
}

}  // namespace
}  // namespace lineseg::scenegen
