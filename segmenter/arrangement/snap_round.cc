#include "segmenter/arrangement/snap_round.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/flat_hash.h"
#include "core/integer_rounding.h"

namespace lineseg::arrangement_steps {

int SnapGridBits(int width, int height) {
  const double span = std::max(width, height) + 2.0;
  int bits = kMaxSnapGridBits;
  while (bits > 0 && std::ldexp(span, bits) > std::ldexp(1.0, 25)) --bits;
  return bits;
}

namespace {

using Int128 = __int128;

struct GridPoint {
  int64_t x, y;
  bool operator==(const GridPoint& o) const { return x == o.x && y == o.y; }
};

int64_t Cross(int64_t ax, int64_t ay, int64_t bx, int64_t by) { return ax * by - ay * bx; }

int Sign(int64_t v) { return (v > 0) - (v < 0); }

// floor(n / d) for d > 0.
Int128 FloorDiv(Int128 n, Int128 d) {
  Int128 q = n / d;
  if ((n % d != 0) && (n < 0)) --q;
  return q;
}

// The nearest integer to n / d (halves up), any sign of d != 0.
int64_t RoundDiv(Int128 n, Int128 d) {
  if (d < 0) n = -n, d = -d;
  return static_cast<int64_t>(FloorDiv(2 * n + d, 2 * d));
}

// Hot pixels: grid points with ids in order of insertion.
class HotPixels {
 public:
  int Insert(const GridPoint& p) {
    const uint64_t key = Key(p);
    const auto [id, inserted] = id_.Emplace(key, static_cast<int>(points_.size()));
    if (inserted) points_.push_back(p);
    return id;
  }
  int Size() const { return static_cast<int>(points_.size()); }
  const GridPoint& operator[](int i) const { return points_[i]; }
  void Reserve(size_t n) {
    id_.Reserve(n);
    points_.reserve(n);
  }

 private:
  static uint64_t Key(const GridPoint& p) {
    constexpr int64_t kOffset = int64_t{1} << 30;  // coordinates are within +-2^26
    return (static_cast<uint64_t>(p.x + kOffset) << 32) | static_cast<uint64_t>(p.y + kOffset);
  }
  FlatHashMap id_;
  std::vector<GridPoint> points_;
};

// Items listed by the cells of a square grid (side kCellPx) that their boxes touch.
struct CellLists {
  static constexpr double kCellPx = 4.0;
  int cols = 0, rows = 0;
  std::vector<int> offset, data;
};

// Cell lists for `n` items; cover(i, fn) calls fn(c0, r0, c1, r1) for boxes (in cells, any
// order, clamped here) that together cover item i.
template <typename Cover>
CellLists MakeCellLists(int n, int width, int height, Cover cover) {
  CellLists grid;
  grid.cols = static_cast<int>(std::ceil((width + 1) / CellLists::kCellPx)) + 1;
  grid.rows = static_cast<int>(std::ceil((height + 1) / CellLists::kCellPx)) + 1;
  const int num_cells = grid.cols * grid.rows;
  auto each_cell = [&](int i, auto&& fn) {
    int last = -1;
    cover(i, [&](int c0, int r0, int c1, int r1) {
      c0 = std::clamp(c0, 0, grid.cols - 1), c1 = std::clamp(c1, 0, grid.cols - 1);
      r0 = std::clamp(r0, 0, grid.rows - 1), r1 = std::clamp(r1, 0, grid.rows - 1);
      for (int r = r0; r <= r1; ++r) {
        for (int c = c0; c <= c1; ++c) {
          const int cell = r * grid.cols + c;
          if (cell != last) fn(cell);
          last = cell;
        }
      }
    });
  };
  grid.offset.assign(num_cells + 1, 0);
  for (int i = 0; i < n; ++i) each_cell(i, [&](int cell) { ++grid.offset[cell + 1]; });
  for (int c = 0; c < num_cells; ++c) grid.offset[c + 1] += grid.offset[c];
  grid.data.resize(grid.offset[num_cells]);
  std::vector<int> fill(grid.offset.begin(), grid.offset.end() - 1);
  for (int i = 0; i < n; ++i) each_cell(i, [&](int cell) { grid.data[fill[cell]++] = i; });
  return grid;
}

// A rounded edge (zero-length ones are dropped).
struct Seg {
  int a, b;  // hot pixels of the ends
  int edge;  // input edge
};

// An edge passing through a hot pixel, ordered along the edge.
struct Pass {
  int seg;
  int64_t along;  // (centre - a) . (b - a), exact
  int hot;
  bool operator<(const Pass& o) const {
    return seg < o.seg || (seg == o.seg && (along < o.along || (along == o.along && hot < o.hot)));
  }
  bool operator==(const Pass& o) const { return seg == o.seg && hot == o.hot; }
};

// The steps of SnapRoundEdges, sharing the grid, the hot pixels and the rounded edges.
class SnapRounder {
 public:
  SnapRounder(int width, int height, int bits)
      : width_(width), height_(height), scale_(std::ldexp(1.0, bits)),
        unit_(std::ldexp(1.0, -bits)), margin_(2.0 * unit_) {}

  // Step 1: the rounded vertices are the first hot pixels; the rounded edges between them.
  void RoundVertices(const std::vector<Vec2>& positions, const std::vector<EdgeBuild>& edges) {
    hot_.Reserve(positions.size() + positions.size() / 4);
    std::vector<int> hot_of_vertex(positions.size());
    for (size_t v = 0; v < positions.size(); ++v) {
      const Vec2& p = positions[v];
      hot_of_vertex[v] = hot_.Insert(GridPoint{std::llround(p.x() * scale_), std::llround(p.y() * scale_)});
    }
    num_vertex_hot_ = hot_.Size();
    segs_.reserve(edges.size());
    for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
      const int a = hot_of_vertex[edges[e].a], b = hot_of_vertex[edges[e].b];
      if (a != b) segs_.push_back({a, b, e});
    }
    seg_cells_ = MakeCellLists(static_cast<int>(segs_.size()), width_, height_,
                               [&](int i, auto&& box) { SegCover(i, box); });
  }

  // Step 2: proper crossings of rounded edges make hot pixels (exact: |coordinates| < 2^26,
  // so every cross product below fits in 64 bits and the crossing's numerator in 128).
  // Returns how many.
  int AddCrossings() {
    for (int c = 0; c < NumCells(); ++c) {
      for (int x = seg_cells_.offset[c]; x < seg_cells_.offset[c + 1]; ++x) {
        for (int y = x + 1; y < seg_cells_.offset[c + 1]; ++y)
          AddCrossing(segs_[seg_cells_.data[x]], segs_[seg_cells_.data[y]]);
      }
    }
    return hot_.Size() - num_vertex_hot_;
  }

  // Step 3: every edge through the hot pixels whose closed square it meets, sorted along
  // each edge, each (edge, hot pixel) once.
  std::vector<Pass> Passes() const {
    const CellLists hot_cells = MakeCellLists(hot_.Size(), width_, height_, [&](int i, auto&& box) {
      const double x = Px(hot_[i].x), y = Px(hot_[i].y), r = 0.5 * unit_ + margin_;
      box(CellOf(x - r), CellOf(y - r), CellOf(x + r), CellOf(y + r));
    });
    std::vector<Pass> passes;
    for (int c = 0; c < NumCells(); ++c) {
      const int h0 = hot_cells.offset[c], h1 = hot_cells.offset[c + 1];
      if (h0 == h1) continue;
      for (int x = seg_cells_.offset[c]; x < seg_cells_.offset[c + 1]; ++x) {
        for (int k = h0; k < h1; ++k) AddPass(seg_cells_.data[x], hot_cells.data[k], &passes);
      }
    }
    std::sort(passes.begin(), passes.end());
    passes.erase(std::unique(passes.begin(), passes.end()), passes.end());
    return passes;
  }

  // Step 4: the fragments of every edge between the hot pixels it passes, each vertex pair
  // once (the larger support kept); vertices numbered by first use.
  void Fragments(const std::vector<EdgeBuild>& edges, const std::vector<Pass>& passes,
                 SnapRounded* out) const {
    std::vector<int> vertex_of_hot(hot_.Size(), -1);
    auto vertex = [&](int h) {
      if (vertex_of_hot[h] < 0) {
        vertex_of_hot[h] = static_cast<int>(out->positions.size());
        out->positions.emplace_back(Px(hot_[h].x), Px(hot_[h].y));
      }
      return vertex_of_hot[h];
    };
    FlatHashMap fragment_of_pair(segs_.size() + passes.size());
    out->edges.reserve(segs_.size() + passes.size());
    auto add_fragment = [&](int ha, int hb, const EdgeBuild& e) {
      const int va = vertex(ha), vb = vertex(hb);
      const uint64_t key = (static_cast<uint64_t>(std::min(va, vb)) << 32) |
                           static_cast<uint64_t>(std::max(va, vb));
      const auto [id, inserted] = fragment_of_pair.Emplace(key, static_cast<int>(out->edges.size()));
      if (inserted) {
        out->edges.push_back({va, vb, e.line, e.support_fraction});
      } else {
        EdgeBuild& kept = out->edges[id];
        kept.support_fraction = std::max(kept.support_fraction, e.support_fraction);
      }
    };
    size_t k = 0;
    for (int si = 0; si < static_cast<int>(segs_.size()); ++si) {
      const Seg& s = segs_[si];
      int from = s.a;
      for (; k < passes.size() && passes[k].seg == si; ++k) {
        add_fragment(from, passes[k].hot, edges[s.edge]);
        from = passes[k].hot;
      }
      add_fragment(from, s.b, edges[s.edge]);
    }
  }

 private:
  double Px(int64_t g) const { return static_cast<double>(g) * unit_; }
  // Pixel coordinate -> cell index (cell c covers [4c - 0.5, 4c + 3.5)).
  static int CellOf(double px) {
    return FloorToInt((px + 0.5) / CellLists::kCellPx);
  }
  int NumCells() const { return seg_cells_.cols * seg_cells_.rows; }

  // The cells rounded edge i meets, as boxes along it (widened by 2 grid steps, far above
  // the rounding of these doubles).
  template <class Box>
  void SegCover(int i, Box&& box) const {
    const GridPoint& p = hot_[segs_[i].a];
    const GridPoint& q = hot_[segs_[i].b];
    const double x0 = Px(p.x), y0 = Px(p.y), x1 = Px(q.x), y1 = Px(q.y);
    const double len = std::hypot(x1 - x0, y1 - y0);
    const int steps = 1 + static_cast<int>(len / CellLists::kCellPx);
    double fx = x0, fy = y0;
    for (int k = 1; k <= steps; ++k) {
      const double s = static_cast<double>(k) / steps;
      const double tx = k == steps ? x1 : x0 + s * (x1 - x0);
      const double ty = k == steps ? y1 : y0 + s * (y1 - y0);
      box(CellOf(std::min(fx, tx) - margin_), CellOf(std::min(fy, ty) - margin_),
          CellOf(std::max(fx, tx) + margin_), CellOf(std::max(fy, ty) + margin_));
      fx = tx, fy = ty;
    }
  }

  // Inserts the rounded proper crossing of s and t as a hot pixel (none for edges sharing
  // an end, touching or collinear: their ends are hot already).
  void AddCrossing(const Seg& s, const Seg& t) {
    if (t.a == s.a || t.a == s.b || t.b == s.a || t.b == s.b) return;
    const GridPoint a = hot_[s.a], b = hot_[s.b];
    const int64_t dx = b.x - a.x, dy = b.y - a.y;
    const GridPoint p = hot_[t.a], q = hot_[t.b];
    const int o1 = Sign(Cross(dx, dy, p.x - a.x, p.y - a.y));
    const int o2 = Sign(Cross(dx, dy, q.x - a.x, q.y - a.y));
    if (o1 * o2 >= 0) return;
    const int64_t ex = q.x - p.x, ey = q.y - p.y;
    const int o3 = Sign(Cross(ex, ey, a.x - p.x, a.y - p.y));
    const int o4 = Sign(Cross(ex, ey, b.x - p.x, b.y - p.y));
    if (o3 * o4 >= 0) return;
    // a + s (b - a), s = cross(p - a, e) / cross(d, e).
    const Int128 den = Int128{dx} * ey - Int128{dy} * ex;
    const Int128 num = Int128{p.x - a.x} * ey - Int128{p.y - a.y} * ex;
    hot_.Insert({a.x + RoundDiv(num * dx, den), a.y + RoundDiv(num * dy, den)});
  }

  // Appends the pass of rounded edge si through hot pixel h when the edge meets h's closed
  // square (in doubled coordinates the square of centre h is [2h - 1, 2h + 1]).
  void AddPass(int si, int h, std::vector<Pass>* passes) const {
    const Seg& s = segs_[si];
    if (h == s.a || h == s.b) return;
    const int64_t ax = 2 * hot_[s.a].x, ay = 2 * hot_[s.a].y;
    const int64_t bx = 2 * hot_[s.b].x, by = 2 * hot_[s.b].y;
    const int64_t dx = bx - ax, dy = by - ay;
    const int64_t hx = 2 * hot_[h].x, hy = 2 * hot_[h].y;
    if (hx + 1 < std::min(ax, bx) || hx - 1 > std::max(ax, bx) || hy + 1 < std::min(ay, by) ||
        hy - 1 > std::max(ay, by))
      return;
    int positive = 0, negative = 0;
    for (int corner = 0; corner < 4; ++corner) {
      const int64_t cx = hx + ((corner & 1) ? 1 : -1) - ax;
      const int64_t cy = hy + ((corner & 2) ? 1 : -1) - ay;
      const int64_t side = Cross(dx, dy, cx, cy);
      positive += side > 0;
      negative += side < 0;
    }
    if (positive == 4 || negative == 4) return;
    passes->push_back({si, (hx - ax) * dx + (hy - ay) * dy, h});
  }

  int width_, height_;
  double scale_, unit_, margin_;
  HotPixels hot_;
  int num_vertex_hot_ = 0;
  std::vector<Seg> segs_;
  CellLists seg_cells_;
};

}  // namespace

SnapRounded SnapRoundEdges(const std::vector<Vec2>& positions,
                           const std::vector<EdgeBuild>& edges, int width, int height,
                           int bits) {
  SnapRounder rounder(width, height, bits);
  rounder.RoundVertices(positions, edges);
  SnapRounded out;
  out.num_hot_crossings = rounder.AddCrossings();
  rounder.Fragments(edges, rounder.Passes(), &out);
  return out;
}

}  // namespace lineseg::arrangement_steps
