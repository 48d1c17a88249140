#include "segmenter/lines/lines.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/error.h"
#include "core/option_checks.h"

namespace lineseg {

Eigen::Matrix2d LineAccumulator::Scatter() const {
  Eigen::Matrix2d c;
  if (n <= 0.0) return Eigen::Matrix2d::Zero();
  c(0, 0) = sxx - sx * sx / n;
  c(0, 1) = c(1, 0) = sxy - sx * sy / n;
  c(1, 1) = syy - sy * sy / n;
  return c;
}

InfiniteLine FitLine(const LineAccumulator& sums, LineFitMethod method,
                     double* sum_squared_distance) {
  InfiniteLine line;
  if (sums.n <= 0.0) {
    if (sum_squared_distance) *sum_squared_distance = 0.0;
    return line;
  }
  line.point = sums.Centroid();
  const Eigen::Matrix2d c = sums.Scatter();
  if (method == LineFitMethod::kTotalLeastSquares) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver;
    solver.computeDirect(c);
    // Eigenvalues ascending: column 1 is the direction, column 0 the normal.
    const Vec2 d = solver.eigenvectors().col(1);
    if (d.allFinite() && d.norm() > 0.0) line.direction = d.normalized();
  } else if (c(0, 0) >= c(1, 1)) {
    // y = a x + b, a = Cxy / Cxx.
    const double a = c(0, 0) > 0.0 ? c(0, 1) / c(0, 0) : 0.0;
    line.direction = Vec2(1.0, a).normalized();
  } else {
    // x = a y + b, a = Cxy / Cyy.
    const double a = c(0, 1) / c(1, 1);
    line.direction = Vec2(a, 1.0).normalized();
  }
  if (sum_squared_distance) {
    // Sum of squared perpendicular distances from the line through the centroid with
    // normal m: m^T C m.
    const Vec2 m = line.Normal();
    *sum_squared_distance = std::max(0.0, m.dot(c * m));
  }
  return line;
}

bool LineFitOptions::Check(std::string* error) const {
  LINESEG_OPTION_IN_OPEN_BELOW("fit", split_max_distance_px, 0.0, 100.0);
  LINESEG_OPTION_IN("fit", min_points, 2, 100000);
  LINESEG_OPTION_IN("fit", merge_max_angle_deg, 0.0, 45.0);
  LINESEG_OPTION_IN("fit", merge_max_offset_px, 0.0, 50.0);
  LINESEG_OPTION_IN("fit", merge_max_gap_px, 0.0, 10000.0);
  LINESEG_OPTION_IN("fit", min_length_px, 0.0, 100000.0);
  LINESEG_OPTION_IN("fit", merge_min_support, 0.0, 1.0);
  LINESEG_OPTION_IN_OPEN_BELOW("fit", merge_max_rms_px, 0.0, 50.0);
  return true;
}

namespace {

Vec2 ToVec(const cv::Point& p) { return Vec2(p.x, p.y); }

// The segment of `line` spanned by the projections of points[lo, hi).
LineSegment Extent(const InfiniteLine& line, const std::vector<cv::Point>& points, int lo,
                   int hi) {
  double t_min = std::numeric_limits<double>::infinity();
  double t_max = -t_min;
  for (int k = lo; k < hi; ++k) {
    const double t = (ToVec(points[k]) - line.point).dot(line.direction);
    t_min = std::min(t_min, t);
    t_max = std::max(t_max, t);
  }
  return {line.point + t_min * line.direction, line.point + t_max * line.direction};
}

// Fits points[lo, hi) of one chain, splitting it while the fit is too far off (see
// LineFitOptions::split_chains):
//  1. Trim: while an end point lies farther than the threshold from the current fit, drop
//     that end (the farther one) and refit from the running sums, O(1) per point. A short
//     hook where the edge turns into a corner goes; the trimmed runs are fitted again on
//     their own, so a genuine second arm becomes its own segment.
//  2. Split: if a point inside is still too far, split at the point farthest from the
//     chord between the ends (Douglas-Peucker; strictly inside, so both parts shrink).
//     Also used when trimming would leave fewer than min_points (a symmetric bend).
void FitRange(const std::vector<cv::Point>& points, const std::vector<LineAccumulator>& prefix,
              int lo, int hi, const LineFitOptions& options, std::vector<FittedSegment>* out) {
  if (hi - lo < options.min_points) return;
  LineAccumulator sums = prefix[hi];
  sums.Subtract(prefix[lo]);
  double ssd = 0.0;
  InfiniteLine line = FitLine(sums, options.method, &ssd);
  const double tol = options.split_max_distance_px;
  auto distance = [&](int k) { return std::abs(line.SignedDistance(ToVec(points[k]))); };
  int a = lo, b = hi;
  if (options.split_chains) {
    while (b - a >= options.min_points) {
      const double da = distance(a), db = distance(b - 1);
      if (std::max(da, db) <= tol) break;
      LineAccumulator end;
      const cv::Point& p = da >= db ? points[a++] : points[--b];
      end.Add(p.x, p.y);
      sums.Subtract(end);
      line = FitLine(sums, options.method, &ssd);
    }
    int split = -1;
    if (b - a < options.min_points) {
      a = lo;
      b = hi;
      split = lo;  // trimming failed: split the whole range
    } else {
      for (int k = a; k < b; ++k) {
        if (distance(k) > tol) {
          split = k;
          break;
        }
      }
    }
    if (split >= 0) {
      const Vec2 pa = ToVec(points[a]);
      const Vec2 ab = ToVec(points[b - 1]) - pa;
      const double ab_norm = ab.norm();
      int at = a + (b - a) / 2;
      double farthest = -1.0;
      for (int k = a + 1; k + 1 < b; ++k) {
        const Vec2 ap = ToVec(points[k]) - pa;
        const double d = ab_norm > 0.0 ? std::abs(ab.x() * ap.y() - ab.y() * ap.x()) / ab_norm
                                       : ap.norm();
        if (d > farthest) {
          farthest = d;
          at = k;
        }
      }
      FitRange(points, prefix, lo, a, options, out);
      FitRange(points, prefix, a, at + 1, options, out);
      FitRange(points, prefix, at, b, options, out);
      FitRange(points, prefix, b, hi, options, out);
      return;
    }
  }
  FitRange(points, prefix, lo, a, options, out);
  FittedSegment s;
  s.line = line;
  s.sums = sums;
  s.rms_px = std::sqrt(ssd / sums.n);
  s.segment = Extent(line, points, a, b);
  out->push_back(s);
  FitRange(points, prefix, b, hi, options, out);
}

}  // namespace

std::vector<FittedSegment> FitChains(const std::vector<PointChain>& chains,
                                     const LineFitOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  std::vector<FittedSegment> out;
  std::vector<LineAccumulator> prefix;
  for (const PointChain& chain : chains) {
    const std::vector<cv::Point>& points = chain.points;
    prefix.assign(points.size() + 1, LineAccumulator());
    for (size_t k = 0; k < points.size(); ++k) {
      prefix[k + 1] = prefix[k];
      prefix[k + 1].Add(points[k].x, points[k].y);
    }
    FitRange(points, prefix, 0, static_cast<int>(points.size()), options, &out);
  }
  return out;
}

namespace {

// Stable sort by decreasing length, each length computed once (the order is the one
// std::stable_sort with the comparator a.Length() > b.Length() gives, which is unique).
void SortByDecreasingLength(std::vector<FittedSegment>* segments) {
  const size_t n = segments->size();
  std::vector<double> length(n);
  std::vector<int> order(n);
  for (size_t i = 0; i < n; ++i) {
    length[i] = (*segments)[i].segment.Length();
    order[i] = static_cast<int>(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&length](int a, int b) { return length[a] > length[b]; });
  std::vector<FittedSegment> sorted;
  sorted.reserve(n);
  for (const int i : order) sorted.push_back((*segments)[i]);
  segments->swap(sorted);
}

// Interval of the segment's endpoints along the unit direction d, from origin o.
std::pair<double, double> Interval(const LineSegment& s, const Vec2& o, const Vec2& d) {
  const double t0 = (s.p0 - o).dot(d), t1 = (s.p1 - o).dot(d);
  return {std::min(t0, t1), std::max(t0, t1)};
}

// The pair rule of MergeCollinearPair with cos(merge_max_angle_deg) precomputed.
bool MergePair(const FittedSegment& a, const FittedSegment& b, const LineFitOptions& options,
               double min_cos, FittedSegment* merged) {
  if (std::abs(a.line.direction.dot(b.line.direction)) < min_cos) return false;
  const double tol = options.merge_max_offset_px;
  if (std::abs(a.line.SignedDistance(b.segment.p0)) > tol ||
      std::abs(a.line.SignedDistance(b.segment.p1)) > tol ||
      std::abs(b.line.SignedDistance(a.segment.p0)) > tol ||
      std::abs(b.line.SignedDistance(a.segment.p1)) > tol) {
    return false;
  }
  const Vec2& o = a.line.point;
  const Vec2& d = a.line.direction;
  const auto [a0, a1] = Interval(a.segment, o, d);
  const auto [b0, b1] = Interval(b.segment, o, d);
  if (std::max(b0 - a1, a0 - b1) > options.merge_max_gap_px) return false;
  LineAccumulator sums = a.sums;
  sums.Add(b.sums);
  double ssd = 0.0;
  const InfiniteLine line = FitLine(sums, options.method, &ssd);
  const double rms = std::sqrt(ssd / sums.n);
  if (rms > options.merge_max_rms_px) return false;
  const Vec2 ends[4] = {a.segment.p0, a.segment.p1, b.segment.p0, b.segment.p1};
  double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
  for (const Vec2& e : ends) {
    const double t = (e - line.point).dot(line.direction);
    t_min = std::min(t_min, t);
    t_max = std::max(t_max, t);
  }
  const Vec2 extent = (t_max - t_min) * line.direction;
  const double digital_length = std::max(std::abs(extent.x()), std::abs(extent.y())) + 1.0;
  if (sums.n < options.merge_min_support * digital_length) return false;
  *merged = a;
  merged->line = line;
  merged->sums = sums;
  merged->rms_px = rms;
  merged->segment = {line.point + t_min * line.direction, line.point + t_max * line.direction};
  return true;
}

double MinCos(const LineFitOptions& options) {
  return std::cos(options.merge_max_angle_deg * std::numbers::pi / 180.0);
}

// Candidates for merging by place and direction: two segments can only merge when their
// bounding boxes, grown by the gap and offset tolerances, overlap and their angles differ by
// at most the angle tolerance. The grid files segments by (cell of the grown box, angle bin
// of width >= the tolerance); a query visits the segments filed in the cells of a grown box
// and in its own and the two neighbouring angle bins. The cells cover the bounding box of
// the segments given to the constructor, grown by the reach; boxes outside are clamped.
class MergeGrid {
 public:
  MergeGrid(const std::vector<FittedSegment>& segments, const LineFitOptions& options)
      : reach_(options.merge_max_gap_px + options.merge_max_offset_px),
        cell_(std::max(32.0, 2.0 * reach_)),
        bin_width_(std::max(0.5, options.merge_max_angle_deg) * std::numbers::pi / 180.0),
        bins_(std::max(3, static_cast<int>(std::ceil(std::numbers::pi / bin_width_)))) {
    double max_x = -min_x_, max_y = -min_x_;
    for (const FittedSegment& f : segments) {
      for (const Vec2& p : {f.segment.p0, f.segment.p1}) {
        min_x_ = std::min(min_x_, p.x());
        min_y_ = std::min(min_y_, p.y());
        max_x = std::max(max_x, p.x());
        max_y = std::max(max_y, p.y());
      }
    }
    const bool any = !segments.empty();
    cols_ = any ? static_cast<int>((max_x - min_x_ + 2 * reach_) / cell_) + 1 : 0;
    rows_ = any ? static_cast<int>((max_y - min_y_ + 2 * reach_) / cell_) + 1 : 0;
    const size_t keys = static_cast<size_t>(cols_) * rows_ * bins_;
    first_.assign(keys, kNone);
    last_.assign(keys, kNone);
  }

  // The angle bin of a segment's line direction (angle in [0, pi) over the bin width).
  int Bin(const FittedSegment& f) const {
    double a = std::atan2(f.line.direction.y(), f.line.direction.x());
    if (a < 0.0) a += std::numbers::pi;
    return std::clamp(static_cast<int>(a / bin_width_), 0, bins_ - 1) % bins_;
  }

  // Empties the grid (cost: the keys used since the last Clear).
  void Clear() {
    for (const size_t key : used_keys_) first_[key] = last_[key] = kNone;
    used_keys_.clear();
    entries_.clear();
  }

  // Files segment `id` (its current extent s and angle bin) in every cell of its grown box.
  void File(int id, const LineSegment& s, int bin) {
    int c0, c1, r0, r1;
    CellsOf(s, &c0, &c1, &r0, &r1);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const size_t key = static_cast<size_t>(r * cols_ + c) * bins_ + bin;
        const int e = static_cast<int>(entries_.size());
        entries_.push_back({id, kNone});
        if (first_[key] == kNone) {
          used_keys_.push_back(key);
          first_[key] = e;
        } else {
          entries_[last_[key]].next = e;
        }
        last_[key] = e;
      }
    }
  }

  // Calls visit(id) for every entry filed in the cells of s's grown box (row by row) under
  // bin - 1, bin and bin + 1 (cyclically, in that order), in filing order; a segment filed
  // in several of those cells is visited once per cell. Stops when visit returns true.
  template <typename Visit>
  void ForEachNear(const LineSegment& s, int bin, Visit&& visit) const {
    int c0, c1, r0, r1;
    CellsOf(s, &c0, &c1, &r0, &r1);
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        for (const int db : {bins_ - 1, 0, 1}) {
          const size_t key = static_cast<size_t>(r * cols_ + c) * bins_ + (bin + db) % bins_;
          for (int e = first_[key]; e != kNone; e = entries_[e].next) {
            if (visit(entries_[e].segment)) return;
          }
        }
      }
    }
  }

 private:
  // The segments filed under each (cell, angle bin) key, in filing order: a list through
  // `entries_` from first_[key] along Entry::next (last_[key] for appending, kNone ends
  // it), so filing allocates nothing per key.
  static constexpr int kNone = -1;
  struct Entry {
    int segment;
    int next;
  };

  // Cell range [c0, c1] x [r0, r1] of a segment's grown box.
  void CellsOf(const LineSegment& s, int* c0, int* c1, int* r0, int* r1) const {
    const double x0 = std::min(s.p0.x(), s.p1.x()) - min_x_;
    const double x1 = std::max(s.p0.x(), s.p1.x()) + 2 * reach_ - min_x_;
    const double y0 = std::min(s.p0.y(), s.p1.y()) - min_y_;
    const double y1 = std::max(s.p0.y(), s.p1.y()) + 2 * reach_ - min_y_;
    *c0 = std::clamp(static_cast<int>(x0 / cell_), 0, cols_ - 1);
    *c1 = std::clamp(static_cast<int>(x1 / cell_), 0, cols_ - 1);
    *r0 = std::clamp(static_cast<int>(y0 / cell_), 0, rows_ - 1);
    *r1 = std::clamp(static_cast<int>(y1 / cell_), 0, rows_ - 1);
  }

  double reach_, cell_, bin_width_;
  int bins_;
  double min_x_ = std::numeric_limits<double>::infinity(), min_y_ = min_x_;
  int cols_ = 0, rows_ = 0;
  std::vector<Entry> entries_;
  std::vector<int> first_, last_;
  std::vector<size_t> used_keys_;
};

// The merge passes over segments sorted by decreasing length (index order = length order):
// the longer of a pair absorbs the shorter. alive[i]: not absorbed; bin[i]: the angle bin of
// i's current line; grew[i]: i absorbed a segment in the previous pass.
struct MergeState {
  const LineFitOptions& options;
  double min_cos;
  std::vector<FittedSegment>& segments;
  MergeGrid grid;
  std::vector<char> alive, grew, grew_now;
  std::vector<int> bin, seen;

  MergeState(std::vector<FittedSegment>& s, const LineFitOptions& o)
      : options(o), min_cos(MinCos(o)), segments(s), grid(s, o) {
    const int n = static_cast<int>(s.size());
    alive.assign(n, 1);
    grew.assign(n, 0);
    grew_now.assign(n, 0);
    seen.assign(n, -1);
    bin.resize(n);
    for (int i = 0; i < n; ++i) bin[i] = grid.Bin(s[i]);
  }

  // Segment `longer` absorbs `shorter` if the pair rule allows; true when it did.
  bool TryMerge(int longer, int shorter) {
    FittedSegment merged;
    if (!MergePair(segments[longer], segments[shorter], options, min_cos, &merged)) {
      return false;
    }
    segments[longer] = merged;
    bin[longer] = grid.Bin(segments[longer]);
    alive[shorter] = 0;
    grew_now[longer] = 1;
    return true;
  }

  void StartPass() {
    std::fill(grew_now.begin(), grew_now.end(), 0);
    grid.Clear();
    std::fill(seen.begin(), seen.end(), -1);
  }

  // The first pass: segments from the shortest to the longest, each queried against the
  // shorter ones filed so far (which it absorbs), then filed itself with its box after any
  // merges; every pair is met once. True when anything merged.
  bool FirstPass() {
    StartPass();
    bool changed = false;
    for (int i = static_cast<int>(segments.size()) - 1; i >= 0; --i) {
      if (!alive[i]) continue;
      grid.ForEachNear(segments[i].segment, bin[i], [&](int j) {
        if (!alive[j] || seen[j] == i) return false;
        seen[j] = i;
        changed |= TryMerge(i, j);
        return false;
      });
      grid.File(i, segments[i].segment, bin[i]);
    }
    grew.swap(grew_now);
    return changed;
  }

  // A later pass: the test of a pair depends only on the two segments, so only pairs with
  // a segment g that grew in the previous pass are tested again. Every live segment is
  // filed, then each g queries around itself; the query stops when g is absorbed.
  bool LaterPass() {
    StartPass();
    const int n = static_cast<int>(segments.size());
    for (int i = 0; i < n; ++i) {
      if (alive[i]) grid.File(i, segments[i].segment, bin[i]);
    }
    bool changed = false;
    for (int g = 0; g < n; ++g) {
      if (!alive[g] || !grew[g]) continue;
      grid.ForEachNear(segments[g].segment, bin[g], [&](int h) {
        if (h == g || !alive[h] || seen[h] == g) return false;
        seen[h] = g;
        const int longer = std::min(g, h), shorter = std::max(g, h);
        if (!TryMerge(longer, shorter)) return false;
        changed = true;
        return shorter == g;
      });
    }
    grew.swap(grew_now);
    return changed;
  }
};

}  // namespace

bool MergeCollinearPair(const FittedSegment& a, const FittedSegment& b,
                        const LineFitOptions& options, FittedSegment* merged) {
  return MergePair(a, b, options, MinCos(options), merged);
}

std::vector<FittedSegment> MergeCollinear(std::vector<FittedSegment> segments,
                                          const LineFitOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  SortByDecreasingLength(&segments);
  auto drop_short = [&](std::vector<FittedSegment>* list) {
    while (!list->empty() && list->back().segment.Length() < options.min_length_px) {
      list->pop_back();
    }
  };
  if (!options.merge_collinear) {
    drop_short(&segments);
    return segments;
  }
  // A segment that grows by a merge may reach new cells and turn a little: passes repeat
  // until one merges nothing.
  MergeState state(segments, options);
  if (state.FirstPass()) {
    while (state.LaterPass()) {
    }
  }
  std::vector<FittedSegment> merged;
  for (int i = 0; i < static_cast<int>(segments.size()); ++i) {
    if (state.alive[i]) merged.push_back(segments[i]);
  }
  SortByDecreasingLength(&merged);
  drop_short(&merged);
  return merged;
}

}  // namespace lineseg
