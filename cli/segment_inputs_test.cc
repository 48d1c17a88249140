// `lineseg segment` on folders, @lists and mixed inputs (output names, cli/image_inputs.h),
// its views (--overlay, --labels, --format geojson) and the option grammar
// (cli/option_grammar.h). Runs the built executable.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include <nlohmann/json.hpp>

#include "core/file_io.h"
#include "core/image_io.h"
#include "core/polygon_ops.h"
#include "segmenter/pipeline/segmentation_io.h"

namespace lineseg {
namespace {

namespace fs = std::filesystem;

const fs::path kLineseg = fs::path(LINESEG_BINARY_DIR) / "lineseg";

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::path(LINESEG_BINARY_DIR) / "test_tmp" / "cli_inputs" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

struct RunResult {
  int status = -1;
  std::string out, err;
};

// `lineseg <verb> <args>` with stdout and stderr captured.
RunResult Lineseg(const std::string& verb, const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = kLineseg.string() + " " + verb + " " + args + " >" + out.string() +
                          " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = fs::exists(out) ? ReadFile(out) : "";
  r.err = fs::exists(err) ? ReadFile(err) : "";
  return r;
}

// A wall with a door, shifted by `shift` px, with sensor noise.
cv::Mat DoorImage(int shift = 0) {
  cv::Mat bgr(120, 160, CV_8UC3, cv::Scalar(160, 175, 190));
  bgr(cv::Rect(50 + 4 * shift, 30, 40, 90)).setTo(cv::Scalar(50, 60, 120));
  cv::Mat noise(bgr.size(), CV_16SC3);
  cv::RNG rng(8 + shift);
  rng.fill(noise, cv::RNG::NORMAL, 0, 2.0);
  cv::Mat out;
  cv::add(bgr, noise, out, cv::noArray(), CV_8UC3);
  return out;
}

// The renderer's frame layout: NAME/image.png, ids.png, gt.json.
void WriteFrame(const fs::path& dir, int shift) {
  WriteImage(dir / "image.png", DoorImage(shift));
  WriteImage(dir / "ids.png", cv::Mat(120, 160, CV_16U, cv::Scalar(1)));
  WriteFileAtomic(dir / "gt.json", "{}");
}

TEST(SegmentInputs, FrameFoldersKeepTheirNameAndSkipIds) {
  const fs::path dir = TempDir("frames");
  WriteFrame(dir / "frames" / "b_corridor", 1);
  WriteFrame(dir / "frames" / "a_corridor", 0);
  const RunResult r = Lineseg("segment", (dir / "frames").string() + " --out " + (dir / "out").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "a_corridor" / "image.json"));
  EXPECT_TRUE(fs::exists(dir / "out" / "b_corridor" / "image.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "image.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "a_corridor" / "ids.json"));
  // Sorted order: a before b, each once.
  const size_t a = r.out.find("a_corridor/image.png:"), b = r.out.find("b_corridor/image.png:");
  ASSERT_NE(a, std::string::npos) << r.out;
  ASSERT_NE(b, std::string::npos) << r.out;
  EXPECT_LT(a, b);
  EXPECT_EQ(r.out.find("a_corridor/image.png:", a + 1), std::string::npos);
}

TEST(SegmentInputs, MixedFilesFoldersAndListsUnderTheCommonRoot) {
  const fs::path dir = TempDir("mixed");
  const fs::path in = dir / "in";
  WriteImage(in / "photos" / "x.jpg", DoorImage(0));
  WriteImage(in / "photos" / "sub" / "Y.PNG", DoorImage(1));
  WriteFileAtomic(in / "photos" / "notes.txt", "not an image\n");
  WriteFrame(in / "frames" / "f1", 2);
  // A list: relative paths from its own folder, comments and blank lines skipped, and a
  // file that the folder also holds (segmented once).
  WriteFileAtomic(in / "lists" / "some.txt", "# my photos\n../photos\n\n  ../frames/f1/image.png  \n../photos/x.jpg\n");
  const RunResult r = Lineseg("segment", "@" + (in / "lists" / "some.txt").string() + " --out " +
                                       (dir / "out").string(),
                        dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "photos" / "x.json"));
  EXPECT_TRUE(fs::exists(dir / "out" / "photos" / "sub" / "Y.json"));
  EXPECT_TRUE(fs::exists(dir / "out" / "frames" / "f1" / "image.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "photos" / "notes.json"));
  int lines = 0;
  for (char c : r.out) lines += c == '\n';
  EXPECT_EQ(lines, 3) << r.out;
}

TEST(SegmentInputs, SameStemKeepsTheExtensionAndOutputFolderIsSkipped) {
  const fs::path dir = TempDir("stems");
  WriteImage(dir / "in" / "p.png", DoorImage(0));
  WriteImage(dir / "in" / "p.tif", DoorImage(1));
  WriteImage(dir / "in" / "q.png", DoorImage(2));
  const std::string args = (dir / "in").string() + " --out " + (dir / "in" / "seg").string() + " --overlay";
  ASSERT_EQ(Lineseg("segment", args, dir).status, 0);
  EXPECT_TRUE(fs::exists(dir / "in" / "seg" / "p.png.json"));
  EXPECT_TRUE(fs::exists(dir / "in" / "seg" / "p.tif.json"));
  EXPECT_TRUE(fs::exists(dir / "in" / "seg" / "q.json"));
  // Again: the overlays written into the output folder below the input are not inputs.
  const RunResult again = Lineseg("segment", args, dir);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(again.out.find("overlay"), std::string::npos) << again.out;
}

TEST(SegmentInputs, FolderWithoutImagesAndMissingListAreNamed) {
  const fs::path dir = TempDir("empty");
  fs::create_directories(dir / "nothing");
  WriteFileAtomic(dir / "nothing" / "a.txt", "x");
  WriteImage(dir / "good.png", DoorImage());
  // One failure of the batch: the image beside it is still segmented.
  RunResult r = Lineseg("segment", (dir / "nothing").string() + " " + (dir / "good.png").string() +
                                       " --out " + (dir / "out").string(),
                        dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("nothing: found a folder without image files"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 of 2 images failed"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "good.json"));
  r = Lineseg("segment", "@" + (dir / "no-list.txt").string() + " --out " + (dir / "out").string(), dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no-list.txt"), std::string::npos) << r.err;
}

// The label image holds id + 1 exactly where each region's polygons cover pixel centres;
// the GeoJSON has one Polygon per region polygon; the overlay has the input's size.
TEST(SegmentOutputs, LabelsGeoJsonAndOverlayMatchTheRegions) {
  const fs::path dir = TempDir("views");
  WriteImage(dir / "door.png", DoorImage());
  const RunResult r = Lineseg("segment", (dir / "door.png").string() + " --out " + (dir / "out").string() +
                                       " --method paper --overlay --labels --format json,geojson",
                        dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const Segmentation s = ReadSegmentation(dir / "out" / "door.json");
  ASSERT_GE(s.regions.size(), 2u);
  const cv::Mat labels = cv::imread((dir / "out" / "door.labels.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(labels.type(), CV_16UC1);
  ASSERT_EQ(labels.size(), cv::Size(160, 120));
  int covered = 0;
  for (const Region& region : s.regions) {
    cv::Mat mine(120, 160, CV_32S, cv::Scalar(0));
    RasterizeMultiPolygon(region.polygons, 1, &mine);
    cv::Mat in_labels = labels == (region.id + 1);
    cv::Mat in_polygons = mine == 1;
    EXPECT_EQ(cv::countNonZero(in_labels != in_polygons), 0) << "region " << region.id;
    EXPECT_GT(cv::countNonZero(in_labels), 0) << "region " << region.id;
    covered += cv::countNonZero(in_labels);
  }
  EXPECT_EQ(covered + cv::countNonZero(labels == 0), 160 * 120);
  double max_label = 0;
  cv::minMaxLoc(labels, nullptr, &max_label);
  EXPECT_EQ(static_cast<size_t>(max_label), s.regions.size());

  const nlohmann::json g = nlohmann::json::parse(ReadFile(dir / "out" / "door.geojson"));
  EXPECT_EQ(g.at("type"), "FeatureCollection");
  EXPECT_NE(g.at("coordinate_system").get<std::string>().find("y down"), std::string::npos);
  size_t polygons = 0;
  for (const Region& region : s.regions) polygons += region.polygons.size();
  ASSERT_EQ(g.at("features").size(), polygons);
  for (const nlohmann::json& f : g["features"]) {
    EXPECT_EQ(f["geometry"]["type"], "Polygon");
    const nlohmann::json& outer = f["geometry"]["coordinates"][0];
    EXPECT_EQ(outer.front(), outer.back());
    const int id = f["properties"]["id"];
    ASSERT_LT(id, static_cast<int>(s.regions.size()));
    EXPECT_NEAR(f["properties"]["area"].get<double>(), s.regions[id].area, 1e-2);
    EXPECT_TRUE(f["properties"].contains("class"));
    EXPECT_TRUE(f["properties"].contains("mean_yuv"));
  }

  const cv::Mat overlay = cv::imread((dir / "out" / "door.overlay.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(overlay.size(), cv::Size(160, 120));
  EXPECT_EQ(overlay.channels(), 3);

  // --format geojson alone: no JSON.
  ASSERT_EQ(Lineseg("segment", (dir / "door.png").string() + " --out " + (dir / "geo").string() +
                                   " --format geojson",
                    dir)
                .status,
            0);
  EXPECT_TRUE(fs::exists(dir / "geo" / "door.geojson"));
  EXPECT_FALSE(fs::exists(dir / "geo" / "door.json"));
  const RunResult bad = Lineseg("segment", (dir / "door.png").string() + " --out " + (dir / "bad").string() +
                                         " --format shapefile",
                          dir);
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("'shapefile' is not one of json, geojson"), std::string::npos) << bad.err;
}

TEST(OptionGrammar, SetWithMethodPrefixAndParamsFile) {
  const fs::path dir = TempDir("grammar");
  WriteImage(dir / "door.png", DoorImage());
  const std::string image = (dir / "door.png").string();
  // A prefix naming the method that runs applies; another is refused by name.
  RunResult r = Lineseg("segment", image + " --out " + (dir / "a").string() +
                                 " --method paper --set paper:merge.max_colour_distance=17",
                  dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(ReadSegmentation(dir / "a" / "door.json").params["merge"]["max_colour_distance"], 17.0);
  r = Lineseg("segment", image + " --out " + (dir / "b").string() + " --set issa:merge.max_colour_distance=17", dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("does not run method issa"), std::string::npos) << r.err;
  // --params then --set: the later wins.
  WriteFileAtomic(dir / "p.json", R"({"merge": {"max_colour_distance": 11}})");
  r = Lineseg("segment", image + " --out " + (dir / "c").string() + " --params " +
                             (dir / "p.json").string() + " --set merge.max_colour_distance=13",
              dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(ReadSegmentation(dir / "c" / "door.json").params["merge"]["max_colour_distance"], 13.0);
  // --list-params on every verb that runs methods, from the one table.
  for (const char* verb : {"segment", "eval", "bench", "report"}) {
    r = Lineseg(verb, "--list-params", dir);
    EXPECT_EQ(r.status, 0) << verb << ": " << r.err;
    EXPECT_NE(r.out.find("merge.max_colour_distance"), std::string::npos) << verb;
    EXPECT_NE(r.out.find("felzenszwalb.k"), std::string::npos) << verb;
  }
}

}  // namespace
}  // namespace lineseg
