// The suite harness from known answers: a segmentation equal to the ground truth scores 1,
// the results files follow lineseg.results/3, frames are rendered once and then reused
// exactly by the documented rule.
#include "eval/suite/suite_eval.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/file_io.h"
#include "scenegen/scene/scene.h"

namespace lineseg::eval {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using ::testing::HasSubstr;

Ring Rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// A 100x80 frame: floor below y = 50, one wall above it with a door in it.
scenegen::GroundTruth DrawnTruth() {
  scenegen::GroundTruth gt;
  gt.width = 100;
  gt.height = 80;
  scenegen::GtObject floor{1, scenegen::ObjectClass::kFloor, {{Rect(0, 50, 100, 80), {}}}, 3000};
  Polygon wall{Rect(0, 0, 100, 50), {Rect(40, 10, 60, 50)}};
  std::reverse(wall.holes[0].begin(), wall.holes[0].end());  // holes run clockwise
  scenegen::GtObject w{2, scenegen::ObjectClass::kWall, {wall}, 4200};
  scenegen::GtObject door{3, scenegen::ObjectClass::kDoor, {{Rect(40, 10, 60, 50), {}}}, 800};
  gt.objects = {floor, w, door};
  gt.lines = {{{{0, 50}, {100, 50}}, "wall-floor"}, {{{40, 10}, {40, 50}}, "door-frame"}};
  return gt;
}

Segmentation FromTruth(const scenegen::GroundTruth& gt) {
  Segmentation s;
  s.width = gt.width;
  s.height = gt.height;
  for (const scenegen::GtObject& o : gt.objects) {
    Region r;
    r.id = o.id + 10;
    r.polygons = o.polygons;
    s.regions.push_back(r);
  }
  for (const scenegen::GtLine& l : gt.lines) s.lines.push_back(l.segment);
  return s;
}

TEST(ScoreSegmentation, TruthScoresOneAndEmptyScoresZero) {
  const scenegen::GroundTruth gt = DrawnTruth();
  EvalOptions options;
  const MethodFrameResult r = ScoreSegmentation(gt, FromTruth(gt), true, options);
  for (const char* c : {"floor", "wall", "door", "all"}) {
    EXPECT_NEAR(r.classes.at(c).mean_iou, 1.0, 1e-9) << c;
    EXPECT_NEAR(r.classes.at(c).recall, 1.0, 1e-9) << c;
  }
  EXPECT_EQ(r.classes.at("all").objects, 3);
  EXPECT_EQ(r.classes.at("ceiling").objects, 0);
  EXPECT_TRUE(std::isnan(r.classes.at("ceiling").mean_iou));
  EXPECT_NEAR(r.lines.Recall(), 1.0, 1e-9);
  EXPECT_NEAR(r.lines.Precision(), 1.0, 1e-9);

  // One region over the whole frame: floor IoU = 3000 / 8000; the door unmatched (the
  // one region goes to the object it overlaps most).
  Segmentation one;
  one.width = 100;
  one.height = 80;
  one.regions.push_back({});
  one.regions[0].polygons = {{Rect(0, 0, 100, 80), {}}};
  const MethodFrameResult u = ScoreSegmentation(gt, one, true, options);
  EXPECT_NEAR(u.classes.at("wall").mean_iou, 4200.0 / 8000.0, 1e-9);
  EXPECT_EQ(u.classes.at("floor").mean_iou, 0.0);
  EXPECT_EQ(u.classes.at("door").mean_iou, 0.0);
  EXPECT_EQ(u.lines.Recall(), 0.0);
}

TEST(ScoreSegmentation, SmallObjectsAreExcludedAndCounted) {
  const scenegen::GroundTruth gt = DrawnTruth();
  EvalOptions options;
  options.regions.min_object_area_px2 = 1000;  // the 800 px^2 door is excluded
  const MethodFrameResult r = ScoreSegmentation(gt, FromTruth(gt), true, options);
  EXPECT_EQ(r.classes.at("door").objects, 0);
  EXPECT_EQ(r.classes.at("door").excluded_small, 1);
  EXPECT_EQ(r.classes.at("all").excluded_small, 1);
  EXPECT_EQ(r.classes.at("all").objects, 2);
}

TEST(Methods, NamesAndParams) {
  EXPECT_TRUE(IsMethodName("paper"));
  EXPECT_TRUE(IsMethodName("lines:lsd"));
  EXPECT_FALSE(IsMethodName("lines:sobel"));
  MethodParams p;
  AddMethodParam("paper:merge.max_colour_distance=30", &p);
  EXPECT_EQ(MethodParamsJson("paper", p)["merge"]["max_colour_distance"].get<double>(), 30.0);
  AddMethodParam("felzenszwalb:felzenszwalb.k=500", &p);
  EXPECT_EQ(MethodParamsJson("felzenszwalb", p)["felzenszwalb"]["k"].get<double>(), 500.0);
  EXPECT_THROW(AddMethodParam("sobel:k=1", &p), Error);
  EXPECT_THROW(AddMethodParam("paper-k", &p), Error);
  MethodParams bad;
  AddMethodParam("paper:merge.no_such_key=1", &bad);
  EXPECT_THROW(MethodParamsJson("paper", bad), Error);
}

// The grammar's order: preset, params file, --set for every method, --set method:...
TEST(Methods, ParamsApplyInGrammarOrder) {
  MethodParams p;
  p.file = {{"merge", {{"max_colour_distance", 12}}}, {"edges", {{"high_threshold", 300}}}};
  p.file_name = "params.json";
  AddMethodParam("merge.max_colour_distance=20", &p);
  AddMethodParam("lineseg:merge.max_colour_distance=25", &p);
  // Every method gets the file and the unprefixed assignment ...
  EXPECT_EQ(MethodParamsJson("paper", p)["merge"]["max_colour_distance"].get<double>(), 20.0);
  EXPECT_EQ(MethodParamsJson("paper", p)["edges"]["high_threshold"].get<double>(), 300.0);
  EXPECT_EQ(MethodParamsJson("issa", p)["edges"]["high_threshold"].get<double>(), 300.0);
  // ... and the prefixed one only its method, last.
  EXPECT_EQ(MethodParamsJson("lineseg", p)["merge"]["max_colour_distance"].get<double>(), 25.0);
  // A value may hold ':' and '.'; a method prefix is recognised before the key only.
  MethodParams q;
  AddMethodParam("lines:lsd:lsd.scale=0.5", &q);
  EXPECT_EQ(q.overrides.at("lines:lsd").front(), "lsd.scale=0.5");
  EXPECT_TRUE(q.every_method.empty());
  MethodParams bad_file;
  bad_file.file = {{"merge", {{"no_such_key", 1}}}};
  bad_file.file_name = "bad.json";
  try {
    MethodParamsJson("paper", bad_file);
    ADD_FAILURE() << "an unknown key in the params file was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
  }
}

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::path(LINESEG_BINARY_DIR) / "suite_test" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<FrameSpec> OneRandomFrame() {
  SuiteSpec suite;
  suite.random_count = 1;
  suite.random_seed = 11;
  suite.overrides = {"camera.width=160", "camera.height=120"};
  return SuiteFrames(suite);
}

// A random frame holds its recipe, not its scene (memory flat in the number of frames,
// issue 15), and makes the same scene each time: the generator's, normalized, with the
// suite's overrides in order.
TEST(Frames, RandomFramesKeepARecipeAndMakeTheirSceneAgain) {
  const std::vector<FrameSpec> frames = OneRandomFrame();
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_TRUE(frames[0].scene_json.is_null());
  ASSERT_TRUE(frames[0].random.has_value());
  const Json made = frames[0].SceneJson();
  EXPECT_EQ(made, frames[0].SceneJson());
  EXPECT_EQ(made["camera"]["width"].get<int>(), 160);
  EXPECT_EQ(made["camera"]["height"].get<int>(), 120);
  Json expected = scenegen::NormalizeSceneJson(scenegen::RandomSceneJson(11, 0), "x");
  expected["camera"]["width"] = 160;
  expected["camera"]["height"] = 120;
  EXPECT_EQ(made, scenegen::NormalizeSceneJson(expected, "x"));
  // A held scene wins over the recipe.
  FrameSpec held = frames[0];
  held.scene_json = made;
  held.scene_json["lighting"]["exposure"] = 2.0;
  EXPECT_EQ(held.SceneJson()["lighting"]["exposure"].get<double>(), 2.0);
  // A bad override fails when the suite is made, naming the field.
  SuiteSpec bad;
  bad.random_count = 2;
  bad.overrides = {"camera.width=-3"};
  EXPECT_THROW(SuiteFrames(bad), Error);
}

TEST(Frames, RenderedOnceThenReusedByTheRule) {
  const fs::path dir = TempDir("reuse");
  const std::vector<FrameSpec> frames = OneRandomFrame();
  {
    FramePreparer preparer(dir);
    const PreparedFrame first = preparer.Prepare(frames[0]);
    EXPECT_FALSE(first.reused);
    EXPECT_EQ(first.image.cols, 160);
    EXPECT_FALSE(first.gt.objects.empty());
    const PreparedFrame second = preparer.Prepare(frames[0]);
    EXPECT_TRUE(second.reused);
    EXPECT_EQ(cv::norm(first.image, second.image, cv::NORM_INF), 0.0);
  }
  // Drawn by another version of the renderer (render_version.h), or by one too old to
  // say: rendered again, and then reused.
  WriteFileAtomic(dir / frames[0].scene / "render_version.txt", "an older renderer");
  EXPECT_FALSE(FramePreparer(dir).Prepare(frames[0]).reused);
  EXPECT_TRUE(FramePreparer(dir).Prepare(frames[0]).reused);
  fs::remove(dir / frames[0].scene / "render_version.txt");
  EXPECT_FALSE(FramePreparer(dir).Prepare(frames[0]).reused);
  // Another value of one field: rendered again.
  FrameSpec brighter = frames[0];
  brighter.scene_json = brighter.SceneJson();
  brighter.scene_json["lighting"]["exposure"] = 2.0;
  EXPECT_FALSE(FramePreparer(dir).Prepare(brighter).reused);
  // Back to the original: its folder now holds the brighter frame, so it renders again.
  EXPECT_FALSE(FramePreparer(dir).Prepare(frames[0]).reused);
  // Matching scene.json but a corrupt gt.json: an error naming the file, not a re-render.
  WriteFileAtomic(dir / frames[0].scene / "gt.json", "{ broken");
  try {
    FramePreparer(dir).Prepare(frames[0]);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr((dir / frames[0].scene / "gt.json").string()));
  }
}

TEST(RunMethodOnFrame, TheManhattanFrameUsesTheRenderedCameraUnlessTheMethodSetsOne) {
  const PreparedFrame frame = FramePreparer("").Prepare(OneRandomFrame()[0]);
  const CameraIntrinsics k = FrameCamera(frame.gt);
  EXPECT_GT(k.fx, 0.0);
  EXPECT_DOUBLE_EQ(k.cx, frame.gt.K(0, 2));
  EvalOptions options;
  Segmentation s = RunMethodOnFrame("lineseg", frame.image, frame.gt, options);
  ASSERT_TRUE(s.manhattan.has_value());
  EXPECT_EQ(s.manhattan->focal_source, "given");
  EXPECT_DOUBLE_EQ(s.manhattan->K(0, 0), k.fx);
  EXPECT_DOUBLE_EQ(s.manhattan->K(1, 2), k.cy);
  // The method's own intrinsics win; --estimate-camera leaves the focal length unknown.
  options.params.file = {{"manhattan", {{"fx", 300.0}, {"fy", 300.0}}}};
  s = RunMethodOnFrame("lineseg", frame.image, frame.gt, options);
  ASSERT_TRUE(s.manhattan.has_value());
  EXPECT_DOUBLE_EQ(s.manhattan->K(0, 0), 300.0);
  options = EvalOptions{};
  options.ground_truth_camera = false;
  s = RunMethodOnFrame("lineseg", frame.image, frame.gt, options);
  ASSERT_TRUE(s.manhattan.has_value());
  EXPECT_NE(s.manhattan->focal_source, "given");
}

// The cell of a results CSV in the row of (method, class) and column `name` ("" when
// empty).
std::string CsvCell(const std::string& csv, const std::string& method, const std::string& cls,
                    const std::string& name) {
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);  // schema
  std::getline(lines, line);  // header
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream ss(l);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    if (!l.empty() && l.back() == ',') cells.push_back("");
    return cells;
  };
  const std::vector<std::string> header = split(line);
  const size_t k = std::find(header.begin(), header.end(), name) - header.begin();
  while (std::getline(lines, line)) {
    const std::vector<std::string> cells = split(line);
    if (cells.at(3) == method && cells.at(4) == cls) return cells.at(k);
  }
  ADD_FAILURE() << "no row " << method << " " << cls;
  return "";
}

TEST(EvaluateFrames, EveryMethodOnTheSameFrameAndSchemaFiles) {
  const fs::path dir = TempDir("eval");
  EvalOptions options;
  options.methods = {"paper", "issa", "felzenszwalb", "lines:lsd"};
  const SuiteResult r = EvaluateFrames(OneRandomFrame(), dir / "frames", dir, options);
  ASSERT_EQ(r.frames.size(), 1u);
  ASSERT_EQ(r.frames[0].methods.size(), 4u);
  for (const auto& [m, mr] : r.frames[0].methods) {
    EXPECT_GT(mr.n_regions, 0) << m;
    EXPECT_TRUE(fs::exists(dir / mr.segmentation_file)) << m;
  }
  EXPECT_FALSE(r.frames[0].methods.at("felzenszwalb").has_lines);
  const std::string csv = ResultsToCsv(r);
  EXPECT_EQ(csv.rfind("# schema=lineseg.results/3\nsweep,sweep_value,scene,method,class,", 0), 0u);
  // 4 methods x 5 classes rows, each with the header's number of columns.
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  std::getline(lines, line);
  const auto columns = std::count(line.begin(), line.end(), ',');
  int rows = 0;
  while (std::getline(lines, line)) {
    ++rows;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns) << line;
  }
  EXPECT_EQ(rows, 20);
  // Without --oracle the oracle columns are empty; every method classes its regions, so
  // the class rows carry their pixel intersection and union, the door row the door counts.
  for (const std::string& m : options.methods) {
    EXPECT_EQ(CsvCell(csv, m, "wall", "oracle_detected_lines"), "") << m;
    EXPECT_EQ(CsvCell(csv, m, "door", "loss_holes"), "") << m;
    EXPECT_NE(CsvCell(csv, m, "wall", "sem_union"), "") << m;
    EXPECT_GT(std::stod(CsvCell(csv, m, "floor", "sem_union")), 0.0) << m;
    EXPECT_NE(CsvCell(csv, m, "door", "door_fn"), "") << m;
    EXPECT_EQ(CsvCell(csv, m, "wall", "door_fn"), "") << m;
    EXPECT_EQ(CsvCell(csv, m, "all", "sem_union"), "") << m;
  }
  const nlohmann::json j = ResultsToJson(r);
  EXPECT_EQ(j["schema"], "lineseg.results/3");
  // Without --oracle: no oracle fields.
  EXPECT_FALSE(j["oracle"].get<bool>());
  EXPECT_FALSE(j["frames"][0]["methods"]["paper"]["classes"]["all"].contains("oracle"));
  const nlohmann::json& semantic = j["frames"][0]["methods"]["paper"]["semantic"];
  ASSERT_TRUE(semantic.is_object());
  // Every ground-truth pixel of a class is in one confusion cell of its row.
  double row = 0.0;
  for (const auto& [p, a] : semantic["confusion"]["wall"].items()) row += a.get<double>();
  EXPECT_NEAR(row, semantic["gt_area"]["wall"].get<double>(), 0.01);
  EXPECT_THAT(FormatSummaryTable(r), HasSubstr("door.F1"));
  EXPECT_TRUE(fs::exists(dir / j["frames"][0]["image"].get<std::string>()));
  EXPECT_TRUE(fs::exists(dir / j["frames"][0]["gt"].get<std::string>()));
  EXPECT_THAT(FormatSummaryTable(r), HasSubstr("lines:lsd"));
}


TEST(EvaluateFrames, OracleGivesCeilingsToFaceMethodsAndTheLossToEvery) {
  const fs::path dir = TempDir("oracle");
  EvalOptions options;
  options.methods = {"paper", "felzenszwalb", "lines:lsd"};
  options.write_segmentations = false;
  options.oracle = true;
  const SuiteResult r = EvaluateFrames(OneRandomFrame(), dir / "frames", dir, options);
  const auto& methods = r.frames.at(0).methods;
  EXPECT_TRUE(methods.at("paper").oracle->ceilings.has_value());
  EXPECT_TRUE(methods.at("lines:lsd").oracle->ceilings.has_value());
  EXPECT_FALSE(methods.at("felzenszwalb").oracle->ceilings.has_value());
  for (const auto& [m, mr] : methods) {
    ASSERT_TRUE(mr.oracle.has_value()) << m;
    // One loss per scored object, in the objects' order; its parts sum to 1 - IoU up to
    // Clipper's rounding: each operation rounds the vertices it makes to 1/1024 px, which
    // moves an area by up to about (length of the cut edges) / 2048 px^2, e.g. 1 px^2, or 5e-5
    // of the union, on a 20 000 px^2 wall cut along 2 000 px of region edges (1.1e-5 seen).
    // A part missing or counted twice is far more: 1 px^2 of the smallest scored object
    // (200 px^2) is 5e-3.
    size_t k = 0;
    for (const ObjectScore& o : mr.regions.objects) {
      if (!o.excluded.empty()) continue;
      ASSERT_LT(k, mr.oracle->loss.size()) << m;
      EXPECT_EQ(mr.oracle->loss[k].id, o.id);
      EXPECT_NEAR(mr.oracle->loss[k].shares.Sum(), 1.0 - o.matched_iou, 1e-4) << m;
      ++k;
    }
    EXPECT_EQ(k, mr.oracle->loss.size()) << m;
  }
  // The lsd ceiling is of lsd's own faces, not the paper's.
  EXPECT_NE(methods.at("paper").oracle->ceilings->n_detected_faces,
            methods.at("lines:lsd").oracle->ceilings->n_detected_faces);

  const nlohmann::json j = ResultsToJson(r);
  EXPECT_TRUE(j["oracle"].get<bool>());
  const nlohmann::json& paper_all = j["frames"][0]["methods"]["paper"]["classes"]["all"];
  EXPECT_TRUE(paper_all["oracle"]["gt_lines"].is_number());
  EXPECT_TRUE(paper_all["loss"]["spill"].is_number());
  const nlohmann::json& felz = j["frames"][0]["methods"]["felzenszwalb"];
  EXPECT_TRUE(felz["classes"]["all"]["oracle"].is_null());
  EXPECT_TRUE(felz["oracle_faces"].is_null());
  EXPECT_TRUE(felz["classes"]["all"]["loss"]["holes"].is_number());

  const std::string csv = ResultsToCsv(r);
  EXPECT_NE(CsvCell(csv, "paper", "all", "oracle_kept_faces"), "");
  EXPECT_EQ(CsvCell(csv, "felzenszwalb", "all", "oracle_kept_faces"), "");
  EXPECT_NE(CsvCell(csv, "felzenszwalb", "all", "loss_fragments"), "");
  EXPECT_EQ(CsvCell(csv, "paper", "ceiling", "loss_holes") == "",
            methods.at("paper").classes.at("ceiling").objects == 0)
      << "the loss of a class without objects is empty";
}

}  // namespace
}  // namespace lineseg::eval
