#pragma once
// Felzenszwalb-Huttenlocher graph segmentation, the region segmenter a user would pick
// instead of the paper's method: P. F. Felzenszwalb and D. P. Huttenlocher, "Efficient
// Graph-Based Image Segmentation", IJCV 59(2), 2004, through OpenCV's
// cv::ximgproc::segmentation::GraphSegmentation.
//
// The graph has a vertex per pixel and an edge between neighbouring pixels, weighted by the
// colour distance of the Gaussian-smoothed BGR values (OpenCV's implementation of the
// paper's grid graph). Edges are taken by
// increasing weight; two components C1, C2 are joined when the edge weight is at most
//   min(Int(C1) + k / |C1|, Int(C2) + k / |C2|),
// Int(C) being the largest edge weight of C's minimum spanning tree. Components smaller
// than min_size are then merged with a neighbour.

#include <opencv2/core.hpp>
#include <string>

namespace lineseg {

struct FelzenszwalbOptions {
  // Standard deviation of the Gaussian smoothing applied before the graph is built, in px.
  // 0.8 is the value of the paper above: it removes JPEG and sensor noise, not edges.
  double sigma_px = 0.8;
  // Scale k of the threshold function k / |C|, in 8-bit colour units times pixels. Larger k
  // gives larger regions. The paper above uses 300 for 320x240 images; we use 300 at
  // 384x288.
  double k = 300.0;
  // Components smaller than this (px) are merged into a neighbour. The Gaussian smoothing
  // turns a sharp straight edge into 1-px strips of intermediate colour, each as long as
  // the edge, and the k / |C| rule keeps them apart (their internal difference is 0);
  // 200 px (0.18% of a 384x288 frame) merges the strips of edges up to 200 px long while
  // a door 10 m away (~20x60 px = 1200 px) survives. Strips along longer sharp edges
  // remain: that is the method's behaviour, reported as such (segmenter/README.md).
  int min_size_px = 200;

  bool Check(std::string* error) const;
};

// Label image (CV_32SC1, labels 0..n-1) of an 8-bit BGR image (CV_8UC3). Throws Error when
// the options fail Check() or the image is not CV_8UC3.
cv::Mat FelzenszwalbLabels(const cv::Mat& bgr, const FelzenszwalbOptions& options);

}  // namespace lineseg
