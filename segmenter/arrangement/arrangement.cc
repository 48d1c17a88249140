#include "segmenter/arrangement/arrangement.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "core/disjoint_sets.h"
#include "core/error.h"
#include "core/option_checks.h"
#include "segmenter/arrangement/arrangement_steps.h"
#include "segmenter/arrangement/kinetic.h"
#include "segmenter/arrangement/snap_round.h"

namespace lineseg {

bool ArrangementOptions::Check(std::string* error) const {
  LINESEG_OPTION_IN_OPEN_BELOW("arrangement", merge_distance_px, 0.0, 10.0);
  LINESEG_OPTION_IN_OPEN("arrangement", snap_distance_px, 0.0, merge_distance_px);
  LINESEG_OPTION_IN_OPEN_BELOW("arrangement", min_support_fraction, 0.0, 1.0);
  LINESEG_OPTION_GE("arrangement", min_segment_length_px, 0.0);
  LINESEG_OPTION_IN("arrangement", kinetic_hits, 1, kMaxKineticHits);
  LINESEG_OPTION_GE("arrangement", full_max_segments, 0);
  LINESEG_OPTION_IN("arrangement", max_segments_per_megapixel, 0.0, 1e7);
  return true;
}

VertexId Arrangement::AddVertex(const Vec2& position) {
  vertices_.push_back({position, kInvalidHalfEdge});
  return VertexId(static_cast<int32_t>(vertices_.size() - 1));
}

HalfEdgeId Arrangement::AddEdgePair(VertexId a, VertexId b, LineId line) {
  const HalfEdgeId ab(static_cast<int32_t>(half_edges_.size()));
  const HalfEdgeId ba(ab.value + 1);
  half_edges_.push_back({a, ba, kInvalidHalfEdge, kInvalidHalfEdge, kInvalidFace});
  half_edges_.push_back({b, ab, kInvalidHalfEdge, kInvalidHalfEdge, kInvalidFace});
  edges_.push_back({line, 0.0, false});
  if (!vertices_[a.value].incident.IsValid()) vertices_[a.value].incident = ab;
  if (!vertices_[b.value].incident.IsValid()) vertices_[b.value].incident = ba;
  return ab;
}

void Arrangement::SetNext(HalfEdgeId a, HalfEdgeId b) {
  half_edges_[a.value].next = b;
  half_edges_[b.value].prev = a;
}

FaceId Arrangement::AddFace(HalfEdgeId outer, bool bounded, double area) {
  faces_.push_back({outer, bounded, area});
  const FaceId f(static_cast<int32_t>(faces_.size() - 1));
  if (!bounded) outer_face_ = f;
  return f;
}

void Arrangement::SetSupport(HalfEdgeId h, double fraction, bool supported) {
  edges_[h.value / 2].support_fraction = fraction;
  edges_[h.value / 2].supported = supported;
}

LineId Arrangement::AddLine(const ArrangementLine& line) {
  lines_.push_back(line);
  return LineId(static_cast<int32_t>(lines_.size() - 1));
}

void Arrangement::Reserve(int vertices, int edges) {
  vertices_.reserve(vertices);
  half_edges_.reserve(2 * static_cast<size_t>(edges));
  edges_.reserve(edges);
}

void Arrangement::ClearFaces() {
  faces_.clear();
  outer_face_ = kInvalidFace;
  for (HalfEdge& h : half_edges_) h.face = kInvalidFace;
}

namespace {

// A vertex is within a line's extent (bounded partition) to this parameter tolerance [px]
// (kinetic.cc, kExtentEps).
constexpr double kExtentTolerance = 1e-6;

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double DistanceToLine(const Vec2& p, const ArrangementLine& l) {
  return std::abs(Cross(l.direction, p - l.point));
}

// Clips the line to the rectangle [x0,x1]x[y0,y1] (Liang-Barsky); false when it misses.
bool ClipToRectangle(const ArrangementLine& l, double x0, double y0, double x1, double y1,
                     double* t_min, double* t_max) {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  const double p[2] = {l.point.x(), l.point.y()};
  const double d[2] = {l.direction.x(), l.direction.y()};
  const double mn[2] = {x0, y0}, mx[2] = {x1, y1};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (p[k] < mn[k] || p[k] > mx[k]) return false;
      continue;
    }
    double a = (mn[k] - p[k]) / d[k], b = (mx[k] - p[k]) / d[k];
    if (a > b) std::swap(a, b);
    lo = std::max(lo, a);
    hi = std::min(hi, b);
  }
  if (lo > hi) return false;
  *t_min = lo;
  *t_max = hi;
  return true;
}

void NormalizeIntervals(std::vector<std::pair<double, double>>* intervals) {
  std::sort(intervals->begin(), intervals->end());
  std::vector<std::pair<double, double>> merged;
  for (const auto& iv : *intervals) {
    if (!merged.empty() && iv.first <= merged.back().second) {
      merged.back().second = std::max(merged.back().second, iv.second);
    } else {
      merged.push_back(iv);
    }
  }
  *intervals = std::move(merged);
}

// Length of [a, b] covered by the sorted disjoint intervals.
double CoveredLength(const std::vector<std::pair<double, double>>& intervals, double a,
                     double b) {
  if (a > b) std::swap(a, b);
  double covered = 0.0;
  for (const auto& [lo, hi] : intervals) {
    covered += std::max(0.0, std::min(b, hi) - std::max(a, lo));
  }
  return covered;
}

// Unites every two of the points 0..n-1 (position(i) -> Vec2) that are at most `distance`
// apart: a sweep over x on a sorted copy. The sets (single linkage) do not depend on the
// order of the unions.
template <typename Position>
void UniteWithinDistance(int n, Position position, double distance, DisjointSets* sets) {
  struct Point {
    double x, y;
    int index;
  };
  std::vector<Point> by_x(n);
  for (int i = 0; i < n; ++i) {
    const Vec2 p = position(i);
    by_x[i] = {p.x(), p.y(), i};
  }
  std::sort(by_x.begin(), by_x.end(), [](const Point& a, const Point& b) { return a.x < b.x; });
  const double distance2 = distance * distance;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double dx = by_x[j].x - by_x[i].x;
      if (dx > distance) break;
      const double dy = by_x[j].y - by_x[i].y;
      if (dx * dx + dy * dy <= distance2) sets->Unite(by_x[i].index, by_x[j].index);
    }
  }
}

// Lists of ints in one allocation: list i is data[offset[i] .. offset[i + 1]).
struct FlatLists {
  std::vector<int> offset;
  std::vector<int> data;
};

// The set of each element 0..n-1 as 0..*num_sets-1, numbered in order of first element.
std::vector<int> SetIds(DisjointSets* sets, int n, int* num_sets) {
  std::vector<int> id(n), id_of_root(n, -1);
  *num_sets = 0;
  for (int k = 0; k < n; ++k) {
    const int r = sets->Find(k);
    if (id_of_root[r] < 0) id_of_root[r] = (*num_sets)++;
    id[k] = id_of_root[r];
  }
  return id;
}

// The items 0..n-1 grouped by key[item] in 0..num_keys-1, ascending within each group (a
// counting sort).
FlatLists GroupByKey(const std::vector<int>& key, int num_keys) {
  FlatLists lists;
  lists.offset.assign(num_keys + 1, 0);
  for (int k : key) ++lists.offset[k + 1];
  for (int g = 0; g < num_keys; ++g) lists.offset[g + 1] += lists.offset[g];
  lists.data.resize(key.size());
  std::vector<int> fill(lists.offset.begin(), lists.offset.end() - 1);
  for (int i = 0; i < static_cast<int>(key.size()); ++i) lists.data[fill[key[i]]++] = i;
  return lists;
}

// Splits the sets of `sets` (from UniteWithinDistance: single linkage, which chains) that
// are not compact: a set whose bounding box has a diagonal above `distance` is rebuilt by
// uniting its pairs closest first, each only while the united bounding box keeps a diagonal
// of at most `distance`, so that every member lies within `distance` of its set's mean.
// Compact sets are kept as they are. Returns the new sets.
template <typename Position>
DisjointSets SplitChainedSets(int n, Position position, double distance, DisjointSets* sets) {
  const double distance2 = distance * distance;
  struct Box {
    double x0, y0, x1, y1;
    double Diagonal2() const { return (x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0); }
  };
  auto point_box = [&](int i) {
    const Vec2 p = position(i);
    return Box{p.x(), p.y(), p.x(), p.y()};
  };
  auto join = [](const Box& a, const Box& b) {
    return Box{std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1),
               std::max(a.y1, b.y1)};
  };
  int num_sets = 0;
  const std::vector<int> set_of = SetIds(sets, n, &num_sets);
  const FlatLists members = GroupByKey(set_of, num_sets);
  DisjointSets out(n);
  std::vector<Box> box(n);
  for (int i = 0; i < n; ++i) box[i] = point_box(i);
  struct Pair {
    double d2;
    int a, b;
  };
  std::vector<Pair> pairs;
  for (int g = 0; g < num_sets; ++g) {
    const int* m = members.data.data() + members.offset[g];
    const int size = members.offset[g + 1] - members.offset[g];
    if (size == 1) continue;
    Box all = box[m[0]];
    for (int k = 1; k < size; ++k) all = join(all, box[m[k]]);
    if (all.Diagonal2() <= distance2) {
      for (int k = 1; k < size; ++k) out.Unite(m[0], m[k]);
      continue;
    }
    pairs.clear();
    for (int i = 0; i < size; ++i) {
      for (int j = i + 1; j < size; ++j) {
        const double d2 = (position(m[i]) - position(m[j])).squaredNorm();
        if (d2 <= distance2) pairs.push_back({d2, m[i], m[j]});
      }
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& p, const Pair& q) {
      return p.d2 < q.d2 || (p.d2 == q.d2 && (p.a < q.a || (p.a == q.a && p.b < q.b)));
    });
    for (const Pair& pair : pairs) {
      const int ra = out.Find(pair.a), rb = out.Find(pair.b);
      if (ra == rb) continue;
      const Box united = join(box[ra], box[rb]);
      if (united.Diagonal2() > distance2) continue;
      box[out.Unite(ra, rb)] = united;
    }
  }
  return out;
}


// Open-addressing map from a vertex pair (a, b), a <= b, to an edge index, sized once for
// at most `capacity` pairs (load factor <= 1/2; no deletion).
class PairIndex {
 public:
  explicit PairIndex(size_t capacity) {
    size_t size = 16;
    while (size < 2 * capacity) size *= 2;
    mask_ = size - 1;
    slots_.assign(size, {kEmpty, 0});
  }
  // The index stored for (a, b) and false, or `index` (now stored) and true.
  std::pair<int, bool> Insert(int a, int b, int index) {
    const uint64_t key = (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 32) |
                         static_cast<uint32_t>(b);
    size_t slot = static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> 20) & mask_;
    while (true) {
      auto& [k, v] = slots_[slot];
      if (k == kEmpty) {
        k = key;
        v = index;
        return {index, true};
      }
      if (k == key) return {v, false};
      slot = (slot + 1) & mask_;
    }
  }

 private:
  static constexpr uint64_t kEmpty = ~0ull;
  size_t mask_ = 0;
  std::vector<std::pair<uint64_t, int>> slots_;
};

}  // namespace

namespace arrangement_steps {

// ---------------------------------------------------------------------------------------
// Step 1: lines.

namespace {

// The border lines 0..3 (top, right, bottom, left), each with its chord along the border.
std::vector<LineCandidate> BorderLines(const ImageRect& rect) {
  const double width = rect.x1 - rect.x0, height = rect.y1 - rect.y0;
  std::vector<LineCandidate> borders;
  auto add_border = [&](Vec2 p, Vec2 d, double len) {
    LineCandidate c;
    c.line.point = p;
    c.line.direction = d;
    c.line.is_border = true;
    c.t_min = 0.0;
    c.t_max = len;
    borders.push_back(c);
  };
  add_border(Vec2(rect.x0, rect.y0), Vec2(1, 0), width);
  add_border(Vec2(rect.x1, rect.y0), Vec2(0, 1), height);
  add_border(Vec2(rect.x0, rect.y1), Vec2(1, 0), width);
  add_border(Vec2(rect.x0, rect.y0), Vec2(0, 1), height);
  return borders;
}

// The line of each usable segment with its chord, longest support first (stable).
// The most segments the partition takes (0: no cap), ArrangementOptions::
// max_segments_per_megapixel.
int SegmentCap(const ArrangementOptions& options, const ImageRect& rect) {
  if (options.max_segments_per_megapixel <= 0) return 0;
  const double megapixels = (rect.x1 - rect.x0) * (rect.y1 - rect.y0) / 1e6;
  const double cap = std::ceil(options.max_segments_per_megapixel * megapixels);
  return std::max(kMinSegmentCap, static_cast<int>(std::min(cap, 1e9)));
}

// The line of each usable segment with its chord, longest support first (stable), at most
// SegmentCap of them (*left_out: how many more there were).
std::vector<LineCandidate> SegmentLines(const std::vector<LineSegment>& segments,
                                        const ImageRect& rect, const ArrangementOptions& options,
                                        int* left_out) {
  std::vector<LineCandidate> candidates;
  for (int i = 0; i < static_cast<int>(segments.size()); ++i) {
    const LineSegment& s = segments[i];
    const double len = s.Length();
    if (!std::isfinite(len) || len < 1e-9 || len < options.min_segment_length_px) continue;
    LineCandidate c;
    c.line.point = s.p0;
    c.line.direction = (s.p1 - s.p0) / len;
    c.line.segments = {i};
    c.line.support = {{0.0, len}};
    c.support_length = len;
    if (!ClipToRectangle(c.line, rect.x0, rect.y0, rect.x1, rect.y1, &c.t_min, &c.t_max)) {
      continue;
    }
    // A line that only touches the rectangle (a corner) has no chord worth an edge.
    if (c.t_max - c.t_min < options.merge_distance_px) continue;
    candidates.push_back(std::move(c));
  }
  // Longest support first, so a merged group keeps the geometry of its best segment.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const LineCandidate& a, const LineCandidate& b) {
                     return a.support_length > b.support_length;
                   });
  const int cap = SegmentCap(options, rect);
  if (cap > 0 && static_cast<int>(candidates.size()) > cap) {
    if (left_out != nullptr) *left_out = static_cast<int>(candidates.size()) - cap;
    candidates.resize(cap);
  }
  return candidates;
}

// True when both chord ends of each line lie within `merge` of the other line.
bool SameLine(const LineCandidate& c, const LineCandidate& k, double merge) {
  return DistanceToLine(c.Chord0(), k.line) <= merge &&
         DistanceToLine(c.Chord1(), k.line) <= merge &&
         DistanceToLine(k.Chord0(), c.line) <= merge &&
         DistanceToLine(k.Chord1(), c.line) <= merge;
}

// Adds c's segments and support (its ends projected onto `into`'s line) to `into`.
void TransferSupport(const LineCandidate& c, LineCandidate* into) {
  for (const auto& [a, b] : c.line.support) {
    const double ta =
        (c.line.point + a * c.line.direction - into->line.point).dot(into->line.direction);
    const double tb =
        (c.line.point + b * c.line.direction - into->line.point).dot(into->line.direction);
    into->line.support.emplace_back(std::min(ta, tb), std::max(ta, tb));
  }
  into->line.segments.insert(into->line.segments.end(), c.line.segments.begin(),
                             c.line.segments.end());
}

}  // namespace

std::vector<LineCandidate> CollectLines(const std::vector<LineSegment>& segments,
                                        const ImageRect& rect,
                                        const ArrangementOptions& options, int* left_out) {
  if (left_out != nullptr) *left_out = 0;
  std::vector<LineCandidate> kept = BorderLines(rect);
  for (LineCandidate& c : SegmentLines(segments, rect, options, left_out)) {
    LineCandidate* same = nullptr;
    for (LineCandidate& k : kept) {
      if (SameLine(c, k, options.merge_distance_px)) {
        same = &k;
        break;
      }
    }
    if (same == nullptr) {
      kept.push_back(std::move(c));
    } else {
      TransferSupport(c, same);
    }
  }
  for (LineCandidate& k : kept) {
    NormalizeIntervals(&k.line.support);
    std::sort(k.line.segments.begin(), k.line.segments.end());
  }
  return kept;
}

// ---------------------------------------------------------------------------------------
// Step 2: crossings.

std::vector<Crossing> FindCrossings(const std::vector<LineCandidate>& lines,
                                    const ImageRect& rect, double snap) {
  const int num_lines = static_cast<int>(lines.size());
  std::vector<Crossing> crossings;
  for (int i = 0; i < num_lines; ++i) {
    for (int j = i + 1; j < num_lines; ++j) {
      const ArrangementLine& a = lines[i].line;
      double s = 0.0;
      if (!CrossLines(a, lines[j].line, &s)) continue;
      const Vec2 p = a.point + s * a.direction;
      if (!InExpandedRect(p, rect, snap)) continue;
      crossings.push_back({p, i, j});
    }
  }
  return crossings;
}

// ---------------------------------------------------------------------------------------
// Step 3: snapping.

namespace {

// Joins the borders within `snap` of `mean` (and those already in *lines) and projects the
// point onto them, so every vertex lies in the closed rectangle and border vertices lie
// exactly on their border. *lines (in/out) gets the borders, then is sorted and unique.
Vec2 ProjectOntoBorders(const Vec2& mean, const ImageRect& rect, double snap,
                        std::vector<int>* lines) {
  bool on_x0 = mean.x() <= rect.x0 + snap, on_x1 = mean.x() >= rect.x1 - snap;
  bool on_y0 = mean.y() <= rect.y0 + snap, on_y1 = mean.y() >= rect.y1 - snap;
  for (int l : *lines) {
    if (l == 0) on_y0 = true;
    if (l == 1) on_x1 = true;
    if (l == 2) on_y1 = true;
    if (l == 3) on_x0 = true;
  }
  // In an image at most 2 snap wide (or a cluster of crossings with both side borders, at
  // most about a merge distance wide) the point is near both opposite borders, but a
  // vertex can lie on one only: it keeps the nearer (the first on a tie) and leaves the
  // other, whose edges would otherwise bend through it (fuzz finding 2026-12-24, a 1 x 449
  // image whose outer face came out at -446.0 instead of -449).
  auto keep_nearer = [&](bool* on_low, bool* on_high, double value, double low, double high,
                         int low_line, int high_line) {
    if (!*on_low || !*on_high) return;
    const bool low_is_nearer = value - low <= high - value;
    *(low_is_nearer ? on_high : on_low) = false;
    const int dropped = low_is_nearer ? high_line : low_line;
    lines->erase(std::remove(lines->begin(), lines->end(), dropped), lines->end());
  };
  keep_nearer(&on_x0, &on_x1, mean.x(), rect.x0, rect.x1, 3, 1);
  keep_nearer(&on_y0, &on_y1, mean.y(), rect.y0, rect.y1, 0, 2);
  Vec2 p(std::clamp(mean.x(), rect.x0, rect.x1), std::clamp(mean.y(), rect.y0, rect.y1));
  if (on_y0) p.y() = rect.y0, lines->push_back(0);
  if (on_x1) p.x() = rect.x1, lines->push_back(1);
  if (on_y1) p.y() = rect.y1, lines->push_back(2);
  if (on_x0) p.x() = rect.x0, lines->push_back(3);
  std::sort(lines->begin(), lines->end());
  lines->erase(std::unique(lines->begin(), lines->end()), lines->end());
  return p;
}

// One vertex per compact cluster of crossings (mean, projected). Cluster ids in order of
// their first crossing; members and lines in flat lists (offsets + data), since nearly
// every cluster is one crossing of two lines and a vector per cluster would cost more than
// the geometry.
VertexBuilds ClusterCrossings(const std::vector<Crossing>& crossings, const ImageRect& rect,
                              double snap) {
  const int n_cross = static_cast<int>(crossings.size());
  DisjointSets uf(n_cross);
  UniteWithinDistance(n_cross, [&](int k) { return crossings[k].position; }, snap, &uf);
  uf = SplitChainedSets(n_cross, [&](int k) { return crossings[k].position; }, snap, &uf);
  int num_clusters = 0;
  const std::vector<int> cluster_of = SetIds(&uf, n_cross, &num_clusters);
  const FlatLists members = GroupByKey(cluster_of, num_clusters);
  VertexBuilds clusters;
  clusters.Reserve(num_clusters);
  std::vector<int> lines;
  for (int c = 0; c < num_clusters; ++c) {
    lines.clear();
    Vec2 mean = Vec2::Zero();
    for (int m = members.offset[c]; m < members.offset[c + 1]; ++m) {
      const Crossing& x = crossings[members.data[m]];
      lines.push_back(x.line_a);
      lines.push_back(x.line_b);
      mean += x.position;
    }
    const int weight = members.offset[c + 1] - members.offset[c];
    mean /= static_cast<double>(weight);
    clusters.Add(ProjectOntoBorders(mean, rect, snap, &lines), lines, weight);
  }
  return clusters;
}

// Projection onto the borders can bring two clusters within `snap` (two clusters near a
// corner both land on it): merges those (weighted mean, projected again). The groups are
// kept compact as in ClusterCrossings (a bounding-box diagonal of at most `snap`): single
// linkage alone chained the clusters of a knot of ~24 nearly concurrent lines into one
// vertex 1.3 px from some of its lines, bending a face past the convexity tolerance (fuzz
// finding crash-27f0...). So a vertex lies within 2 snap of each of its crossings.
VertexBuilds MergeNearClusters(const VertexBuilds& clusters, const ImageRect& rect,
                               double snap) {
  const int nc = clusters.Size();
  DisjointSets near(nc);
  auto position = [&](int c) { return clusters.position[c]; };
  UniteWithinDistance(nc, position, snap, &near);
  near = SplitChainedSets(nc, position, snap, &near);
  int num_groups = 0;
  const std::vector<int> group_of = SetIds(&near, nc, &num_groups);
  const FlatLists groups = GroupByKey(group_of, num_groups);
  VertexBuilds vertices;
  vertices.Reserve(num_groups);
  std::vector<int> lines;
  for (int g = 0; g < num_groups; ++g) {
    lines.clear();
    Vec2 sum = Vec2::Zero();
    int weight = 0;
    for (int m = groups.offset[g]; m < groups.offset[g + 1]; ++m) {
      const int c = groups.data[m];
      lines.insert(lines.end(), clusters.LinesBegin(c), clusters.LinesEnd(c));
      weight += clusters.weight[c];
      sum += clusters.weight[c] * clusters.position[c];
    }
    vertices.Add(ProjectOntoBorders(sum / weight, rect, snap, &lines), lines, weight);
  }
  return vertices;
}

}  // namespace

VertexBuilds SnapCrossings(const std::vector<Crossing>& crossings, const ImageRect& rect,
                           double snap) {
  return MergeNearClusters(ClusterCrossings(crossings, rect, snap), rect, snap);
}

// ---------------------------------------------------------------------------------------
// Step 4: vertices on nearby lines.

bool LineIncidence::OnLine(int v, int l) const {
  if (std::binary_search(vertices.LinesBegin(v), vertices.LinesEnd(v), l)) return true;
  if (!has_added_lines[v]) return false;
  const auto it = added_lines_of_vertex.find(v);
  return it != added_lines_of_vertex.end() &&
         std::find(it->second.begin(), it->second.end(), l) != it->second.end();
}

namespace {

VertexOnLine MakeVertexOnLine(const ArrangementLine& line, int v, const Vec2& position) {
  return {(position - line.point).dot(line.direction), v, position.x(), position.y()};
}

// Sorts line l's vertices by (t, vertex), each vertex once.
void SortLine(std::vector<VertexOnLine>* on_line) {
  std::sort(on_line->begin(), on_line->end());
  on_line->erase(std::unique(on_line->begin(), on_line->end(),
                             [](const auto& a, const auto& b) { return a.vertex == b.vertex; }),
                 on_line->end());
}

// (a) of step 4: the (line l, vertex w) pairs found by walking along every line m from each
// of its vertices p, for every other line l through p, both ways while m's vertices stay
// within `snap` of l; a walk stops at a vertex already on l, since that vertex walks the
// rest of the stretch itself. (The distance of m's vertices from l grows linearly away from
// their crossing, so the walk finds them all.) Iterating m's vertices in order keeps the
// walks in one array.
void WalkShallowCrossings(const std::vector<LineCandidate>& lines, const LineIncidence& inc,
                          double snap, const LineExtents* extents,
                          std::vector<std::pair<int, int>>* added) {
  const int num_lines = static_cast<int>(lines.size());
  for (int m = 0; m < num_lines; ++m) {
    const auto& on_m = inc.on_line[m];
    for (int k = 0; k < static_cast<int>(on_m.size()); ++k) {
      auto walk = [&](int l) {
        // Never onto a border: ProjectOntoBorders already put every vertex within `snap` of
        // a border exactly on it, so a vertex found here is one that test left inside (at
        // `snap` to rounding); on the border's list it would cut the outer face into the
        // image (set pixel_centres #45034 of the planarity test: the border's edge bent
        // through (2, 0), 0.5 px inside a 7 x 5 image, outer area -34.81 for -35).
        if (l == m || l < kNumBorders) return;
        const ArrangementLine& line_l = lines[l].line;
        for (int dir : {-1, 1}) {
          for (int q = k + dir; q >= 0 && q < static_cast<int>(on_m.size()); q += dir) {
            if (DistanceToLine(Vec2(on_m[q].x, on_m[q].y), line_l) > snap) break;
            const int w = on_m[q].vertex;
            if (inc.OnLine(w, l)) break;
            if (extents != nullptr && l >= kNumBorders) {
              const double t = (Vec2(on_m[q].x, on_m[q].y) - line_l.point).dot(line_l.direction);
              if (!extents->Holds(l, t, kExtentTolerance)) continue;
            }
            added->emplace_back(l, w);
          }
        }
      };
      inc.ForEachLineOf(on_m[k].vertex, walk);
    }
  }
}

// (b) of step 4: two consecutive vertices a, b of a line l that were both projected onto
// the same border m (a line running within `snap` of the border; two straight lines cross
// only once) make l's edge a-b lie exactly on the border: the border's vertices between a
// and b go onto l too, so the common edges are built once. Otherwise the edge a-b would
// overlap the border's edges between a and b: a non-planar graph whose outer face is not
// the image rectangle (seen on York photos).
void AddBorderStretches(const LineIncidence& inc, std::vector<std::pair<int, int>>* added) {
  const int num_lines = static_cast<int>(inc.on_line.size());
  for (int l = kNumBorders; l < num_lines; ++l) {
    const auto& on_l = inc.on_line[l];
    for (size_t k = 1; k < on_l.size(); ++k) {
      const int a = on_l[k - 1].vertex, b = on_l[k].vertex;
      inc.ForEachLineOf(a, [&](int m) {
        if (m >= kNumBorders || !inc.OnLine(b, m)) return;
        const auto& on_m = inc.on_line[m];
        int ia = -1, ib = -1;
        for (int q = 0; q < static_cast<int>(on_m.size()); ++q) {
          if (on_m[q].vertex == a) ia = q;
          if (on_m[q].vertex == b) ib = q;
        }
        for (int q = std::min(ia, ib) + 1; q < std::max(ia, ib); ++q) {
          added->emplace_back(l, on_m[q].vertex);
        }
      });
    }
  }
}

// Puts the new ones of the (line, vertex) pairs `added` onto their lines; false when none
// was new.
bool AddIncidences(const std::vector<LineCandidate>& lines,
                   std::vector<std::pair<int, int>> added, LineIncidence* inc) {
  std::sort(added.begin(), added.end());
  added.erase(std::unique(added.begin(), added.end()), added.end());
  std::vector<int> changed;
  for (const auto& [l, w] : added) {
    if (inc->OnLine(w, l)) continue;
    inc->added_lines_of_vertex[w].push_back(l);
    inc->has_added_lines[w] = 1;
    inc->on_line[l].push_back(MakeVertexOnLine(lines[l].line, w, inc->vertices.position[w]));
    changed.push_back(l);
  }
  if (changed.empty()) return false;
  std::sort(changed.begin(), changed.end());
  changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
  for (int l : changed) SortLine(&inc->on_line[l]);
  return true;
}

}  // namespace

LineIncidence PutVerticesOnNearbyLines(const std::vector<LineCandidate>& lines,
                                       VertexBuilds vertices, double snap,
                                       const LineExtents* extents) {
  LineIncidence inc;
  inc.vertices = std::move(vertices);
  inc.on_line.resize(lines.size());
  inc.has_added_lines.assign(inc.vertices.Size(), 0);
  for (int v = 0; v < inc.vertices.Size(); ++v) {
    const Vec2& position = inc.vertices.position[v];
    for (const int* l = inc.vertices.LinesBegin(v); l != inc.vertices.LinesEnd(v); ++l) {
      inc.on_line[*l].push_back(MakeVertexOnLine(lines[*l].line, v, position));
    }
  }
  for (auto& on_line : inc.on_line) SortLine(&on_line);
  // Each pass can add vertices that start new walks; in practice one or two passes.
  constexpr int kMaxSnapPasses = 8;
  for (int pass = 0; pass < kMaxSnapPasses; ++pass) {
    std::vector<std::pair<int, int>> added;  // (line, vertex)
    WalkShallowCrossings(lines, inc, snap, extents, &added);
    AddBorderStretches(inc, &added);
    if (!AddIncidences(lines, std::move(added), &inc)) break;
  }
  return inc;
}

// ---------------------------------------------------------------------------------------
// Step 5: edges.

std::vector<EdgeBuild> BuildEdgesAlongLines(const std::vector<LineCandidate>& lines,
                                            const LineIncidence& incidence) {
  std::vector<EdgeBuild> edges;
  size_t max_edges = 0;
  for (const auto& on_line : incidence.on_line) max_edges += on_line.size();
  edges.reserve(max_edges);
  PairIndex edge_of_pair(max_edges);
  const int num_lines = static_cast<int>(lines.size());
  for (int l = 0; l < num_lines; ++l) {
    const ArrangementLine& line = lines[l].line;
    int prev = -1;
    double prev_t = 0.0;
    for (const VertexOnLine& on : incidence.on_line[l]) {
      const double t = on.t;
      const int v = on.vertex;
      if (v == prev) continue;
      if (prev >= 0) {
        const double len = t - prev_t;
        const double fraction = len > 0 ? CoveredLength(line.support, prev_t, t) / len : 0.0;
        const auto [index, inserted] = edge_of_pair.Insert(
            std::min(prev, v), std::max(prev, v), static_cast<int>(edges.size()));
        if (inserted) {
          edges.push_back({prev, v, l, fraction});
        } else {
          edges[index].support_fraction = std::max(edges[index].support_fraction, fraction);
        }
      }
      prev = v;
      prev_t = t;
    }
  }
  return edges;
}

// ---------------------------------------------------------------------------------------
// Step 6 is snap rounding (snap_round.cc); its grid is shared with the validator.

SegmentGrid MakeSegmentGrid(const std::vector<std::pair<Vec2, Vec2>>& segments, int width,
                            int height) {
  constexpr double kCell = SegmentGrid::kCell;
  SegmentGrid grid;
  const int cols = static_cast<int>(std::ceil((width + 1) / kCell)) + 1;
  const int rows = static_cast<int>(std::ceil((height + 1) / kCell)) + 1;
  grid.cols = cols;
  grid.rows = rows;
  auto cell_of = [&](double x, double y, int* c, int* r) {
    *c = std::clamp(static_cast<int>((x + 0.5) / kCell), 0, cols - 1);
    *r = std::clamp(static_cast<int>((y + 0.5) / kCell), 0, rows - 1);
  };
  auto pieces = [&](int e, auto&& fn) {
    const Vec2& p = segments[e].first;
    const Vec2& q = segments[e].second;
    const int steps = 1 + static_cast<int>((q - p).norm() / kCell);
    Vec2 from = p;
    int last = -1;
    for (int k = 1; k <= steps; ++k) {
      const Vec2 to = k == steps ? q : p + (static_cast<double>(k) / steps) * (q - p);
      int c0, r0, c1, r1;
      cell_of(std::min(from.x(), to.x()), std::min(from.y(), to.y()), &c0, &r0);
      cell_of(std::max(from.x(), to.x()), std::max(from.y(), to.y()), &c1, &r1);
      for (int r = r0; r <= r1; ++r) {
        for (int c = c0; c <= c1; ++c) {
          const int cell = r * cols + c;
          if (cell != last) fn(cell);  // consecutive pieces share their end cell
          last = cell;
        }
      }
      from = to;
    }
  };
  // A counting sort by cell.
  const int n = static_cast<int>(segments.size());
  const int num_cells = cols * rows;
  grid.offset.assign(num_cells + 1, 0);
  for (int e = 0; e < n; ++e) pieces(e, [&](int cell) { ++grid.offset[cell + 1]; });
  for (int c = 0; c < num_cells; ++c) grid.offset[c + 1] += grid.offset[c];
  grid.data.resize(grid.offset[num_cells]);
  std::vector<int> fill(grid.offset.begin(), grid.offset.end() - 1);
  for (int e = 0; e < n; ++e) pieces(e, [&](int cell) { grid.data[fill[cell]++] = e; });
  return grid;
}

// ---------------------------------------------------------------------------------------
// Step 7: the DCEL.

void AddEdges(const std::vector<EdgeBuild>& edges, double min_support_fraction,
              Arrangement* arrangement) {
  arrangement->Reserve(arrangement->NumVertices(), static_cast<int>(edges.size()));
  for (const EdgeBuild& e : edges) {
    const HalfEdgeId h = arrangement->AddEdgePair(VertexId(e.a), VertexId(e.b), LineId(e.line));
    arrangement->SetSupport(h, e.support_fraction, e.support_fraction >= min_support_fraction);
  }
}

// At each vertex the outgoing half-edges are sorted by angle (mathematical sense,
// counter-clockwise on pixel coordinates; PseudoAngle is monotonic in the angle and 5x
// cheaper than atan2); next(h) is the outgoing half-edge immediately clockwise of twin(h),
// i.e. the previous one in counter-clockwise order (cyclically).
void LinkTurnRight(Arrangement* arrangement) {
  // Outgoing half-edges grouped by origin (counting sort), then sorted by angle.
  const int nv = arrangement->NumVertices(), nh = arrangement->NumHalfEdges();
  std::vector<int> offset(nv + 1, 0);
  for (int h = 0; h < nh; ++h) ++offset[arrangement->Origin(HalfEdgeId(h)).value + 1];
  for (int v = 0; v < nv; ++v) offset[v + 1] += offset[v];
  std::vector<std::pair<Vec2, int>> outgoing(nh);
  {
    std::vector<int> fill(offset.begin(), offset.end() - 1);
    for (int h = 0; h < nh; ++h) {
      const HalfEdgeId id(h);
      const Vec2 d = arrangement->DestPosition(id) - arrangement->OriginPosition(id);
      outgoing[fill[arrangement->Origin(id).value]++] = {d, h};
    }
  }
  // Exact on the snap-rounded grid (AngleLess); ties (none in a planar graph) by id.
  auto angle_less = [](const std::pair<Vec2, int>& p, const std::pair<Vec2, int>& q) {
    if (AngleLess(p.first, q.first)) return true;
    if (AngleLess(q.first, p.first)) return false;
    return p.second < q.second;
  };
  std::vector<int> index_at_origin(nh);
  for (int v = 0; v < nv; ++v) {
    std::sort(outgoing.begin() + offset[v], outgoing.begin() + offset[v + 1], angle_less);
    for (int k = offset[v]; k < offset[v + 1]; ++k) index_at_origin[outgoing[k].second] = k;
  }
  for (int h = 0; h < nh; ++h) {
    const HalfEdgeId twin = Arrangement::Twin(HalfEdgeId(h));
    const int v = arrangement->Origin(twin).value;
    const int k = index_at_origin[twin.value];
    const int prev = k == offset[v] ? offset[v + 1] - 1 : k - 1;
    arrangement->SetNext(HalfEdgeId(h), HalfEdgeId(outgoing[prev].second));
  }
}

}  // namespace arrangement_steps

Arrangement BuildArrangement(const std::vector<LineSegment>& segments, int width, int height,
                             const ArrangementOptions& options, ArrangementReport* report) {
  using namespace arrangement_steps;  // NOLINT: the steps read as a page of calls
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (width <= 0 || height <= 0) {
    throw Error("BuildArrangement: image size must be positive, got " + std::to_string(width) +
                "x" + std::to_string(height));
  }
  const ImageRect rect = ImageRect::Of(width, height);
  const double snap = options.snap_distance_px;

  int left_out = 0;
  const std::vector<LineCandidate> lines = CollectLines(segments, rect, options, &left_out);
  const bool fallback = options.partition == PartitionKind::kFull &&
                        options.full_max_segments > 0 &&
                        static_cast<int64_t>(segments.size()) > options.full_max_segments;
  const bool kinetic = options.partition == PartitionKind::kKinetic || fallback;
  KineticPartition partition;
  std::vector<Crossing> crossings;
  if (kinetic) {
    partition =
        GrowKinetic(lines, rect, fallback ? kFallbackKineticHits : options.kinetic_hits, snap);
    crossings = FindCrossingsWithinExtents(lines, partition, rect, snap);
  } else {
    crossings = FindCrossings(lines, rect, snap);
  }
  if (report != nullptr) {
    report->partition = kinetic ? PartitionKind::kKinetic : PartitionKind::kFull;
    report->fell_back = fallback;
    report->kinetic_hits = fallback ? kFallbackKineticHits : options.kinetic_hits;
    report->num_lines = static_cast<int>(lines.size()) - kNumBorders;
    report->segments_left_out = left_out;
    report->segment_cap = SegmentCap(options, rect);
    report->num_crossings = static_cast<int64_t>(crossings.size());
  }
  VertexBuilds vertices = SnapCrossings(crossings, rect, snap);

  const LineIncidence incidence = PutVerticesOnNearbyLines(
      lines, std::move(vertices), snap, kinetic ? &partition.extents : nullptr);
  const std::vector<EdgeBuild> edges = BuildEdgesAlongLines(lines, incidence);
  // Planar by construction: the edges snap rounded to a grid of 2^-bits px (snap_round.h).
  const SnapRounded planar = SnapRoundEdges(incidence.vertices.position, edges, width, height,
                                            SnapGridBits(width, height));

  Arrangement arrangement(width, height);
  for (const LineCandidate& line : lines) arrangement.AddLine(line.line);
  for (const Vec2& position : planar.positions) arrangement.AddVertex(position);
  AddEdges(planar.edges, options.min_support_fraction, &arrangement);
  LinkTurnRight(&arrangement);
  return arrangement;
}

}  // namespace lineseg
