#pragma once
// Stage 4: point link chains (paper Sec. III.B, Fig. 3).
//
// A chain is a run of 8-connected pixels of the thinned edge map, followed pixel by pixel
// and removed from the map as it is used, so every pixel belongs to at most one chain.
//
// Start order. Chains start first from the end pixels of the map (exactly one 8-neighbour)
// in raster order (rows top to bottom, each left to right), so an open curve is followed
// from one end to the other; then from every pixel still set, in raster order (closed
// curves and what junctions left). Every chain is grown from its start in both
// directions: first forwards, then backwards from the start's remaining neighbours, so a
// start in the middle of a curve does not split it.
//
// Next pixel. From the current end p of the chain the next pixel is the 8-neighbour still
// set whose step best continues the chain's recent direction: it maximises
//     cos(angle(step, p - q)),   q = the chain point (span - 1) points back from p
// (fewer if the chain is shorter); a one-point chain takes the first set neighbour in the
// order E, SE, S, SW, W, NW, N, NE. At a branch point the chain therefore goes straight on;
// the other branches stay in the map and become chains of their own, starting one pixel
// from the (now removed) branch pixel.
//
// Curvature: the string height. For the span s (default 5, the paper's "range of 5
// pixels") consecutive points w_1..w_s (the chain's last s - 1 points and the candidate),
//     h = max_{1 < i < s} dist(w_i, [w_1, w_s]),
// the largest Euclidean distance of the inner points from the closed chord segment
// between the first and the last (the segment, not its line, so a hairpin whose chord is
// shorter than the window still measures high). On a circle of radius r a chord of length
// c has sagitta c^2 / (8 r), so for s = 5 (c about 4 px) h is about 2 / r; at a right
// angle corner it reaches 1.41 px two pixels past the corner, while a digital straight
// line stays at or below about 0.6 px. The chain ends before a candidate with
// h > max_string_height_px; that candidate starts the next chain.
//
// Length: the number of points. Chains with at least min_length_points points are kept
// (the paper's text says "under the min length threshold"; its intent, dropping short
// chains, is "at least").

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace lineseg {

struct ChainOptions {
  // Number of consecutive chain points over which the string height is measured (the
  // paper: 5). Range [3, 50].
  int curvature_span_points = 5;

  // A chain ends before a point that lifts the string height above this, in pixels. At
  // span 5: 1.0 stops at right angles (1.41) and passes 45° bends (0.89) and digital
  // straight lines (<= 0.6). Tuned on York Urban (segmenter/README.md). Range (0, 10].
  double max_string_height_px = 1.0;

  // Chains with fewer points are dropped. An 8-connected chain of n points spans
  // (n - 1) to (n - 1) sqrt(2) pixels. Default 8: short pieces of an edge broken at
  // junctions are kept so that stage 5 can merge them; the final length filter is
  // LineFitOptions::min_length_px. Tuned on York Urban. Range [2, 100000].
  int min_length_points = 8;

  bool Check(std::string* error) const;
};

struct PointChain {
  std::vector<cv::Point> points;  // in order along the curve, 8-connected
};

// String height of `count` >= 2 points (see above): the largest distance of points[1..
// count-2] from the segment [points[0], points[count-1]]; 0 for count <= 2.
double StringHeight(const cv::Point* points, int count);

// Chains of a thinned binary CV_8UC1 map (non-zero = edge). Pixels on the image border
// are followed like any other. Throws lineseg::Error for another type or bad options.
std::vector<PointChain> FindPointChains(const cv::Mat& thinned, const ChainOptions& options);

}  // namespace lineseg
