#include "segmenter/arrangement/snap_round.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>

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
    const auto [it, inserted] = id_.emplace(key, static_cast<int>(points_.size()));
    if (inserted) points_.push_back(p);
    return it->second;
  }
  int Size() const { return static_cast<int>(points_.size()); }
  const GridPoint& operator[](int i) const { return points_[i]; }
  void Reserve(size_t n) {
    id_.reserve(n);
    points_.reserve(n);
  }

 private:
  static uint64_t Key(const GridPoint& p) {
    constexpr int64_t kOffset = int64_t{1} << 30;  // coordinates are within +-2^26
    return (static_cast<uint64_t>(p.x + kOffset) << 32) | static_cast<uint64_t>(p.y + kOffset);
  }
  std::unordered_map<uint64_t, int> id_;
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

}  // namespace

SnapRounded SnapRoundEdges(const std::vector<Vec2>& positions,
                           const std::vector<EdgeBuild>& edges, int width, int height,
                           int bits) {
  const double scale = std::ldexp(1.0, bits), unit = std::ldexp(1.0, -bits);
  auto to_grid = [&](const Vec2& p) {
    return GridPoint{std::llround(p.x() * scale), std::llround(p.y() * scale)};
  };
  // Pixel coordinate of a grid coordinate -> cell index (cell c covers [4c - 0.5, 4c + 3.5)).
  auto cell_of = [&](double px) {
    return static_cast<int>(std::floor((px + 0.5) / CellLists::kCellPx));
  };
  // Boxes are widened by 2 grid steps, far above the rounding of these doubles.
  const double margin = 2.0 * unit;

  // 1. Rounded vertices are the first hot pixels.
  HotPixels hot;
  hot.Reserve(positions.size() + positions.size() / 4);
  std::vector<int> hot_of_vertex(positions.size());
  for (size_t v = 0; v < positions.size(); ++v) hot_of_vertex[v] = hot.Insert(to_grid(positions[v]));
  const int num_vertex_hot = hot.Size();

  // The rounded edges (zero-length ones dropped).
  struct Seg {
    int a, b;  // hot pixels of the ends
    int edge;  // input edge
  };
  std::vector<Seg> segs;
  segs.reserve(edges.size());
  for (int e = 0; e < static_cast<int>(edges.size()); ++e) {
    const int a = hot_of_vertex[edges[e].a], b = hot_of_vertex[edges[e].b];
    if (a != b) segs.push_back({a, b, e});
  }
  const int num_segs = static_cast<int>(segs.size());
  auto px = [&](int64_t g) { return static_cast<double>(g) * unit; };
  auto seg_cover = [&](int i, auto&& box) {
    const GridPoint& p = hot[segs[i].a];
    const GridPoint& q = hot[segs[i].b];
    const double x0 = px(p.x), y0 = px(p.y), x1 = px(q.x), y1 = px(q.y);
    const double len = std::hypot(x1 - x0, y1 - y0);
    const int steps = 1 + static_cast<int>(len / CellLists::kCellPx);
    double fx = x0, fy = y0;
    for (int k = 1; k <= steps; ++k) {
      const double s = static_cast<double>(k) / steps;
      const double tx = k == steps ? x1 : x0 + s * (x1 - x0);
      const double ty = k == steps ? y1 : y0 + s * (y1 - y0);
      box(cell_of(std::min(fx, tx) - margin), cell_of(std::min(fy, ty) - margin),
          cell_of(std::max(fx, tx) + margin), cell_of(std::max(fy, ty) + margin));
      fx = tx, fy = ty;
    }
  };
  const CellLists seg_cells = MakeCellLists(num_segs, width, height, seg_cover);

  // 2. Proper crossings of rounded edges make hot pixels (exact: |coordinates| < 2^26, so
  // every cross product below fits in 64 bits and the crossing's numerator in 128).
  const int num_cells = seg_cells.cols * seg_cells.rows;
  for (int c = 0; c < num_cells; ++c) {
    for (int x = seg_cells.offset[c]; x < seg_cells.offset[c + 1]; ++x) {
      const Seg& s = segs[seg_cells.data[x]];
      const GridPoint a = hot[s.a], b = hot[s.b];
      const int64_t dx = b.x - a.x, dy = b.y - a.y;
      for (int y = x + 1; y < seg_cells.offset[c + 1]; ++y) {
        const Seg& t = segs[seg_cells.data[y]];
        if (t.a == s.a || t.a == s.b || t.b == s.a || t.b == s.b) continue;
        const GridPoint p = hot[t.a], q = hot[t.b];
        const int o1 = Sign(Cross(dx, dy, p.x - a.x, p.y - a.y));
        const int o2 = Sign(Cross(dx, dy, q.x - a.x, q.y - a.y));
        if (o1 * o2 >= 0) continue;  // touching or collinear ends are hot already
        const int64_t ex = q.x - p.x, ey = q.y - p.y;
        const int o3 = Sign(Cross(ex, ey, a.x - p.x, a.y - p.y));
        const int o4 = Sign(Cross(ex, ey, b.x - p.x, b.y - p.y));
        if (o3 * o4 >= 0) continue;
        // a + s (b - a), s = cross(p - a, e) / cross(d, e).
        const Int128 den = Int128{dx} * ey - Int128{dy} * ex;
        const Int128 num = Int128{p.x - a.x} * ey - Int128{p.y - a.y} * ex;
        hot.Insert({a.x + RoundDiv(num * dx, den), a.y + RoundDiv(num * dy, den)});
      }
    }
  }
  SnapRounded out;
  out.num_hot_crossings = hot.Size() - num_vertex_hot;

  // 3. Every edge through the hot pixels whose closed square it meets.
  const int num_hot = hot.Size();
  auto hot_cover = [&](int i, auto&& box) {
    const double x = px(hot[i].x), y = px(hot[i].y), r = 0.5 * unit + margin;
    box(cell_of(x - r), cell_of(y - r), cell_of(x + r), cell_of(y + r));
  };
  const CellLists hot_cells = MakeCellLists(num_hot, width, height, hot_cover);
  struct Pass {
    int seg;
    int64_t along;  // (centre - a) . (b - a), exact
    int hot;
    bool operator<(const Pass& o) const {
      return seg < o.seg || (seg == o.seg && (along < o.along || (along == o.along && hot < o.hot)));
    }
    bool operator==(const Pass& o) const { return seg == o.seg && hot == o.hot; }
  };
  std::vector<Pass> passes;
  for (int c = 0; c < num_cells; ++c) {
    const int h0 = hot_cells.offset[c], h1 = hot_cells.offset[c + 1];
    if (h0 == h1) continue;
    for (int x = seg_cells.offset[c]; x < seg_cells.offset[c + 1]; ++x) {
      const int si = seg_cells.data[x];
      const Seg& s = segs[si];
      // Doubled coordinates: the square of centre h is [2h - 1, 2h + 1].
      const int64_t ax = 2 * hot[s.a].x, ay = 2 * hot[s.a].y;
      const int64_t bx = 2 * hot[s.b].x, by = 2 * hot[s.b].y;
      const int64_t dx = bx - ax, dy = by - ay;
      const int64_t min_x = std::min(ax, bx), max_x = std::max(ax, bx);
      const int64_t min_y = std::min(ay, by), max_y = std::max(ay, by);
      for (int k = h0; k < h1; ++k) {
        const int h = hot_cells.data[k];
        if (h == s.a || h == s.b) continue;
        const int64_t hx = 2 * hot[h].x, hy = 2 * hot[h].y;
        if (hx + 1 < min_x || hx - 1 > max_x || hy + 1 < min_y || hy - 1 > max_y) continue;
        int positive = 0, negative = 0;
        for (int corner = 0; corner < 4; ++corner) {
          const int64_t cx = hx + ((corner & 1) ? 1 : -1) - ax;
          const int64_t cy = hy + ((corner & 2) ? 1 : -1) - ay;
          const int64_t side = Cross(dx, dy, cx, cy);
          positive += side > 0;
          negative += side < 0;
        }
        if (positive == 4 || negative == 4) continue;
        passes.push_back({si, (hx - ax) * dx + (hy - ay) * dy, h});
      }
    }
  }
  std::sort(passes.begin(), passes.end());
  passes.erase(std::unique(passes.begin(), passes.end()), passes.end());

  // 4. Fragments, each vertex pair once; vertices numbered by first use.
  std::vector<int> vertex_of_hot(num_hot, -1);
  auto vertex = [&](int h) {
    if (vertex_of_hot[h] < 0) {
      vertex_of_hot[h] = static_cast<int>(out.positions.size());
      out.positions.emplace_back(px(hot[h].x), px(hot[h].y));
    }
    return vertex_of_hot[h];
  };
  std::unordered_map<uint64_t, int> fragment_of_pair;
  fragment_of_pair.reserve(2 * (segs.size() + passes.size()));
  out.edges.reserve(segs.size() + passes.size());
  auto add_fragment = [&](int ha, int hb, const EdgeBuild& e) {
    const int va = vertex(ha), vb = vertex(hb);
    const uint64_t key = (static_cast<uint64_t>(std::min(va, vb)) << 32) |
                         static_cast<uint64_t>(std::max(va, vb));
    const auto [it, inserted] = fragment_of_pair.emplace(key, static_cast<int>(out.edges.size()));
    if (inserted) {
      out.edges.push_back({va, vb, e.line, e.support_fraction});
    } else {
      EdgeBuild& kept = out.edges[it->second];
      kept.support_fraction = std::max(kept.support_fraction, e.support_fraction);
    }
  };
  size_t k = 0;
  for (int si = 0; si < num_segs; ++si) {
    const Seg& s = segs[si];
    int from = s.a;
    for (; k < passes.size() && passes[k].seg == si; ++k) {
      add_fragment(from, passes[k].hot, edges[s.edge]);
      from = passes[k].hot;
    }
    add_fragment(from, s.b, edges[s.edge]);
  }
  return out;
}

}  // namespace lineseg::arrangement_steps
