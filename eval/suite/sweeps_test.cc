// Which scenes each illumination sweep runs on (frames.h, SweepActsOn / SweepBaseFrames),
// from scenes drawn for the purpose: a corridor without windows, windows on the sunny and
// on the shaded side, an open end, a corridor without lamps. No rendering (label unit);
// that the sun sweep really changes the pixels is checked on the rendered frames of
// `lineseg report --quick` by cli/report_quick_outputs (render).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/json_io.h"
#include "eval/suite/frames.h"
#include "scenegen/scene/scene.h"
#include "scenegen/scene/scene_facts.h"

namespace lineseg::eval {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

// A 20 m corridor (the defaults) with one 1.2 m window at x = 5 on `wall` (none if empty)
// and the sun at `azimuth_deg` (towards the sun, from +x towards +y: 90 = from the left).
Json CorridorJson(const std::string& window_wall, double azimuth_deg) {
  Json scene = {{"lighting", {{"sun", {{"azimuth_deg", azimuth_deg}}}}}};
  scene["geometry"]["windows"] = Json::array();
  if (!window_wall.empty())
    scene["geometry"]["windows"].push_back(
        {{"wall", window_wall}, {"position_m", window_wall == "end" ? 0.0 : 5.0}});
  return scene;
}

Json Normalized(const Json& raw) { return scenegen::NormalizeSceneJson(raw, "test scene"); }

bool SunActs(const Json& raw) { return SweepActsOn(ParseSweepAxis("sun"), Normalized(raw)); }

TEST(SweepActsOn, SunNeedsAWindowInAWallFacingTheSun) {
  EXPECT_FALSE(SunActs(CorridorJson("", 90)));  // closed corridor: the sun never enters
  // Left wall (outward normal +y): sun from the left (sin az > 0) enters, else not.
  EXPECT_TRUE(SunActs(CorridorJson("left", 90)));
  EXPECT_TRUE(SunActs(CorridorJson("left", 150)));
  EXPECT_FALSE(SunActs(CorridorJson("left", -90)));
  EXPECT_FALSE(SunActs(CorridorJson("left", 0)));  // parallel to the wall
  EXPECT_FALSE(SunActs(CorridorJson("left", 180)));
  // Right wall (outward normal -y).
  EXPECT_TRUE(SunActs(CorridorJson("right", -60)));
  EXPECT_FALSE(SunActs(CorridorJson("right", 60)));
  // End wall (outward normal +x): the sun must stand beyond the far end (cos az > 0).
  EXPECT_TRUE(SunActs(CorridorJson("end", 30)));
  EXPECT_FALSE(SunActs(CorridorJson("end", 150)));
  // An open end does not count even with the sun beyond it (it lights a sliver there).
  Json open_end = CorridorJson("", 20);
  open_end["geometry"]["end"] = "open";
  EXPECT_FALSE(SunActs(open_end));
  // cos(90 deg) and sin(180 deg) are 6e-17 and 1.2e-16 in floating point: parallel to the
  // wall, which must not count as "towards" it.
  EXPECT_FALSE(SunActs(CorridorJson("end", 90)));
  EXPECT_FALSE(SunActs(CorridorJson("right", 180)));
  // The sun strength axis follows the same rule.
  EXPECT_TRUE(SweepActsOn(ParseSweepAxis("sun_intensity"), Normalized(CorridorJson("left", 90))));
  EXPECT_FALSE(SweepActsOn(ParseSweepAxis("sun_intensity"), Normalized(CorridorJson("left", -90))));
}

TEST(SweepActsOn, LampStrengthNeedsLampsOtherAxesAlwaysAct) {
  Json dark = CorridorJson("", 90);
  dark["geometry"]["lamps"]["enabled"] = false;
  EXPECT_FALSE(SweepActsOn(ParseSweepAxis("lamp_intensity"), Normalized(dark)));
  EXPECT_TRUE(SweepActsOn(ParseSweepAxis("lamp_intensity"), Normalized(CorridorJson("", 90))));
  for (const std::string axis :
       {"exposure", "color_temperature", "lamps", "floor_gloss", "noise"})
    EXPECT_TRUE(SweepActsOn(ParseSweepAxis(axis), Normalized(dark))) << axis;  // lamps: it switches them on
  try {
    ParseSweepAxis("sunshine");
    FAIL() << "no error for an unknown axis";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown sweep axis 'sunshine' (valid: exposure, "));
  }
}

TEST(SweepOverrides, SunStrengthScalesTheScenesOwnSun) {
  Json sunny = CorridorJson("left", 90);
  sunny["lighting"]["sun"]["intensity"] = 4.0;
  EXPECT_THAT(SweepOverrides(ParseSweepAxis("sun_intensity"), 2.0, Normalized(sunny)),
              ElementsAre("lighting.sun.enabled=true", "lighting.sun.intensity=8.0"));
  // Without a sun of its own a scene has the field's default strength, 3.
  EXPECT_THAT(SweepOverrides(ParseSweepAxis("sun_intensity"), 0.5, Normalized(CorridorJson("", 90))),
              ElementsAre("lighting.sun.enabled=true", "lighting.sun.intensity=1.5"));
}

// A suite folder: two windowless corridors first (as cluttered and cool_6500k sort first
// in scenes/), then a window on the shaded side, then two on the sunny side.
fs::path WriteSuite(const std::string& name, bool with_sunny_windows) {
  const fs::path dir = fs::path(LINESEG_BINARY_DIR) / "sweeps_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  WriteJsonFile(dir / "a_closed.json", CorridorJson("", 90));
  WriteJsonFile(dir / "b_closed.json", CorridorJson("", 90));
  WriteJsonFile(dir / "c_shaded_window.json", CorridorJson("right", 90));
  if (with_sunny_windows) {
    WriteJsonFile(dir / "d_sunny_window.json", CorridorJson("left", 120));
    WriteJsonFile(dir / "e_sunny_window.json", CorridorJson("left", 60));
  }
  return dir;
}

std::vector<std::string> Scenes(const std::vector<FrameSpec>& frames) {
  std::vector<std::string> names;
  for (const FrameSpec& f : frames) names.push_back(f.scene);
  return names;
}

Sweep QuickSweep(const std::string& axis) {
  for (const Sweep& s : DefaultSweeps(/*quick=*/true))
    if (s.axis == ParseSweepAxis(axis)) return s;
  throw Error("no quick sweep " + axis);
}

TEST(SweepBaseFrames, WindowlessFirstScenesStillGiveASunSweepOnAWindowedScene) {
  SuiteSpec suite;
  suite.scenes_dir = WriteSuite("sunny", /*with_sunny_windows=*/true);
  const std::vector<FrameSpec> plain = SuiteFrames(suite);
  ASSERT_EQ(plain.size(), 5u);
  // Axes that act everywhere keep the first K scenes, as before.
  EXPECT_THAT(Scenes(SweepBaseFrames(ParseSweepAxis("exposure"), plain, 2)), ElementsAre("a_closed", "b_closed"));
  EXPECT_EQ(SweepBaseFrames(ParseSweepAxis("noise"), plain, -1).size(), 5u);
  // The sun axes: the first K scenes with a window facing the sun, skipping the shaded one.
  EXPECT_THAT(Scenes(SweepBaseFrames(ParseSweepAxis("sun"), plain, 2)),
              ElementsAre("d_sunny_window", "e_sunny_window"));
  EXPECT_THAT(Scenes(SweepBaseFrames(ParseSweepAxis("sun_intensity"), plain, 1)), ElementsAre("d_sunny_window"));
  EXPECT_THAT(Scenes(SweepBaseFrames(ParseSweepAxis("sun"), plain, -1)),
              ElementsAre("d_sunny_window", "e_sunny_window"));
  // Every frame of the expanded sun sweeps comes from a scene with a window, with the sun
  // switched on or off as the value says.
  for (const std::string axis : {"sun", "sun_intensity"}) {
    const Sweep sweep = QuickSweep(axis);
    const std::vector<FrameSpec> frames = ExpandSweep(SweepBaseFrames(ParseSweepAxis(axis), plain, 2), sweep);
    ASSERT_EQ(frames.size(), 2 * sweep.values.size()) << axis;
    for (const FrameSpec& f : frames) {
      EXPECT_FALSE(f.scene_json["geometry"]["windows"].empty()) << axis << " " << f.scene;
      EXPECT_EQ(f.scene_json["lighting"]["sun"]["enabled"].get<bool>(),
                axis == std::string("sun_intensity") || f.sweep_value != 0)
          << axis << "=" << f.sweep_value << " " << f.scene;
    }
  }
}

TEST(SweepBaseFrames, NoSceneTheAxisActsOnGivesNoBaseAndSweptFramesAreRefused) {
  SuiteSpec suite;
  suite.scenes_dir = WriteSuite("shaded", /*with_sunny_windows=*/false);
  const std::vector<FrameSpec> plain = SuiteFrames(suite);
  EXPECT_TRUE(SweepBaseFrames(ParseSweepAxis("sun"), plain, -1).empty());
  EXPECT_TRUE(SweepBaseFrames(ParseSweepAxis("sun_intensity"), plain, 2).empty());
  EXPECT_EQ(SweepBaseFrames(ParseSweepAxis("exposure"), plain, -1).size(), 3u);
  const std::vector<FrameSpec> swept = ExpandSweep({plain[0]}, QuickSweep("exposure"));
  EXPECT_THROW(SweepBaseFrames(ParseSweepAxis("exposure"), swept, -1), Error);
}

// Every axis of the full sweeps can be applied to every scene of the default suite, as
// `lineseg report` without --sweep-scenes does (issue 15). Until the lamp spacing's range
// reached the longest corridor, lamps=1 on sunlit_right (22 m) asked for a 22 m spacing,
// above the old 20 m limit, and the whole run stopped.
TEST(ExpandSweep, EveryAxisAppliesToEveryDefaultScene) {
  SuiteSpec suite;
  suite.scenes_dir = fs::path(LINESEG_SOURCE_DIR) / "scenes";
  const std::vector<FrameSpec> plain = SuiteFrames(suite);
  for (const Sweep& sweep : DefaultSweeps(/*quick=*/false)) {
    const std::vector<FrameSpec> base = SweepBaseFrames(sweep.axis, plain, -1);
    std::vector<FrameSpec> frames;
    EXPECT_NO_THROW(frames = ExpandSweep(base, sweep)) << SweepAxisName(sweep.axis);
    EXPECT_EQ(frames.size(), base.size() * sweep.values.size()) << SweepAxisName(sweep.axis);
  }
  FrameSpec one_lamp;
  for (const FrameSpec& f : plain)
    if (f.scene == "sunlit_right") one_lamp = f;
  ASSERT_EQ(one_lamp.scene, "sunlit_right");
  const std::vector<FrameSpec> lamps = ExpandSweep({one_lamp}, Sweep{SweepAxis::kLamps, {1}});
  const scenegen::Scene scene = scenegen::SceneFromJson(lamps[0].SceneJson(), "x", "x");
  EXPECT_EQ(scenegen::LampCentres(scene).size(), 1u);
}

// The default suite, as `lineseg report --quick` sees it: its first two scenes have no
// window, so before SweepBaseFrames the sun curves were flat; now the sun axes sweep the
// suite's windowed scenes.
TEST(SweepBaseFrames, DefaultSuiteSunSweepsAWindowedScene) {
  SuiteSpec suite;
  suite.scenes_dir = fs::path(LINESEG_SOURCE_DIR) / "scenes";
  const std::vector<FrameSpec> plain = SuiteFrames(suite);
  ASSERT_GE(plain.size(), 2u);
  EXPECT_TRUE(plain[0].scene_json["geometry"]["windows"].empty()) << plain[0].scene;
  EXPECT_TRUE(plain[1].scene_json["geometry"]["windows"].empty()) << plain[1].scene;
  const std::vector<FrameSpec> base = SweepBaseFrames(ParseSweepAxis("sun"), plain, 2);
  ASSERT_FALSE(base.empty()) << "no scene of scenes/ lets the sun in";
  // The suite's scenes with windows, in name order.
  ASSERT_EQ(base.size(), 2u);
  EXPECT_EQ(base[0].scene, "sunlight");
  EXPECT_EQ(base[1].scene, "sunlit_right");
  for (const FrameSpec& f : base)
    EXPECT_FALSE(f.scene_json["geometry"]["windows"].empty()) << f.scene;
}

}  // namespace
}  // namespace lineseg::eval
