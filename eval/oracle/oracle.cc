#include "eval/oracle/oracle.h"

#include <algorithm>

#include "core/error.h"
#include "core/polygon_ops.h"

namespace lineseg::eval {
namespace {

double IntersectionArea(const PreparedShape& a, const PreparedShape& b) {
  if (!a.box.Overlaps(b.box)) return 0.0;
  return Area(Intersection(a.polygons, b.polygons));
}

// Whether each object is scored, by ScoreRegions' own rule (its `excluded` field), so the
// oracle can never drift from the metric.
std::vector<bool> ScoredObjects(const std::vector<GroundTruthObject>& objects,
                                const RegionMetricOptions& options) {
  const RegionScores none = ScoreRegions(objects, {}, options);
  std::vector<bool> scored(objects.size());
  for (size_t k = 0; k < objects.size(); ++k) scored[k] = none.objects[k].excluded.empty();
  return scored;
}

}  // namespace

std::vector<int> AssignFacesToObjects(const std::vector<GroundTruthObject>& objects,
                                      const std::vector<MultiPolygon>& faces,
                                      const RegionMetricOptions& options) {
  const std::vector<bool> scored = ScoredObjects(objects, options);
  std::vector<PreparedShape> object_shapes;
  object_shapes.reserve(objects.size());
  for (const GroundTruthObject& o : objects) object_shapes.push_back(PrepareShape(o.polygons));

  std::vector<int> owner(faces.size(), -1);
  for (size_t f = 0; f < faces.size(); ++f) {
    const PreparedShape face = PrepareShape(faces[f]);
    int best = -1;
    double best_area = 0.0;
    for (size_t k = 0; k < objects.size(); ++k) {
      const double a = IntersectionArea(face, object_shapes[k]);
      if (a > best_area) {  // strict: a tie keeps the object listed first
        best_area = a;
        best = static_cast<int>(k);
      }
    }
    if (best >= 0 && scored[best]) owner[f] = best;
  }
  return owner;
}

std::vector<Region> OracleRegions(const std::vector<GroundTruthObject>& objects,
                                           const std::vector<MultiPolygon>& faces,
                                           const std::vector<int>& owner,
                                           const std::vector<bool>& use) {
  if (owner.size() != faces.size() || (!use.empty() && use.size() != faces.size()))
    throw Error("oracle: " + std::to_string(faces.size()) + " faces but " +
                std::to_string(owner.size()) + " owners and " + std::to_string(use.size()) +
                " use flags");
  std::vector<std::vector<MultiPolygon>> parts(objects.size());
  for (size_t f = 0; f < faces.size(); ++f) {
    if (owner[f] < 0 || (!use.empty() && !use[f])) continue;
    parts.at(owner[f]).push_back(faces[f]);
  }
  std::vector<Region> regions;
  for (size_t k = 0; k < objects.size(); ++k) {
    if (parts[k].empty()) continue;
    Region r;
    r.id = objects[k].id;
    r.polygons = Union(parts[k]);
    regions.push_back(std::move(r));
  }
  return regions;
}

std::vector<ObjectLoss> DecomposeLoss(const std::vector<GroundTruthObject>& objects,
                                      const std::vector<Region>& regions,
                                      const RegionScores& scores) {
  if (scores.objects.size() != objects.size() || scores.regions.size() != regions.size())
    throw Error("loss decomposition: the scores are not of these objects and regions");
  std::vector<PreparedShape> region_shapes;
  std::vector<MultiPolygon> all_parts;
  for (const Region& r : regions) {
    region_shapes.push_back(PrepareShape(r.polygons));
    all_parts.push_back(region_shapes.back().polygons);
  }
  const MultiPolygon covered = Union(all_parts);

  std::vector<ObjectLoss> out;
  for (size_t k = 0; k < objects.size(); ++k) {
    const ObjectScore& score = scores.objects[k];
    if (!score.excluded.empty()) continue;
    const PreparedShape object = PrepareShape(objects[k].polygons);
    int matched = -1;
    std::vector<MultiPolygon> elsewhere;  // regions matched to other objects, near o
    for (size_t j = 0; j < regions.size(); ++j) {
      if (scores.regions[j].matched_object_id < 0) continue;
      if (scores.regions[j].matched_object_id == score.id) {
        matched = static_cast<int>(j);
      } else if (region_shapes[j].box.Overlaps(object.box)) {
        elsewhere.push_back(region_shapes[j].polygons);
      }
    }
    const MultiPolygon r = matched >= 0 ? region_shapes[matched].polygons : MultiPolygon{};
    const double r_area = matched >= 0 ? region_shapes[matched].area : 0.0;
    const double inter = Area(Intersection(object.polygons, r));
    const double uni = object.area + r_area - inter;
    const MultiPolygon rest = Difference(object.polygons, r);  // o \ r
    const double rest_area = Area(rest);
    const double holes = Area(Difference(rest, covered));
    const double absorbed = Area(Intersection(rest, Union(elsewhere)));
    ObjectLoss loss{score.id, score.class_name, {}};
    if (uni > 0.0) {
      loss.shares.holes = holes / uni;
      loss.shares.absorbed = absorbed / uni;
      // Clipper rounds each operation to 1/1024 px: clamp the remainder's rounding at 0.
      loss.shares.fragments = std::max(0.0, rest_area - holes - absorbed) / uni;
      loss.shares.spill = std::max(0.0, r_area - inter) / uni;
    }
    out.push_back(loss);
  }
  return out;
}

std::map<std::string, LossShares> MeanLossByClass(const std::vector<ObjectLoss>& losses) {
  std::map<std::string, std::pair<LossShares, int>> sums;
  for (const ObjectLoss& l : losses) {
    for (const std::string& c : {l.class_name, std::string("all")}) {
      auto& [s, n] = sums[c];
      s.holes += l.shares.holes;
      s.fragments += l.shares.fragments;
      s.absorbed += l.shares.absorbed;
      s.spill += l.shares.spill;
      ++n;
    }
  }
  std::map<std::string, LossShares> out;
  for (const auto& [c, sn] : sums) {
    const auto& [s, n] = sn;
    out[c] = {s.holes / n, s.fragments / n, s.absorbed / n, s.spill / n};
  }
  return out;
}

}  // namespace lineseg::eval
