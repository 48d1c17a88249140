// The public API of <lineseg/lineseg.h>: its defaults, options by name and file, the label
// image, and one SegmentImage call written as a user writes it.
#include "lineseg/lineseg.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace lineseg {
namespace {

TEST(SegmenterOptions, DefaultIsTheImprovedMethodAndPaperIsThePapers) {
  EXPECT_EQ(OptionsToJson(SegmenterOptions{}), OptionsToJson(ImprovedSegmenterOptions()));
  EXPECT_EQ(OptionsToJson(SegmenterOptions::Paper()), OptionsToJson(PaperSegmenterOptions{}));
  EXPECT_EQ(OptionsToJson(SegmenterOptions{})["merge"]["rule"], "evidence");
  EXPECT_EQ(OptionsToJson(SegmenterOptions::Paper())["merge"]["rule"], "paper");
  std::string error;
  EXPECT_TRUE(SegmenterOptions{}.Check(&error)) << error;
}

TEST(SegmenterOptions, SetOptionByNameAndItsErrors) {
  SegmenterOptions o;
  SetOption("edges.high_threshold", "900", &o);
  EXPECT_EQ(o.lines.edges.high_threshold, 900);
  SetOption("merge.rule", "paper", &o);
  EXPECT_EQ(o.polygons.merge.rule, MergeRule::kPaper);
  try {
    SetOption("edges.no_such_option", "1", &o);
    FAIL() << "no error for an unknown option";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_option"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SetOption("pipeline.max_megapixels", "1000", &o), Error);  // range [0.01, 100]
  EXPECT_THROW(SetOption("merge.rule", "nonsense", &o), Error);
}

TEST(SegmenterOptions, SaveAndLoadRoundTripAndReadASegmentationsParams) {
  const std::filesystem::path dir =
      std::filesystem::path(LINESEG_BINARY_DIR) / "test_tmp" / "lineseg_api";
  std::filesystem::create_directories(dir);
  SegmenterOptions o = SegmenterOptions::Paper();
  o.lines.edges.high_threshold = 777;
  SaveSegmenterOptions(dir / "options.json", o);
  EXPECT_EQ(OptionsToJson(LoadSegmenterOptions(dir / "options.json")), OptionsToJson(o));
  // A subset over the defaults (the improved method), and a segmentation file's params.
  std::ofstream(dir / "subset.json") << R"({"edges": {"low_threshold": 33}})";
  const SegmenterOptions subset = LoadSegmenterOptions(dir / "subset.json");
  EXPECT_EQ(subset.lines.edges.low_threshold, 33);
  EXPECT_EQ(subset.polygons.merge.rule, MergeRule::kEvidence);
  std::ofstream(dir / "segmentation.json")
      << R"({"regions": [], "params": {"run": {"method": "paper"}, "fit": {"min_length_px": 21}}})";
  EXPECT_EQ(LoadSegmenterOptions(dir / "segmentation.json").lines.fit.min_length_px, 21);
  std::ofstream(dir / "bad.json") << R"({"edges": {"high_threshold": "high"}})";
  EXPECT_THROW(LoadSegmenterOptions(dir / "bad.json"), Error);
}

TEST(LabelImage, PixelCentresInsideARegionCarryItsId) {
  Segmentation s;
  s.width = 8;
  s.height = 6;
  Region r;
  r.id = 5;
  // Covers the centres x = 2..4, y = 1..2: 3 x 2 pixels.
  r.polygons = {{{Vec2(1.5, 0.5), Vec2(4.5, 0.5), Vec2(4.5, 2.5), Vec2(1.5, 2.5)}, {}}};
  s.regions.push_back(r);
  const cv::Mat labels = LabelImage(s);
  ASSERT_EQ(labels.type(), CV_32S);
  ASSERT_EQ(labels.size(), cv::Size(8, 6));
  EXPECT_EQ(cv::countNonZero(labels == 5), 6);
  EXPECT_EQ(cv::countNonZero(labels == -1), 8 * 6 - 6);
  EXPECT_EQ(labels.at<int>(1, 2), 5);
  EXPECT_EQ(labels.at<int>(2, 4), 5);
  EXPECT_EQ(labels.at<int>(3, 4), -1);
}

TEST(SegmentImage, ADoorInAWallAsAUserCallsIt) {
  // A dark door (x 60..99, y 30..119, touching the bottom) in a light wall, 160 x 120.
  // The wall's luma (142) is inside the exposure band [90, 160], so no gain is applied.
  cv::Mat image(120, 160, CV_8UC3, cv::Scalar(130, 140, 150));
  image(cv::Rect(60, 30, 40, 90)).setTo(cv::Scalar(50, 70, 120));
  lineseg::Segmentation s = lineseg::SegmentImage(image, lineseg::SegmenterOptions{});
  EXPECT_GE(s.lines.size(), 3u);  // the door's two sides and top
  ASSERT_GE(s.regions.size(), 2u);
  const cv::Mat labels = LabelImage(s);
  const int door = labels.at<int>(75, 80), wall = labels.at<int>(60, 20);
  EXPECT_GE(door, 0);
  EXPECT_GE(wall, 0);
  EXPECT_NE(door, wall);
  // The door's region holds the door's 40 x 90 pixels up to its outline.
  EXPECT_NEAR(cv::countNonZero(labels == door), 40 * 90, 2 * (40 + 90));
  // DetectLines: the same segments, without the regions.
  const std::vector<LineSegment> lines = DetectLines(image);
  ASSERT_EQ(lines.size(), s.lines.size());
  for (size_t i = 0; i < lines.size(); ++i) {
    EXPECT_EQ(lines[i].p0, s.lines[i].p0);
    EXPECT_EQ(lines[i].p1, s.lines[i].p1);
  }
  for (const Region& r : s.regions) {
    if (r.id != door) continue;
    EXPECT_NEAR(r.mean_yuv[0], 0.299 * 120 + 0.587 * 70 + 0.114 * 50, 3.0);
  }
}

}  // namespace
}  // namespace lineseg
