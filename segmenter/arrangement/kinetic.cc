#include "segmenter/arrangement/kinetic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "core/flat_hash.h"

namespace lineseg::arrangement_steps {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Parameter tolerance of "P lies in the extent" during the growth [px]: rounding of the
// crossing parameters (|t| < 1e5 px, ~1e-11 relative).
constexpr double kGrowthEps = 1e-9;
// Parameter tolerance of the final filter [px], above kGrowthEps so that every crossing the
// growth counted as covered is kept.
constexpr double kExtentEps = 1e-6;

// The cells of the grid that a line's chord passes, in order of increasing parameter, with
// the parameter at which the line enters each (Amanatides-Woo traversal; at a grid corner
// both neighbours are listed).
struct LineCells {
  std::vector<int> cell;
  std::vector<double> enter;
};

struct Grid {
  double x0, y0, side;
  int cols, rows;
  int Col(double x) const { return std::clamp(static_cast<int>((x - x0) / side), 0, cols - 1); }
  int Row(double y) const { return std::clamp(static_cast<int>((y - y0) / side), 0, rows - 1); }
  // True when p lies in cell c expanded by `margin`.
  bool InCell(int c, const Vec2& p, double margin) const {
    const int cx = c % cols, cy = c / cols;
    return p.x() >= x0 + cx * side - margin && p.x() <= x0 + (cx + 1) * side + margin &&
           p.y() >= y0 + cy * side - margin && p.y() <= y0 + (cy + 1) * side + margin;
  }
};

LineCells CellsAlong(const LineCandidate& c, double t_min, double t_max, const Grid& g) {
  LineCells out;
  const Vec2& d = c.line.direction;
  const Vec2 p = c.line.point + t_min * d;
  const double length = t_max - t_min;
  int cx = g.Col(p.x()), cy = g.Row(p.y());
  const int step_x = d.x() > 0 ? 1 : -1, step_y = d.y() > 0 ? 1 : -1;
  auto first_boundary = [&](double p0, double dk, int ck, double origin) {
    if (std::abs(dk) < 1e-15) return kInfinity;
    const double b = origin + (dk > 0 ? ck + 1 : ck) * g.side;
    return std::max(0.0, (b - p0) / dk);
  };
  double next_x = first_boundary(p.x(), d.x(), cx, g.x0);
  double next_y = first_boundary(p.y(), d.y(), cy, g.y0);
  const double dt_x = std::abs(d.x()) < 1e-15 ? kInfinity : g.side / std::abs(d.x());
  const double dt_y = std::abs(d.y()) < 1e-15 ? kInfinity : g.side / std::abs(d.y());
  out.cell.push_back(cy * g.cols + cx);
  out.enter.push_back(t_min);
  while (true) {
    double s;
    if (next_x <= next_y) {
      s = next_x;
      cx += step_x;
      next_x += dt_x;
    } else {
      s = next_y;
      cy += step_y;
      next_y += dt_y;
    }
    if (s > length || cx < 0 || cx >= g.cols || cy < 0 || cy >= g.rows) break;
    out.cell.push_back(cy * g.cols + cx);
    out.enter.push_back(t_min + s);
  }
  return out;
}

// Index of the cell of `cells` that holds parameter t (the last entered at or before t).
int CellIndexAt(const LineCells& cells, double t) {
  const auto it = std::upper_bound(cells.enter.begin(), cells.enter.end(), t);
  return std::max(0, static_cast<int>(it - cells.enter.begin()) - 1);
}

// One growing end of a line: ray 2 l (lo end, decreasing t) or 2 l + 1 (hi end).
struct Ray {
  double start = 0.0;  // its end of the detected extent
  double stop = 0.0;   // where it stopped (valid when !alive)
  bool alive = true;
  int hits = 0;
  int cell = 0;  // index into the line's cells of the last cell its tip entered
};

enum class EventKind : int { kHit = 0, kCellEntry = 1, kBorder = 2 };

struct Event {
  double time;
  int ray;
  EventKind kind;
  int other;        // kHit: the line hit
  double u_self;    // kHit: the crossing's parameter on the ray's line
  double u_other;   // kHit: the crossing's parameter on the other line
  // Min-heap order: time, then ray, kind, other (deterministic).
  bool operator>(const Event& e) const {
    if (time != e.time) return time > e.time;
    if (ray != e.ray) return ray > e.ray;
    if (kind != e.kind) return kind > e.kind;
    return other > e.other;
  }
};

class Growth {
 public:
  Growth(const std::vector<LineCandidate>& lines, const ImageRect& rect, int max_hits,
         double snap)
      : lines_(lines), rect_(rect), snap_(snap), max_hits_(max_hits) {
    // The grid covers the rectangle expanded by snap, where the lines end.
    grid_.x0 = rect.x0 - snap;
    grid_.y0 = rect.y0 - snap;
    grid_.side = kKineticCellPx;
    grid_.cols =
        std::max(1, static_cast<int>(std::ceil((rect.x1 - rect.x0 + 2 * snap) / grid_.side)));
    grid_.rows =
        std::max(1, static_cast<int>(std::ceil((rect.y1 - rect.y0 + 2 * snap) / grid_.side)));
    in_cell_.resize(static_cast<size_t>(grid_.cols) * grid_.rows);
    const int n = static_cast<int>(lines.size());
    cells_.resize(n);
    rays_.resize(2 * static_cast<size_t>(n));
    end_lo_.resize(n);
    end_hi_.resize(n);
    seen_.Reserve(8 * static_cast<size_t>(n));
  }

  KineticPartition Run() {
    const int n = static_cast<int>(lines_.size());
    // Time 0: every detected extent is listed in its cells.
    for (int l = kNumBorders; l < n; ++l) {
      const LineCandidate& c = lines_[l];
      end_lo_[l] = ExpandedChordEnd(l, -1);
      end_hi_[l] = ExpandedChordEnd(l, 1);
      cells_[l] = CellsAlong(c, end_lo_[l], end_hi_[l], grid_);
      double s0 = kInfinity, s1 = -kInfinity;
      for (const auto& [a, b] : c.line.support) {
        s0 = std::min(s0, a);
        s1 = std::max(s1, b);
      }
      s0 = std::clamp(s0, end_lo_[l], end_hi_[l]);
      s1 = std::clamp(s1, end_lo_[l], end_hi_[l]);
      Ray& lo = rays_[2 * l];
      Ray& hi = rays_[2 * l + 1];
      lo.start = s0;
      hi.start = s1;
      lo.cell = CellIndexAt(cells_[l], s0);
      hi.cell = CellIndexAt(cells_[l], s1);
      for (int k = lo.cell; k <= hi.cell; ++k) Enter(l, cells_[l].cell[k], 0.0);
    }
    for (int l = kNumBorders; l < n; ++l) {
      ScheduleNextCell(2 * l);
      ScheduleNextCell(2 * l + 1);
    }
    while (!queue_.empty()) {
      const Event e = queue_.top();
      queue_.pop();
      Ray& ray = rays_[e.ray];
      if (!ray.alive) continue;
      const int l = e.ray / 2;
      const bool up = e.ray % 2 == 1;
      switch (e.kind) {
        case EventKind::kCellEntry:
          ++result_.cell_entries;
          ray.cell += up ? 1 : -1;
          Enter(l, cells_[l].cell[ray.cell], e.time);
          ScheduleNextCell(e.ray);
          break;
        case EventKind::kBorder:
          // On the rectangle expanded by the snap distance, where the full arrangement's
          // crossings end too (FindCrossings), so that snapping at the border is the same.
          Stop(e.ray, up ? end_hi_[l] : end_lo_[l]);
          break;
        case EventKind::kHit:
          if (!Covers(e.other, e.u_other, e.time)) break;
          ++result_.hits;
          if (++ray.hits >= max_hits_) Stop(e.ray, e.u_self);
          break;
      }
    }
    LineExtents& extents = result_.extents;
    extents.lo.resize(n);
    extents.hi.resize(n);
    for (int l = 0; l < n; ++l) {
      if (l < kNumBorders) {
        extents.lo[l] = lines_[l].t_min;
        extents.hi[l] = lines_[l].t_max;
      } else {
        extents.lo[l] = rays_[2 * l].stop;
        extents.hi[l] = rays_[2 * l + 1].stop;
      }
    }
    std::sort(result_.pairs.begin(), result_.pairs.end());
    return std::move(result_);
  }

 private:
  // The parameter where line l leaves the rectangle expanded by snap_, going up (+1) or
  // down (-1) from its chord.
  double ExpandedChordEnd(int l, int way) const {
    const LineCandidate& c = lines_[l];
    const Vec2 p = way > 0 ? c.Chord1() : c.Chord0();
    const Vec2 d = way * c.line.direction;
    double exit = kInfinity;
    const double lo[2] = {rect_.x0 - snap_, rect_.y0 - snap_};
    const double hi[2] = {rect_.x1 + snap_, rect_.y1 + snap_};
    for (int k = 0; k < 2; ++k) {
      if (d[k] > 1e-15) exit = std::min(exit, (hi[k] - p[k]) / d[k]);
      if (d[k] < -1e-15) exit = std::min(exit, (lo[k] - p[k]) / d[k]);
    }
    exit = std::max(0.0, exit);
    return way > 0 ? c.t_max + exit : c.t_min - exit;
  }

  void Stop(int r, double at) {
    rays_[r].alive = false;
    rays_[r].stop = at;
  }

  // The time at which line l's extent first holds parameter u: 0 inside the detected
  // extent, the tip's travel if its ray is still growing or stopped beyond u, else infinity.
  double Arrival(int l, double u) const {
    const Ray& lo = rays_[2 * l];
    const Ray& hi = rays_[2 * l + 1];
    if (u >= lo.start - kGrowthEps && u <= hi.start + kGrowthEps) return 0.0;
    if (u > hi.start) {
      if (u > end_hi_[l] + kGrowthEps) return kInfinity;
      if (!hi.alive && u > hi.stop + kGrowthEps) return kInfinity;
      return u - hi.start;
    }
    if (u < end_lo_[l] - kGrowthEps) return kInfinity;
    if (!lo.alive && u < lo.stop - kGrowthEps) return kInfinity;
    return lo.start - u;
  }

  // True when line l's extent at time t holds parameter u.
  bool Covers(int l, double u, double t) const {
    const double arrival = Arrival(l, u);
    return arrival <= t + kGrowthEps;
  }

  void ScheduleNextCell(int r) {
    const int l = r / 2;
    const bool up = r % 2 == 1;
    const Ray& ray = rays_[r];
    const LineCells& cells = cells_[l];
    const int next = ray.cell + (up ? 1 : -1);
    Event e{0.0, r, EventKind::kCellEntry, -1, 0.0, 0.0};
    if (next >= 0 && next < static_cast<int>(cells.cell.size())) {
      // Going up the tip enters cell `next` at its entry parameter; going down it enters
      // it where it leaves the current one.
      const double at = up ? cells.enter[next] : cells.enter[ray.cell];
      e.time = std::max(0.0, up ? at - ray.start : ray.start - at);
    } else {
      e.kind = EventKind::kBorder;
      e.time = std::max(0.0, up ? end_hi_[l] - ray.start : ray.start - end_lo_[l]);
    }
    queue_.push(e);
  }

  // Line l's extent reaches cell c at time `now`: it is tested against every line listed
  // there, then listed.
  void Enter(int l, int c, double now) {
    std::vector<int>& listed = in_cell_[c];
    for (int m : listed) Meet(l, m, c, now);
    listed.push_back(l);
  }

  // Lines l and m are both in cell c: if their crossing lies in the cell (with a margin, so
  // that rounding at a cell side cannot lose it), the pair is listed and the later of the two
  // tips to reach it gets a hit event there.
  void Meet(int l, int m, int c, double now) {
    const ArrangementLine& a = lines_[l].line;
    const ArrangementLine& b = lines_[m].line;
    double u_l = 0.0;
    if (!CrossLines(a, b, &u_l)) return;
    const Vec2 p = a.point + u_l * a.direction;
    constexpr double kCellMargin = 1.0;  // px
    if (!grid_.InCell(c, p, kCellMargin)) return;
    const int lo_id = std::min(l, m), hi_id = std::max(l, m);
    const uint64_t key = (static_cast<uint64_t>(lo_id) << 32) | static_cast<uint32_t>(hi_id);
    if (!seen_.Emplace(key, 0).second) return;
    result_.pairs.emplace_back(lo_id, hi_id);
    const double u_m = (p - b.point).dot(b.direction);
    const double t_l = Arrival(l, u_l), t_m = Arrival(m, u_m);
    if (!std::isfinite(t_l) || !std::isfinite(t_m)) return;
    if (t_l == 0.0 && t_m == 0.0) return;  // two detected extents cross: no hit
    // The later tip hits; at equal times the higher line id.
    const bool l_hits = t_l > t_m || (t_l == t_m && l > m);
    const int hitter = l_hits ? l : m;
    const double u_h = l_hits ? u_l : u_m, u_o = l_hits ? u_m : u_l;
    const int ray = 2 * hitter + (u_h > rays_[2 * hitter + 1].start ? 1 : 0);
    queue_.push({std::max(now, l_hits ? t_l : t_m), ray, EventKind::kHit, l_hits ? m : l, u_h,
                 u_o});
  }

  const std::vector<LineCandidate>& lines_;
  const ImageRect rect_;
  const double snap_;
  const int max_hits_;
  Grid grid_{};
  std::vector<std::vector<int>> in_cell_;
  std::vector<LineCells> cells_;
  std::vector<double> end_lo_, end_hi_;  // each line's chord on the expanded rectangle
  std::vector<Ray> rays_;
  FlatHashMap seen_;  // the pairs met (values unused)
  std::priority_queue<Event, std::vector<Event>, std::greater<Event>> queue_;
  KineticPartition result_;
};

}  // namespace

KineticPartition GrowKinetic(const std::vector<LineCandidate>& lines, const ImageRect& rect,
                             int hits, double snap) {
  return Growth(lines, rect, std::max(1, hits), snap).Run();
}

std::vector<Crossing> FindCrossingsWithinExtents(const std::vector<LineCandidate>& lines,
                                                 const KineticPartition& partition,
                                                 const ImageRect& rect, double snap) {
  const int n = static_cast<int>(lines.size());
  std::vector<std::pair<int, int>> pairs;
  pairs.reserve(partition.pairs.size() + 4 * static_cast<size_t>(n));
  for (int a = 0; a < std::min(n, kNumBorders); ++a) {
    for (int b = a + 1; b < n; ++b) pairs.emplace_back(a, b);
  }
  pairs.insert(pairs.end(), partition.pairs.begin(), partition.pairs.end());
  // Border pairs come first (a < 4 <= every listed a), so the list stays ascending.
  auto within = [&](int l, double u) {
    return l < kNumBorders || partition.extents.Holds(l, u, kExtentEps);
  };
  std::vector<Crossing> crossings;
  crossings.reserve(pairs.size());
  for (const auto& [i, j] : pairs) {
    const ArrangementLine& a = lines[i].line;
    const ArrangementLine& b = lines[j].line;
    double s = 0.0;
    if (!CrossLines(a, b, &s)) continue;
    const Vec2 p = a.point + s * a.direction;
    if (!InExpandedRect(p, rect, snap)) continue;
    if (!within(i, s) || !within(j, (p - b.point).dot(b.direction))) continue;
    crossings.push_back({p, i, j});
  }
  return crossings;
}

}  // namespace lineseg::arrangement_steps
