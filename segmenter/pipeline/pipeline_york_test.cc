// Stages 6-7 on real photos (label `accuracy`; skipped when the York Urban data is absent):
// the arrangement of the paper's lines on every York training photo, at the paper's
// 384x288 and at the photos' 640x480, as the full arrangement and as the lineseg preset's
// kinetic partition (K = 6), and the improved preset's lines (chroma lines too) in its own
// partition, must pass every check of Validate, planarity included, with V - E + F = 2.
// (Before stage 6 snap rounded its edges, 73 of the 102 full arrangements
// had V - E + F != 2.)

#include <gtest/gtest.h>

#include <cstdio>
#include <utility>
#include <vector>
#include <opencv2/imgproc.hpp>

#include "core/file_io.h"
#include "core/image_io.h"
#include "segmenter/pipeline/pipeline.h"
#include "segmenter/pipeline/presets.h"

namespace lineseg {
namespace {

TEST(PipelineYork, ArrangementsValidate) {
  const std::vector<std::filesystem::path> files =
      ListFilesWithExtension(LINESEG_YORK_DIR, ".jpg");
  if (files.empty()) GTEST_SKIP() << "York Urban data not found at " << LINESEG_YORK_DIR;
  const PaperSegmenterOptions paper;
  const PaperSegmenterOptions improved = ImprovedSegmenterOptions();
  int runs = 0, partitions = 0, euler_deficient = 0;
  for (const bool paper_size : {true, false}) {
    for (const auto& file : files) {
      cv::Mat bgr = ToBgr8(ReadImage(file));
      if (paper_size) cv::resize(bgr, bgr, cv::Size(384, 288), 0, 0, cv::INTER_AREA);
      const PreprocessedImage pre = Preprocess(bgr, paper.lines.preprocess);
      // The paper's lines in the full arrangement and in the kinetic one (K = 6), and the
      // improved preset's own lines (chroma lines too) in its partition.
      const std::vector<LineSegment> paper_lines =
          DetectPaperLines(pre.grey, paper.lines).segments;
      ArrangementOptions kinetic = paper.polygons.arrangement;
      kinetic.partition = PartitionKind::kKinetic;
      kinetic.kinetic_hits = 6;
      const std::vector<std::pair<std::vector<LineSegment>, ArrangementOptions>> cases = {
          {paper_lines, paper.polygons.arrangement},
          {paper_lines, kinetic},
          {DetectPaperLinesInImage(bgr, improved.lines).segments,
           improved.polygons.arrangement}};
      for (size_t c = 0; c < cases.size(); ++c) {
        Arrangement a = BuildArrangement(cases[c].first, bgr.cols, bgr.rows, cases[c].second);
        BuildFaces(&a);
        std::string error;
        EXPECT_TRUE(Validate(a, &error)) << file.filename() << " at " << bgr.cols << "x"
                                         << bgr.rows << ", case " << c << ": " << error;
        euler_deficient += a.NumVertices() - a.NumEdges() + a.NumFaces() != 2;
        ++partitions;
      }
      ++runs;
    }
  }
  std::printf("%d of %d partitions (3 on each of %d photo runs) have V - E + F != 2\n",
              euler_deficient, partitions, runs);
  EXPECT_EQ(euler_deficient, 0);
}

}  // namespace
}  // namespace lineseg
