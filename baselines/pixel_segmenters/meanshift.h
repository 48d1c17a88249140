#pragma once
// Mean-shift segmentation, the method the paper's related-work section shows failing on
// indoor images (D. Comaniciu and P. Meer, "Mean Shift: A Robust Approach Toward Feature
// Space Analysis", IEEE TPAMI 24(5), 2002): mean-shift filtering in the joint spatial-colour
// domain, then connected regions of similar filtered colour, then small regions merged
// into their most similar neighbour.
//
// Steps (all parameters below):
//  1. The BGR image is converted to CIE L*u*v* (8-bit OpenCV scaling), the colour space of
//     Comaniciu and Meer, in which Euclidean distance approximates perceived difference.
//  2. cv::pyrMeanShiftFiltering: every pixel moves to the mode of the joint density with a
//     flat kernel of radius spatial_radius_px in (x, y) and colour_radius in (L, u, v).
//  3. Regions: 4-neighbours are joined (union-find) when their filtered colours are within
//     join_distance (Euclidean, L*u*v* units). After filtering, pixels of one mode differ by
//     far less than colour_radius, so join_distance is a fraction of it.
//  4. Regions smaller than min_region_px are merged, smallest first, into the 4-adjacent
//     region whose mean filtered colour is nearest (Comaniciu-Meer's pruning step).

#include <opencv2/core.hpp>
#include <string>

namespace lineseg {

struct MeanShiftOptions {
  // Spatial radius of the mean-shift window, px. 8 px at 384x288: several times the
  // width of an edge, well below the size of a door.
  double spatial_radius_px = 8.0;
  // Colour radius of the window, in 8-bit L*u*v* units. 16 separates a door from the wall
  // around it in typical indoor photos, and keeps shading gradients in one mode.
  double colour_radius = 16.0;
  // Levels of the Gaussian pyramid cv::pyrMeanShiftFiltering uses to speed up (0 = none).
  // 1 halves the cost; more levels make block artefacts along region borders.
  int max_pyramid_level = 1;
  // Mean-shift iterations per pixel stop after max_iterations or when the window moves
  // less than 1 unit (OpenCV's default criteria are 5 iterations / 1 unit).
  int max_iterations = 5;
  // Two 4-neighbours of filtered colour within this Euclidean L*u*v* distance join one
  // region. 4 = a quarter of colour_radius (see step 3 above).
  double join_distance = 4.0;
  // Regions smaller than this many pixels are merged into their nearest-colour neighbour.
  // 50 px as for felzenszwalb.h, so both baselines report regions of comparable grain.
  int min_region_px = 50;

  bool Check(std::string* error) const;
};

// Label image (CV_32SC1, labels 0..n-1, numbered in raster order of each region's first
// pixel) of an 8-bit BGR image (CV_8UC3). Throws Error when the options fail Check() or the
// image is not CV_8UC3.
cv::Mat MeanShiftLabels(const cv::Mat& bgr, const MeanShiftOptions& options);

}  // namespace lineseg
