#include "segmenter/arrangement/arrangement.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "core/disjoint_sets.h"
#include "core/error.h"

namespace lineseg {

bool ArrangementOptions::Check(std::string* error) const {
  std::ostringstream e;
  if (!(merge_distance_px > 0.0 && merge_distance_px <= 10.0)) {
    e << "arrangement.merge_distance_px must be in (0, 10], got " << merge_distance_px;
  } else if (!(snap_distance_px > 0.0 && snap_distance_px < merge_distance_px)) {
    e << "arrangement.snap_distance_px must be in (0, merge_distance_px = " << merge_distance_px
      << "), got " << snap_distance_px;
  } else if (!(min_support_fraction > 0.0 && min_support_fraction <= 1.0)) {
    e << "arrangement.min_support_fraction must be in (0, 1], got " << min_support_fraction;
  } else if (!(min_segment_length_px >= 0.0)) {
    e << "arrangement.min_segment_length_px must be >= 0, got " << min_segment_length_px;
  }
  if (e.str().empty()) return true;
  if (error) *error = e.str();
  return false;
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

// Lines 0..3 of every arrangement are the image borders (top, right, bottom, left).
constexpr int kNumBorders = 4;

// Below this |sin| of the angle between two unit directions, lines are parallel for the
// intersection: their crossing would lie more than ~1e9 px away (image sizes are < 1e5 px).
constexpr double kParallelSin = 1e-9;

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double DistanceToLine(const Vec2& p, const ArrangementLine& l) {
  return std::abs(Cross(l.direction, p - l.point));
}

struct Candidate {
  ArrangementLine line;
  double t_min = 0.0, t_max = 0.0;  // chord across the image rectangle
  double support_length = 0.0;
  Vec2 Chord0() const { return line.point + t_min * line.direction; }
  Vec2 Chord1() const { return line.point + t_max * line.direction; }
};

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

struct Crossing {
  Vec2 position;
  int line_a, line_b;
};

// A number in [0, 4) that increases with the counter-clockwise angle of d != 0 from the +x
// axis (like atan2 but without its cost): 0 at +x, 1 at +y, 2 at -x, 3 at -y.
double PseudoAngle(const Vec2& d) {
  const double p = d.y() / (std::abs(d.x()) + std::abs(d.y()));
  if (d.x() < 0) return 2.0 - p;
  return d.y() < 0 ? 4.0 + p : p;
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

// A vertex on a line: its parameter t along the line and its position, kept beside the id so
// the walks below read one array. Ordered by (t, vertex).
struct VertexOnLine {
  double t;
  int vertex;
  double x, y;
  bool operator<(const VertexOnLine& o) const {
    return t < o.t || (t == o.t && vertex < o.vertex);
  }
};

// An edge before it enters the DCEL.
struct EdgeBuild {
  int a, b;  // vertex ids
  int line;
  double support_fraction;
};

// Snapping moves vertices by up to the snap distance off their lines, so in knots of nearly
// concurrent lines two edges a pixel long can cross between their vertices, which no line
// test above sees (the graph is then not planar: V - E + F < 2). Each such pair is split at
// its crossing, a new vertex on both (the sub-edges keep their edge's line and support).
//
// Only an edge with a displaced end can be crossed so: two edges whose ends lie exactly on
// their lines are pieces of two straight lines, which cross only at their own (shared)
// vertex. `displaced[v]` marks the vertices that may lie off a line of theirs (snapped
// clusters, projected onto a border, or put on a line by the snap walks); the search
// buckets the edges with a displaced end and tests every edge against those near it.
void SplitCrossingEdges(const std::vector<char>& displaced, Arrangement* arrangement,
                        std::vector<EdgeBuild>* edges) {
  const int n = static_cast<int>(edges->size());
  auto position = [&](int v) -> const Vec2& { return arrangement->vertex(VertexId(v)).position; };
  // Edges by the cells of side kCell their bounding boxes touch.
  constexpr double kCell = 4.0;
  const int cols = static_cast<int>(std::ceil((arrangement->width() + 1) / kCell)) + 1;
  const int rows = static_cast<int>(std::ceil((arrangement->height() + 1) / kCell)) + 1;
  auto cell_of = [&](double x, double y, int* c, int* r) {
    *c = std::clamp(static_cast<int>((x + 0.5) / kCell), 0, cols - 1);
    *r = std::clamp(static_cast<int>((y + 0.5) / kCell), 0, rows - 1);
  };
  // Every edge listed in the cells it passes (the bounding boxes of its pieces a cell
  // long), grouped by cell with a counting sort; then every pair in a cell with a displaced
  // edge among the two is tested, once.
  auto pieces = [&](int e, auto&& fn) {
    const Vec2& p = position((*edges)[e].a);
    const Vec2& q = position((*edges)[e].b);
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
  const int num_cells = cols * rows;
  std::vector<int> offset(num_cells + 1, 0);
  for (int e = 0; e < n; ++e) pieces(e, [&](int cell) { ++offset[cell + 1]; });
  for (int c = 0; c < num_cells; ++c) offset[c + 1] += offset[c];
  std::vector<int> in_cell(offset[num_cells]);
  {
    std::vector<int> fill(offset.begin(), offset.end() - 1);
    for (int e = 0; e < n; ++e) pieces(e, [&](int cell) { in_cell[fill[cell]++] = e; });
  }
  // Crossings as found: edge e at parameter s_e crosses edge f at s_f (both in (0, 1)).
  struct EdgeCrossing {
    int e, f;
    double s_e, s_f;
    std::pair<int, int> Key() const { return {std::min(e, f), std::max(e, f)}; }
  };
  std::vector<EdgeCrossing> crossings;
  for (int c = 0; c < num_cells; ++c) {
    for (int x = offset[c]; x < offset[c + 1]; ++x) {
      const int ie = in_cell[x];
      const EdgeBuild& e = (*edges)[ie];
      const bool e_displaced = displaced[e.a] || displaced[e.b];
      for (int y = x + 1; y < offset[c + 1]; ++y) {
        const int jf = in_cell[y];
        const EdgeBuild& f = (*edges)[jf];
        if (jf == ie || !(e_displaced || displaced[f.a] || displaced[f.b])) continue;
        if (e.a == f.a || e.a == f.b || e.b == f.a || e.b == f.b) continue;
        const Vec2& p = position(e.a);
        const Vec2 d = position(e.b) - p;
        const Vec2& r = position(f.a);
        const Vec2 g = position(f.b) - r;
        const double den = Cross(d, g);
        if (std::abs(den) < 1e-12) continue;
        const double s_e = Cross(r - p, g) / den, s_f = Cross(r - p, d) / den;
        constexpr double kInterior = 1e-9;
        if (!(s_e > kInterior && s_e < 1 - kInterior && s_f > kInterior && s_f < 1 - kInterior))
          continue;
        crossings.push_back({ie, jf, s_e, s_f});
      }
    }
  }
  if (crossings.empty()) return;
  // A pair sharing several cells was found several times: keep its first finding.
  std::stable_sort(crossings.begin(), crossings.end(),
                   [](const EdgeCrossing& p, const EdgeCrossing& q) { return p.Key() < q.Key(); });
  struct Split {
    int edge;
    double s;  // parameter along the edge, (0, 1)
    int vertex;
  };
  std::vector<Split> unique_splits;
  for (size_t k = 0; k < crossings.size(); ++k) {
    const EdgeCrossing& x = crossings[k];
    if (k > 0 && x.Key() == crossings[k - 1].Key()) continue;
    const EdgeBuild& e = (*edges)[x.e];
    const int v =
        arrangement->AddVertex(position(e.a) + x.s_e * (position(e.b) - position(e.a))).value;
    unique_splits.push_back({x.e, x.s_e, v});
    unique_splits.push_back({x.f, x.s_f, v});
  }
  std::sort(unique_splits.begin(), unique_splits.end(), [](const Split& p, const Split& q) {
    return p.edge < q.edge || (p.edge == q.edge && p.s < q.s);
  });
  std::vector<EdgeBuild> out;
  out.reserve(edges->size() + unique_splits.size());
  size_t k = 0;
  for (int e = 0; e < n; ++e) {
    const EdgeBuild& edge = (*edges)[e];
    int from = edge.a;
    for (; k < unique_splits.size() && unique_splits[k].edge == e; ++k) {
      out.push_back({from, unique_splits[k].vertex, edge.line, edge.support_fraction});
      from = unique_splits[k].vertex;
    }
    out.push_back({from, edge.b, edge.line, edge.support_fraction});
  }
  *edges = std::move(out);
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

// Vertices under construction: position, number of crossings snapped into it (its weight
// when clusters merge) and the sorted ids of the lines through it.
struct VertexBuilds {
  std::vector<Vec2> position;
  std::vector<int> weight;
  std::vector<int> line_offset{0};
  std::vector<int> line_data;

  int Size() const { return static_cast<int>(position.size()); }
  void Reserve(int n) {
    position.reserve(n);
    weight.reserve(n);
    line_offset.reserve(n + 1);
    line_data.reserve(2 * static_cast<size_t>(n));
  }
  void Add(const Vec2& p, const std::vector<int>& lines, int w) {
    position.push_back(p);
    weight.push_back(w);
    line_data.insert(line_data.end(), lines.begin(), lines.end());
    line_offset.push_back(static_cast<int>(line_data.size()));
  }
  const int* LinesBegin(int v) const { return line_data.data() + line_offset[v]; }
  const int* LinesEnd(int v) const { return line_data.data() + line_offset[v + 1]; }
};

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

Arrangement BuildArrangement(const std::vector<LineSegment>& segments, int width, int height,
                             const ArrangementOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (width <= 0 || height <= 0) {
    throw Error("BuildArrangement: image size must be positive, got " + std::to_string(width) +
                "x" + std::to_string(height));
  }
  const double x0 = -0.5, y0 = -0.5, x1 = width - 0.5, y1 = height - 0.5;
  const double snap = options.snap_distance_px;

  // --- Lines: the four borders first (top, right, bottom, left), then detected lines. ---
  std::vector<Candidate> kept;
  auto add_border = [&](Vec2 p, Vec2 d, double len) {
    Candidate c;
    c.line.point = p;
    c.line.direction = d;
    c.line.is_border = true;
    c.t_min = 0.0;
    c.t_max = len;
    kept.push_back(c);
  };
  add_border(Vec2(x0, y0), Vec2(1, 0), width);
  add_border(Vec2(x1, y0), Vec2(0, 1), height);
  add_border(Vec2(x0, y1), Vec2(1, 0), width);
  add_border(Vec2(x0, y0), Vec2(0, 1), height);

  std::vector<Candidate> candidates;
  for (int i = 0; i < static_cast<int>(segments.size()); ++i) {
    const LineSegment& s = segments[i];
    const double len = s.Length();
    if (!std::isfinite(len) || len < 1e-9 || len < options.min_segment_length_px) continue;
    Candidate c;
    c.line.point = s.p0;
    c.line.direction = (s.p1 - s.p0) / len;
    c.line.segments = {i};
    c.line.support = {{0.0, len}};
    c.support_length = len;
    if (!ClipToRectangle(c.line, x0, y0, x1, y1, &c.t_min, &c.t_max)) continue;
    // A line that only touches the rectangle (a corner) has no chord worth an edge.
    if (c.t_max - c.t_min < options.merge_distance_px) continue;
    candidates.push_back(std::move(c));
  }
  // Longest support first, so a merged group keeps the geometry of its best segment.
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) {
                     return a.support_length > b.support_length;
                   });
  const double merge = options.merge_distance_px;
  for (Candidate& c : candidates) {
    Candidate* same = nullptr;
    for (Candidate& k : kept) {
      if (DistanceToLine(c.Chord0(), k.line) <= merge &&
          DistanceToLine(c.Chord1(), k.line) <= merge &&
          DistanceToLine(k.Chord0(), c.line) <= merge &&
          DistanceToLine(k.Chord1(), c.line) <= merge) {
        same = &k;
        break;
      }
    }
    if (same == nullptr) {
      kept.push_back(std::move(c));
      continue;
    }
    // Transfer the support: project the segment's ends onto the kept line.
    for (const auto& [a, b] : c.line.support) {
      const double ta = (c.line.point + a * c.line.direction - same->line.point)
                            .dot(same->line.direction);
      const double tb = (c.line.point + b * c.line.direction - same->line.point)
                            .dot(same->line.direction);
      same->line.support.emplace_back(std::min(ta, tb), std::max(ta, tb));
    }
    same->line.segments.insert(same->line.segments.end(), c.line.segments.begin(),
                               c.line.segments.end());
  }
  const int num_lines = static_cast<int>(kept.size());
  for (Candidate& k : kept) {
    NormalizeIntervals(&k.line.support);
    std::sort(k.line.segments.begin(), k.line.segments.end());
  }

  // --- All pairwise intersections inside the (snap-expanded) rectangle. ---
  std::vector<Crossing> crossings;
  for (int i = 0; i < num_lines; ++i) {
    for (int j = i + 1; j < num_lines; ++j) {
      const ArrangementLine& a = kept[i].line;
      const ArrangementLine& b = kept[j].line;
      const double den = Cross(a.direction, b.direction);
      if (std::abs(den) < kParallelSin) continue;
      // a.point + s a.dir = b.point + u b.dir  =>  s = cross(b.point - a.point, b.dir) / den.
      const double s = Cross(b.point - a.point, b.direction) / den;
      const Vec2 p = a.point + s * a.direction;
      if (p.x() < x0 - snap || p.x() > x1 + snap || p.y() < y0 - snap || p.y() > y1 + snap) {
        continue;
      }
      crossings.push_back({p, i, j});
    }
  }

  // --- Snap crossings closer than `snap` (single linkage; a sweep over x). ---
  const int n_cross = static_cast<int>(crossings.size());
  DisjointSets uf(n_cross);
  UniteWithinDistance(n_cross, [&](int k) { return crossings[k].position; }, snap, &uf);
  uf = SplitChainedSets(n_cross, [&](int k) { return crossings[k].position; }, snap, &uf);

  // --- One vertex per cluster. Cluster ids in order of their first crossing; members and
  // lines in flat lists (offsets + data), since nearly every cluster is one crossing of two
  // lines and a vector per cluster would cost more than the geometry. ---
  int num_clusters = 0;
  const std::vector<int> cluster_of = SetIds(&uf, n_cross, &num_clusters);
  const FlatLists members = GroupByKey(cluster_of, num_clusters);
  // Borders near a vertex join it and the vertex is projected onto its borders, so every
  // vertex lies in the closed rectangle and border vertices lie exactly on the border.
  // `lines` is the vertex's line list (in/out): borders are added, then sorted and unique.
  auto finalize = [&](const Vec2& mean, std::vector<int>* lines) {
    bool on_x0 = mean.x() <= x0 + snap, on_x1 = mean.x() >= x1 - snap;
    bool on_y0 = mean.y() <= y0 + snap, on_y1 = mean.y() >= y1 - snap;
    for (int l : *lines) {
      if (l == 0) on_y0 = true;
      if (l == 1) on_x1 = true;
      if (l == 2) on_y1 = true;
      if (l == 3) on_x0 = true;
    }
    Vec2 p(std::clamp(mean.x(), x0, x1), std::clamp(mean.y(), y0, y1));
    if (on_y0) p.y() = y0, lines->push_back(0);
    if (on_x1) p.x() = x1, lines->push_back(1);
    if (on_y1) p.y() = y1, lines->push_back(2);
    if (on_x0) p.x() = x0, lines->push_back(3);
    std::sort(lines->begin(), lines->end());
    lines->erase(std::unique(lines->begin(), lines->end()), lines->end());
    return p;
  };
  VertexBuilds clusters;
  clusters.Reserve(num_clusters);
  {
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
      clusters.Add(finalize(mean, &lines), lines, weight);
    }
  }
  // Projection onto the borders can bring two clusters within `snap` (two clusters near a
  // corner both land on it): merge those too, so no two vertices are closer than `snap`.
  VertexBuilds vertices;
  {
    const int nc = clusters.Size();
    DisjointSets near(nc);
    UniteWithinDistance(nc, [&](int c) { return clusters.position[c]; }, snap, &near);
    int num_groups = 0;
    const std::vector<int> group_of = SetIds(&near, nc, &num_groups);
    const FlatLists groups = GroupByKey(group_of, num_groups);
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
      vertices.Add(finalize(sum / weight, &lines), lines, weight);
    }
  }

  Arrangement arrangement(width, height);
  for (const Candidate& k : kept) arrangement.AddLine(k.line);
  // vertices_on_line[l]: the vertices on line l with their parameter t along it.
  std::vector<std::vector<VertexOnLine>> vertices_on_line(num_lines);
  for (int v = 0; v < vertices.Size(); ++v) {
    const Vec2& position = vertices.position[v];
    arrangement.AddVertex(position);
    for (const int* l = vertices.LinesBegin(v); l != vertices.LinesEnd(v); ++l) {
      const ArrangementLine& line = kept[*l].line;
      vertices_on_line[*l].push_back(
          {(position - line.point).dot(line.direction), v, position.x(), position.y()});
    }
  }

  // --- Vertices within `snap` of a line lie on it. Two lines crossing at a shallow angle
  // stay within `snap` of each other over a stretch of length ~2 snap / sin(angle) around
  // their crossing; a vertex of one of them in that stretch must also split the other,
  // or the two would overlap there without sharing vertices (a non-planar graph). The
  // distance of a line M's vertices from L grows linearly away from their crossing P, so
  // walking along M from P in both directions until a vertex is further than `snap` finds
  // them all. Repeat until no line gains a vertex (each pass can add vertices that start
  // new walks; in practice one or two passes). ---
  // A vertex's lines: its cluster's (sorted) plus the few added by these passes.
  std::unordered_map<int, std::vector<int>> added_lines_of_vertex;
  std::vector<char> has_added_lines(arrangement.NumVertices(), 0);
  auto vertex_on_line = [&](int v, int l) {
    if (std::binary_search(vertices.LinesBegin(v), vertices.LinesEnd(v), l)) return true;
    if (!has_added_lines[v]) return false;
    const auto it = added_lines_of_vertex.find(v);
    return it != added_lines_of_vertex.end() &&
           std::find(it->second.begin(), it->second.end(), l) != it->second.end();
  };
  auto for_each_line_of = [&](int v, auto&& fn) {
    for (const int* l = vertices.LinesBegin(v); l != vertices.LinesEnd(v); ++l) fn(*l);
    if (has_added_lines[v]) {
      for (int l : added_lines_of_vertex.at(v)) fn(l);
    }
  };
  auto sort_line = [&](int l) {
    auto& on_line = vertices_on_line[l];
    std::sort(on_line.begin(), on_line.end());
    on_line.erase(std::unique(on_line.begin(), on_line.end(),
                              [](const auto& a, const auto& b) { return a.vertex == b.vertex; }),
                  on_line.end());
  };
  for (int l = 0; l < num_lines; ++l) sort_line(l);
  constexpr int kMaxSnapPasses = 8;
  for (int pass = 0; pass < kMaxSnapPasses; ++pass) {
    std::vector<std::pair<int, int>> added;  // (line, vertex)
    // For every vertex p of every line m and every other line l through p: walk along m
    // from p both ways. (Iterating m's vertices in order keeps the walks in one array.)
    for (int m = 0; m < num_lines; ++m) {
      const auto& on_m = vertices_on_line[m];
      for (int k = 0; k < static_cast<int>(on_m.size()); ++k) {
        auto walk = [&](int l) {
          if (l == m) return;
          const ArrangementLine& line_l = kept[l].line;
          for (int dir : {-1, 1}) {
            for (int q = k + dir; q >= 0 && q < static_cast<int>(on_m.size()); q += dir) {
              if (DistanceToLine(Vec2(on_m[q].x, on_m[q].y), line_l) > snap) break;
              // A vertex of both lines starts its own walk over the rest of this stretch.
              const int w = on_m[q].vertex;
              if (vertex_on_line(w, l)) break;
              added.emplace_back(l, w);
            }
          }
        };
        for_each_line_of(on_m[k].vertex, walk);
      }
    }
    // Two consecutive vertices a, b of a line l that were both projected onto the same
    // border m (a line running within `snap` of the border; two straight lines cross only
    // once) make l's edge a-b lie exactly on the border: the border's vertices between a
    // and b go onto l too, so the common edges are built once. Otherwise the edge a-b
    // would overlap the border's edges between a and b: a non-planar graph whose outer face
    // is not the image rectangle (seen on York photos).
    for (int l = kNumBorders; l < num_lines; ++l) {
      const auto& on_l = vertices_on_line[l];
      for (size_t k = 1; k < on_l.size(); ++k) {
        const int a = on_l[k - 1].vertex, b = on_l[k].vertex;
        for_each_line_of(a, [&](int m) {
          if (m >= kNumBorders || !vertex_on_line(b, m)) return;
          const auto& on_m = vertices_on_line[m];
          int ia = -1, ib = -1;
          for (int q = 0; q < static_cast<int>(on_m.size()); ++q) {
            if (on_m[q].vertex == a) ia = q;
            if (on_m[q].vertex == b) ib = q;
          }
          for (int q = std::min(ia, ib) + 1; q < std::max(ia, ib); ++q) {
            added.emplace_back(l, on_m[q].vertex);
          }
        });
      }
    }
    std::sort(added.begin(), added.end());
    added.erase(std::unique(added.begin(), added.end()), added.end());
    std::vector<int> changed;
    for (const auto& [l, w] : added) {
      if (vertex_on_line(w, l)) continue;
      added_lines_of_vertex[w].push_back(l);
      has_added_lines[w] = 1;
      const ArrangementLine& line = kept[l].line;
      const Vec2& position = arrangement.vertex(VertexId(w)).position;
      vertices_on_line[l].push_back(
          {(position - line.point).dot(line.direction), w, position.x(), position.y()});
      changed.push_back(l);
    }
    if (changed.empty()) break;
    std::sort(changed.begin(), changed.end());
    changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
    for (int l : changed) sort_line(l);
  }

  // --- Edges between consecutive vertices along each line; one edge per vertex pair. ---
  std::vector<EdgeBuild> edges;
  size_t max_edges = 0;
  for (const auto& on_line : vertices_on_line) max_edges += on_line.size();
  edges.reserve(max_edges);
  PairIndex edge_of_pair(max_edges);
  for (int l = 0; l < num_lines; ++l) {
    const auto& on_line = vertices_on_line[l];
    const ArrangementLine& line = kept[l].line;
    int prev = -1;
    double prev_t = 0.0;
    for (const VertexOnLine& on : on_line) {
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
  if (options.split_crossings) {
    // Exact vertices: one crossing of two lines, never moved, on no other line.
    std::vector<char> displaced(arrangement.NumVertices(), 0);
    for (int v = 0; v < vertices.Size(); ++v) {
      displaced[v] = vertices.weight[v] > 1 ||
                     vertices.LinesEnd(v) - vertices.LinesBegin(v) != 2 || has_added_lines[v];
    }
    SplitCrossingEdges(displaced, &arrangement, &edges);
  }
  arrangement.Reserve(arrangement.NumVertices(), static_cast<int>(edges.size()));
  for (const EdgeBuild& e : edges) {
    const HalfEdgeId h = arrangement.AddEdgePair(VertexId(e.a), VertexId(e.b), LineId(e.line));
    arrangement.SetSupport(h, e.support_fraction,
                           e.support_fraction >= options.min_support_fraction);
  }

  // --- next/prev: at each vertex sort the outgoing half-edges by angle (mathematical
  // sense, counter-clockwise on pixel coordinates; PseudoAngle is monotonic in the angle and
  // 5x cheaper than atan2); next(h) is the outgoing half-edge immediately clockwise of
  // twin(h), i.e. the previous one in counter-clockwise order (cyclically). ---
  // Outgoing half-edges grouped by origin (counting sort), then sorted by angle.
  const int nv = arrangement.NumVertices(), nh = arrangement.NumHalfEdges();
  std::vector<int> offset(nv + 1, 0);
  for (int h = 0; h < nh; ++h) ++offset[arrangement.Origin(HalfEdgeId(h)).value + 1];
  for (int v = 0; v < nv; ++v) offset[v + 1] += offset[v];
  std::vector<std::pair<double, int>> outgoing(nh);
  {
    std::vector<int> fill(offset.begin(), offset.end() - 1);
    for (int h = 0; h < nh; ++h) {
      const HalfEdgeId id(h);
      const Vec2 d = arrangement.DestPosition(id) - arrangement.OriginPosition(id);
      outgoing[fill[arrangement.Origin(id).value]++] = {PseudoAngle(d), h};
    }
  }
  std::vector<int> index_at_origin(nh);
  for (int v = 0; v < nv; ++v) {
    std::sort(outgoing.begin() + offset[v], outgoing.begin() + offset[v + 1]);
    for (int k = offset[v]; k < offset[v + 1]; ++k) index_at_origin[outgoing[k].second] = k;
  }
  for (int h = 0; h < nh; ++h) {
    const HalfEdgeId twin = Arrangement::Twin(HalfEdgeId(h));
    const int v = arrangement.Origin(twin).value;
    const int k = index_at_origin[twin.value];
    const int prev = k == offset[v] ? offset[v + 1] - 1 : k - 1;
    arrangement.SetNext(HalfEdgeId(h), HalfEdgeId(outgoing[prev].second));
  }
  return arrangement;
}

}  // namespace lineseg
