#pragma once
// A class for every region (floor, ceiling, wall, door, other) from the Manhattan frame
// (segmenter/manhattan/manhattan.h): rules on each region's outline, its neighbours and its
// mean colour, no training. Works on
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
//  * Wall plane (with a frame): the region's non-vertical inner edges each point at the
//    closer of the horizontal vanishing points K d1, K d2; the one with more edge length is
//    its wall's horizontal direction h, the other one n the wall's normal. Each outline
//    vertex p is put on the plane n . X = 1 (X = r / (n . r), r = K^-1 [p; 1]) and given
//    plane coordinates (u, v) = (X . h, X . d0): a metric picture of the wall up to scale,
//    so a door (0.9 x 2.1 m) keeps its proportions however it is foreshortened.
//    plane_aspect = (v range) / (u range), plane_fill = plane area / (u range x v range)
//    (the region against its own rectangle in the wall, i.e. the perspective trapezoid, not
//    the image bounding box). Not defined (rectified false) when a vertex's ray is within
//    ~1 degree of the plane or the outline crosses the plane's vanishing line.
//  * Neighbours (Region::neighbours, after the first pass below): touches_ceiling /
//    touches_floor, and wall_contrast = |mean YUV - area-weighted mean YUV of its
//    wall-labelled neighbours| (a door is painted unlike its wall; a strip cut off a wall
//    by a shadow or a lamp's reflection has the wall's colour).
//  * Rules, two passes:
//    1. floor   below(R) >= 1 - plane_tolerance and vertical(R) <= wall_min_vertical, or
//               <= front_floor_max_vertical when R reaches the image's bottom row;
//       ceiling below(R) <= plane_tolerance and vertical(R) <= wall_min_vertical;
//       wall    otherwise, if R has inner edges; other when it has none (a region bounded
//               by the image border alone: no evidence).
//    2. door (replacing pass 1's class) when vertical(R) >= door_min_vertical, the box
//       straddles the horizon (top above, bottom below), area <= door_max_area_fraction of
//       the image, below(R) <= door_max_below, wall_contrast >= door_min_contrast (when
//       defined), and — with a rectified wall plane — plane_aspect in
//       [door_min_plane_aspect, door_max_plane_aspect] and plane_fill >= door_min_plane_fill;
//       without one (no frame, no horizontal edge) the image box instead: h / w in
//       [door_min_aspect, door_max_aspect] and area / box area >= door_min_fill.
//    Confidence: floor/ceiling |2 below - 1| (1 - vertical / wall_min_vertical) mixed
//    half-half with 1; wall min(1, vertical / wall_min_vertical) or, for a region on one
//    side of the horizon, 0.5; door 0.5 + 0.25 (how central its aspect is in its range +
//    how far its fill is from the minimum towards 1); other 0.2. Halved without a frame.
//  * Measured (lineseg eval --random 40 --seed 17 --methods lineseg, training corridors,
//    segmenter/MEASUREMENTS.md): the wall-plane aspect of the regions matching a door at
//    IoU >= 0.5 has median 2.8 but quartiles 2.0 and 4.5 (partial doors, frame errors on
//    doors seen at grazing angles), hence the wide range; their wall contrast median 43
//    levels against 19 for the other tall regions straddling the horizon.

#include <limits>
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
  // [0, 0.5]. Lines meeting the horizon at the vanishing point put a few pixels across it,
  // and a floor region often keeps a sliver of the wall foot: 0.15 instead of 0.1 gave floor
  // class IoU 0.674 -> 0.728, wall 0.581 -> 0.595, ceiling 0.731 -> 0.724 (training 17).
  double plane_tolerance = 0.15;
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
  // A region on the floor side of the horizon (below >= 1 - plane_tolerance) that reaches the
  // image's bottom row is floor up to this vertical fraction instead of wall_min_vertical,
  // [0, 1] (at most wall_min_vertical: off). The floor in front of the camera keeps the
  // vertical edges of the door jambs, pillar feet and wall corners it touches; a box on a
  // wall reaching the bottom row (a cabinet: two tall sides, ~0.75) stays a wall. Measured
  // on training seeds 17 (lineseg regions on the floor side reaching the bottom row):
  // vertical(R) in (0.25, 0.6] held 113k floor pixels against 0.1k wall pixels (19% of all
  // floor pixels had been classed wall), above 0.6 0.7k floor pixels. Class IoU, floor /
  // wall: training 0.715 / 0.625 -> 0.801 / 0.653, default suite 0.785 / 0.842 -> 0.894 /
  // 0.889, validation seeds 1001 0.751 / 0.669 -> 0.825 / 0.693.
  double front_floor_max_vertical = 0.6;
  // Door: vertical fraction, image-box aspect h / w and fill (used without a wall plane),
  // largest area fraction.
  double door_min_vertical = 0.45;   // [0, 1]: two vertical sides of a tall box are >= 0.6
  double door_min_aspect = 1.6;      // (0, inf): a door 0.9 x 2.1 m seen head-on is 2.3
  double door_max_aspect = 5.0;      // seen at an angle it narrows
  double door_min_fill = 0.75;       // [0, 1]: area / bounding-box area
  double door_max_area_fraction = 0.25;  // [0, 1]
  // Door, in its wall's plane (with a frame, RegionFeatures): height / width and fill.
  // A door is 1.95-2.3 m x 0.8-1.2 m (aspect 1.6-2.9); measured door regions spread wider
  // (above). Chosen on training seeds 17 by door F1 over a grid (aspect min 1.0/1.3/1.6,
  // max 5/6.5/8/12, fill 0.5-0.8, contrast 0-25, below 0.7-1): 1.3-8, 0.6, 10 levels, 0.8
  // gave door F1 0.185 -> 0.418 (P 0.409, R 0.427) and the default suite 0.048 -> 0.538.
  double door_min_plane_aspect = 1.3;  // (0, inf): 2.1 m / 0.9 m = 2.3 for a door
  double door_max_plane_aspect = 8.0;  // >= door_min_plane_aspect
  double door_min_plane_fill = 0.6;    // [0, 1]: a rectangle in its plane is 1
  // Door: YUV distance of its mean colour from its wall neighbours' at least this [levels],
  // [0, 442]; 0: off. A strip of the wall cut off by lines has the wall's colour.
  double door_min_contrast = 10.0;
  // Door: at most this fraction of its area below the horizon, [0, 1]. Cameras are below a
  // door's top (the rendered ones at 0.3-1.6 m, doors 1.95-2.3 m tall).
  double door_max_below = 0.8;

  bool Check(std::string* error) const;
};

// The measurements the rules use, per region (definitions above and per field).
struct RegionFeatures {
  double area = 0;          // [px^2], outer rings
  double below = 0;         // below(R)
  double inner_length = 0;  // [px] outline not on the image border
  double vertical = 0;      // vertical(R)
  double box_aspect = 0;    // bounding box h / w
  double box_fill = 0;      // area / bounding-box area
  bool straddles = false;   // box top above the horizon and bottom below (at its centre x)
  double area_fraction = 0; // area / image area
  bool touches_bottom = false;  // reaches the image's bottom row
  // Wall plane (with a frame): the horizontal direction (1 or 2) the region's non-vertical
  // inner edges point at most (by length), and the region rectified onto the plane spanned
  // by it and d0: rectified false when no edge is horizontal or the outline crosses the
  // plane's vanishing line (the plane seen edge-on).
  int wall_direction = -1;
  bool rectified = false;
  double plane_aspect = 0;  // height / width in the plane (scale-free)
  double plane_fill = 0;    // area / (width x height) in the plane
  // Neighbours (regions listed in Region::neighbours), after the first pass's labels.
  bool touches_ceiling = false, touches_floor = false;
  // |mean YUV - area-weighted mean YUV of its wall neighbours| [levels]; NaN without wall
  // neighbours or without colours (mean_yuv all zero).
  double wall_contrast = std::numeric_limits<double>::quiet_NaN();
};


// The features of each outline (no neighbour features: those need ClassifyRegions).
std::vector<RegionFeatures> MeasureRegions(const std::vector<MultiPolygon>& regions, int width,
                                           int height,
                                           const std::optional<ManhattanFrame>& frame,
                                           const SemanticsOptions& options);

// One label per region of `regions` (pixel coordinates of a width x height image), using
// their outlines, neighbours and mean colours; `features`, when given, receives each one's.
std::vector<RegionLabel> ClassifyRegions(const std::vector<Region>& regions, int width,
                                         int height,
                                         const std::optional<ManhattanFrame>& frame,
                                         const SemanticsOptions& options,
                                         std::vector<RegionFeatures>* features = nullptr);
// The same for bare outlines (regions without neighbours or colours).
std::vector<RegionLabel> ClassifyRegions(const std::vector<MultiPolygon>& regions, int width,
                                         int height,
                                         const std::optional<ManhattanFrame>& frame,
                                         const SemanticsOptions& options);

}  // namespace lineseg
