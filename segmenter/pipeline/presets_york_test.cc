// The improved preset may change stages 1-5 (exposure normalisation, Canny's noise floor)
// only if the York Urban line recall is not lowered (issue 11). Label `accuracy`; skipped
// when the dataset is absent. Metric: lines/york_test_util.h (2 px, 5 deg).

#include <gtest/gtest.h>

#include <cstdio>

#include "core/image_io.h"
#include "segmenter/lines/paper_lines.h"
#include "segmenter/lines/york_test_util.h"
#include "segmenter/pipeline/presets.h"

namespace lineseg {
namespace {

constexpr double kMaxDistancePx = 2.0;
constexpr double kMaxAngleDeg = 5.0;

TEST(ImprovedPresetYork, LineRecallIsNotLowered) {
  const std::vector<testing::YorkImage> images = testing::ListYorkImages(LINESEG_YORK_DIR);
  if (images.empty()) GTEST_SKIP() << "York Urban data not found at " << LINESEG_YORK_DIR;
  const PaperLineOptions paper;
  const PaperLineOptions improved = ImprovedSegmenterOptions().lines;
  testing::CoverageSums recall_paper, recall_improved, precision_paper, precision_improved;
  for (const testing::YorkImage& image : images) {
    const cv::Mat bgr = ReadImage(image.image_path);
    const LineDetection a = DetectPaperLinesInImage(bgr, paper);
    const LineDetection b = DetectPaperLinesInImage(bgr, improved);
    testing::AddCoverage(image.truth, a.segments, kMaxDistancePx, kMaxAngleDeg, &recall_paper);
    testing::AddCoverage(image.truth, b.segments, kMaxDistancePx, kMaxAngleDeg, &recall_improved);
    testing::AddCoverage(a.segments, image.truth, kMaxDistancePx, kMaxAngleDeg, &precision_paper);
    testing::AddCoverage(b.segments, image.truth, kMaxDistancePx, kMaxAngleDeg,
                         &precision_improved);
  }
  std::printf("York Urban (%zu images): paper recall %.4f precision %.4f, improved recall %.4f "
              "precision %.4f\n",
              images.size(), recall_paper.Ratio(), precision_paper.Ratio(),
              recall_improved.Ratio(), precision_improved.Ratio());
  // Not lowered: the same or higher, up to summation order (1e-9).
  EXPECT_GE(recall_improved.Ratio(), recall_paper.Ratio() - 1e-9);
}

}  // namespace
}  // namespace lineseg
