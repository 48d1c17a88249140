// Stages 6-7 on real photos (label `accuracy`; skipped when the York Urban data is absent):
// the arrangement of the paper's lines on every York training photo, at the paper's
// 384x288 and at the photos' 640x480, must tile the image rectangle.

#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "core/file_io.h"
#include "core/image_io.h"
#include "segmenter/pipeline/pipeline.h"

namespace lineseg {
namespace {

TEST(PipelineYork, ArrangementsTileTheImage) {
  const std::vector<std::filesystem::path> files =
      ListFilesWithExtension(LINESEG_YORK_DIR, ".jpg");
  if (files.empty()) GTEST_SKIP() << "York Urban data not found at " << LINESEG_YORK_DIR;
  const PaperSegmenterOptions options;
  // Everything Validate checks, with the convexity tolerance raised from 1 px to 2 px: where
  // 6-9 nearly concurrent lines snap into one vertex it can sit up to 1.5 px from one of
  // its lines (segmenter/README.md, stage 7, known limit), which bends a face by that much.
  ValidateOptions tiling;
  tiling.convexity_tolerance_px = 2.0;
  int runs = 0, strict_failures = 0;
  for (const bool paper_size : {true, false}) {
    for (const auto& file : files) {
      cv::Mat bgr = ToBgr8(ReadImage(file));
      if (paper_size) cv::resize(bgr, bgr, cv::Size(384, 288), 0, 0, cv::INTER_AREA);
      const PreprocessedImage pre = Preprocess(bgr, options.lines.preprocess);
      const std::vector<LineSegment> lines = DetectPaperLines(pre.grey, options.lines).segments;
      Arrangement a = BuildArrangement(lines, bgr.cols, bgr.rows, options.polygons.arrangement);
      BuildFaces(&a);
      std::string error;
      EXPECT_TRUE(Validate(a, &error, tiling))
          << file.filename() << " at " << bgr.cols << "x" << bgr.rows << ": " << error;
      strict_failures += !Validate(a, &error);
      ++runs;
    }
  }
  std::printf("%d of %d arrangements exceed the default 1 px convexity tolerance\n",
              strict_failures, runs);
}

}  // namespace
}  // namespace lineseg
