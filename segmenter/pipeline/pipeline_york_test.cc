// Stages 6-7 on real photos (label `accuracy`; skipped when the York Urban data is absent):
// the arrangement of the paper's lines on every York training photo, at the paper's
// 384x288 and at the photos' 640x480, must pass Validate (tiles the image rectangle with
// convex faces, 1 px tolerance); with split_crossings on, also its planarity check.

#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "core/file_io.h"
#include "core/image_io.h"
#include "segmenter/pipeline/pipeline.h"

namespace lineseg {
namespace {

TEST(PipelineYork, ArrangementsValidate) {
  const std::vector<std::filesystem::path> files =
      ListFilesWithExtension(LINESEG_YORK_DIR, ".jpg");
  if (files.empty()) GTEST_SKIP() << "York Urban data not found at " << LINESEG_YORK_DIR;
  PaperSegmenterOptions options;
  int runs = 0, euler_deficient = 0;
  for (const bool paper_size : {true, false}) {
    for (const auto& file : files) {
      cv::Mat bgr = ToBgr8(ReadImage(file));
      if (paper_size) cv::resize(bgr, bgr, cv::Size(384, 288), 0, 0, cv::INTER_AREA);
      const PreprocessedImage pre = Preprocess(bgr, options.lines.preprocess);
      const std::vector<LineSegment> lines = DetectPaperLines(pre.grey, options.lines).segments;
      Arrangement a = BuildArrangement(lines, bgr.cols, bgr.rows, options.polygons.arrangement);
      BuildFaces(&a);
      // The default (split_crossings off) must validate; with the split it is also planar.
      ArrangementOptions split = options.polygons.arrangement;
      split.split_crossings = true;
      Arrangement planar = BuildArrangement(lines, bgr.cols, bgr.rows, split);
      BuildFaces(&planar);
      // With the split every check holds, planarity included (ValidateOptions).
      ValidateOptions all_checks;
      all_checks.check_planarity = true;
      std::string planar_error;
      EXPECT_TRUE(Validate(planar, &planar_error, all_checks))
          << file.filename() << ": " << planar_error;
      EXPECT_EQ(planar.NumVertices() - planar.NumEdges() + planar.NumFaces(), 2)
          << file.filename() << " at " << bgr.cols << "x" << bgr.rows << " (split_crossings)";
      std::string error;
      EXPECT_TRUE(Validate(a, &error))
          << file.filename() << " at " << bgr.cols << "x" << bgr.rows << ": " << error;
      // Without the split, edges crossing without a vertex in knots of nearly concurrent lines
      // leave V - E + F below 2 (segmenter/README.md, stage 7): counted, not asserted.
      euler_deficient += a.NumVertices() - a.NumEdges() + a.NumFaces() != 2;
      ++runs;
    }
  }
  std::printf("%d of %d default arrangements have V - E + F != 2 (0 with split_crossings)\n",
              euler_deficient, runs);
}

}  // namespace
}  // namespace lineseg
