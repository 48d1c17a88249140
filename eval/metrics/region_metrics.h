#pragma once
// Region accuracy of a segmentation against ground-truth objects, on exact polygons.
//
// Inputs are ground-truth objects (id, class, MultiPolygon, e.g. from gt.json) and
// predicted regions (id, MultiPolygon, e.g. from a lineseg.segmentation/1 file), in the
// pixel coordinates of core/geometry.h. All areas and intersections are computed on the
// polygons with Clipper (core/polygon_ops.h), exact to 1/1024 px, never on rasters.
//
// Definitions, for a scored object o and a region r (|.| is area, I(o, r) = |o ∩ r|):
//   IoU(o, r) = I / (|o| + |r| - I).
//   Scored objects: |o| >= min_object_area_px2 and (class != "other" or include_other).
//     The others are reported with the reason and counted, and take no part in anything
//     below (in particular they are not matched: a region over a poster is then simply
//     an unmatched region).
//   Matching: one-to-one between scored objects and regions maximising sum IoU (Hungarian,
//     eval/metrics/assignment.h); a pair with IoU 0 is no match. An unmatched object
//     scores matched_iou = 0.
//   mean_iou: mean of matched_iou over scored objects (per class: over that class).
//   recall: fraction of scored objects with matched_iou >= recall_min_iou.
//   covering: sum_o |o| max_r IoU(o, r) / sum_o |o| (segmentation covering of the ground
//     truth, Arbeláez et al. PAMI 2011: best IoU per object, not one-to-one, area-weighted).
//   over-segmentation of o: the number of regions r with I(o, r) > 0 and
//     I(o, r) >= over_segmentation_region_fraction * |r|, i.e. regions lying mostly inside
//     o (default: at least half of the region). A perfect segmentation gives 1; an object
//     cut in two gives 2; an object no region lies mostly inside gives 0.
//   under-segmentation of r: the number of scored objects o with I(o, r) > 0 and
//     I(o, r) >= under_segmentation_object_fraction * |o|, i.e. objects r covers mostly
//     (default: at least half of the object). One region over a wall and a door gives 2.
//   mean_over_segmentation: mean over scored objects; mean_under_segmentation: mean over
//     regions that span at least one scored object.
// A mean over no object is NaN (written as null in JSON).

#include <map>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/polygon_ops.h"
#include "core/region.h"

namespace lineseg {

struct GroundTruthObject {
  int id = 0;
  std::string class_name;  // floor, ceiling, wall, door, other
  MultiPolygon polygons;
};

struct RegionMetricOptions {
  // Objects whose visible area is below this (px^2) are excluded and counted: a sliver of
  // a wall at the image border or a door seen edge-on cannot be segmented meaningfully
  // and would dominate the mean. 200 px^2 is about 0.2% of a 384x288 frame, the size of
  // a 14x14 px patch. >= 0.
  double min_object_area_px2 = 200.0;
  // An object is recalled when its one-to-one matched IoU reaches this. In (0, 1].
  double recall_min_iou = 0.5;
  // A region is a piece of an object when at least this fraction of the region's area
  // lies inside the object (over-segmentation count). In (0, 1].
  double over_segmentation_region_fraction = 0.5;
  // A region spans an object when it covers at least this fraction of the object's area
  // (under-segmentation count). In (0, 1].
  double under_segmentation_object_fraction = 0.5;
  // Score objects of class "other" (distractors, lamps, baseboards) too. Off by default:
  // the method segments structure (floor, ceiling, walls, doors), and the others are small
  // things that are not its target.
  bool include_other = false;

  bool Check(std::string* error) const;
};

struct ObjectScore {
  int id = 0;
  std::string class_name;
  double area = 0.0;
  // "" when scored, else "small" (below min_object_area_px2) or "other".
  std::string excluded;
  int matched_region_id = -1;  // -1: unmatched
  double matched_iou = 0.0;
  int best_region_id = -1;
  double best_iou = 0.0;
  int over_segmentation = 0;
};

struct RegionScore {
  int id = 0;
  double area = 0.0;
  int matched_object_id = -1;
  double matched_iou = 0.0;
  int under_segmentation = 0;
};

// The scores of one class of objects, or of all of them: the one metric type every row of
// lineseg.results and every golden is read from. NaN where undefined (no object; for
// mean_under_segmentation: no region spanning an object of the class).
struct ClassScore {
  int objects = 0;         // scored objects of the class
  int excluded_small = 0;  // objects of the class below the minimum area
  double mean_iou = 0.0;
  double recall = 0.0;     // at recall_min_iou
  double covering = 0.0;
  double mean_over_segmentation = 0.0;
  // Per class: over the regions matched to an object of the class; for all objects: over
  // the regions spanning at least one scored object (see above).
  double mean_under_segmentation = 0.0;
};

struct RegionScores {
  std::vector<ObjectScore> objects;  // input order
  std::vector<RegionScore> regions;  // input order
  // Always holds floor, ceiling, wall and door, plus every other class that has a scored
  // object; sorted by name.
  std::map<std::string, ClassScore> classes;
  ClassScore all;  // every scored object (all.objects scored, all.excluded_small excluded)
  int excluded_other_objects = 0;
  int matched_regions = 0;
};

// A MultiPolygon as every area here is measured: normalised by Clipper (overlapping parts
// merged, orientation fixed), so that its area is the area of its point set, with its
// bounding box to skip pairs that cannot meet.
struct PreparedShape {
  MultiPolygon polygons;
  double area = 0.0;
  BoundingBox box;
};
PreparedShape PrepareShape(const MultiPolygon& mp);

// Throws Error when the options fail Check() or ids repeat.
RegionScores ScoreRegions(const std::vector<GroundTruthObject>& objects,
                          const std::vector<Region>& regions,
                          const RegionMetricOptions& options);

}  // namespace lineseg
