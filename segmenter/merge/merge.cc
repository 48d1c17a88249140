#include "segmenter/merge/merge.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <tuple>

#include "core/disjoint_sets.h"
#include "core/error.h"

namespace lineseg {

bool MergeOptions::Check(std::string* error) const {
  std::ostringstream e;
  if (!(weight_y >= 0 && weight_u >= 0 && weight_v >= 0) ||
      !(weight_y + weight_u + weight_v > 0)) {
    e << "merge.weight_y/weight_u/weight_v must be >= 0 and not all 0, got " << weight_y << ", "
      << weight_u << ", " << weight_v;
  } else if (!(max_colour_distance >= 0 && max_colour_distance <= 500)) {
    e << "merge.max_colour_distance must be in [0, 500] levels, got " << max_colour_distance;
  } else if (!(region_scale >= 0 && region_scale <= 1e9)) {
    e << "merge.region_scale must be in [0, 1e9] levels x px, got " << region_scale;
  } else if (!(min_step >= 0 && min_step <= 500)) {
    e << "merge.min_step must be in [0, 500] levels, got " << min_step;
  } else if (!(max_step >= 0 && max_step <= 500)) {
    e << "merge.max_step must be in [0, 500] levels, got " << max_step;
  } else if (!(noise_factor >= 0 && noise_factor <= 20)) {
    e << "merge.noise_factor must be in [0, 20], got " << noise_factor;
  } else if (!(max_region_distance >= 0 && max_region_distance <= 500)) {
    e << "merge.max_region_distance must be in [0, 500] levels, got " << max_region_distance;
  } else if (!(max_supported_step >= 0 && max_supported_step <= 500)) {
    e << "merge.max_supported_step must be in [0, 500] levels, got " << max_supported_step;
  } else if (!step.Check(error)) {
    return false;
  }
  if (e.str().empty()) return true;
  if (error) *error = e.str();
  return false;
}

double ColourDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const MergeOptions& o) {
  const Eigen::Vector3d d = a - b;
  return std::sqrt(o.weight_y * d[0] * d[0] + o.weight_u * d[1] * d[1] + o.weight_v * d[2] * d[2]);
}

double StepWeight(const EdgeStep& step, const MergeOptions& o) {
  if (step.samples == 0) return std::numeric_limits<double>::infinity();
  const Eigen::Vector3d& s = step.step;
  const double w =
      std::sqrt(o.weight_y * s[0] * s[0] + o.weight_u * s[1] * s[1] + o.weight_v * s[2] * s[2]);
  return std::max(0.0, w - o.noise_factor * step.noise_sd);
}

namespace {

// Regions numbered by their smallest face id; faces with assigned[f] false stay -1.
void NumberRegions(DisjointSets* sets, const std::vector<char>& assigned, MergeResult* result) {
  const int n = static_cast<int>(assigned.size());
  result->region_of_face.assign(n, -1);
  std::vector<int> region_of_root(n, -1);
  for (int f = 0; f < n; ++f) {
    if (!assigned[f]) continue;
    const int r = sets->Find(f);
    if (region_of_root[r] < 0) region_of_root[r] = result->num_regions++;
    result->region_of_face[f] = region_of_root[r];
  }
}

MergeResult MergeByEvidence(const Arrangement& arrangement, const std::vector<FaceStats>& stats,
                            const MergeOptions& options, const std::vector<EdgeStep>& steps) {
  const int n = static_cast<int>(stats.size());
  // In the main pass: kept faces, and failed faces when included.
  std::vector<char> in_main(n, 0);
  for (int f = 0; f < n; ++f) {
    in_main[f] = stats[f].kept || (options.include_failed_faces && !stats[f].too_small);
  }
  struct Candidate {
    double w;
    int edge, fa, fb;
    bool operator<(const Candidate& o) const { return w < o.w || (w == o.w && edge < o.edge); }
  };
  std::vector<Candidate> main_edges, other_edges;
  for (int e = 0; e < arrangement.NumEdges(); ++e) {
    const HalfEdgeId h(2 * e);
    const int fa = arrangement.Face(h).value, fb = arrangement.Face(Arrangement::Twin(h)).value;
    if (fa < 0 || fb < 0 || fa >= n || fb >= n || fa == fb) continue;
    const double w = StepWeight(steps[e], options);
    if (in_main[fa] && in_main[fb]) {
      if (!std::isfinite(w) || w > options.max_step) continue;
      if (arrangement.edge(h).supported && w > options.max_supported_step) continue;
      main_edges.push_back({w, e, fa, fb});
    } else if (in_main[fa] != in_main[fb] || options.attach_small_faces) {
      other_edges.push_back({w, e, fa, fb});
    }
  }
  std::sort(main_edges.begin(), main_edges.end());

  DisjointSets sets(n);
  std::vector<Eigen::Vector3d> sum(n);
  std::vector<int64_t> count(n);
  std::vector<double> internal(n, 0.0);  // Int(C) per root
  for (int f = 0; f < n; ++f) sum[f] = stats[f].sum, count[f] = stats[f].count;
  const auto tolerance = [&](int root) {
    return internal[root] + options.region_scale / std::max<int64_t>(1, count[root]);
  };
  const auto unite = [&](int ra, int rb) {
    const int root = sets.Unite(ra, rb), other = root == ra ? rb : ra;
    sum[root] += sum[other];
    count[root] += count[other];
    return root;
  };
  const bool colour_guard = options.max_region_distance < 500;
  MergeResult result;
  for (const Candidate& c : main_edges) {
    const int ra = sets.Find(c.fa), rb = sets.Find(c.fb);
    if (ra == rb) continue;
    if (c.w > std::max(options.min_step, std::min(tolerance(ra), tolerance(rb)))) continue;
    if (colour_guard && count[ra] > 0 && count[rb] > 0 &&
        ColourDistance(sum[ra] / count[ra], sum[rb] / count[rb], options) >
            options.max_region_distance) {
      continue;
    }
    const double int_ab = std::max({internal[ra], internal[rb], c.w});
    internal[unite(ra, rb)] = int_ab;
    ++result.num_merges;
  }

  std::vector<char> assigned = in_main;
  if (options.attach_small_faces) {
    // Attach passes: every unassigned face joins the assigned neighbour region closest to
    // it in colour (D between the face's mean and the region's; w for a face without
    // pixels), ties by edge order; repeated until no face changes (a chain of slivers
    // attaches from its assigned end).
    std::sort(other_edges.begin(), other_edges.end());
    bool changed = true;
    while (changed) {
      changed = false;
      std::vector<double> best(n, std::numeric_limits<double>::infinity());
      std::vector<int> best_root(n, -1);
      for (const Candidate& c : other_edges) {
        for (int side = 0; side < 2; ++side) {
          const int f = side ? c.fb : c.fa, g = side ? c.fa : c.fb;
          if (assigned[f] || !assigned[g]) continue;
          const int rg = sets.Find(g);
          const double score =
              stats[f].count > 0 && count[rg] > 0
                  ? ColourDistance(stats[f].mean, sum[rg] / count[rg], options)
                  : c.w;
          if (score < best[f] || best_root[f] < 0) best[f] = score, best_root[f] = rg;
        }
      }
      for (int f = 0; f < n; ++f) {
        if (assigned[f] || best_root[f] < 0) continue;
        unite(sets.Find(best_root[f]), f);
        assigned[f] = 1;
        changed = true;
      }
    }
    // Faces with no assigned neighbour at all (an island of slivers): their own region.
    for (int f = 0; f < n; ++f) assigned[f] = 1;
  }
  NumberRegions(&sets, assigned, &result);
  for (int f = 0; f < n; ++f) {
    if (result.region_of_face[f] >= 0) continue;
    ++result.num_unassigned_faces;
    result.unassigned_pixels += stats[f].count;
  }
  return result;
}

}  // namespace

MergeResult MergeFaces(const Arrangement& arrangement, const std::vector<FaceStats>& stats,
                       const MergeOptions& options, const std::vector<EdgeStep>* steps) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (options.rule == MergeRule::kEvidence) {
    if (!steps || static_cast<int>(steps->size()) != arrangement.NumEdges()) {
      throw Error("MergeFaces: the evidence rule needs one edge step per edge (MeasureEdgeSteps)");
    }
    return MergeByEvidence(arrangement, stats, options, *steps);
  }
  const int n = static_cast<int>(stats.size());
  // Candidate edges: both faces bounded, kept and distinct; the edge unsupported.
  std::vector<std::tuple<double, int, int, int>> candidates;  // (D, edge, face a, face b)
  for (int e = 0; e < arrangement.NumEdges(); ++e) {
    const HalfEdgeId h(2 * e);
    if (arrangement.edge(h).supported) continue;
    const int fa = arrangement.Face(h).value, fb = arrangement.Face(Arrangement::Twin(h)).value;
    if (fa < 0 || fb < 0 || fa >= n || fb >= n || fa == fb) continue;
    if (!stats[fa].kept || !stats[fb].kept) continue;
    candidates.emplace_back(ColourDistance(stats[fa].mean, stats[fb].mean, options), e, fa, fb);
  }
  std::sort(candidates.begin(), candidates.end());

  DisjointSets sets(n);  // the root of a set is its smallest face id
  // Running pixel sums per root, for the region means.
  std::vector<Eigen::Vector3d> sum(n);
  std::vector<int64_t> count(n);
  for (int f = 0; f < n; ++f) sum[f] = stats[f].sum, count[f] = stats[f].count;

  MergeResult result;
  for (const auto& [d_faces, e, fa, fb] : candidates) {
    const int ra = sets.Find(fa), rb = sets.Find(fb);
    if (ra == rb) continue;
    const double d = options.compare_region_means
                         ? ColourDistance(sum[ra] / count[ra], sum[rb] / count[rb], options)
                         : d_faces;
    if (d > options.max_colour_distance) continue;
    const int root = sets.Unite(ra, rb), other = root == ra ? rb : ra;
    sum[root] += sum[other];
    count[root] += count[other];
    ++result.num_merges;
  }
  std::vector<char> kept(n);
  for (int f = 0; f < n; ++f) kept[f] = stats[f].kept;
  NumberRegions(&sets, kept, &result);
  for (int f = 0; f < n; ++f) {
    if (kept[f]) continue;
    ++result.num_unassigned_faces;
    result.unassigned_pixels += stats[f].count;
  }
  return result;
}

}  // namespace lineseg
