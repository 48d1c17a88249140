#include "eval/metrics/region_metrics.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/option_checks.h"
#include "core/polygon_ops.h"
#include "eval/metrics/assignment.h"

namespace lineseg {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <typename T>
void RequireUniqueIds(const std::vector<T>& items, const char* what) {
  std::set<int> seen;
  for (const T& item : items) {
    if (!seen.insert(item.id).second) {
      throw Error(std::string("region metrics: ") + what + " id " + std::to_string(item.id) +
                  " appears more than once");
    }
  }
}

double MeanOr(double sum, int count) { return count > 0 ? sum / count : kNaN; }

}  // namespace

PreparedShape PrepareShape(const MultiPolygon& mp) {
  PreparedShape s;
  s.polygons = Union(mp, MultiPolygon{});
  s.area = Area(s.polygons);
  s.box = BoundsOf(s.polygons);
  return s;
}

bool RegionMetricOptions::Check(std::string* error) const {
  LINESEG_OPTION_FINITE("regions", min_object_area_px2);
  LINESEG_OPTION_GE("regions", min_object_area_px2, 0.0);
  LINESEG_OPTION_IN_OPEN_BELOW("regions", recall_min_iou, 0.0, 1.0);
  LINESEG_OPTION_IN_OPEN_BELOW("regions", over_segmentation_region_fraction, 0.0, 1.0);
  LINESEG_OPTION_IN_OPEN_BELOW("regions", under_segmentation_object_fraction, 0.0, 1.0);
  return true;
}

namespace {

// Pairwise intersection areas and IoUs of the scored objects (rows) and the regions.
struct PairAreas {
  Eigen::MatrixXd intersection, iou;
};

// Fills out->objects (id, class, area, exclusion) and the exclusion counts; returns the
// indices of the scored objects, in input order.
std::vector<int> ClassifyObjects(const std::vector<GroundTruthObject>& objects,
                                 const std::vector<PreparedShape>& shapes,
                                 const RegionMetricOptions& options, RegionScores* out) {
  std::vector<int> scored;
  out->objects.resize(objects.size());
  for (size_t k = 0; k < objects.size(); ++k) {
    ObjectScore& o = out->objects[k];
    o.id = objects[k].id;
    o.class_name = objects[k].class_name;
    o.area = shapes[k].area;
    if (o.class_name == "other" && !options.include_other) {
      o.excluded = "other";
      ++out->excluded_other_objects;
    } else if (o.area < options.min_object_area_px2) {
      o.excluded = "small";
      ++out->all.excluded_small;
      ++out->classes[o.class_name].excluded_small;
    } else {
      scored.push_back(static_cast<int>(k));
      out->classes[o.class_name];
    }
  }
  return scored;
}

PairAreas ComputePairAreas(const std::vector<PreparedShape>& object_shapes,
                           const std::vector<int>& scored,
                           const std::vector<PreparedShape>& region_shapes) {
  const int n = static_cast<int>(scored.size());
  const int m = static_cast<int>(region_shapes.size());
  PairAreas p{Eigen::MatrixXd::Zero(n, m), Eigen::MatrixXd::Zero(n, m)};
  for (int i = 0; i < n; ++i) {
    const PreparedShape& o = object_shapes[scored[i]];
    for (int j = 0; j < m; ++j) {
      const PreparedShape& r = region_shapes[j];
      if (!o.box.Overlaps(r.box)) continue;
      const double a = Area(Intersection(o.polygons, r.polygons));
      p.intersection(i, j) = a;
      const double uni = o.area + r.area - a;
      p.iou(i, j) = uni > 0.0 ? a / uni : 0.0;
    }
  }
  return p;
}

// The one-to-one matching (maximal total IoU), each object's best region, and the over- and
// under-segmentation counts of every pair.
void MatchAndCount(const std::vector<Region>& regions,
                   const std::vector<PreparedShape>& object_shapes,
                   const std::vector<PreparedShape>& region_shapes, const std::vector<int>& scored,
                   const PairAreas& pairs, const RegionMetricOptions& options,
                   RegionScores* out) {
  const int m = static_cast<int>(regions.size());
  const std::vector<int> match = MaxWeightAssignment(pairs.iou);
  for (size_t i = 0; i < scored.size(); ++i) {
    ObjectScore& o = out->objects[scored[i]];
    const int j = match[i];
    if (j >= 0 && pairs.iou(i, j) > 0.0) {
      o.matched_region_id = regions[j].id;
      o.matched_iou = pairs.iou(i, j);
      out->regions[j].matched_object_id = o.id;
      out->regions[j].matched_iou = o.matched_iou;
      ++out->matched_regions;
    }
    for (int jj = 0; jj < m; ++jj) {
      if (pairs.iou(i, jj) > o.best_iou) {
        o.best_iou = pairs.iou(i, jj);
        o.best_region_id = regions[jj].id;
      }
      const double piece = pairs.intersection(i, jj);
      if (piece > 0.0 &&
          piece >= options.over_segmentation_region_fraction * region_shapes[jj].area) {
        ++o.over_segmentation;
      }
      if (piece > 0.0 &&
          piece >= options.under_segmentation_object_fraction * object_shapes[scored[i]].area) {
        ++out->regions[jj].under_segmentation;
      }
    }
  }
}

// The means of every class and of all scored objects from the per-object and per-region
// scores (definitions in region_metrics.h).
void SummarizeClasses(const std::vector<int>& scored, const RegionMetricOptions& options,
                      RegionScores* out) {
  // Sums per class and overall.
  struct Sums {
    int count = 0, recalled = 0;
    double iou = 0.0, over = 0.0, area = 0.0, area_best_iou = 0.0;
  };
  std::map<std::string, Sums> class_sums;
  Sums all;
  for (int k : scored) {
    const ObjectScore& o = out->objects[k];
    for (Sums* s : {&all, &class_sums[o.class_name]}) {
      ++s->count;
      s->recalled += o.matched_iou >= options.recall_min_iou ? 1 : 0;
      s->iou += o.matched_iou;
      s->over += o.over_segmentation;
      s->area += o.area;
      s->area_best_iou += o.area * o.best_iou;
    }
  }
  auto fill = [](const Sums& s, double* mean_iou, double* recall, double* covering,
                 double* over) {
    *mean_iou = MeanOr(s.iou, s.count);
    *recall = MeanOr(s.recalled, s.count);
    *covering = s.area > 0.0 ? s.area_best_iou / s.area : kNaN;
    *over = MeanOr(s.over, s.count);
  };
  // Under-segmentation per class over the regions matched to an object of that class.
  std::map<int, std::string> class_of;
  for (const ObjectScore& o : out->objects) class_of[o.id] = o.class_name;
  std::map<std::string, std::pair<double, int>> under;  // class -> (sum, count)
  for (const RegionScore& r : out->regions) {
    if (r.matched_object_id < 0) continue;
    auto& u = under[class_of[r.matched_object_id]];
    u.first += r.under_segmentation;
    ++u.second;
  }
  for (auto& [name, c] : out->classes) {
    const Sums& s = class_sums[name];
    c.objects = s.count;
    fill(s, &c.mean_iou, &c.recall, &c.covering, &c.mean_over_segmentation);
    const auto u = under.find(name);
    c.mean_under_segmentation = u == under.end() ? kNaN : u->second.first / u->second.second;
  }
  out->all.objects = all.count;
  fill(all, &out->all.mean_iou, &out->all.recall, &out->all.covering,
       &out->all.mean_over_segmentation);
  double under_sum = 0.0;
  int spanning = 0;
  for (const RegionScore& r : out->regions) {
    if (r.under_segmentation == 0) continue;
    under_sum += r.under_segmentation;
    ++spanning;
  }
  out->all.mean_under_segmentation = MeanOr(under_sum, spanning);
}

}  // namespace

RegionScores ScoreRegions(const std::vector<GroundTruthObject>& objects,
                          const std::vector<Region>& regions,
                          const RegionMetricOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error("region metric options: " + error);
  RequireUniqueIds(objects, "ground-truth object");
  RequireUniqueIds(regions, "predicted region");

  RegionScores out;
  for (const char* c : {"floor", "ceiling", "wall", "door"}) out.classes[c];
  std::vector<PreparedShape> object_shapes(objects.size());
  for (size_t k = 0; k < objects.size(); ++k) object_shapes[k] = PrepareShape(objects[k].polygons);
  const std::vector<int> scored = ClassifyObjects(objects, object_shapes, options, &out);
  out.all.objects = static_cast<int>(scored.size());

  std::vector<PreparedShape> region_shapes(regions.size());
  out.regions.resize(regions.size());
  for (size_t k = 0; k < regions.size(); ++k) {
    region_shapes[k] = PrepareShape(regions[k].polygons);
    out.regions[k].id = regions[k].id;
    out.regions[k].area = region_shapes[k].area;
  }

  const PairAreas pairs = ComputePairAreas(object_shapes, scored, region_shapes);
  MatchAndCount(regions, object_shapes, region_shapes, scored, pairs, options, &out);
  SummarizeClasses(scored, options, &out);
  return out;
}

}  // namespace lineseg
