// Accuracy of the paper's line detector on the York Urban training photos (label
// `accuracy`; skipped when the dataset is absent). Metric: the project's one line-coverage
// metric, eval/metrics/line_metrics.h (exact, length-weighted, 2 px / 5 deg as in the York
// README), on the dataset as eval/datasets/line_dataset.h reads it — the same numbers
// `lineseg eval lines --lines paper` prints. (A test may use a higher layer's code; the
// library may not.)

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "core/image_io.h"
#include "eval/datasets/line_dataset.h"
#include "eval/metrics/line_metrics.h"
#include "segmenter/lines/paper_lines.h"

namespace lineseg {
namespace {

// Floors earned by measurement with the default options (segmenter/README.md,
// "Stages 1-5: lines": recall 0.808, precision 0.365 on the 51 images), a little below
// the measured values so that harmless changes (rounding, OpenCV versions) do not fail.
// EDLines reaches recall 0.80, precision 0.35 in the same metric.
constexpr double kMinRecall = 0.79;
constexpr double kMinPrecision = 0.34;

TEST(PaperLinesYork, RecallAndPrecisionFloors) {
  if (!std::filesystem::is_directory(LINESEG_YORK_DIR)) {
    GTEST_SKIP() << "York Urban data not found at " << LINESEG_YORK_DIR;
  }
  const std::vector<LineDatasetImage> images = ReadLineDataset(LINESEG_YORK_DIR);
  const PaperLineOptions options;
  LineScores sums;
  for (const LineDatasetImage& image : images) {
    const LineDetection d = DetectPaperLinesInImage(ReadImage(image.image_path), options);
    sums += ScoreLines(image.lines, d.segments, LineMatchOptions{});
  }
  std::printf("York Urban (%zu images): recall %.3f precision %.3f F %.3f\n", images.size(),
              sums.Recall(), sums.Precision(), sums.F());
  EXPECT_GE(sums.Recall(), kMinRecall);
  EXPECT_GE(sums.Precision(), kMinPrecision);
}

}  // namespace
}  // namespace lineseg
