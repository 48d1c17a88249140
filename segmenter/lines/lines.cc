#include "segmenter/lines/lines.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/error.h"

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
  std::ostringstream s;
  if (!(split_max_distance_px > 0.0 && split_max_distance_px <= 100.0)) {
    s << "fit.split_max_distance_px = " << split_max_distance_px << " is outside (0, 100]";
  } else if (min_points < 2 || min_points > 100000) {
    s << "fit.min_points = " << min_points << " is outside [2, 100000]";
  } else if (!(merge_max_angle_deg >= 0.0 && merge_max_angle_deg <= 45.0)) {
    s << "fit.merge_max_angle_deg = " << merge_max_angle_deg << " is outside [0, 45]";
  } else if (!(merge_max_offset_px >= 0.0 && merge_max_offset_px <= 50.0)) {
    s << "fit.merge_max_offset_px = " << merge_max_offset_px << " is outside [0, 50]";
  } else if (!(merge_max_gap_px >= 0.0 && merge_max_gap_px <= 10000.0)) {
    s << "fit.merge_max_gap_px = " << merge_max_gap_px << " is outside [0, 10000]";
  } else if (!(min_length_px >= 0.0 && min_length_px <= 100000.0)) {
    s << "fit.min_length_px = " << min_length_px << " is outside [0, 100000]";
  } else if (!(merge_min_support >= 0.0 && merge_min_support <= 1.0)) {
    s << "fit.merge_min_support = " << merge_min_support << " is outside [0, 1]";
  } else if (!(merge_max_rms_px > 0.0 && merge_max_rms_px <= 50.0)) {
    s << "fit.merge_max_rms_px = " << merge_max_rms_px << " is outside (0, 50]";
  } else {
    return true;
  }
  if (error) *error = s.str();
  return false;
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

}  // namespace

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

  const double min_cos = std::cos(options.merge_max_angle_deg * std::numbers::pi / 180.0);
  const int n = static_cast<int>(segments.size());
  std::vector<char> alive(n, 1);
  // Segment i (the longer, earlier one) absorbs j when the rules of LineFitOptions hold.
  auto try_merge = [&](FittedSegment* a, const FittedSegment& b) {
    if (std::abs(a->line.direction.dot(b.line.direction)) < min_cos) return false;
    const double tol = options.merge_max_offset_px;
    if (std::abs(a->line.SignedDistance(b.segment.p0)) > tol ||
        std::abs(a->line.SignedDistance(b.segment.p1)) > tol ||
        std::abs(b.line.SignedDistance(a->segment.p0)) > tol ||
        std::abs(b.line.SignedDistance(a->segment.p1)) > tol) {
      return false;
    }
    const Vec2& o = a->line.point;
    const Vec2& d = a->line.direction;
    const auto [a0, a1] = Interval(a->segment, o, d);
    const auto [b0, b1] = Interval(b.segment, o, d);
    if (std::max(b0 - a1, a0 - b1) > options.merge_max_gap_px) return false;
    LineAccumulator sums = a->sums;
    sums.Add(b.sums);
    double ssd = 0.0;
    const InfiniteLine line = FitLine(sums, options.method, &ssd);
    const double rms = std::sqrt(ssd / sums.n);
    if (rms > options.merge_max_rms_px) return false;
    const Vec2 ends[4] = {a->segment.p0, a->segment.p1, b.segment.p0, b.segment.p1};
    double t_min = std::numeric_limits<double>::infinity(), t_max = -t_min;
    for (const Vec2& e : ends) {
      const double t = (e - line.point).dot(line.direction);
      t_min = std::min(t_min, t);
      t_max = std::max(t_max, t);
    }
    const Vec2 extent = (t_max - t_min) * line.direction;
    const double digital_length =
        std::max(std::abs(extent.x()), std::abs(extent.y())) + 1.0;
    if (sums.n < options.merge_min_support * digital_length) return false;
    a->line = line;
    a->sums = sums;
    a->rms_px = rms;
    a->segment = {line.point + t_min * line.direction, line.point + t_max * line.direction};
    return true;
  };
  // Candidates by place and direction: two segments can only merge when their bounding
  // boxes, grown by the gap and offset tolerances, overlap and their angles differ by at
  // most the angle tolerance. Each pass files the live segments by (grid cell of the
  // grown box, angle bin of width >= the tolerance) and compares a segment only with the
  // segments filed in its cells and in its own and the two neighbouring angle bins. A
  // segment that grows by a merge may reach new cells and turn a little; passes repeat
  // until one merges nothing. The test of a pair depends only on the two segments, so
  // after the first pass only pairs with a segment that grew in the previous pass are
  // tested again.
  const double reach = options.merge_max_gap_px + options.merge_max_offset_px;
  const double cell = std::max(32.0, 2.0 * reach);
  const double bin_width =
      std::max(0.5, options.merge_max_angle_deg) * std::numbers::pi / 180.0;
  const int bins = std::max(3, static_cast<int>(std::ceil(std::numbers::pi / bin_width)));
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  for (const FittedSegment& f : segments) {
    for (const Vec2& p : {f.segment.p0, f.segment.p1}) {
      min_x = std::min(min_x, p.x());
      min_y = std::min(min_y, p.y());
      max_x = std::max(max_x, p.x());
      max_y = std::max(max_y, p.y());
    }
  }
  const int cols = n > 0 ? static_cast<int>((max_x - min_x + 2 * reach) / cell) + 1 : 0;
  const int rows = n > 0 ? static_cast<int>((max_y - min_y + 2 * reach) / cell) + 1 : 0;
  // Cell range [c0, c1] x [r0, r1] of a segment's grown box.
  auto cells_of = [&](const LineSegment& s, int* c0, int* c1, int* r0, int* r1) {
    const double x0 = std::min(s.p0.x(), s.p1.x()) - min_x;
    const double x1 = std::max(s.p0.x(), s.p1.x()) + 2 * reach - min_x;
    const double y0 = std::min(s.p0.y(), s.p1.y()) - min_y;
    const double y1 = std::max(s.p0.y(), s.p1.y()) + 2 * reach - min_y;
    *c0 = std::clamp(static_cast<int>(x0 / cell), 0, cols - 1);
    *c1 = std::clamp(static_cast<int>(x1 / cell), 0, cols - 1);
    *r0 = std::clamp(static_cast<int>(y0 / cell), 0, rows - 1);
    *r1 = std::clamp(static_cast<int>(y1 / cell), 0, rows - 1);
  };
  auto compute_bin = [&](const FittedSegment& f) {
    double a = std::atan2(f.line.direction.y(), f.line.direction.x());
    if (a < 0.0) a += std::numbers::pi;
    return std::clamp(static_cast<int>(a / bin_width), 0, bins - 1) % bins;
  };
  // bin[i]: the angle bin of segment i's current line (updated when it absorbs another).
  std::vector<int> bin(n);
  for (int i = 0; i < n; ++i) bin[i] = compute_bin(segments[i]);
  const size_t keys = static_cast<size_t>(cols) * rows * bins;
  // The segments filed under each (cell, angle bin) key, in filing order: a list through
  // `entries` from first[key] along Entry::next (last[key] for appending, kNone ends it),
  // so filing allocates nothing per key. Segments are visited from the shortest to the
  // longest and each is filed after its own query, so a query sees only shorter segments,
  // which the longer one absorbs; every pair is met once per pass.
  constexpr int kNone = -1;
  struct Entry {
    int segment;
    int next;
  };
  std::vector<Entry> entries;
  std::vector<int> first(keys, kNone), last(keys, kNone);
  std::vector<size_t> used_keys;
  std::vector<int> seen(n, -1);
  std::vector<char> grew(n, 0), grew_now(n, 0);
  auto file = [&](int i) {
    int c0, c1, r0, r1;
    cells_of(segments[i].segment, &c0, &c1, &r0, &r1);
    const int b = bin[i];
    for (int r = r0; r <= r1; ++r) {
      for (int c = c0; c <= c1; ++c) {
        const size_t key = static_cast<size_t>(r * cols + c) * bins + b;
        const int e = static_cast<int>(entries.size());
        entries.push_back({i, kNone});
        if (first[key] == kNone) {
          used_keys.push_back(key);
          first[key] = e;
        } else {
          entries[last[key]].next = e;
        }
        last[key] = e;
      }
    }
  };
  bool changed = true;
  bool first_pass = true;
  while (changed) {
    changed = false;
    std::fill(grew_now.begin(), grew_now.end(), 0);
    for (const size_t key : used_keys) first[key] = last[key] = kNone;
    used_keys.clear();
    entries.clear();
    std::fill(seen.begin(), seen.end(), -1);
    if (!first_pass) {
      // Later passes: only pairs with a segment g that grew in the previous pass. File
      // every live segment, then query around each g; the longer of a pair absorbs the
      // shorter, as in the first pass.
      for (int i = 0; i < n; ++i) {
        if (alive[i]) file(i);
      }
      for (int g = 0; g < n; ++g) {
        if (!alive[g] || !grew[g]) continue;
        int c0, c1, r0, r1;
        cells_of(segments[g].segment, &c0, &c1, &r0, &r1);
        const int bin_g = bin[g];
        for (int r = r0; r <= r1 && alive[g]; ++r) {
          for (int c = c0; c <= c1 && alive[g]; ++c) {
            for (const int db : {bins - 1, 0, 1}) {
              if (!alive[g]) break;
              const size_t key =
                  static_cast<size_t>(r * cols + c) * bins + (bin_g + db) % bins;
              for (int e = first[key]; e != kNone; e = entries[e].next) {
                const int h = entries[e].segment;
                if (h == g || !alive[h] || seen[h] == g) continue;
                seen[h] = g;
                const int longer = std::min(g, h), shorter = std::max(g, h);
                if (try_merge(&segments[longer], segments[shorter])) {
                  bin[longer] = compute_bin(segments[longer]);
                  alive[shorter] = 0;
                  grew_now[longer] = 1;
                  changed = true;
                  if (shorter == g) break;
                }
              }
            }
          }
        }
      }
      grew.swap(grew_now);
      continue;
    }
    first_pass = false;
    for (int i = n - 1; i >= 0; --i) {
      if (!alive[i]) continue;
      int c0, c1, r0, r1;
      cells_of(segments[i].segment, &c0, &c1, &r0, &r1);
      const int bin_i = bin[i];
      for (int r = r0; r <= r1; ++r) {
        for (int c = c0; c <= c1; ++c) {
          for (const int db : {bins - 1, 0, 1}) {
            const size_t key = static_cast<size_t>(r * cols + c) * bins + (bin_i + db) % bins;
            for (int e = first[key]; e != kNone; e = entries[e].next) {
              const int j = entries[e].segment;
              // Only segments after i (shorter) are filed: i absorbs them.
              if (!alive[j] || seen[j] == i) continue;
              seen[j] = i;
              if (try_merge(&segments[i], segments[j])) {
                bin[i] = compute_bin(segments[i]);
                alive[j] = 0;
                grew_now[i] = 1;
                changed = true;
              }
            }
          }
        }
      }
      // File i (with its box after any merges) for the longer segments still to come.
      file(i);
    }
    grew.swap(grew_now);
  }
  std::vector<FittedSegment> merged;
  for (int i = 0; i < n; ++i) {
    if (alive[i]) merged.push_back(segments[i]);
  }
  SortByDecreasingLength(&merged);
  drop_short(&merged);
  return merged;
}

}  // namespace lineseg
