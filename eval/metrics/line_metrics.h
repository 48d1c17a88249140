#pragma once
// Line-detection accuracy by length-based coverage.
//
// A point X of a reference segment s is covered by a set of segments D when some d in D
// has
//     dist(X, d) <= max_distance_px            (distance to the closed segment d), and
//     angle(s, d) <= max_angle_deg             (undirected directions, in [0, 90] deg).
// covered(s, D) is the length of the covered part of s. Then, for ground truth G and
// detections D,
//     recall    R = sum_{g in G} covered(g, D) / sum_{g in G} |g|
//     precision P = sum_{d in D} covered(d, G) / sum_{d in D} |d|
//     F         = 2 P R / (P + R)          (0 when P + R = 0).
// A dataset is scored by adding the four lengths over its images before dividing
// (length-weighted: a long segment counts more than a short one, and an image with many
// lines more than an image with few), which is what LineScores::operator+= does.
//
// Exact computation, no sampling: the points within r of segment d form a convex capsule
// (a rectangle of half-width r along d plus two discs of radius r at its ends), so its
// intersection with the line through s is one interval of arc length, found in closed
// form (see CoveredInterval in line_metrics.cc). covered(s, D) is the length of the union
// of those intervals clipped to [0, |s|]. The only error is floating-point rounding.
//
// Coordinates are pixel coordinates of core/geometry.h; both sets must use the same.

#include <string>
#include <vector>

#include "core/geometry.h"

namespace lineseg {

struct LineMatchOptions {
  // A point is covered when it lies within this distance (px) of a segment of the other
  // set. 2 px is the usual tolerance for hand-marked lines (marking error ~1 px plus the
  // detector's own localisation error). Must be >= 0.
  double max_distance_px = 2.0;
  // ...and that segment's direction differs from the covered segment's by at most this
  // angle (degrees, undirected). 5 deg keeps a segment crossing the reference from
  // counting as coverage. In [0, 90].
  double max_angle_deg = 5.0;

  bool Check(std::string* error) const;
};

// The length of the part of `segment` covered by `by` (see above). Zero-length segments in
// `by` cover nothing (they have no direction).
double CoveredLength(const LineSegment& segment, const std::vector<LineSegment>& by,
                     const LineMatchOptions& options);

// Sums of lengths, so that images add up into a dataset score.
struct LineScores {
  double gt_length = 0.0;          // sum of |g|
  double gt_covered_length = 0.0;  // sum of covered(g, D)
  double detected_length = 0.0;    // sum of |d|
  double detected_covered_length = 0.0;  // sum of covered(d, G)
  int gt_segments = 0;
  int detected_segments = 0;

  // Each returns 0 when its denominator is 0 (no ground truth / no detection).
  double Recall() const;
  double Precision() const;
  double F() const;

  LineScores& operator+=(const LineScores& other);
};

LineScores ScoreLines(const std::vector<LineSegment>& ground_truth,
                      const std::vector<LineSegment>& detected,
                      const LineMatchOptions& options);

}  // namespace lineseg
