#pragma once
// A class for every region (floor, ceiling, wall, door, other) from the Manhattan frame
// (segmenter/manhattan/manhattan.h): rules on each region's outline, no training. Works on
// any method's regions (outlines in pixel coordinates), so pixel baselines can be classed
// with a frame from lines detected on the same image.
//
// Definitions, for one region R (its outer rings; holes are ignored: a door cut out of a
// wall does not change the wall's outline orientation):
//  * Horizon: the frame's, a x + b y + c = 0 with the sign chosen so that s(p) = a x + b y + c
//    grows downwards (b > 0); without a frame, or when |b| < 0.1 (the camera rolled by more
//    than ~84 degrees), the image row (H - 1) / 2 and the image vertical stand in for it
//    (`position alone`, confidences halved).
//  * below(R): the fraction of R's area on the downward side of the horizon (each outer ring
//    clipped by the half-plane, Sutherland-Hodgman, shoelace areas).
//  * Outline: each outer ring straightened first (Douglas-Peucker at outline_tolerance_px),
//    so that a pixel method's staircase along a slanted boundary counts as that boundary's
//    direction, not as unit steps that are half vertical.
//  * Boundary orientation: every outline edge not lying on the image border (both ends
//    within 1 px of one border) is vertical when it points at the vertical vanishing point
//    K d0 within edge_angle_deg (the angle between the edge and the line from its midpoint
//    to K d0, as in the Manhattan stage); without a frame, when it is within edge_angle_deg
//    of the image vertical. vertical(R) = vertical edge length / inner edge length.
//  * Rules, in order:
//      door    vertical(R) >= door_min_vertical, its bounding box h / w in
//              [door_min_aspect, door_max_aspect], area / box area >= door_min_fill (a
//              quadrilateral), the box straddles the horizon (top above, bottom below)
//              and area <= door_max_area_fraction of the image;
//      floor   below(R) >= 1 - plane_tolerance and vertical(R) <= wall_min_vertical;
//      ceiling below(R) <= plane_tolerance and vertical(R) <= wall_min_vertical;
//      wall    otherwise, if R has inner edges; other when it has none (a region bounded
//              by the image border alone: no evidence).
//    Confidence: floor/ceiling |2 below - 1| (1 - vertical / wall_min_vertical) mixed
//    half-half with 1; wall min(1, vertical / wall_min_vertical) or, for a region on one
//    side of the horizon, 0.5; door the product of how far inside its bounds each test
//    is, at least 0.5; other 0.2. Halved without a frame.

#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/region.h"
#include "segmenter/manhattan/manhattan.h"

namespace lineseg {

// RegionClass and RegionLabel: core/region.h.
// "floor", "ceiling", "wall", "door", "other".
const char* RegionClassName(RegionClass c);
// Throws Error naming `where` for another name.
RegionClass RegionClassFromName(const std::string& name, const std::string& where);

// The straightening of a pixel method's outline [px]: a staircase along pixel borders lies
// within 1 px of the line it traces, and the corners of a real boundary much farther out.
// Measured (lineseg eval, class IoU of Felzenszwalb): floor 0.025 -> 0.586 and ceiling
// 0.009 -> 0.784 on the training seeds 17, 0.014 -> 0.548 and 0.018 -> 0.806 on the
// validation seeds 1001.
inline constexpr double kPixelOutlineTolerancePx = 1.5;

struct SemanticsOptions {
  // An outline edge counts as vertical within this angle [deg], (0, 30]. 4 degrees: the
  // Manhattan stage's 2 degrees plus the outline's snapping on short edges.
  double edge_angle_deg = 4.0;
  // Floor and ceiling: at most this fraction of the area on the wrong side of the horizon,
  // [0, 0.5]. Lines meeting the horizon at the vanishing point put a few pixels across it.
  double plane_tolerance = 0.1;
  // Outlines are straightened at this distance [px], [0, 10] (0: as they are) before their
  // edge directions are measured. 0 for line methods, whose outlines are straight by
  // construction; kPixelOutlineTolerancePx for pixel methods.
  double outline_tolerance_px = 0.0;
  // What outline_tolerance_px becomes for a pixel method's regions [px], [0, 10]
  // (baselines/registry: the pixel methods' outlines are pixel staircases).
  double pixel_outline_tolerance_px = kPixelOutlineTolerancePx;
  // A region with at least this fraction of vertical inner boundary is a wall (or door),
  // [0, 1]: floor and ceiling outlines run along depth and cross directions only.
  double wall_min_vertical = 0.25;
  // Door: vertical fraction, box aspect h / w, fill, largest area fraction.
  double door_min_vertical = 0.45;   // [0, 1]: two vertical sides of a tall box are >= 0.6
  double door_min_aspect = 1.6;      // (0, inf): a door 0.9 x 2.1 m seen head-on is 2.3
  double door_max_aspect = 5.0;      // seen at an angle it narrows
  double door_min_fill = 0.75;       // [0, 1]: area / bounding-box area
  double door_max_area_fraction = 0.25;  // [0, 1]

  bool Check(std::string* error) const;
};


// One label per region of `regions` (pixel coordinates of a width x height image).
std::vector<RegionLabel> ClassifyRegions(const std::vector<MultiPolygon>& regions, int width,
                                         int height,
                                         const std::optional<ManhattanFrame>& frame,
                                         const SemanticsOptions& options);

}  // namespace lineseg
