#pragma once
// Test-only: "is this true segment among the detected ones?", the one matcher the line
// detector tests share (paper lines, ISSA, the OpenCV sources).
//
// A detected segment d lies along a true segment t when
//   - their directions differ by at most max_angle_deg (undirected),
//   - both ends of d lie within max_offset_px of t's infinite line, and
//   - d's projection onto t covers at least min_coverage of |t|.
// The offset is measured to the line, not the segment, so a detection that runs on past a
// corner still matches; the coverage counts only the part over t.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace lineseg::testing {

struct SegmentMatchTolerance {
  double max_angle_deg = 2.0;
  double max_offset_px = 1.5;
  double min_coverage = 0.9;
};

// The covered fraction of `truth` by `d` when d's direction and ends are within tolerance,
// else -1 (no match at all).
inline double CoverageAlong(const LineSegment& truth, const LineSegment& d,
                            const SegmentMatchTolerance& tol) {
  const double angle_deg = AngleBetweenRad(truth.AngleRad(), d.AngleRad()) * 180.0 / std::numbers::pi;
  if (angle_deg > tol.max_angle_deg || truth.Length() <= 0.0) return -1.0;
  const Vec2 u = (truth.p1 - truth.p0) / truth.Length();
  const Vec2 n(-u.y(), u.x());
  if (std::abs((d.p0 - truth.p0).dot(n)) > tol.max_offset_px ||
      std::abs((d.p1 - truth.p0).dot(n)) > tol.max_offset_px)
    return -1.0;
  double t0 = (d.p0 - truth.p0).dot(u), t1 = (d.p1 - truth.p0).dot(u);
  if (t0 > t1) std::swap(t0, t1);
  return std::max(0.0, std::min(t1, truth.Length()) - std::max(t0, 0.0)) / truth.Length();
}

// Fails the calling test, naming `what` and listing the detections, unless some detected
// segment lies along `truth`. When one matches in direction and offset but covers too
// little, the message says how much it covers.
inline void ExpectSegmentFound(const LineSegment& truth, const std::vector<LineSegment>& detected,
                               const SegmentMatchTolerance& tol, const std::string& what) {
  double best = -1.0;
  for (const LineSegment& d : detected) {
    const double c = CoverageAlong(truth, d, tol);
    if (c >= tol.min_coverage) return;
    best = std::max(best, c);
  }
  std::ostringstream list;
  for (const LineSegment& d : detected)
    list << "  (" << d.p0.transpose() << ") - (" << d.p1.transpose() << ")\n";
  ADD_FAILURE() << what << ": (" << truth.p0.transpose() << ") - (" << truth.p1.transpose()
                << ") not found"
                << (best >= 0 ? " (a segment along it covers only " + std::to_string(best) + ")"
                              : std::string())
                << " among " << detected.size() << " segments\n"
                << list.str();
}

}  // namespace lineseg::testing
