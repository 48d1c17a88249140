#pragma once
// The ISSA-style method (segmenter/README.md, "Baselines"): Canny edges, the
// orientation-selective Hough lines of baselines/issa/issa_lines.h, then the SAME stages
// 6-10 as the paper's method (segmenter/pipeline/polygon_stages.h: arrangement of all
// lines extended across the image, convex faces, homogeneity, merge, objects). Only the
// line source differs from the paper's pipeline, so timing and accuracy differences are
// the line source's.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "baselines/issa/issa_lines.h"
#include "segmenter/pipeline/polygon_stages.h"

namespace lineseg {

struct IssaMethodOptions {
  IssaLineOptions lines;
  PolygonStagesOptions polygons;

  bool Check(std::string* error) const;
};

struct IssaMethodResult {
  std::vector<IssaLine> lines;  // strongest first; lines[i].segment enters the arrangement
  PolygonStagesResult polygons;
  double ms_edges = 0.0;  // stage 2 (DetectEdges with options.lines.edges)
  double ms_lines = 0.0;  // Hough over the bands, NMS, supported extents
};

// `grey` (CV_8UC1) feeds the edges, `yuv` (CV_8UC3, same size) the homogeneity and merge
// tests: pass the paper pipeline's preprocessed images so both methods see the same input.
// Throws Error on invalid options or images.
IssaMethodResult SegmentIssa(const cv::Mat& grey, const cv::Mat& yuv,
                             const IssaMethodOptions& options);

}  // namespace lineseg
