// The golden gate from known answers: goldens and fresh results written by hand, so every
// expectation (what fell, by how much, what is stale) is known before the code runs.
#include "eval/golden/golden.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "core/file_io.h"
#include "core/json_io.h"
#include "scenegen/scene/scene.h"

namespace lineseg::eval {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

Golden MakeTestGolden(double shift_a, double shift_b) {
  Golden g;
  g.producer_version = "0.1.0";
  g.suite = "default";
  g.method = "paper";
  g.params = {{"edges", {{"high_threshold", 60}}}};
  g.scoring = {{"min_object_area_px2", 200}};
  g.metrics["a"] = {{"all.mean_iou", 0.80 + shift_a}, {"lines.recall", 0.90}};
  g.metrics["b"] = {{"all.mean_iou", 0.60 + shift_b}, {"lines.recall", 0.70}};
  g.ms_total = {{"a", 10.0}, {"b", 12.0}};
  return g;
}

TEST(GoldenCheck, IdenticalPasses) {
  const Golden g = MakeTestGolden(0, 0);
  const GoldenCheck c = CheckGolden(g, g, GoldenTolerance{});
  EXPECT_TRUE(c.Passed());
  EXPECT_TRUE(c.improved.empty());
  EXPECT_FALSE(c.params_differ);
}

TEST(GoldenCheck, DifferingParametersAreNamed) {
  const Golden g = MakeTestGolden(0, 0);
  Golden fresh = g;
  fresh.params["edges"]["high_threshold"] = 400;
  fresh.params["arrangement"] = {{"split_crossings", false}};
  const GoldenCheck c = CheckGolden(g, fresh, GoldenTolerance{});
  EXPECT_TRUE(c.Passed());
  EXPECT_TRUE(c.params_differ);
  EXPECT_THAT(c.differing_params,
              ::testing::ElementsAre("params.arrangement (not in the golden)",
                                     "params.edges.high_threshold: 60 -> 400"));
  EXPECT_THAT(FormatGoldenCheck(g, c), HasSubstr("params.edges.high_threshold: 60 -> 400"));
}

TEST(GoldenCheck, DropWithinTolerancePasses) {
  // 0.03 < per-scene 0.04; the mean drops by 0.015 = the mean tolerance (not more).
  const GoldenCheck c = CheckGolden(MakeTestGolden(0, 0), MakeTestGolden(-0.03, 0.0),
                                    GoldenTolerance{});
  EXPECT_TRUE(c.Passed()) << FormatGoldenCheck(MakeTestGolden(0, 0), c);
}

TEST(GoldenCheck, SceneDropBeyondToleranceFailsWithTable) {
  const Golden golden = MakeTestGolden(0, 0);
  const GoldenCheck c = CheckGolden(golden, MakeTestGolden(-0.10, 0.0), GoldenTolerance{});
  ASSERT_FALSE(c.Passed());
  // Scene a fell by 0.10, and the mean of the two by 0.05 > 0.015.
  ASSERT_EQ(c.fell.size(), 2u);
  EXPECT_EQ(c.fell[0].scene, "a");
  EXPECT_EQ(c.fell[0].metric, "all.mean_iou");
  EXPECT_DOUBLE_EQ(c.fell[0].golden, 0.80);
  EXPECT_DOUBLE_EQ(c.fell[0].fresh, 0.70);
  EXPECT_EQ(c.fell[1].scene, "(suite mean)");
  EXPECT_NEAR(c.fell[1].fresh - c.fell[1].golden, -0.05, 1e-12);
  const std::string text = FormatGoldenCheck(golden, c);
  EXPECT_THAT(text, HasSubstr("FAILED, 2 metric(s) fell below golden"));
  EXPECT_THAT(text, HasSubstr("  0.8000   0.7000  -0.1000   0.0400"));
}

TEST(GoldenCheck, SuiteMeanDropFailsEvenWhenEverySceneIsWithinTolerance) {
  const GoldenCheck c = CheckGolden(MakeTestGolden(0, 0), MakeTestGolden(-0.03, -0.03),
                                    GoldenTolerance{});
  ASSERT_EQ(c.fell.size(), 1u);
  EXPECT_EQ(c.fell[0].scene, "(suite mean)");
  EXPECT_EQ(c.fell[0].metric, "all.mean_iou");
}

TEST(GoldenCheck, ImprovementPassesAndSaysStale) {
  const Golden golden = MakeTestGolden(0, 0);
  const GoldenCheck c = CheckGolden(golden, MakeTestGolden(0.1, 0.1), GoldenTolerance{});
  EXPECT_TRUE(c.Passed());
  EXPECT_EQ(c.improved.size(), 3u);  // a, b and the mean
  EXPECT_THAT(FormatGoldenCheck(golden, c), HasSubstr("the golden is stale"));
}

TEST(GoldenCheck, MissingSceneOrMetricFailsNewSceneIsNotGated) {
  const Golden golden = MakeTestGolden(0, 0);
  Golden fresh = golden;
  fresh.metrics.erase("b");
  fresh.metrics["a"].erase("lines.recall");
  fresh.metrics["c"] = {{"all.mean_iou", 0.1}};
  const GoldenCheck c = CheckGolden(golden, fresh, GoldenTolerance{});
  EXPECT_FALSE(c.Passed());
  EXPECT_THAT(c.missing, ::testing::ElementsAre("a lines.recall", "b"));
  EXPECT_THAT(c.new_scenes, ::testing::ElementsAre("c"));
}

TEST(GoldenFile, RoundTripAndSortedText) {
  const Golden g = MakeTestGolden(0, 0);
  const Golden back = GoldenFromJson(nlohmann::json::parse(GoldenToJson(g).dump()), "mem");
  EXPECT_EQ(back.metrics, g.metrics);
  EXPECT_EQ(back.params, g.params);
  EXPECT_EQ(back.producer_version, g.producer_version);
  const std::string text = GoldenToJson(g).dump(2);
  // The schema first, then what produced the file; no timing is written.
  EXPECT_EQ(text.find("\"schema\""), 4u) << text;
  EXPECT_LT(text.find("\"schema\""), text.find("\"producer\""));
  EXPECT_LT(text.find("\"producer\""), text.find("\"params\""));
  EXPECT_EQ(text.find("ms_total"), std::string::npos) << text;
}

TEST(GoldenFile, NoScenesIsRefusedRatherThanPassingAsZeroScenes) {
  nlohmann::json j = nlohmann::json::parse(GoldenToJson(MakeTestGolden(0, 0)).dump());
  j["scenes"] = nlohmann::json::object();
  try {
    GoldenFromJson(j, "golden/default/paper.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("golden/default/paper.json: \"scenes\" is empty"));
  }
}

TEST(GoldenFile, AGoldenFiledUnderAnotherMethodOrSuiteIsRefused) {
  const fs::path dir = fs::path(LINESEG_BINARY_DIR) / "golden_place_test";
  fs::remove_all(dir);
  WriteFileAtomic(dir / "default" / "paper.json", GoldenToJson(MakeTestGolden(0, 0)).dump(2));
  EXPECT_EQ(ReadGolden(dir / "default" / "paper.json").method, "paper");
  // The paper golden copied over issa's, and into the seeds suite.
  for (const char* place : {"default/issa.json", "seeds/paper.json"}) {
    fs::create_directories((dir / place).parent_path());
    fs::copy_file(dir / "default" / "paper.json", dir / place);
    try {
      ReadGolden(dir / place);
      FAIL() << place << ": no error";
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), HasSubstr("the golden of suite 'default' method 'paper' is filed as"))
          << place;
    }
  }
}

TEST(GoldenFile, TheOldSchemaIsRefusedWithAnInstructionToReEarnIt) {
  nlohmann::json j = nlohmann::json::parse(GoldenToJson(MakeTestGolden(0, 0)).dump());
  j["schema"] = "lineseg.golden/1";
  try {
    GoldenFromJson(j, "golden/default/paper.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("golden/default/paper.json"));
    EXPECT_THAT(e.what(), HasSubstr("lineseg golden update"));
  }
}

TEST(GoldenFile, OtherSchemaNamesTheFileAndBothSchemas) {
  nlohmann::json j = nlohmann::json::parse(GoldenToJson(MakeTestGolden(0, 0)).dump());
  j["schema"] = "lineseg.golden/0";
  try {
    GoldenFromJson(j, "golden/default/paper.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("golden/default/paper.json"));
    EXPECT_THAT(e.what(), HasSubstr("lineseg.golden/0"));
    EXPECT_THAT(e.what(), HasSubstr("lineseg.golden/2"));
  }
}

TEST(GoldenDiff, ShowsEveryChangeAndNewScenes) {
  const Golden old = MakeTestGolden(0, 0);
  Golden fresh = MakeTestGolden(-0.1, 0);
  fresh.metrics["c"] = {{"all.mean_iou", 0.5}};
  const std::string diff = DiffGoldens(&old, fresh);
  EXPECT_THAT(diff, HasSubstr("a all.mean_iou: 0.8000 -> 0.7000 (-0.1000)"));
  EXPECT_THAT(diff, HasSubstr("+ c (new scene)"));
  EXPECT_EQ(diff.find(" b "), std::string::npos) << diff;  // unchanged scene not listed
  EXPECT_THAT(NewScenes(&old, fresh), ::testing::ElementsAre("c"));
  EXPECT_EQ(NewScenes(nullptr, fresh).size(), 3u);
  EXPECT_EQ(DiffGoldens(&old, old), "");
}

TEST(GoldenWrite, FailureMidwayLeavesOldGoldensUntouched) {
  const fs::path dir = fs::path(LINESEG_BINARY_DIR) / "golden_write_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "default");
  const fs::path first = dir / "default" / "paper.json";
  WriteFileAtomic(first, "old\n");
  // The second file's folder is a regular file: creating it fails after the first file
  // was written to its temporary.
  WriteFileAtomic(dir / "blocked", "x");
  EXPECT_THROW(WriteGoldensAtomically({{first, MakeTestGolden(0, 0)},
                                       {dir / "blocked" / "issa.json", MakeTestGolden(0, 0)}}),
               std::exception);
  EXPECT_EQ(ReadFile(first), "old\n");
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir / "default")) files += e.is_regular_file();
  EXPECT_EQ(files, 1) << "a temporary was left behind";
  WriteGoldensAtomically({{first, MakeTestGolden(0, 0)}});
  EXPECT_EQ(ReadGolden(first).metrics, MakeTestGolden(0, 0).metrics);
}

TEST(GoldenSuites, NamedSuitesAndUnknownName) {
  EXPECT_EQ(FindGoldenSuite("seeds").random_count, 6);
  EXPECT_THROW(FindGoldenSuite("nightly"), Error);
}

// ---- Sweeps map onto the real scene fields -------------------------------------------------

nlohmann::json PlainScene() {
  const fs::path f = fs::path(LINESEG_SOURCE_DIR) / "scenes" / "plain.json";
  return scenegen::NormalizeSceneJson(ReadJsonFile(f), f.string());
}

TEST(Sweeps, OverridesAreTheSceneFields) {
  nlohmann::json scene = PlainScene();
  scene["lighting"]["exposure"] = 0.5;
  EXPECT_THAT(SweepOverrides(ParseSweepAxis("exposure"), 4.0, scene), ::testing::ElementsAre("lighting.exposure=2.0"));
  EXPECT_THAT(SweepOverrides(ParseSweepAxis("sun"), 0, scene), ::testing::ElementsAre("lighting.sun.enabled=false"));
  EXPECT_THAT(SweepOverrides(ParseSweepAxis("noise"), 0.02, scene), ::testing::ElementsAre("effects.shot_noise=0.02"));
  EXPECT_THAT(SweepOverrides(ParseSweepAxis("lamps"), 0, scene),
              ::testing::ElementsAre("geometry.lamps.enabled=false"));
  // plain.json is 20 m long: 4 lamps are 5 m apart, the first at 2.5 m.
  EXPECT_THAT(SweepOverrides(ParseSweepAxis("lamps"), 4, scene),
              ::testing::ElementsAre("geometry.lamps.enabled=true", "geometry.lamps.spacing_m=5.0",
                                     "geometry.lamps.first_m=2.5"));
  EXPECT_THROW(SweepOverrides(ParseSweepAxis("lamps"), 2.5, scene), Error);
  EXPECT_THROW(SweepOverrides(ParseSweepAxis("brightness"), 1, scene), Error);
}

TEST(Sweeps, ExpandAppliesEveryValueAndNamesFolders) {
  SuiteSpec suite;
  suite.random_count = 1;
  suite.random_seed = 3;
  const std::vector<FrameSpec> base = SuiteFrames(suite);
  ASSERT_EQ(base.size(), 1u);
  EXPECT_EQ(base[0].scene, "random_3_0");
  EXPECT_EQ(FrameDirName(base[0]), "random_3_0");
  const std::vector<FrameSpec> swept = ExpandSweep(base, {SweepAxis::kFloorGloss, {0.0, 0.75}});
  ASSERT_EQ(swept.size(), 2u);
  EXPECT_EQ(swept[1].scene_json["materials"]["floor"]["gloss"].get<double>(), 0.75);
  EXPECT_EQ(FrameDirName(swept[1]), "floor_gloss_0.75/random_3_0");
  for (const Sweep& s : DefaultSweeps(/*quick=*/false))
    EXPECT_NO_THROW(ExpandSweep(base, s)) << SweepAxisName(s.axis);  // every value is a valid scene
}

}  // namespace
}  // namespace lineseg::eval
