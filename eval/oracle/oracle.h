#pragma once
// Where the IoU is lost: the oracle ceilings of a face-based segmentation and the loss
// decomposition of any segmentation, on exact polygons, under the matching and the rules
// of eval/metrics/region_metrics.h (ScoreRegions).
//
// Oracle of a set of faces (convex faces of an arrangement, or any disjoint pieces):
//   Each face f is given to the ground-truth object that covers most of its area,
//     owner(f) = argmax_o |f ∩ o| over ALL ground-truth objects (scored or not; ties go to
//     the object listed first), when that object is scored and |f ∩ owner| > 0;
//     otherwise f goes to nothing (owner -1): a face mostly over an "other" object (a
//     poster, a lamp), over an object excluded as too small, or over no object at all
//     takes part in no oracle region and is a hole of every object it touches.
//   The oracle region of a scored object o is the union of the faces given to it (and
//     among those only the faces `use` allows: the faces kept by stage 8 for the kept-faces
//     ceiling); an object no face is given to has no region. The oracle regions, one per
//     object and carrying the object's id, are scored by ScoreRegions like any method's.
//   So the oracle takes every per-face decision perfectly (keep it, and join it to the
//     right neighbours) and keeps the faces themselves: its IoU is what the faces allow.
//     It is not a strict upper bound on the matched IoU (giving a face that is 51% inside
//     an object with IoU 0.9 to it lowers that IoU), but it is the decision a perfect
//     merge would take face by face.
//
// Loss decomposition of a scored object o whose matched region is r (r = ∅ when
// unmatched), over the regions R of the segmentation, with U = |o ∪ r| (|o| when
// unmatched) and M = the union of the regions matched to other objects:
//   holes     = |o \ ∪R| / U          object pixels in no region
//   absorbed  = |(o \ r) ∩ M| / U     object pixels in a region matched to another object
//   fragments = |((o \ r) ∩ ∪R) \ M| / U
//                                     object pixels in regions no object was matched to
//                                     (pieces of the object that lost the one-to-one
//                                     matching to its matched region)
//   spill     = |r \ o| / U           pixels of the matched region outside the object
// These are disjoint parts of the symmetric difference, so
//   holes + absorbed + fragments + spill = (|o| + |r| - 2|o ∩ r|) / U = 1 - IoU(o, r)
// exactly (up to Clipper's 1/1024 px rounding). Means over the objects of a class sum to
// 1 - the class mean IoU. Where regions overlap (no method's do), a pixel in a region
// matched elsewhere counts as absorbed before fragment.

#include <map>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "eval/metrics/region_metrics.h"

namespace lineseg::eval {

// For every face, the index into `objects` of the scored object it is given to, or -1
// (the rule above; scoring rules from `options`). Throws Error like ScoreRegions.
std::vector<int> AssignFacesToObjects(const std::vector<GroundTruthObject>& objects,
                                      const std::vector<MultiPolygon>& faces,
                                      const RegionMetricOptions& options);

// The oracle regions: per scored object with at least one face given to it and allowed
// by `use` (empty `use`: every face), the union of those faces, id = the object's id, in
// the order of `objects`. `owner` is AssignFacesToObjects' result for the same faces.
std::vector<Region> OracleRegions(const std::vector<GroundTruthObject>& objects,
                                           const std::vector<MultiPolygon>& faces,
                                           const std::vector<int>& owner,
                                           const std::vector<bool>& use);

// Shares of 1 - IoU of one scored object (definitions above), each in [0, 1].
struct LossShares {
  double holes = 0.0, fragments = 0.0, absorbed = 0.0, spill = 0.0;
  double Sum() const { return holes + fragments + absorbed + spill; }
};

struct ObjectLoss {
  int id = 0;
  std::string class_name;
  LossShares shares;
};

// The decomposition for every scored object of `scores` (= ScoreRegions(objects, regions,
// options) for the same inputs), in the order of `objects`.
std::vector<ObjectLoss> DecomposeLoss(const std::vector<GroundTruthObject>& objects,
                                      const std::vector<Region>& regions,
                                      const RegionScores& scores);

// Mean shares per class over its objects, plus "all" over every object. Classes without
// objects are absent.
std::map<std::string, LossShares> MeanLossByClass(const std::vector<ObjectLoss>& losses);

}  // namespace lineseg::eval
