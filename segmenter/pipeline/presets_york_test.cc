// The improved preset may change stages 1-5 only if the York Urban line recall is not
// lowered (issue 11). Label `accuracy`; skipped when the dataset is absent. Metric:
// eval/metrics/line_metrics.h (exact, length-weighted, 2 px / 5 deg), as in
// segmenter/lines/paper_lines_york_test.cc.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "core/image_io.h"
#include "eval/datasets/line_dataset.h"
#include "eval/metrics/line_metrics.h"
#include "segmenter/lines/paper_lines.h"
#include "segmenter/pipeline/presets.h"

namespace lineseg {
namespace {

TEST(ImprovedPresetYork, LineRecallIsNotLowered) {
  if (!std::filesystem::is_directory(LINESEG_YORK_DIR)) {
    GTEST_SKIP() << "York Urban data not found at " << LINESEG_YORK_DIR;
  }
  const std::vector<LineDatasetImage> images = ReadLineDataset(LINESEG_YORK_DIR);
  const PaperLineOptions paper;
  const PaperLineOptions improved = ImprovedSegmenterOptions().lines;
  LineScores paper_sums, improved_sums;
  for (const LineDatasetImage& image : images) {
    const cv::Mat bgr = ReadImage(image.image_path);
    paper_sums += ScoreLines(image.lines, DetectPaperLinesInImage(bgr, paper).segments,
                             LineMatchOptions{});
    improved_sums += ScoreLines(image.lines, DetectPaperLinesInImage(bgr, improved).segments,
                                LineMatchOptions{});
  }
  std::printf("York Urban (%zu images): paper recall %.4f precision %.4f, improved recall "
              "%.4f precision %.4f\n",
              images.size(), paper_sums.Recall(), paper_sums.Precision(),
              improved_sums.Recall(), improved_sums.Precision());
  // Not lowered: the same or higher, up to summation order (1e-9).
  EXPECT_GE(improved_sums.Recall(), paper_sums.Recall() - 1e-9);
}

}  // namespace
}  // namespace lineseg
