// Accuracy of the paper's line detector on the York Urban training photos (label
// `accuracy`; skipped when the dataset is absent). Metric: lines/york_test_util.h.

#include <gtest/gtest.h>

#include <cstdio>

#include "core/image_io.h"
#include "segmenter/lines/paper_lines.h"
#include "segmenter/lines/york_test_util.h"

namespace lineseg {
namespace {

// Coverage tolerances of the York README: 2 px, 5°.
constexpr double kMaxDistancePx = 2.0;
constexpr double kMaxAngleDeg = 5.0;

// Floors earned by measurement with the default options (segmenter/README.md,
// "Stages 1-5: lines": recall 0.811, precision 0.363 on the 51 images), a little below
// the measured values so that harmless changes (rounding, OpenCV versions) do not fail.
// EDLines reaches recall 0.80, precision 0.35 in the same metric.
constexpr double kMinRecall = 0.79;
constexpr double kMinPrecision = 0.34;

TEST(PaperLinesYork, RecallAndPrecisionFloors) {
  const std::vector<testing::YorkImage> images = testing::ListYorkImages(LINESEG_YORK_DIR);
  if (images.empty()) GTEST_SKIP() << "York Urban data not found at " << LINESEG_YORK_DIR;
  const PaperLineOptions options;
  testing::CoverageSums recall, precision;
  for (const testing::YorkImage& image : images) {
    const LineDetection d = DetectPaperLinesInImage(ReadImage(image.image_path), options);
    testing::AddCoverage(image.truth, d.segments, kMaxDistancePx, kMaxAngleDeg, &recall);
    testing::AddCoverage(d.segments, image.truth, kMaxDistancePx, kMaxAngleDeg, &precision);
  }
  const double r = recall.Ratio(), p = precision.Ratio();
  std::printf("York Urban (%zu images): recall %.3f precision %.3f F %.3f\n", images.size(), r,
              p, 2 * p * r / (p + r));
  EXPECT_GE(r, kMinRecall);
  EXPECT_GE(p, kMinPrecision);
}

}  // namespace
}  // namespace lineseg
