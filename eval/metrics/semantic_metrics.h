#pragma once
// Semantic accuracy of a segmentation's region classes (floor, ceiling, wall, door, other;
// segmenter/semantics/semantics.h) against the ground truth's object classes, on exact
// polygons (Clipper, core/polygon_ops.h), never on rasters.
//
// Definitions, for one frame. GT_c is the union of every ground-truth object of class c
// (all objects, small ones and "other" included: a semantic label is per pixel), P_c the
// union of the predicted regions labelled c; a region without a label counts as class
// "none", and so does every pixel in no region.
//   confusion(g, p) = |GT_g ∩ P_p| for g in kSemanticClasses and p in kSemanticClasses or
//     "none"; the "none" column is |GT_g| minus the row's sum over the five classes (pixels
//     of g in no labelled region). Areas in px^2.
//   I_c = confusion(c, c), U_c = |GT_c| + |P_c| - I_c.
// Over a set of frames, the semantic IoU of class c is sum I_c / sum U_c (intersections
// and unions summed over frames, as PASCAL VOC and Cityscapes do), NaN when sum U_c is 0.
// All of the above are sums, so a frame set's scores are the sum of its frames'
// (SemanticScores::Add).
//
// Door detection: a predicted door (a region labelled door) matches a ground-truth door at
// IoU >= door_match_iou, one to one (Hungarian matching maximising the total IoU over the
// pairs at or above it). Ground-truth doors below min_object_area_px2 are not required: a
// predicted door matching only such a door is neither a true nor a false positive.
//   tp = matched pairs, fp = predicted doors - tp - predicted doors matching a small door,
//   fn = required doors - tp; precision = tp / (tp + fp), recall = tp / (tp + fn),
//   F1 = 2 tp / (2 tp + fp + fn), each NaN with a zero denominator.

#include <array>
#include <string>
#include <vector>

#include "core/region.h"
#include "eval/metrics/region_metrics.h"

namespace lineseg {

// Rows of the confusion matrix; its columns are these and then "none".
inline constexpr std::array<const char*, 5> kSemanticClasses = {"floor", "ceiling", "wall",
                                                                 "door", "other"};
inline constexpr int kSemanticColumns = 6;  // the five classes and "none"

struct SemanticMetricOptions {
  // A predicted door matches a ground-truth door at this IoU or more. In (0, 1].
  double door_match_iou = 0.5;
  // Ground-truth doors below this area [px^2] are not required (region_metrics.h). >= 0.
  double min_object_area_px2 = 200.0;
  bool Check(std::string* error) const;
};

struct SemanticScores {
  // confusion[g][p] [px^2], g over kSemanticClasses, p over them and "none".
  std::array<std::array<double, kSemanticColumns>, kSemanticClasses.size()> confusion{};
  std::array<double, kSemanticClasses.size()> gt_area{}, predicted_area{};
  int door_tp = 0, door_fp = 0, door_fn = 0;

  // Sums another frame's (or frame set's) scores into this one.
  void Add(const SemanticScores& other);
  double Intersection(int c) const { return confusion[c][c]; }
  double Union(int c) const { return gt_area[c] + predicted_area[c] - confusion[c][c]; }
  double Iou(int c) const;  // NaN when the union is 0
  double DoorPrecision() const;
  double DoorRecall() const;
  double DoorF1() const;
};

// Index of a class name in kSemanticClasses, or -1.
int SemanticClassIndex(const std::string& name);

// Throws Error on bad options or an object class outside kSemanticClasses.
SemanticScores ScoreSemantics(const std::vector<GroundTruthObject>& objects,
                              const std::vector<Region>& regions,
                              const SemanticMetricOptions& options);

}  // namespace lineseg
