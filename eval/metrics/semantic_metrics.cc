#include "eval/metrics/semantic_metrics.h"

#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/option_checks.h"
#include "core/polygon_ops.h"
#include "eval/metrics/assignment.h"

namespace lineseg {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kNone = kSemanticColumns - 1;
constexpr int kDoor = 3;

double RatioOr(double num, double den) { return den > 0.0 ? num / den : kNaN; }

// kSemanticClasses lists the classes in RegionClass's order (core/region.h).
static_assert(static_cast<int>(RegionClass::kFloor) == 0 &&
              static_cast<int>(RegionClass::kDoor) == kDoor &&
              static_cast<int>(RegionClass::kOther) == 4);

// The class column of a region: its label's class, or "none" without a label.
int ColumnOf(const Region& r) {
  return r.label ? static_cast<int>(r.label->region_class) : kNone;
}

// Door detection counts of one frame (definitions in semantic_metrics.h).
void CountDoors(const std::vector<PreparedShape>& gt_doors, const std::vector<bool>& required,
                const std::vector<PreparedShape>& predicted, double match_iou,
                SemanticScores* out) {
  const int n = static_cast<int>(gt_doors.size());
  const int m = static_cast<int>(predicted.size());
  int n_required = 0;
  for (bool r : required) n_required += r ? 1 : 0;
  if (m == 0) {
    out->door_fn += n_required;
    return;
  }
  // Only pairs at or above the matching IoU carry weight, so the assignment maximises the
  // total IoU over admissible pairs.
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(n, m);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      if (!gt_doors[i].box.Overlaps(predicted[j].box)) continue;
      const double a = Area(Intersection(gt_doors[i].polygons, predicted[j].polygons));
      const double iou = RatioOr(a, gt_doors[i].area + predicted[j].area - a);
      if (iou >= match_iou) w(i, j) = iou;
    }
  }
  int tp = 0, ignored = 0;
  if (n > 0) {
    const std::vector<int> match = MaxWeightAssignment(w);
    for (int i = 0; i < n; ++i) {
      if (match[i] < 0 || w(i, match[i]) <= 0.0) continue;
      (required[i] ? tp : ignored) += 1;
    }
  }
  out->door_tp += tp;
  out->door_fp += m - tp - ignored;
  out->door_fn += n_required - tp;
}

}  // namespace

bool SemanticMetricOptions::Check(std::string* error) const {
  LINESEG_OPTION_IN_OPEN_BELOW("semantic", door_match_iou, 0.0, 1.0);
  LINESEG_OPTION_FINITE("semantic", min_object_area_px2);
  LINESEG_OPTION_GE("semantic", min_object_area_px2, 0.0);
  return true;
}

int SemanticClassIndex(const std::string& name) {
  for (size_t c = 0; c < kSemanticClasses.size(); ++c) {
    if (name == kSemanticClasses[c]) return static_cast<int>(c);
  }
  return -1;
}

void SemanticScores::Add(const SemanticScores& other) {
  for (size_t g = 0; g < confusion.size(); ++g) {
    for (int p = 0; p < kSemanticColumns; ++p) confusion[g][p] += other.confusion[g][p];
    gt_area[g] += other.gt_area[g];
    predicted_area[g] += other.predicted_area[g];
  }
  door_tp += other.door_tp;
  door_fp += other.door_fp;
  door_fn += other.door_fn;
}

double SemanticScores::Iou(int c) const { return RatioOr(Intersection(c), Union(c)); }
double SemanticScores::DoorPrecision() const { return RatioOr(door_tp, door_tp + door_fp); }
double SemanticScores::DoorRecall() const { return RatioOr(door_tp, door_tp + door_fn); }
double SemanticScores::DoorF1() const {
  return RatioOr(2.0 * door_tp, 2.0 * door_tp + door_fp + door_fn);
}

SemanticScores ScoreSemantics(const std::vector<GroundTruthObject>& objects,
                              const std::vector<Region>& regions,
                              const SemanticMetricOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error("semantic metric options: " + error);
  constexpr int kClasses = static_cast<int>(kSemanticClasses.size());
  std::vector<std::vector<MultiPolygon>> gt_parts(kClasses), predicted_parts(kClasses);
  std::vector<PreparedShape> gt_doors, predicted_doors;
  std::vector<bool> required;
  for (const GroundTruthObject& o : objects) {
    const int c = SemanticClassIndex(o.class_name);
    if (c < 0) {
      throw Error("ground-truth object " + std::to_string(o.id) + ": class \"" +
                  o.class_name + "\" is not one of floor, ceiling, wall, door, other");
    }
    gt_parts[c].push_back(o.polygons);
    if (c == kDoor) {
      gt_doors.push_back(PrepareShape(o.polygons));
      required.push_back(gt_doors.back().area >= options.min_object_area_px2);
    }
  }
  for (const Region& r : regions) {
    const int p = ColumnOf(r);
    if (p == kNone) continue;
    predicted_parts[p].push_back(r.polygons);
    if (p == kDoor) predicted_doors.push_back(PrepareShape(r.polygons));
  }

  SemanticScores out;
  std::vector<MultiPolygon> gt(kClasses), predicted(kClasses);
  for (int c = 0; c < kClasses; ++c) {
    gt[c] = Union(gt_parts[c]);
    predicted[c] = Union(predicted_parts[c]);
    out.gt_area[c] = Area(gt[c]);
    out.predicted_area[c] = Area(predicted[c]);
  }
  for (int g = 0; g < kClasses; ++g) {
    double labelled = 0.0;
    for (int p = 0; p < kClasses; ++p) {
      if (gt[g].empty() || predicted[p].empty()) continue;
      out.confusion[g][p] = Area(Intersection(gt[g], predicted[p]));
      labelled += out.confusion[g][p];
    }
    // Clipper's 1/1024 px rounding can leave a few 1e-6 px^2 of negative remainder.
    out.confusion[g][kNone] = std::max(0.0, out.gt_area[g] - labelled);
  }
  CountDoors(gt_doors, required, predicted_doors, options.door_match_iou, &out);
  return out;
}

}  // namespace lineseg
