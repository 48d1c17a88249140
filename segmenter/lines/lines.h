#pragma once
// Stage 5: least-squares lines through the point link chains (paper Sec. III.C), chain
// splitting where one line does not fit, and merging of collinear pieces.
//
// Running sums. A LineAccumulator holds n, Sx, Sy, Sxx, Sxy, Syy of its points, so adding
// or removing points and merging two sets are O(1), and so is every fit below. The
// central second moments are
//     Cxx = Sxx - Sx^2 / n,   Cxy = Sxy - Sx Sy / n,   Cyy = Syy - Sy^2 / n,
// and every least-squares line passes through the centroid (Sx / n, Sy / n).
//
// Two fits (LineFitMethod):
//  * kTotalLeastSquares (default): the line minimising the sum of squared perpendicular
//    distances. Its normal is the eigenvector of the smallest eigenvalue lambda_min of
//    C = [Cxx Cxy; Cxy Cyy] (Eigen's closed-form 2x2 solver), its direction the other
//    eigenvector, and the sum of squared distances is lambda_min, so the rms residual is
//    sqrt(lambda_min / n). The result does not depend on the image axes: rotating the
//    points rotates the line. That is why it is the default.
//  * kTwoForm, the paper's: a line closer to the x axis (Cxx >= Cyy) is fitted as
//    y = a x + b with a = Cxy / Cxx (vertical residuals), any other as x = a y + b with
//    a = Cxy / Cyy (horizontal residuals). The paper writes the first form for lines
//    "parallel to the X axis"; we read that as "closer to the x axis than to the y axis",
//    the condition under which y = a x + b is well conditioned. Its slopes are biased
//    towards the axis on noisy points and the switch at 45° is a discontinuity.
//
// Segment. The fitted segment runs between the projections onto the fitted line of the
// chain's two extreme points along it (the smallest and largest (p - c) . d over the
// points p, c the centroid, d the unit direction).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "segmenter/chains/chains.h"

namespace lineseg {

enum class LineFitMethod { kTotalLeastSquares, kTwoForm };

// A line through `point` with unit `direction`.
struct InfiniteLine {
  Vec2 point = Vec2::Zero();
  Vec2 direction = Vec2::UnitX();

  Vec2 Normal() const { return Vec2(-direction.y(), direction.x()); }
  // Signed perpendicular distance of p (positive on the side of Normal()).
  double SignedDistance(const Vec2& p) const { return (p - point).dot(Normal()); }
  Vec2 Project(const Vec2& p) const { return point + (p - point).dot(direction) * direction; }
};

struct LineAccumulator {
  double n = 0.0, sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0, syy = 0.0;

  void Add(double x, double y) {
    n += 1.0;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
    syy += y * y;
  }
  void Add(const LineAccumulator& o) {
    n += o.n;
    sx += o.sx;
    sy += o.sy;
    sxx += o.sxx;
    sxy += o.sxy;
    syy += o.syy;
  }
  void Subtract(const LineAccumulator& o) {
    n -= o.n;
    sx -= o.sx;
    sy -= o.sy;
    sxx -= o.sxx;
    sxy -= o.sxy;
    syy -= o.syy;
  }
  Vec2 Centroid() const { return Vec2(sx / n, sy / n); }
  // Central second moments C (see above).
  Eigen::Matrix2d Scatter() const;
};

// Least-squares line of the accumulated points (n >= 2; fewer gives the x axis through
// the centroid or the origin). `sum_squared_distance`, if given, receives the sum of
// squared perpendicular distances of the points from the returned line.
InfiniteLine FitLine(const LineAccumulator& sums, LineFitMethod method,
                     double* sum_squared_distance = nullptr);

struct LineFitOptions {
  // The fit (see above). Default total least squares: rotation invariant.
  LineFitMethod method = LineFitMethod::kTotalLeastSquares;

  // Split a chain that one line does not fit: while an end point lies more than
  // split_max_distance_px from the fit, trim that end (refitting in O(1) from the running
  // sums; trimmed runs are fitted on their own), then, if an inner point is still that
  // far, split at the point farthest from the chord between the ends (Douglas-Peucker),
  // recursively. The 5-point string height of stage 4 only sees sharp bends; this catches
  // gentle curves, bends spread over more than 5 points, and the rounded corners that
  // smoothing leaves. Default on.
  bool split_chains = true;
  // In pixels. A digital straight line lies within 0.5 px of its line; 1.0 px leaves
  // room for edge noise. On York Urban 1.0 gave higher precision than 1.5 at the same
  // recall. Range (0, 100].
  double split_max_distance_px = 1.0;

  // Pieces (of a split chain) with fewer points are dropped; as
  // ChainOptions::min_length_points. Range [2, 100000].
  int min_points = 8;

  // Merge collinear segments (the same edge broken by a gap or a junction) before the
  // arrangement, which would otherwise fill with slivers between near-identical lines.
  // Two segments merge when all of these hold:
  //   * their directions differ by at most merge_max_angle_deg,
  //   * every endpoint of each lies within merge_max_offset_px of the other's line,
  //   * along the longer one's direction, the gap between their extents is at most
  //     merge_max_gap_px (overlap counts as gap 0),
  // and the merged points' rms distance from their new line is at most
  // merge_max_rms_px. Merged segments refit from the summed accumulators (O(1)).
  bool merge_collinear = true;
  // Segments shorter than this after merging are dropped, in pixels. Separate from the
  // chain and piece minimum (counted in points, before merging) so that pieces of one
  // edge broken at junctions survive long enough to be joined. Default 15 px (tuned on
  // York Urban). Range [0, 100000].
  double min_length_px = 15.0;
  // Defaults: 2° (twice the direction error of a 15 px fit with 0.5 px noise), 2 px (a
  // little more than the 1 px split tolerance on both sides), 25 px (a door frame or a
  // junction interrupts a wall edge by less), 1 px rms. Tuned on York Urban (recall
  // +0.01 over 1.5 px / 20 px).
  double merge_max_angle_deg = 2.0;   // range [0, 45]
  double merge_max_offset_px = 2.0;   // range [0, 50]
  double merge_max_gap_px = 25.0;     // range [0, 10000]
  double merge_max_rms_px = 1.0;      // range (0, 50]
  // And the merged segment must be supported by edge points along at least this fraction
  // of its length: n / (max(|dx|, |dy|) + 1) >= merge_min_support, where n is the number
  // of chain points and dx, dy the segment's extent (a solid 8-connected digital line has
  // exactly max(|dx|, |dy|) + 1 points, at any angle). Keeps merging from bridging
  // texture into long lines: merged noise fragments have support about 0.5. Default 0.6
  // (York Urban: 0.7 cost 0.006 recall, 0.5 let noise merge).
  // Range [0, 1].
  double merge_min_support = 0.6;

  bool Check(std::string* error) const;
};

// A fitted segment with the sums that produced it.
struct FittedSegment {
  LineSegment segment;
  InfiniteLine line;
  LineAccumulator sums;
  double rms_px = 0.0;  // rms perpendicular distance of the points from `line`
};

// Fits (and, if enabled, splits) every chain. Segments keep the chain order; a split
// chain's pieces are in order along it.
std::vector<FittedSegment> FitChains(const std::vector<PointChain>& chains,
                                     const LineFitOptions& options);

// The pair rule of MergeCollinear: true when a (the longer) and b may merge under the rules
// of LineFitOptions (angle, offset, gap, rms, support), with the merged segment in *merged
// (a's fields refit from the summed sums, the extent spanning all four ends).
bool MergeCollinearPair(const FittedSegment& a, const FittedSegment& b,
                        const LineFitOptions& options, FittedSegment* merged);

// Merges collinear near-duplicates (see LineFitOptions), then drops segments shorter than
// min_length_px. Deterministic: longer segments absorb shorter ones; the result is sorted
// by decreasing length.
std::vector<FittedSegment> MergeCollinear(std::vector<FittedSegment> segments,
                                          const LineFitOptions& options);

}  // namespace lineseg
