#include "segmenter/pipeline/presets.h"

#include <gtest/gtest.h>

#include <fstream>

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
