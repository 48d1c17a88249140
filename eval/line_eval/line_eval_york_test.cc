#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "eval/line_eval/line_eval.h"

namespace lineseg {
namespace {

namespace fs = std::filesystem;

// The York Urban training split with OpenCV's default detectors: the README's reference
// table, measured with the same length-based coverage. Matching it within 0.02 checks the
// metric (its 2 px / 5 deg rule, the pixel-centre convention of the .lines files and of
// each detector, and the length weighting over the dataset).
TEST(YorkAccuracy, ReproducesTheReferenceTable) {
  const fs::path york = LINESEG_YORK_DIR;
  if (!fs::is_directory(york)) GTEST_SKIP() << "York Urban data not at " << york;
  struct Row {
    double recall, precision;
  };
  const std::map<std::string, Row> reference = {
      {"edlines", {0.80, 0.35}}, {"fld", {0.78, 0.34}}, {"lsd", {0.77, 0.36}},
      {"houghp", {0.55, 0.21}}};
  // The table gives two decimals (±0.005) and OpenCV builds differ slightly: 0.02.
  constexpr double kTableTolerance = 0.02;
  LineEvalOptions options;
  options.sources = {"edlines", "fld", "lsd", "houghp"};
  const LineEvalResult r = EvaluateLineSources(ReadLineDataset(york), options);
  for (const LineEvalSource& s : r.sources) {
    const Row& want = reference.at(s.source);
    EXPECT_NEAR(s.total.Recall(), want.recall, kTableTolerance) << s.source;
    EXPECT_NEAR(s.total.Precision(), want.precision, kTableTolerance) << s.source;
  }
  // The brief's named check: EDLines recall in [0.78, 0.82].
  EXPECT_GE(r.sources[0].total.Recall(), 0.78);
  EXPECT_LE(r.sources[0].total.Recall(), 0.82);
}

}  // namespace
}  // namespace lineseg
