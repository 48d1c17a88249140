#pragma once
// Regions of a label image, in the shape of the paper's objects: exact outline as a
// MultiPolygon with holes, mean YUV colour, area and neighbours. Shared by the pixel-based
// region segmenters (felzenszwalb.h, meanshift.h), so that they are scored like the paper's
// method.
//
// Outline convention. A region is the union of its pixels, pixel (x, y) being the square
// [x-0.5, x+0.5] x [y-0.5, y+0.5] (core/geometry.h). Its outline runs along pixel borders,
// so every vertex has half-integer coordinates and the outline's area equals the pixel
// count exactly. Pixels of one label are grouped into 4-connected pieces, one Polygon
// each; pieces that touch only at a corner are separate polygons that share that corner
// vertex. A piece's outer ring has positive shoelace area and its holes negative
// (core/geometry.h). Consistently with 4-connected pieces, the background is taken
// 8-connected: a cavity that opens to the outside only through a diagonal gap is no hole;
// the outer ring then touches itself at the gap's corner (a weakly simple ring, which
// Clipper and the shoelace formula handle exactly). Rings carry only their corners (no
// collinear vertices).

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "core/geometry.h"
#include "core/region.h"

namespace lineseg {

// Regions (core/region.h) of `labels` (CV_32SC1, any values), ordered by ascending label
// value; a region's index in the result is its id, and (*label_values)[id], when asked for,
// the value of its pixels. polygons: the exact pixel-border outline above; area ==
// pixel_count == the number of its pixels; faces = 0. `yuv` (CV_8UC3, same size) gives the
// mean colours; pass an empty Mat to leave them zero. Two regions are neighbours when a
// pixel of one is 4-adjacent to a pixel of the other. O(pixels). Throws Error on a type or
// size mismatch.
std::vector<Region> RegionsFromLabels(const cv::Mat& labels, const cv::Mat& yuv,
                                      std::vector<int>* label_values = nullptr);

}  // namespace lineseg
