#include <gtest/gtest.h>

#include <filesystem>

#include "eval/vp_eval/vp_eval.h"

namespace lineseg {
namespace {

namespace fs = std::filesystem;

// The Manhattan stage on the 51 York Urban training photographs with the database's
// calibration and the default method's lines, against the gate below. The bounds come from
// a checked run (segmenter/MEASUREMENTS.md, "Manhattan frame on York Urban") with a margin
// for OpenCV builds; the diamond-space detector's figures (mean 2.11, AA@10 0.850) are the
// issue's target.
// The checked run (default options, calibrated): mean 1.14, median 0.73, AA@10 0.896, every
// image with a frame. Gate: 0.4 deg on the mean, 0.25 on the median and 0.03 on AA@10 of
// slack, which still beats the diamond space on mean and AA@10.
constexpr double kMaxMeanDeg = 1.55;
constexpr double kMaxMedianDeg = 0.98;
constexpr double kMinAa10 = 0.866;

TEST(YorkVanishingPoints, BeatsTheDiamondSpaceFigures) {
  const fs::path york = LINESEG_YORK_DIR;
  if (!fs::is_directory(york)) GTEST_SKIP() << "York Urban data not at " << york;
  const VpEvalResult r = EvaluateVanishingPoints(ReadVpDataset(york), VpEvalOptions{});
  ASSERT_EQ(r.images.size(), 51u);
  EXPECT_EQ(r.frames_found, 51);
  EXPECT_LT(r.summary.mean_deg, kMaxMeanDeg);
  EXPECT_LT(r.summary.median_deg, kMaxMedianDeg);
  EXPECT_GT(r.summary.aa10, kMinAa10);
  EXPECT_LT(r.summary.mean_deg, 2.11);  // the diamond space's
  EXPECT_GT(r.summary.aa10, 0.850);
}

}  // namespace
}  // namespace lineseg
