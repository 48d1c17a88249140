#include "segmenter/pipeline/presets.h"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/core.hpp>
#include <vector>

#include "segmenter/pipeline/options_io.h"

namespace lineseg {
namespace {

TEST(Presets, ImprovedIsValidAndThePaperDefaultsStayThePapers) {
  const PaperSegmenterOptions improved = ImprovedSegmenterOptions();
  std::string error;
  EXPECT_TRUE(improved.Check(&error)) << error;
  EXPECT_EQ(improved.polygons.merge.rule, MergeRule::kEvidence);
  const PaperSegmenterOptions paper;
  EXPECT_EQ(paper.polygons.merge.rule, MergeRule::kPaper);
  EXPECT_EQ(paper.lines.preprocess.exposure_min_median, 0.0);
  EXPECT_EQ(paper.lines.edges.noise_high_factor, 0.0);
}

TEST(Presets, ImprovedCapsThePartitionsSegmentsAndSaysSo) {
  // 2100 segments of 20 px on a grey 640 x 480 image: the preset's cap (max(2000, 5000 per
  // megapixel)) leaves the 100 shortest out of stages 6-10, keeps all 2100 in the lines and
  // says so; the paper's method has no cap.
  std::vector<LineSegment> lines;
  for (int i = 0; i < 2100; ++i) {
    const double x = 10 + (i % 60) * 10, y = 10 + (i / 60) * 13, len = 10 + (i % 7);
    lines.push_back({Vec2(x, y), Vec2(x + len * 0.6, y + len * 0.8)});
  }
  PreprocessedImage pre;
  pre.yuv = cv::Mat(480, 640, CV_8UC3, cv::Scalar(120, 128, 128));
  const Segmentation s = SegmentWithLines(lines, pre, ImprovedSegmenterOptions().polygons);
  EXPECT_EQ(s.lines.size(), 2100u);
  EXPECT_NE(s.partition_warning.find("took the 2000 longest usable segments of 2100, 100 more "
                                     "left out"),
            std::string::npos)
      << s.partition_warning;
  EXPECT_TRUE(s.validation_error.empty()) << s.validation_error;
  // The paper's full arrangement falls back past 1500 segments (said so), but takes all.
  const Segmentation paper = SegmentWithLines(lines, pre, PaperSegmenterOptions{}.polygons);
  EXPECT_NE(paper.partition_warning.find("full arrangement refused"), std::string::npos);
  EXPECT_EQ(paper.partition_warning.find("left out"), std::string::npos)
      << paper.partition_warning;
}

TEST(Presets, TheParamsFileIsTheImprovedPreset) {
  // segmenter/pipeline/improved.json is the preset as `--params` takes it (lineseg segment,
  // lineseg bench); it must give exactly ImprovedSegmenterOptions().
  std::ifstream in(std::string(LINESEG_SOURCE_DIR) + "/segmenter/pipeline/improved.json");
  ASSERT_TRUE(in) << "segmenter/pipeline/improved.json not found";
  const nlohmann::json j = nlohmann::json::parse(in);
  PaperSegmenterOptions from_file;
  ApplyOptionsJson(j, "improved.json", &from_file);
  EXPECT_EQ(OptionsToJson(from_file), OptionsToJson(ImprovedSegmenterOptions()));
}

}  // namespace
}  // namespace lineseg
