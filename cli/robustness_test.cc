// Hostile input to every verb (issue 16, "Found"): each case ran into a crash, an internal
// error, a silent wrong answer or a half-written file before. Runs the built executable.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <string>

#include "core/file_io.h"
#include "core/image_io.h"
#include "core/json_io.h"
#include "scenegen/groundtruth/gt_io.h"
#include "segmenter/pipeline/segmentation_io.h"

namespace lineseg {
namespace {

namespace fs = std::filesystem;

const fs::path kLineseg = fs::path(LINESEG_BINARY_DIR) / "lineseg";
const fs::path kScenes = fs::path(LINESEG_SOURCE_DIR) / "scenes";

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::path(LINESEG_BINARY_DIR) / "test_tmp" / "cli_robustness" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

struct Outcome {
  int status = -1;  // exit status; -1 when killed by a signal (a crash)
  std::string err;
};

// Runs `lineseg <args>` through /bin/sh (`prefix` goes before it, e.g. a ulimit).
Outcome Lineseg(const std::string& args, const fs::path& dir, const std::string& prefix = "") {
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = prefix + kLineseg.string() + " " + args + " >/dev/null 2>" + err.string();
  const int status = std::system(cmd.c_str());
  Outcome r;
  r.err = fs::exists(err) ? ReadFile(err) : "";
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

cv::Mat Wall(int width, int height) {
  cv::Mat bgr(height, width, CV_8UC3, cv::Scalar(160, 175, 190));
  if (width > 40 && height > 40) {
    bgr(cv::Rect(width / 3, height / 4, width / 4, height * 3 / 4)).setTo(cv::Scalar(50, 60, 120));
  }
  return bgr;
}

// Files left in `dir` (recursively) whose name says they are a writer's temporary.
int Temporaries(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    n += e.path().filename().string().find(".tmp-") != std::string::npos;
  return n;
}

TEST(Robustness, DeeplyNestedJsonIsRefusedByDepthNotByACrash) {
  const fs::path dir = TempDir("deep");
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  WriteFileAtomic(dir / "scene.json", "{\"geometry\": " + deep + "}");
  WriteFileAtomic(dir / "params.json", "{\"merge\": " + deep + "}");
  WriteImage(dir / "wall.png", Wall(64, 48));

  Outcome r = Lineseg("render " + (dir / "scene.json").string() + " --out " + (dir / "out").string(),
                  dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("scene.json: JSON nested deeper than 100 levels at geometry[0][0]"),
            std::string::npos)
      << r.err.substr(0, 500);
  EXPECT_LT(r.err.size(), 600u);  // an excerpt, never the whole value

  r = Lineseg("segment " + (dir / "wall.png").string() + " --out " + (dir / "seg").string() +
                  " --params " + (dir / "params.json").string(),
              dir);
  EXPECT_EQ(r.status, 1) << r.err.substr(0, 500);
  EXPECT_NE(r.err.find("params.json: JSON nested deeper than 100 levels at merge"),
            std::string::npos)
      << r.err.substr(0, 500);
  EXPECT_LT(r.err.size(), 600u);

  // A --set value: the same limit, named by the option.
  r = Lineseg("segment " + (dir / "wall.png").string() + " --out " + (dir / "seg").string() +
                  " --set merge.max_colour_distance=" + std::string(50000, '['),
              dir);
  EXPECT_EQ(r.status, 1) << r.err.substr(0, 500);
  EXPECT_LT(r.err.size(), 600u);
}

TEST(Robustness, ANumberBeyondADoubleNamesTheFileAndTheField) {
  const fs::path dir = TempDir("overflow");
  WriteFileAtomic(dir / "scene.json", R"({"lighting": {"exposure": 1e309}})");
  WriteFileAtomic(dir / "params.json", R"({"merge": {"max_colour_distance": -1e309}})");
  WriteImage(dir / "wall.png", Wall(64, 48));
  Outcome r = Lineseg("render " + (dir / "scene.json").string() + " --out " + (dir / "out").string(),
                  dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("scene.json: lighting.exposure = 1e309 is beyond the range of a double"),
            std::string::npos)
      << r.err;
  r = Lineseg("segment " + (dir / "wall.png").string() + " --out " + (dir / "seg").string() +
                  " --params " + (dir / "params.json").string(),
              dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("params.json: merge.max_colour_distance = -1e309 is beyond"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
}

// A gt.json and a segmentation of a 40 x 30 image: one square object, one square region.
void WriteFrame(const fs::path& dir) {
  scenegen::GroundTruth gt;
  gt.width = 40;
  gt.height = 30;
  scenegen::GtObject o;
  o.id = 1;
  o.object_class = scenegen::ObjectClass::kWall;
  o.polygons = {Polygon{{Vec2(-0.5, -0.5), Vec2(39.5, -0.5), Vec2(39.5, 29.5), Vec2(-0.5, 29.5)}, {}}};
  o.area = 1200;
  gt.objects.push_back(o);
  scenegen::WriteGroundTruth(dir / "gt.json", gt);
  Segmentation s;
  s.width = 40;
  s.height = 30;
  s.method = "felzenszwalb";
  Region region;
  region.polygons = o.polygons;
  region.area = 1200;
  s.regions.push_back(region);
  WriteSegmentation(dir / "seg.json", s);
}

TEST(Robustness, EvalFrameRefusesMalformedPolygonsAndHugeCoordinates) {
  const fs::path dir = TempDir("frame");
  WriteFrame(dir);
  const std::string args = "eval frame --gt " + (dir / "gt.json").string() + " --segmentation ";
  Outcome r = Lineseg(args + (dir / "seg.json").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;

  Json seg = ReadJsonFile(dir / "seg.json");
  Json bow = seg;  // a bow tie: its edges 1 and 3 cross
  bow["regions"][0]["polygons"][0][0] = Json::parse("[[0,0],[10,0],[0,10],[10,10],[0,0]]");
  WriteJsonFile(dir / "bow.json", bow);
  r = Lineseg(args + (dir / "bow.json").string(), dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("bow.json: regions[0].polygons[0][0] is not a polygon ring: edges 1 and "
                       "3 cross"),
            std::string::npos)
      << r.err;

  Json flat = seg;  // zero area
  flat["regions"][0]["polygons"][0][0] = Json::parse("[[0,0],[5,5],[10,10],[0,0]]");
  WriteJsonFile(dir / "flat.json", flat);
  r = Lineseg(args + (dir / "flat.json").string(), dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("zero area"), std::string::npos) << r.err;

  Json huge = seg;
  huge["regions"][0]["polygons"][0][0][1] = Json::parse("[1e300, 0]");
  WriteJsonFile(dir / "huge.json", huge);
  r = Lineseg(args + (dir / "huge.json").string(), dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("huge.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("coordinate 1e+300 is outside"), std::string::npos) << r.err;

  Json over = ReadJsonFile(dir / "gt.json");
  over["objects"][0]["area"] = "AREA";
  std::string text = over.dump();
  text.replace(text.find("\"AREA\""), 6, "1e999");
  WriteFileAtomic(dir / "over.json", text);
  r = Lineseg("eval frame --gt " + (dir / "over.json").string() + " --segmentation " +
                  (dir / "seg.json").string(),
              dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("over.json: objects[0].area = 1e999 is beyond the range of a double"),
            std::string::npos)
      << r.err;
}

TEST(Robustness, OneBadImageNeverStopsTheBatch) {
  const fs::path dir = TempDir("batch");
  WriteImage(dir / "good.png", Wall(96, 72));
  WriteImage(dir / "thin.png", Wall(5, 60));   // fld asserted on 5 px or less
  WriteImage(dir / "tiny.png", Wall(3, 3));
  fs::create_directories(dir / "folder.png");
  WriteImage(dir / "full.jpg", Wall(96, 72));
  const std::string jpeg = ReadFile(dir / "full.jpg");
  WriteFileAtomic(dir / "half.jpg", jpeg.substr(0, jpeg.size() / 2));
  WriteImage(dir / "later.png", Wall(80, 60));
  std::string inputs;
  for (const char* f : {"good.png", "thin.png", "tiny.png", "folder.png", "half.jpg", "later.png"})
    inputs += (dir / f).string() + " ";
  const Outcome r = Lineseg("segment " + inputs + "--method paper --lines fld --out " + (dir / "out").string(), dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("folder.png"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("found a folder"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("half.jpg"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("of 6 images failed"), std::string::npos) << r.err;
  // The good images before and after the bad ones are complete and valid.
  for (const char* stem : {"good", "later"}) {
    const Segmentation s = ReadSegmentation(dir / "out" / (std::string(stem) + ".json"));
    EXPECT_GE(s.regions.size(), 1u) << stem;
  }
  EXPECT_FALSE(fs::exists(dir / "out" / "half.json"));
  EXPECT_EQ(Temporaries(dir / "out"), 0);
}

TEST(Robustness, EvalLinesGoesOnPastAnImageADetectorCannotTake) {
  const fs::path dir = TempDir("lines");
  WriteImage(dir / "a.png", Wall(96, 72));
  WriteImage(dir / "b.png", Wall(4, 40));
  WriteImage(dir / "c.png", Wall(96, 72));
  for (const char* n : {"a", "b", "c"}) WriteFileAtomic(dir / (std::string(n) + ".lines"), "1 1 3 30\n");
  const Outcome r = Lineseg("eval lines --dataset " + dir.string() + " --lines fld,lsd --out " +
                            (dir / "out").string(),
                        dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("b.png"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 of 3 images failed"), std::string::npos) << r.err;
  const Json j = ReadJsonFile(dir / "out" / "lines_results.json");
  EXPECT_EQ(j["images"], 2);
  ASSERT_EQ(j["failed"].size(), 1u);
  EXPECT_NE(j["failed"][0].get<std::string>().find("b.png"), std::string::npos);
}

TEST(Robustness, AFullDiskLeavesNoTruncatedOrEmptyFileUnderItsFinalName) {
  const fs::path dir = TempDir("full");
  WriteImage(dir / "door.png", Wall(160, 120));
  // A file size limit of 2 KB (SIGXFSZ ignored, so write(2) fails with EFBIG as on a full
  // disk): the panels and the JSON cannot be written.
  const Outcome r = Lineseg("segment " + (dir / "door.png").string() + " --stages --out " +
                            (dir / "out").string(),
                        dir, "trap '' XFSZ; ulimit -f 4; ");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write"), std::string::npos) << r.err;
  // Panels that fitted may stay (the JSON, written last, marks an image complete); any file
  // under a final name is whole.
  EXPECT_FALSE(fs::exists(dir / "out" / "door.json"));
  EXPECT_EQ(Temporaries(dir / "out"), 0);
  for (const auto& e : fs::directory_iterator(dir / "out")) {
    EXPECT_EQ(e.path().extension(), ".png") << e.path();
    EXPECT_EQ(ReadImage(e.path()).size(), cv::Size(160, 120)) << e.path();
  }
}

TEST(Robustness, OutputPathsAreCheckedBeforeAnyWork) {
  const fs::path dir = TempDir("paths");
  WriteImage(dir / "wall.png", Wall(64, 48));
  WriteFileAtomic(dir / "file", "x");
  // eval --frames naming a file: refused, and no empty output folder is left.
  Outcome r = Lineseg("eval --suite " + kScenes.string() + " --methods paper --out " +
                      (dir / "eval").string() + " --frames " + (dir / "file").string(),
                  dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("file exists and is not a folder"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "eval"));
  // bench --out naming a folder: refused before the run.
  fs::create_directories(dir / "bench.json");
  r = Lineseg("bench " + (dir / "wall.png").string() + " --runs 1 --out " +
                  (dir / "bench.json").string(),
              dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("bench.json: a folder of that name is in the way"), std::string::npos)
      << r.err;
  // A folder where segment's output JSON goes: named, no "Success".
  fs::create_directories(dir / "seg" / "wall.json");
  r = Lineseg("segment " + (dir / "wall.png").string() + " --out " + (dir / "seg").string(), dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("wall.json: a folder of that name is in the way"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("Success"), std::string::npos) << r.err;
  // An empty --out.
  r = Lineseg("segment " + (dir / "wall.png").string() + " --out ''", dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("--out '': the output folder name is empty"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("wall.json"));
}

TEST(Robustness, SeedsOutsideSixtyFourBitsAreRefused) {
  const fs::path dir = TempDir("seed");
  for (const char* seed : {"-1", "18446744073709551616", "1e3", "12x"}) {
    const Outcome r = Lineseg(std::string("render --random 1 --seed ") + seed + " --out " +
                              (dir / "out").string(),
                          dir);
    EXPECT_EQ(r.status, 1) << seed << ": " << r.err;
    EXPECT_NE(r.err.find("a seed is a whole number in 0..18446744073709551615"),
              std::string::npos)
        << seed << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A PNG header claiming 20000 x 20000 pixels and no data (refused from the header).
std::string HugePngHeader() {
  const unsigned char png[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48,
      0x44, 0x52, 0x00, 0x00, 0x4e, 0x20, 0x00, 0x00, 0x4e, 0x20, 0x08, 0x00, 0x00, 0x00,
      0x00, 0xc6, 0x1b, 0x19, 0xe5, 0x00, 0x00, 0x00, 0x08, 0x49, 0x44, 0x41, 0x54, 0x78,
      0x9c, 0x03, 0x00, 0x00, 0x00, 0x00, 0x01, 0x48, 0x06, 0x89, 0xd2, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae,
      0x42, 0x60, 0x82};
  return std::string(reinterpret_cast<const char*>(png), sizeof(png));
}

// Writes `copies` of each kind of input into `dir`; returns the paths, each with whether it
// is a good image.
std::vector<std::pair<std::string, bool>> MixedBatch(const fs::path& dir, int copies) {
  std::vector<std::pair<std::string, bool>> names;
  cv::Mat grey16;
  cv::cvtColor(Wall(90, 70), grey16, cv::COLOR_BGR2GRAY);
  grey16.convertTo(grey16, CV_16U, 257.0);
  cv::Mat rgba;
  cv::cvtColor(Wall(80, 64), rgba, cv::COLOR_BGR2BGRA);
  WriteImage(dir / "full.jpg", Wall(96, 72));
  const std::string jpeg = ReadFile(dir / "full.jpg");
  for (int i = 0; i < copies; ++i) {
    const std::string n = std::to_string(i);
    auto add = [&](const std::string& name, bool ok) { names.emplace_back((dir / name).string(), ok); };
    WriteImage(dir / ("good" + n + ".png"), Wall(96 + i % 7, 72 + i % 5)), add("good" + n + ".png", true);
    WriteImage(dir / ("grey16_" + n + ".tif"), grey16), add("grey16_" + n + ".tif", true);
    WriteImage(dir / ("rgba" + n + ".png"), rgba), add("rgba" + n + ".png", true);
    WriteImage(dir / ("dot" + n + ".png"), Wall(1, 1)), add("dot" + n + ".png", true);
    WriteFileAtomic(dir / ("text" + n + ".png"), "not an image\n"), add("text" + n + ".png", false);
    WriteFileAtomic(dir / ("empty" + n + ".jpg"), ""), add("empty" + n + ".jpg", false);
    WriteFileAtomic(dir / ("cut" + n + ".jpg"), jpeg.substr(0, jpeg.size() / 2)),
        add("cut" + n + ".jpg", false);
    WriteFileAtomic(dir / ("huge" + n + ".png"), HugePngHeader()), add("huge" + n + ".png", false);
  }
  return names;
}

// The peak resident size of the largest child process so far [KiB].
long PeakChildKiB() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  return usage.ru_maxrss;
}

TEST(Robustness, AMixedBatchWritesEveryGoodOutputNamesEveryBadOneAndKeepsMemoryFlat) {
  long peak[2] = {0, 0};
  const int copies[2] = {3, 12};
  for (int k = 0; k < 2; ++k) {
    const fs::path dir = TempDir("load" + std::to_string(k));
    const std::vector<std::pair<std::string, bool>> names = MixedBatch(dir, copies[k]);
    std::string inputs;
    int bad = 0;
    for (const auto& [n, good] : names) {
      inputs += n + " ";
      bad += !good;
    }
    const Outcome r = Lineseg("segment " + inputs + "--out " + (dir / "out").string(), dir);
    peak[k] = PeakChildKiB();
    EXPECT_EQ(r.status, 1) << r.err.substr(0, 2000);
    EXPECT_NE(r.err.find(std::to_string(bad) + " of " + std::to_string(names.size()) +
                         " images failed"),
              std::string::npos)
        << r.err.substr(0, 2000);
    for (const auto& [n, good] : names) {
      const fs::path json = dir / "out" / (fs::path(n).stem().string() + ".json");
      if (good) {
        const Segmentation s = ReadSegmentation(json);  // complete and valid
        const cv::Mat image = ReadImage(n);
        EXPECT_EQ(s.width, image.cols) << n;
        EXPECT_EQ(s.height, image.rows) << n;
        EXPECT_GE(s.regions.size(), 1u) << n;
      } else {
        EXPECT_FALSE(fs::exists(json)) << n;
        EXPECT_NE(r.err.find(fs::path(n).filename().string()), std::string::npos) << n;
      }
    }
    EXPECT_EQ(Temporaries(dir / "out"), 0);
  }
  // Four times the images, about the same peak memory (not 4x): nothing accumulates per image.
  EXPECT_LT(peak[1], peak[0] * 1.5 + 20000) << peak[0] << " KiB vs " << peak[1] << " KiB";
}

TEST(Robustness, ARunKilledAtAnyMomentLeavesNoPartialFileUnderItsFinalName) {
  const fs::path dir = TempDir("killed");
  std::vector<std::string> args = {kLineseg.string(), "segment", "--stages", "--out",
                                   (dir / "out").string()};
  for (int i = 0; i < 12; ++i) {
    WriteImage(dir / ("w" + std::to_string(i) + ".png"), Wall(200 + 8 * i, 150));
    args.push_back((dir / ("w" + std::to_string(i) + ".png")).string());
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  for (const int delay_ms : {30, 90, 170, 260, 400}) {
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      if (!freopen("/dev/null", "w", stdout)) _exit(126);
      execv(argv[0], argv.data());
      _exit(127);
    }
    usleep(delay_ms * 1000);
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    if (!fs::exists(dir / "out")) continue;
    for (const auto& e : fs::directory_iterator(dir / "out")) {
      const std::string name = e.path().filename().string();
      if (name.find(".tmp-") != std::string::npos) continue;  // never a final name
      if (e.path().extension() == ".json") {
        EXPECT_NO_THROW(ReadSegmentation(e.path())) << name << " after " << delay_ms << " ms";
      } else {
        EXPECT_NO_THROW(ReadImage(e.path())) << name << " after " << delay_ms << " ms";
      }
    }
  }
}

}  // namespace
}  // namespace lineseg
