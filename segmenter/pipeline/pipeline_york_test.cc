// Stages 6-7 on real photos (label `accuracy`; skipped when the York Urban data is absent):
// the arrangement of the paper's lines on every York training photo, at the paper's
// 384x288 and at the photos' 640x480, as the full arrangement and as the lineseg preset's
// kinetic partition (K = 6), must pass every check of Validate, planarity included, with
// V - E + F = 2. (Before stage 6 snap rounded its edges, 73 of the 102 full arrangements
// had V - E + F != 2.)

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
      for (const int hits : {0, 6}) {  // 0: the full arrangement (the paper's)
        ArrangementOptions arrangement = options.polygons.arrangement;
        if (hits > 0) {
          arrangement.partition = PartitionKind::kKinetic;
          arrangement.kinetic_hits = hits;
        }
        Arrangement a = BuildArrangement(lines, bgr.cols, bgr.rows, arrangement);
        BuildFaces(&a);
        std::string error;
        EXPECT_TRUE(Validate(a, &error)) << file.filename() << " at " << bgr.cols << "x"
                                         << bgr.rows << ", K = " << hits << ": " << error;
        euler_deficient += a.NumVertices() - a.NumEdges() + a.NumFaces() != 2;
      }
      ++runs;
    }
  }
  std::printf("%d of %d partitions (full and K = 6 on each of %d photo runs) have V - E + F != 2\n",
              euler_deficient, 2 * runs, runs);
  EXPECT_EQ(euler_deficient, 0);
}

}  // namespace
}  // namespace lineseg
