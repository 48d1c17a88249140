// End-to-end tests of `lineseg segment`: runs the built executable on files written here.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/file_io.h"
#include "core/image_io.h"
#include "segmenter/pipeline/segmentation_io.h"

namespace lineseg {
namespace {

namespace fs = std::filesystem;

const fs::path kLineseg = fs::path(LINESEG_BINARY_DIR) / "lineseg";

fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::path(LINESEG_BINARY_DIR) / "test_tmp" / "cli_segment" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Runs lineseg with `args`; returns the exit status and fills *stderr_text.
int RunLineseg(const std::string& args, const fs::path& dir, std::string* stderr_text) {
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = kLineseg.string() + " segment " + args + " >/dev/null 2>" + err.string();
  const int status = std::system(cmd.c_str());
  *stderr_text = fs::exists(err) ? ReadFile(err) : "";
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A wall (BGR) with a door touching the floor, and sensor noise.
cv::Mat DoorImage() {
  cv::Mat bgr(120, 160, CV_8UC3, cv::Scalar(160, 175, 190));
  bgr(cv::Rect(60, 30, 40, 90)).setTo(cv::Scalar(50, 60, 120));
  cv::Mat noise(bgr.size(), CV_16SC3);
  cv::RNG rng(8);
  rng.fill(noise, cv::RNG::NORMAL, 0, 2.0);
  cv::Mat out;
  cv::add(bgr, noise, out, cv::noArray(), CV_8UC3);
  return out;
}

TEST(SegmentCommand, WritesJsonAndPanelsForColourAndSixteenBitGreyImages) {
  const fs::path dir = TempDir("good");
  WriteImage(dir / "door.png", DoorImage());
  cv::Mat grey16;
  cv::cvtColor(DoorImage(), grey16, cv::COLOR_BGR2GRAY);
  grey16.convertTo(grey16, CV_16U, 257.0);
  WriteImage(dir / "door16.tif", grey16);
  std::string err;
  ASSERT_EQ(RunLineseg((dir / "door.png").string() + " " + (dir / "door16.tif").string() + " --out " +
                    (dir / "out").string() + " --stages",
                dir, &err),
            0)
      << err;
  for (const char* stem : {"door", "door16"}) {
    const Segmentation s = ReadSegmentation(dir / "out" / (std::string(stem) + ".json"));
    EXPECT_EQ(s.width, 160);
    EXPECT_EQ(s.height, 120);
    EXPECT_GE(s.regions.size(), 2u) << stem;  // at least the wall and the door
    EXPECT_GE(s.lines.size(), 3u) << stem;    // the door's three sides
    EXPECT_TRUE(s.params.contains("homogeneity"));
  }
  for (const char* panel : {"edges", "chains", "lines", "intersections", "faces", "objects"}) {
    EXPECT_TRUE(fs::exists(dir / "out" / (std::string("door.") + panel + ".png"))) << panel;
  }
}

TEST(SegmentCommand, BatchKeepsGoingPastBadFilesAndFails) {
  const fs::path dir = TempDir("batch");
  WriteImage(dir / "good.png", DoorImage());
  WriteFileAtomic(dir / "text.png", "this is not an image\n");
  WriteFileAtomic(dir / "empty.jpg", "");
  std::string err;
  const int status = RunLineseg((dir / "missing.png").string() + " " + (dir / "text.png").string() +
                             " " + (dir / "empty.jpg").string() + " " +
                             (dir / "good.png").string() + " --out " + (dir / "out").string(),
                         dir, &err);
  EXPECT_NE(status, 0);
  EXPECT_NE(err.find("missing.png"), std::string::npos) << err;
  EXPECT_NE(err.find("text.png"), std::string::npos) << err;
  EXPECT_NE(err.find("empty.jpg"), std::string::npos) << err;
  EXPECT_NE(err.find("3 of 4 images failed"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(dir / "out" / "good.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "text.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "missing.json"));
}

TEST(SegmentCommand, RefusesBadOptionsAndUnwritableOutputByName) {
  const fs::path dir = TempDir("options");
  WriteImage(dir / "good.png", DoorImage());
  const std::string image = (dir / "good.png").string();
  std::string err;
  EXPECT_NE(RunLineseg(image + " --out " + (dir / "o1").string() + " --set merge.max_color_distance=3",
                dir, &err),
            0);
  EXPECT_NE(err.find("merge.max_color_distance"), std::string::npos) << err;

  WriteFileAtomic(dir / "params.json", R"({"homogeneity": {"min_pixels": 0}})");
  EXPECT_NE(RunLineseg(image + " --out " + (dir / "o2").string() + " --params " +
                    (dir / "params.json").string(),
                dir, &err),
            0);
  EXPECT_NE(err.find("homogeneity.min_pixels"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "o2" / "good.json"));

  // The output folder below a regular file cannot be created.
  EXPECT_NE(RunLineseg(image + " --out " + (dir / "good.png" / "sub").string(), dir, &err), 0);
  EXPECT_NE(err.find("sub"), std::string::npos) << err;
}


// The segmentation JSON without its timing (which differs from run to run).
nlohmann::json WithoutTiming(const fs::path& file) {
  nlohmann::json j = nlohmann::json::parse(ReadFile(file));
  j.erase("timing_ms");
  return j;
}

// Distinct images: the door shifted, so every output differs.
cv::Mat ShiftedDoor(int shift) {
  cv::Mat bgr = DoorImage();
  bgr(cv::Rect(10 + 5 * shift, 5, 30, 40)).setTo(cv::Scalar(90 + 10 * shift, 140, 60));
  return bgr;
}

TEST(SegmentCommand, JobsGiveTheOutputsOfOneJob) {
  const fs::path dir = TempDir("jobs");
  std::string images;
  for (int i = 0; i < 6; ++i) {
    const fs::path p = dir / ("door" + std::to_string(i) + ".png");
    WriteImage(p, ShiftedDoor(i));
    images += p.string() + " ";
  }
  std::string err;
  ASSERT_EQ(RunLineseg(images + "--out " + (dir / "one").string() + " --jobs 1", dir, &err), 0)
      << err;
  ASSERT_EQ(RunLineseg(images + "--out " + (dir / "three").string() + " --jobs 3", dir, &err), 0)
      << err;
  for (int i = 0; i < 6; ++i) {
    const std::string name = "door" + std::to_string(i) + ".json";
    EXPECT_EQ(WithoutTiming(dir / "one" / name), WithoutTiming(dir / "three" / name)) << name;
  }
  // Different images give different outputs (the comparison could fail).
  EXPECT_NE(WithoutTiming(dir / "one" / "door0.json"), WithoutTiming(dir / "one" / "door1.json"));
}

// A segmentation of a downscaled copy, mapped back: the input's size, and regions covering
// the input image (their areas sum to width x height, not to the processed image's).
void ExpectInInputCoordinates(const Segmentation& s, int width, int height) {
  EXPECT_EQ(s.width, width);
  EXPECT_EQ(s.height, height);
  double area = 0;
  for (const Region& r : s.regions) area += r.area;
  EXPECT_GT(area, 0.5 * width * height);
  EXPECT_LE(area, width * height * (1 + 1e-9));
}

TEST(SegmentCommand, MaxSideSegmentsSmallerWithOutputInInputCoordinates) {
  const fs::path dir = TempDir("max_side");
  cv::Mat big;
  cv::resize(DoorImage(), big, cv::Size(320, 240), 0, 0, cv::INTER_NEAREST);
  WriteImage(dir / "big.png", big);
  std::string err;
  ASSERT_EQ(RunLineseg((dir / "big.png").string() + " --out " + (dir / "out").string() +
                           " --max-side 160",
                       dir, &err),
            0)
      << err;
  EXPECT_NE(err.find("downscaled to 160x120 (--max-side 160)"), std::string::npos) << err;
  const Segmentation s = ReadSegmentation(dir / "out" / "big.json");
  ExpectInInputCoordinates(s, 320, 240);
  // The door's left edge (x = 59.5 at 160 px, 119.5 here) is among the lines, scaled.
  bool door_edge = false;
  for (const LineSegment& l : s.lines) {
    door_edge |= std::abs(l.p0.x() - 119.5) < 2.5 && std::abs(l.p1.x() - 119.5) < 2.5;
  }
  EXPECT_TRUE(door_edge);
  EXPECT_NE(RunLineseg((dir / "big.png").string() + " --out " + (dir / "o2").string() +
                           " --max-side -3",
                       dir, &err),
            0);
  EXPECT_NE(err.find("max-side"), std::string::npos) << err;
}

TEST(SegmentCommand, SizeSegmentsAtTheGivenSizeWithOutputInInputCoordinates) {
  const fs::path dir = TempDir("size");
  cv::Mat big;
  cv::resize(DoorImage(), big, cv::Size(320, 240), 0, 0, cv::INTER_NEAREST);
  WriteImage(dir / "big.png", big);
  const std::string image = (dir / "big.png").string();
  std::string err;
  ASSERT_EQ(RunLineseg(image + " --out " + (dir / "out").string() + " --size 160x120", dir, &err),
            0)
      << err;
  EXPECT_NE(err.find("resized to 160x120 (--size)"), std::string::npos) << err;
  const Segmentation s = ReadSegmentation(dir / "out" / "big.json");
  ExpectInInputCoordinates(s, 320, 240);
  // The same segmentation as --max-side 160 (the same 160x120 image, INTER_AREA).
  ASSERT_EQ(RunLineseg(image + " --out " + (dir / "side").string() + " --max-side 160", dir, &err),
            0)
      << err;
  EXPECT_EQ(WithoutTiming(dir / "out" / "big.json"), WithoutTiming(dir / "side" / "big.json"));
  // native and the input's own size: no resize, no message.
  ASSERT_EQ(RunLineseg(image + " --out " + (dir / "own").string() + " --size 320x240", dir, &err),
            0)
      << err;
  EXPECT_EQ(err.find("resized"), std::string::npos) << err;
  // Refused by name: a bad size, and --size with --max-side.
  EXPECT_NE(RunLineseg(image + " --out " + (dir / "bad").string() + " --size 160by120", dir, &err),
            0);
  EXPECT_NE(err.find("--size 160by120"), std::string::npos) << err;
  EXPECT_NE(RunLineseg(image + " --out " + (dir / "both").string() +
                           " --size 160x120 --max-side 160",
                       dir, &err),
            0);
  EXPECT_NE(err.find("excludes"), std::string::npos) << err;
}

TEST(SegmentCommand, CameraFlagSetsTheManhattanIntrinsicsAndRefusesBadOnesByName) {
  const fs::path dir = TempDir("camera");
  WriteImage(dir / "good.png", DoorImage());
  const std::string image = (dir / "good.png").string();
  std::string err;
  ASSERT_EQ(RunLineseg(image + " --out " + (dir / "ok").string() + " --camera 150,150,79.5,59.5",
                       dir, &err),
            0)
      << err;
  const Segmentation s = ReadSegmentation(dir / "ok" / "good.json");
  EXPECT_EQ(s.params["manhattan"]["fx"], 150.0);
  EXPECT_EQ(s.params["manhattan"]["cy"], 59.5);
  // Every line has a direction entry (or the stage found too few lines and said so).
  EXPECT_EQ(s.line_directions.size(), s.lines.size());
  if (s.manhattan) {
    EXPECT_EQ(s.manhattan->focal_source, "given");
    EXPECT_EQ(s.manhattan->K(0, 0), 150.0);
  } else {
    EXPECT_NE(err.find("Manhattan frame"), std::string::npos) << err;
  }

  EXPECT_NE(RunLineseg(image + " --out " + (dir / "neg").string() + " --camera -150,150,80,60",
                       dir, &err),
            0);
  EXPECT_NE(err.find("fx"), std::string::npos) << err;
  EXPECT_NE(RunLineseg(image + " --out " + (dir / "three").string() + " --camera 150,150,80",
                       dir, &err),
            0);
  EXPECT_NE(err.find("four numbers"), std::string::npos) << err;
  EXPECT_NE(RunLineseg(image + " --out " + (dir / "far").string() + " --camera 150,150,80,900",
                       dir, &err),
            0);
  EXPECT_NE(err.find("manhattan.cy"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "far" / "good.json"));
  WriteFileAtomic(dir / "params.json", R"({"manhattan": {"fx": 0, "fy": 200}})");
  EXPECT_NE(RunLineseg(image + " --out " + (dir / "half").string() + " --params " +
                           (dir / "params.json").string(),
                       dir, &err),
            0);
  EXPECT_NE(err.find("fx and fy"), std::string::npos) << err;
}

}  // namespace
}  // namespace lineseg
