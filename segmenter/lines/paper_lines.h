#pragma once
// Stages 1-5 in one call: the paper's line detector (Canny -> Golay L thinning -> point
// link chains -> least-squares lines -> collinear merging).
//
// Stage 6 onwards (the arrangement, polygons, homogeneity, merge) consume
// LineDetection::segments.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "segmenter/chains/chains.h"
#include "segmenter/edges/edges.h"
#include "segmenter/lines/lines.h"
#include "segmenter/preprocess/preprocess.h"
#include "segmenter/thinning/thinning.h"

namespace lineseg {

struct PaperLineOptions {
  // Used by DetectPaperLinesInImage and by the pipeline's own call of Preprocess;
  // DetectPaperLines expects a grey image that is already preprocessed.
  PreprocessOptions preprocess;
  EdgeOptions edges;
  ThinningOptions thinning;
  ChainOptions chains;
  LineFitOptions fit;

  // Checks every stage's options; the message names the first bad field.
  bool Check(std::string* error) const;
};

struct LineDetection {
  // Fitted segments, pixel coordinates (core/geometry.h), sorted by decreasing length.
  std::vector<LineSegment> segments;
  // The same segments with their fits (line, sums, rms residual), same order.
  std::vector<FittedSegment> fits;
  cv::Mat edges;    // CV_8UC1 Canny map, 255 on edges
  cv::Mat thinned;  // CV_8UC1 thinned map, 255 on edges
  std::vector<PointChain> chains;  // kept chains (before splitting)
  // Wall-clock time of each stage in milliseconds (ms_fit includes splitting and
  // merging; ms_preprocess is 0 unless DetectPaperLinesInImage ran stage 1).
  double ms_preprocess = 0.0;
  double ms_edges = 0.0;
  double ms_thinning = 0.0;
  double ms_chains = 0.0;
  double ms_fit = 0.0;

  double TotalMs() const { return ms_preprocess + ms_edges + ms_thinning + ms_chains + ms_fit; }
};

// Stages 2-5 on a preprocessed CV_8UC1 grey image (PreprocessedImage::grey). Throws
// lineseg::Error for another image type or options that fail Check(). `yuv`
// (PreprocessedImage::yuv, CV_8UC3 of grey's size) is read only for the chroma edges
// (edges.chroma_gain > 0); without it they are skipped.
LineDetection DetectPaperLines(const cv::Mat& grey, const PaperLineOptions& options,
                               const cv::Mat& yuv = cv::Mat());

// Stages 1-5 on any image lineseg::ReadImage returns (colour or grey, 8 or 16 bit):
// Preprocess (YUV only for the chroma edges) and then DetectPaperLines.
LineDetection DetectPaperLinesInImage(const cv::Mat& image, const PaperLineOptions& options);

}  // namespace lineseg
