#include "scenegen/scene/scene_facts.h"

#include <gtest/gtest.h>

#include <string>

namespace lineseg::scenegen {
namespace {

using Json = nlohmann::json;

Scene SceneOf(const Json& raw) { return SceneFromJson(raw, "test", "test scene"); }

int LampObjects(const World& world) {
  int n = 0;
  for (const WorldObject& o : world.objects) n += o.name.rfind("lamp_", 0) == 0;
  return n;
}

// The count the builder places is the count LampCentres reports, including lamps that would
// come too close to the start wall (first_m small) and the end wall.
TEST(SceneFacts, LampCentresAreTheLampsTheWorldBuilderPlaces) {
  for (const double first : {0.2, 0.4, 1.0, 2.5}) {
    for (const double spacing : {1.0, 2.5, 7.0}) {
      Json raw;
      raw["geometry"]["lamps"] = {{"enabled", true}, {"first_m", first}, {"spacing_m", spacing}};
      const Scene scene = SceneOf(raw);
      const std::vector<double> centres = LampCentres(scene);
      EXPECT_EQ(static_cast<int>(centres.size()), LampObjects(BuildWorld(scene)))
          << "first " << first << " spacing " << spacing;
      for (const double x : centres) {
        EXPECT_GE(x - scene.geometry.lamp_length_m / 2, 0.1 - 1e-12);
        EXPECT_LE(x + scene.geometry.lamp_length_m / 2, scene.geometry.length_m - 0.1 + 1e-12);
      }
    }
  }
}

TEST(SceneFacts, NoLampsWhenSwitchedOff) {
  Json raw;
  raw["geometry"]["lamps"]["enabled"] = false;
  EXPECT_TRUE(LampCentres(SceneOf(raw)).empty());
}

Scene WithWindow(const std::string& wall, double azimuth_deg) {
  Json raw = {{"lighting", {{"sun", {{"azimuth_deg", azimuth_deg}}}}}};
  raw["geometry"]["windows"] = Json::array();
  if (!wall.empty())
    raw["geometry"]["windows"].push_back(
        {{"wall", wall}, {"position_m", wall == "end" ? 0.0 : 5.0}});
  return SceneOf(raw);
}

TEST(SceneFacts, SunEntersOnlyThroughAWindowFacingIt) {
  EXPECT_FALSE(SunCanEnter(WithWindow("", 90)));
  EXPECT_TRUE(SunCanEnter(WithWindow("left", 90)));
  EXPECT_FALSE(SunCanEnter(WithWindow("left", -90)));
  EXPECT_FALSE(SunCanEnter(WithWindow("left", 180)));  // parallel: sin(180 deg) = 1.2e-16
  EXPECT_TRUE(SunCanEnter(WithWindow("right", -60)));
  EXPECT_FALSE(SunCanEnter(WithWindow("right", 60)));
  EXPECT_TRUE(SunCanEnter(WithWindow("end", 30)));
  EXPECT_FALSE(SunCanEnter(WithWindow("end", 90)));  // parallel: cos(90 deg) = 6e-17
}

}  // namespace
}  // namespace lineseg::scenegen
