#include "eval/datasets/line_dataset.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace lineseg {
namespace {

namespace fs = std::filesystem;

class LineDatasetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(LINESEG_BINARY_DIR) / "test_tmp" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  // The reader never decodes images, so any bytes do for an image file.
  void WriteImage(const std::string& name) { Write(name, "not decoded here"); }

  std::string ErrorOf() {
    try {
      ReadLineDataset(dir_);
    } catch (const Error& e) {
      return e.what();
    }
    ADD_FAILURE() << "no Error thrown";
    return "";
  }

  fs::path dir_;
};

TEST_F(LineDatasetTest, ReadsPairsSortedByName) {
  WriteImage("b.jpg");
  Write("b.lines", "1 2 3 4\n\n# a comment\n5.5 6.25 7 8\r\n");
  WriteImage("a.png");
  Write("a.lines", "  0 0 10 0  \n");
  Write("README.md", "ignored");
  const std::vector<LineDatasetImage> d = ReadLineDataset(dir_);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].name, "a");
  EXPECT_EQ(d[1].name, "b");
  EXPECT_EQ(d[1].image_path, dir_ / "b.jpg");
  ASSERT_EQ(d[1].lines.size(), 2u);
  EXPECT_EQ(d[1].lines[1].p0, Vec2(5.5, 6.25));
  EXPECT_EQ(d[1].lines[1].p1, Vec2(7, 8));
  ASSERT_EQ(d[0].lines.size(), 1u);
  EXPECT_DOUBLE_EQ(d[0].lines[0].Length(), 10.0);
}

TEST_F(LineDatasetTest, ImageWithoutLinesNamesTheImage) {
  WriteImage("a.jpg");
  Write("a.lines", "0 0 1 1\n");
  WriteImage("lonely.jpg");
  const std::string e = ErrorOf();
  EXPECT_NE(e.find("lonely.jpg"), std::string::npos) << e;
  EXPECT_NE(e.find("lonely.lines"), std::string::npos) << e;
}

TEST_F(LineDatasetTest, LinesWithoutImageNamesTheFile) {
  WriteImage("a.jpg");
  Write("a.lines", "0 0 1 1\n");
  Write("orphan.lines", "0 0 1 1\n");
  EXPECT_NE(ErrorOf().find("orphan.lines"), std::string::npos);
}

TEST_F(LineDatasetTest, MalformedLineNamesFileAndLineNumber) {
  WriteImage("a.jpg");
  for (const std::string bad : {"1 2 3\n", "1 2 3 4 5\n", "1 2 x 4\n", "1 2 nan 4\n"}) {
    Write("a.lines", "0 0 1 1\n" + bad);
    const std::string e = ErrorOf();
    EXPECT_NE(e.find("a.lines:2"), std::string::npos) << e;
    EXPECT_NE(e.find("x0 y0 x1 y1"), std::string::npos) << e;
  }
}

TEST_F(LineDatasetTest, EmptyOrMissingFolderIsAnError) {
  EXPECT_NE(ErrorOf().find("no images"), std::string::npos);
  EXPECT_THROW(ReadLineDataset(dir_ / "missing"), Error);
}

TEST(YorkDataset, ReadsTheTrainingSplit) {
  const fs::path york = LINESEG_YORK_DIR;
  if (!fs::is_directory(york)) GTEST_SKIP() << "York Urban data not at " << york;
  const std::vector<LineDatasetImage> d = ReadLineDataset(york);
  // The README of the split: 51 images, 640x480. Hand-marked ends overshoot the image
  // [-0.5, 639.5] x [-0.5, 479.5] by up to ~1.2 px; 2 px (the metric's distance tolerance)
  // bounds that marking error while still catching a 1-based or scaled file.
  constexpr double kMarkingPx = 2.0;
  EXPECT_EQ(d.size(), 51u);
  for (const LineDatasetImage& image : d) {
    EXPECT_FALSE(image.lines.empty()) << image.name;
    for (const LineSegment& s : image.lines) {
      for (const Vec2& p : {s.p0, s.p1}) {
        EXPECT_GE(p.x(), -0.5 - kMarkingPx) << image.name;
        EXPECT_LE(p.x(), 639.5 + kMarkingPx) << image.name;
        EXPECT_GE(p.y(), -0.5 - kMarkingPx) << image.name;
        EXPECT_LE(p.y(), 479.5 + kMarkingPx) << image.name;
      }
    }
  }
}

}  // namespace
}  // namespace lineseg
