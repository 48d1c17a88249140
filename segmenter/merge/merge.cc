#include "segmenter/merge/merge.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <unordered_map>
#include <sstream>
#include <tuple>

#include "core/disjoint_sets.h"
#include "core/error.h"
#include "core/option_checks.h"

namespace lineseg {

bool MergeOptions::Check(std::string* error) const {
  LINESEG_OPTION_GE("merge", weight_y, 0.0);
  LINESEG_OPTION_GE("merge", weight_u, 0.0);
  LINESEG_OPTION_GE("merge", weight_v, 0.0);
  LINESEG_OPTION_RULE("merge", weight_y + weight_u + weight_v > 0,
                      "merge.weight_y + weight_u + weight_v > 0");
  LINESEG_OPTION_IN("merge", max_colour_distance, 0.0, 500.0);
  LINESEG_OPTION_IN("merge", region_scale, 0.0, 1e9);
  LINESEG_OPTION_IN("merge", min_step, 0.0, 500.0);
  LINESEG_OPTION_IN("merge", max_step, 0.0, 500.0);
  LINESEG_OPTION_IN("merge", noise_factor, 0.0, 20.0);
  LINESEG_OPTION_IN("merge", max_region_distance, 0.0, 500.0);
  LINESEG_OPTION_IN("merge", max_supported_step, 0.0, 500.0);
  LINESEG_OPTION_IN("merge", depth_split, 0.0, 10.0);
  LINESEG_OPTION_NESTED(step);
  return true;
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

// A candidate merge across one arrangement edge: its step weight w (StepWeight).
struct Candidate {
  double w;
  int edge, fa, fb;
  bool operator<(const Candidate& o) const { return w < o.w || (w == o.w && edge < o.edge); }
};

// The edges between two faces of the main pass (`main`, ascending w, without those whose
// step exceeds max_step, or max_supported_step on a detected segment), and the edges with
// a face outside it (`other`, ascending w; all of them when attach_small_faces).
struct Candidates {
  std::vector<Candidate> main, other;
};

Candidates CollectCandidates(const Arrangement& arrangement, const std::vector<char>& in_main,
                             const MergeOptions& options, const std::vector<EdgeStep>& steps) {
  const int n = static_cast<int>(in_main.size());
  Candidates c;
  for (int e = 0; e < arrangement.NumEdges(); ++e) {
    const HalfEdgeId h(2 * e);
    const int fa = arrangement.Face(h).value, fb = arrangement.Face(Arrangement::Twin(h)).value;
    if (fa < 0 || fb < 0 || fa >= n || fb >= n || fa == fb) continue;
    const double w = StepWeight(steps[e], options);
    if (in_main[fa] && in_main[fb]) {
      if (!std::isfinite(w) || w > options.max_step) continue;
      if (arrangement.edge(h).supported && w > options.max_supported_step) continue;
      c.main.push_back({w, e, fa, fb});
    } else if (in_main[fa] != in_main[fb] || options.attach_small_faces) {
      c.other.push_back({w, e, fa, fb});
    }
  }
  std::sort(c.main.begin(), c.main.end());
  std::sort(c.other.begin(), c.other.end());
  return c;
}

// Regions being grown: union-find over the faces, with each root's colour sum, pixel count,
// internal difference Int(C) (the largest w merged into it) and horizon span (depth split).
struct GrowingRegions {
  GrowingRegions(const std::vector<FaceStats>& stats, const std::vector<FaceSpans>* spans,
                 double split_margin)
      : sets(static_cast<int>(stats.size())), internal(stats.size(), 0.0),
        span(spans ? *spans : std::vector<FaceSpans>()), margin(split_margin) {
    for (const FaceStats& s : stats) sum.push_back(s.sum), count.push_back(s.count);
    if (span.size() != stats.size()) span.clear();
  }
  int Unite(int ra, int rb) {
    const int root = sets.Unite(ra, rb), other = root == ra ? rb : ra;
    sum[root] += sum[other];
    count[root] += count[other];
    if (!span.empty()) {
      span[root].horizon.Add(span[other].horizon);
      span[root].centre.Add(span[other].centre);
    }
    return root;
  }
  Eigen::Vector3d Mean(int root) const { return sum[root] / static_cast<double>(count[root]); }
  // The depth split: would the union of roots ra and rb reach beyond the margin along two
  // or more of the four half-axes from the depth vanishing point?
  bool SplitForbids(int ra, int rb) const {
    if (span.empty() || margin <= 0) return false;
    AxisSpan h = span[ra].horizon, c = span[ra].centre;
    h.Add(span[rb].horizon), c.Add(span[rb].centre);
    return (h.t0 < -margin) + (h.t1 > margin) + (c.t0 < -margin) + (c.t1 > margin) >= 2;
  }

  DisjointSets sets;
  std::vector<Eigen::Vector3d> sum;
  std::vector<int64_t> count;
  std::vector<double> internal;
  std::vector<FaceSpans> span;  // per root; empty when the depth split is off
  double margin = 0.0;            // depth_split * W [px]
};

// The main pass, in ascending w: two regions merge when w is within both tolerances
// Int(C) + region_scale / |C| (or below min_step), unless their mean colours differ by more
// than max_region_distance.
void MergeMainPass(const std::vector<Candidate>& main, const MergeOptions& options,
                   GrowingRegions* g, MergeResult* result) {
  const auto tolerance = [&](int root) {
    return g->internal[root] + options.region_scale / std::max<int64_t>(1, g->count[root]);
  };
  const bool colour_guard = options.max_region_distance < 500;
  for (const Candidate& c : main) {
    const int ra = g->sets.Find(c.fa), rb = g->sets.Find(c.fb);
    if (ra == rb) continue;
    if (c.w > std::max(options.min_step, std::min(tolerance(ra), tolerance(rb)))) continue;
    if (g->SplitForbids(ra, rb)) continue;
    if (colour_guard && g->count[ra] > 0 && g->count[rb] > 0 &&
        ColourDistance(g->Mean(ra), g->Mean(rb), options) > options.max_region_distance) {
      continue;
    }
    const double int_ab = std::max({g->internal[ra], g->internal[rb], c.w});
    g->internal[g->Unite(ra, rb)] = int_ab;
    ++result->num_merges;
  }
}

// ---- The pooled main pass (pool_boundaries) ----

// What the edges between two regions X and Y say, pooled: the samples' step sum oriented
// X - Y (sum of m_e s_e over the edges, m_e an edge's valid samples), its sample count,
// the sum of m_e^2 noise_sd_e^2 (for the pooled noise sd), and the same step sum and count
// over the supported edges only. `version` tells a heap entry whether it is current.
struct Boundary {
  Eigen::Vector3d step_sum = Eigen::Vector3d::Zero();
  int64_t samples = 0;
  double noise_var_sum = 0.0;
  Eigen::Vector3d supported_sum = Eigen::Vector3d::Zero();
  int64_t supported_samples = 0;
  int64_t version = 0;

  void Add(const Boundary& o) {
    step_sum += o.step_sum, samples += o.samples, noise_var_sum += o.noise_var_sum;
    supported_sum += o.supported_sum, supported_samples += o.supported_samples;
  }
  Boundary Reversed() const {
    Boundary r = *this;
    r.step_sum = -step_sum, r.supported_sum = -supported_sum;
    return r;
  }
};

// w of a pooled boundary: the weighted norm of the mean step over all its samples, less
// noise_factor times that mean's noise sd; +inf without samples.
double PooledWeight(const Boundary& b, const MergeOptions& o) {
  if (b.samples == 0) return std::numeric_limits<double>::infinity();
  EdgeStep mean;
  mean.step = b.step_sum / static_cast<double>(b.samples);
  mean.samples = 1;
  mean.noise_sd = std::sqrt(b.noise_var_sum) / static_cast<double>(b.samples);
  return StepWeight(mean, o);
}

// The supported part's own mean step, weighted like w but without noise subtraction (0
// without supported samples).
double PooledSupportedStep(const Boundary& b, const MergeOptions& o) {
  if (b.supported_samples == 0) return 0.0;
  return ColourDistance(b.supported_sum / static_cast<double>(b.supported_samples),
                        Eigen::Vector3d::Zero(), o);
}

// Region adjacency for the pooled pass. A region is named by a "slot": the id of one of its
// faces, which owns the region's neighbour map. When two regions merge, the smaller map
// moves into the larger one's slot (small-to-large: O(E log E) moves over the whole pass)
// and only the moved neighbours are re-keyed.
class PooledRegions {
 public:
  PooledRegions(const Arrangement& arrangement, const std::vector<char>& in_main,
                const std::vector<EdgeStep>& steps, GrowingRegions* g)
      : g_(g), adjacency_(in_main.size()) {
    const int n = static_cast<int>(in_main.size());
    for (int e = 0; e < arrangement.NumEdges(); ++e) {
      const HalfEdgeId h(2 * e);
      const int fa = arrangement.Face(h).value, fb = arrangement.Face(Arrangement::Twin(h)).value;
      if (fa < 0 || fb < 0 || fa >= n || fb >= n || fa == fb) continue;
      if (!in_main[fa] || !in_main[fb]) continue;
      const EdgeStep& s = steps[e];
      Boundary b;
      b.step_sum = s.step * s.samples;  // s.step is Face(2e)'s side minus the twin's
      b.samples = s.samples;
      b.noise_var_sum = (s.noise_sd * s.samples) * (s.noise_sd * s.samples);
      if (arrangement.edge(h).supported) b.supported_sum = b.step_sum, b.supported_samples = s.samples;
      adjacency_[fa][fb].Add(b);
      adjacency_[fb][fa].Add(b.Reversed());
    }
  }

  // Every current boundary, for the first heap.
  template <typename Push>
  void ForEachBoundary(Push push) const {
    for (int x = 0; x < static_cast<int>(adjacency_.size()); ++x)
      for (const auto& [y, b] : adjacency_[x])
        if (x < y) push(x, y, b);
  }

  // The boundary between slots x and y if it is still the one of `version`.
  const Boundary* Current(int x, int y, int64_t version) const {
    const auto it = adjacency_[x].find(y);
    return it != adjacency_[x].end() && it->second.version == version ? &it->second : nullptr;
  }

  int RootOfSlot(int slot) { return g_->sets.Find(slot); }

  // Merges the regions of slots x and y; calls push(x', n, boundary) for every boundary
  // whose pooled statistics changed. Returns the surviving slot.
  template <typename Push>
  int Merge(int x, int y, double w, Push push) {
    const int rx = RootOfSlot(x), ry = RootOfSlot(y);
    const double internal = std::max({g_->internal[rx], g_->internal[ry], w});
    const int root = g_->Unite(rx, ry);
    g_->internal[root] = internal;
    const int big = adjacency_[x].size() >= adjacency_[y].size() ? x : y;
    const int small = big == x ? y : x;
    adjacency_[big].erase(small);
    for (auto& [nb, b] : adjacency_[small]) {
      if (nb == big) continue;
      Boundary& merged = adjacency_[big][nb];
      merged.Add(b);
      merged.version = ++version_;
      adjacency_[nb].erase(small);
      Boundary reversed = merged.Reversed();
      reversed.version = merged.version;
      adjacency_[nb][big] = reversed;
      push(big, nb, merged);
    }
    adjacency_[small].clear();
    return big;
  }

 private:
  GrowingRegions* g_;
  std::vector<std::unordered_map<int, Boundary>> adjacency_;
  int64_t version_ = 0;
};

// The pooled main pass: like MergeMainPass, but a merge is decided on everything the two
// regions' shared edges say, not on one edge: repeatedly the adjacent pair whose pooled
// boundary weight is smallest is taken (a min-heap, ties by slot ids), and merged when
//   w(A, B) <= max(min_step, min(Int(A) + tau(A), Int(B) + tau(B))) and w(A, B) <= max_step
//   and the supported part's pooled step <= max_supported_step (and the colour guard);
// a rejected pair is looked at again only when its pooled boundary changes (one of the two
// regions merged with a neighbour they share), as FH looks at each edge once.
void MergePooledPass(const Arrangement& arrangement, const std::vector<char>& in_main,
                     const std::vector<EdgeStep>& steps, const MergeOptions& options,
                     GrowingRegions* g, MergeResult* result) {
  struct Entry {
    double w;
    int x, y;
    int64_t version;
    bool operator>(const Entry& o) const {
      return std::tie(w, x, y) > std::tie(o.w, o.x, o.y);
    }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  const auto push = [&](int x, int y, const Boundary& b) {
    const double w = PooledWeight(b, options);
    if (std::isfinite(w) && w <= options.max_step)
      heap.push({w, std::min(x, y), std::max(x, y), b.version});
  };
  PooledRegions regions(arrangement, in_main, steps, g);
  regions.ForEachBoundary(push);
  const auto tolerance = [&](int root) {
    return g->internal[root] + options.region_scale / std::max<int64_t>(1, g->count[root]);
  };
  const bool colour_guard = options.max_region_distance < 500;
  while (!heap.empty()) {
    const Entry top = heap.top();
    heap.pop();
    const Boundary* b = regions.Current(top.x, top.y, top.version);
    if (!b) continue;  // stale: one of the regions has merged since
    if (PooledSupportedStep(*b, options) > options.max_supported_step) continue;
    const int ra = regions.RootOfSlot(top.x), rb = regions.RootOfSlot(top.y);
    if (top.w > std::max(options.min_step, std::min(tolerance(ra), tolerance(rb)))) continue;
    if (g->SplitForbids(ra, rb)) continue;
    if (colour_guard && g->count[ra] > 0 && g->count[rb] > 0 &&
        ColourDistance(g->Mean(ra), g->Mean(rb), options) > options.max_region_distance) {
      continue;
    }
    regions.Merge(top.x, top.y, top.w, push);
    ++result->num_merges;
  }
}

// Attach passes: every unassigned face joins the assigned neighbour region closest to it in
// colour (D between the face's mean and the region's; w for a face without pixels), ties by
// edge order; repeated until no face changes (a chain of slivers attaches from its assigned
// end). Faces with no assigned neighbour at all (an island of slivers) keep their own region.
void AttachUnassignedFaces(const std::vector<Candidate>& other,
                           const std::vector<FaceStats>& stats, const MergeOptions& options,
                           GrowingRegions* g, std::vector<char>* assigned) {
  const int n = static_cast<int>(stats.size());
  bool changed = true;
  while (changed) {
    changed = false;
    std::vector<double> best(n, std::numeric_limits<double>::infinity());
    std::vector<int> best_root(n, -1);
    for (const Candidate& c : other) {
      for (int side = 0; side < 2; ++side) {
        const int f = side ? c.fb : c.fa, h = side ? c.fa : c.fb;
        if ((*assigned)[f] || !(*assigned)[h]) continue;
        const int rh = g->sets.Find(h);
        const double score = stats[f].count > 0 && g->count[rh] > 0
                                 ? ColourDistance(stats[f].mean, g->Mean(rh), options)
                                 : c.w;
        if (score < best[f] || best_root[f] < 0) best[f] = score, best_root[f] = rh;
      }
    }
    for (int f = 0; f < n; ++f) {
      if ((*assigned)[f] || best_root[f] < 0) continue;
      g->Unite(g->sets.Find(best_root[f]), f);
      (*assigned)[f] = 1;
      changed = true;
    }
  }
  for (int f = 0; f < n; ++f) (*assigned)[f] = 1;
}

MergeResult MergeByEvidence(const Arrangement& arrangement, const std::vector<FaceStats>& stats,
                            const MergeOptions& options, const std::vector<EdgeStep>& steps,
                            const std::vector<FaceSpans>* spans, int image_width) {
  const int n = static_cast<int>(stats.size());
  // In the main pass: kept faces, and failed faces when included.
  std::vector<char> in_main(n, 0);
  for (int f = 0; f < n; ++f) {
    in_main[f] = stats[f].kept || (options.include_failed_faces && !stats[f].too_small);
  }
  const Candidates candidates = CollectCandidates(arrangement, in_main, options, steps);
  GrowingRegions regions(stats, options.depth_split > 0 ? spans : nullptr,
                         options.depth_split * image_width);
  MergeResult result;
  if (options.pool_boundaries) {
    MergePooledPass(arrangement, in_main, steps, options, &regions, &result);
  } else {
    MergeMainPass(candidates.main, options, &regions, &result);
  }
  std::vector<char> assigned = in_main;
  if (options.attach_small_faces)
    AttachUnassignedFaces(candidates.other, stats, options, &regions, &assigned);
  NumberRegions(&regions.sets, assigned, &result);
  for (int f = 0; f < n; ++f) {
    if (result.region_of_face[f] >= 0) continue;
    ++result.num_unassigned_faces;
    result.unassigned_pixels += stats[f].count;
  }
  return result;
}

}  // namespace

MergeResult MergeFaces(const Arrangement& arrangement, const std::vector<FaceStats>& stats,
                       const MergeOptions& options, const std::vector<EdgeStep>* steps,
                       const std::vector<FaceSpans>* spans, int image_width) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (options.rule == MergeRule::kEvidence) {
    if (!steps || static_cast<int>(steps->size()) != arrangement.NumEdges()) {
      throw Error("MergeFaces: the evidence rule needs one edge step per edge (MeasureEdgeSteps)");
    }
    return MergeByEvidence(arrangement, stats, options, *steps, spans, image_width);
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
