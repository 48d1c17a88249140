#include "eval/metrics/line_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <utility>

#include "core/error.h"
#include "core/option_checks.h"

namespace lineseg {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Interval {
  double lo = kInf;
  double hi = -kInf;
  bool Empty() const { return !(lo <= hi); }
};

Interval Intersect(const Interval& a, const Interval& b) {
  return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
}

// {s : lo <= c0 + c1 s <= hi} for a line X(s) = a + s u.
Interval LinearBand(double c0, double c1, double lo, double hi) {
  if (c1 == 0.0) return (lo <= c0 && c0 <= hi) ? Interval{-kInf, kInf} : Interval{};
  double s0 = (lo - c0) / c1, s1 = (hi - c0) / c1;
  if (s0 > s1) std::swap(s0, s1);
  return {s0, s1};
}

// {s : |a + s u - c| <= r} with |u| = 1: |a - c|^2 + 2 s u.(a - c) + s^2 <= r^2, i.e.
// s in [w - h, w + h] with w = u.(c - a), h^2 = r^2 - |c - a|^2 + w^2.
Interval Disc(const Vec2& a, const Vec2& u, const Vec2& c, double r) {
  const double w = u.dot(c - a);
  const double h2 = r * r - (c - a).squaredNorm() + w * w;
  if (h2 < 0.0) return {};
  const double h = std::sqrt(h2);
  return {w - h, w + h};
}

// The arc-length interval of the line a + s u (|u| = 1) inside the capsule of radius r
// around segment [p, q]. The capsule is convex, so the union of the three pieces'
// intervals (rectangle, disc at p, disc at q) is itself one interval: its hull.
Interval CapsuleInterval(const Vec2& a, const Vec2& u, const Vec2& p, const Vec2& q,
                         double r) {
  const Vec2 d = q - p;
  const double length = d.norm();
  const Vec2 e = d / length;
  const Vec2 n(-e.y(), e.x());
  // Rectangle: 0 <= (X - p).e <= |d| and |(X - p).n| <= r.
  const Interval along = LinearBand((a - p).dot(e), u.dot(e), 0.0, length);
  const Interval across = LinearBand((a - p).dot(n), u.dot(n), -r, r);
  Interval hull = Intersect(along, across);
  for (const Interval& disc : {Disc(a, u, p, r), Disc(a, u, q, r)}) {
    if (disc.Empty()) continue;
    if (hull.Empty()) {
      hull = disc;
    } else {
      hull = {std::min(hull.lo, disc.lo), std::max(hull.hi, disc.hi)};
    }
  }
  return hull;
}

}  // namespace

bool LineMatchOptions::Check(std::string* error) const {
  LINESEG_OPTION_FINITE("match", max_distance_px);
  LINESEG_OPTION_GE("match", max_distance_px, 0.0);
  LINESEG_OPTION_IN("match", max_angle_deg, 0.0, 90.0);
  return true;
}

double CoveredLength(const LineSegment& segment, const std::vector<LineSegment>& by,
                     const LineMatchOptions& options) {
  const double length = segment.Length();
  if (length == 0.0) return 0.0;
  const Vec2 a = segment.p0;
  const Vec2 u = (segment.p1 - segment.p0) / length;
  const double angle = segment.AngleRad();
  const double max_angle_rad = options.max_angle_deg * std::numbers::pi / 180.0;
  std::vector<Interval> covered;
  for (const LineSegment& d : by) {
    if (d.Length() == 0.0) continue;
    if (AngleBetweenRad(angle, d.AngleRad()) > max_angle_rad) continue;
    Interval i = CapsuleInterval(a, u, d.p0, d.p1, options.max_distance_px);
    i = Intersect(i, {0.0, length});
    if (!i.Empty() && i.hi > i.lo) covered.push_back(i);
  }
  // Length of the union: sort by start and merge overlapping intervals.
  std::sort(covered.begin(), covered.end(),
            [](const Interval& x, const Interval& y) { return x.lo < y.lo; });
  double total = 0.0;
  double run_lo = 0.0, run_hi = -kInf;
  for (const Interval& i : covered) {
    if (i.lo > run_hi) {
      if (run_hi > run_lo) total += run_hi - run_lo;
      run_lo = i.lo;
      run_hi = i.hi;
    } else {
      run_hi = std::max(run_hi, i.hi);
    }
  }
  if (run_hi > run_lo) total += run_hi - run_lo;
  return total;
}

double LineScores::Recall() const {
  return gt_length > 0.0 ? gt_covered_length / gt_length : 0.0;
}

double LineScores::Precision() const {
  return detected_length > 0.0 ? detected_covered_length / detected_length : 0.0;
}

double LineScores::F() const {
  const double p = Precision(), r = Recall();
  return p + r > 0.0 ? 2.0 * p * r / (p + r) : 0.0;
}

LineScores& LineScores::operator+=(const LineScores& other) {
  gt_length += other.gt_length;
  gt_covered_length += other.gt_covered_length;
  detected_length += other.detected_length;
  detected_covered_length += other.detected_covered_length;
  gt_segments += other.gt_segments;
  detected_segments += other.detected_segments;
  return *this;
}

LineScores ScoreLines(const std::vector<LineSegment>& ground_truth,
                      const std::vector<LineSegment>& detected,
                      const LineMatchOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error("line match options: " + error);
  LineScores scores;
  scores.gt_segments = static_cast<int>(ground_truth.size());
  scores.detected_segments = static_cast<int>(detected.size());
  for (const LineSegment& g : ground_truth) {
    scores.gt_length += g.Length();
    scores.gt_covered_length += CoveredLength(g, detected, options);
  }
  for (const LineSegment& d : detected) {
    scores.detected_length += d.Length();
    scores.detected_covered_length += CoveredLength(d, ground_truth, options);
  }
  return scores;
}

}  // namespace lineseg
