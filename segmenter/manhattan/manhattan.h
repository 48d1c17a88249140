#pragma once
// The Manhattan frame: the scene's three orthogonal vanishing directions, estimated from
// fitted line segments, and the direction (or none) of every segment. Runs after the line
// stage on any line source; it never changes the lines or the regions.
//
// Conventions. Camera frame x right, y down, z forward (scenegen/world/world.h, OpenCV).
// K = [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] maps a direction d of the camera frame to its
// vanishing point, the homogeneous image point v = K d, in pixel coordinates with pixel
// centres at integers (core/geometry.h). Directions are sign-free; the output fixes signs.
//
// Definitions.
//  * Interpretation plane of segment i with endpoints p, q: n_i = (K^-1 p~) x (K^-1 q~),
//    normalised (p~ = [p; 1]). Every 3D line that projects onto the segment lies in the
//    plane through the camera centre with normal n_i, so a direction d can be the segment's
//    only if n_i . d = 0.
//  * Consistency of segment i with direction d, measured in the image: the angle theta_i(d)
//    between the segment and the line joining its midpoint m to v = K d,
//        sin theta = |s x u| / |u|,  s = (q - p) / |q - p|,  u = (v_x - v_z m_x, v_y - v_z m_y)
//    (u is the image direction from m towards v, also when v is at infinity, v_z = 0).
//  * Score of an orthonormal frame R = [d0 d1 d2]: every segment goes to the direction with
//    the smallest theta; if theta < tau (inlier_angle_deg) it adds
//        L_i (1 - (sin theta / sin tau)^2)
//    (its length times a truncated quadratic kernel), else nothing.
//  * Search (hypotheses from segments; Lu et al., "2-Line Exhaustive Searching for
//    Real-Time Vanishing Point Estimation in Manhattan World", WACV 2017, but with the
//    second direction voted for instead of swept):
//      1. every pair (a, b) of the seed_segments longest segments gives v1 = n_a x n_b,
//         scored alone (as a one-direction frame, on the search_segments longest
//         segments); the best max_first_directions of them,
//         at least 2 degrees apart, are kept;
//      2. for each kept v1, the second direction lies on the great circle v1-perp. Each
//         segment not consistent with v1 meets that circle at c_i = n_i x v1, angle phi_i in
//         the circle's basis (e1, e2). Because d2 and d3 = d1 x d2 are 90 degrees apart on
//         the circle, phi_i mod 90 votes (weight L_i) for both at once: a histogram of
//         90 / circle_bin_deg bins, smoothed [1 2 1], gives phi* at its peak (weighted mean
//         of the peak and its two neighbours); d2 = cos phi* e1 + sin phi* e2, d3 = d1 x d2;
//      3. the frame with the best score wins.
//  * Refinement: assign (as in the score), then Gauss-Newton on the rotation minimising
//        E(R) = sum_i w_i (n_i . R e_j(i))^2,   w_i = L_i (1 - (sin theta / sin tau)^2)^2
//    with R <- exp([omega]x) R, residual Jacobian d r / d omega = (d_j x n_i)^T (3x3 normal
//    equations, so orthogonality holds by construction); refine_iterations rounds of
//    assignment + 3 Gauss-Newton steps.
//  * Output order and signs: direction 0 is the one closest to the image vertical (largest
//    |d_y|), pointing down (d_y > 0); direction 1 the remaining one with the largest |d_z|
//    (the corridor's depth), pointing forward (d_z >= 0); direction 2 = d0 x d1 (so
//    [d2 d0 d1] is right-handed and d2 points right when d0 is down and d1 forward).
//  * Image points: v = K d dehomogenised, null when |d_z| < 1e-4 |d| (farther than 10^4
//    focal lengths from the principal point: at infinity for every practical purpose).
//  * Horizon: the image of the plane through the camera orthogonal to direction 0,
//    l = K^-T d0, scaled so that a^2 + b^2 = 1 (a x + b y + c = 0 in pixels); null when
//    a^2 + b^2 < 1e-12 |l|^2 (the camera looks along the vertical).
//  * Unknown intrinsics (fx = fy = 0): principal point at the image centre ((W-1)/2,
//    (H-1)/2) unless cx, cy are given, focal from fallback_fov_deg (horizontal field of
//    view) first. With estimate_focal, the image vanishing point of each direction is then
//    fitted alone to its segments (the smallest eigenvector of sum w_i l_i l_i^T over their
//    image lines l_i), and every pair of finite ones (within 10 focal lengths of c) gives
//    f^2 = -(v_a - c) . (v_b - c) (orthogonality of K^-1 v_a and K^-1 v_b with square pixels);
//    the weighted median of the positive estimates in [0.2 W, 20 W] replaces f and the
//    frame is estimated again (twice at most). With fewer than two finite vanishing points
//    (a camera facing a wall, or looking down a corridor with its vertical and horizontal
//    vanishing points at infinity) the focal length is not observable: the fallback stays,
//    focal_source = "fallback", and the warning says so.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace lineseg {

// Pinhole intrinsics in pixels; fx = fy = 0 means unknown.
struct CameraIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  bool Known() const { return fx > 0 && fy > 0; }
  Eigen::Matrix3d Matrix() const;
};

struct ManhattanOptions {
  // Run the stage at all. Off: no "manhattan" in the output, no line directions.
  bool enabled = true;
  // Intrinsics [px]: fx = fy = 0 (the default) for unknown (then cx = cy = 0 also mean
  // "image centre"); else both positive, and (cx, cy) the principal point, which must lie
  // within one image size of the image (checked when the image size is known).
  double fx = 0, fy = 0, cx = 0, cy = 0;
  // Horizontal field of view assumed when the focal length is unknown [deg], (1, 179].
  // 60 is a common webcam/robot camera; York Urban's is 50.7, the rendered corridors' 60.
  double fallback_fov_deg = 60.0;
  // Estimate the focal length from orthogonality when it is unknown (see above).
  bool estimate_focal = true;
  // tau: largest angle between a segment and the line from its midpoint to a vanishing
  // point for it to count as that direction's [deg], (0, 20]. 2 degrees is the angular
  // noise of a 30 px segment fitted to 1 px.
  double inlier_angle_deg = 2.0;
  // Segments shorter than this take no part [px], [0, inf). Short segments' directions are
  // noisy (a 10 px segment at 1 px noise is +-6 degrees).
  double min_length_px = 10.0;
  // Pairs of this many longest segments seed the first direction, [3, 200]. 20 gives 190
  // pairs (25: 300 pairs, York mean error within 0.03 deg, 1.6x the time).
  int seed_segments = 20;
  // Hypotheses are scored on this many longest segments, [10, 100000]; the refinement and
  // the output use all. York photographs have ~450 segments; 100 instead of 150 changes
  // York's mean error by -0.03 deg at 0.6x the time.
  int search_segments = 100;
  // At most this many first directions are completed to frames, [1, 100].
  int max_first_directions = 12;
  // Bin width of the second direction's vote on the circle [deg], (0, 10].
  double circle_bin_deg = 0.5;
  // Rounds of assignment + Gauss-Newton, [0, 20].
  int refine_iterations = 3;
  // Fewer segments (of at least min_length_px) than this give no frame, [3, 1000].
  int min_segments = 6;

  bool Check(std::string* error) const;
  // Throws Error naming manhattan.cx / manhattan.cy when a known principal point lies more
  // than one image width/height outside the W x H image.
  void CheckAgainstImage(int width, int height) const;
};

struct ManhattanFrame {
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  std::array<Eigen::Vector3d, 3> directions;             // unit, camera frame, order above
  std::array<std::optional<Vec2>, 3> image_points;       // vanishing points [px] or null
  std::optional<Eigen::Vector3d> horizon;                // [a, b, c], a^2 + b^2 = 1
  std::array<int, 3> segments_per_direction = {0, 0, 0};
  std::string focal_source;  // "given", "estimated" or "fallback"
  double score = 0;          // the frame's score (definition above) [px]
};

struct ManhattanResult {
  std::optional<ManhattanFrame> frame;  // nullopt: too few segments (see warning)
  std::vector<int> segment_direction;   // per input segment: 0, 1, 2 or -1 (none)
  std::string warning;                  // empty, or why there is no frame / no focal
  double ms = 0;                        // wall time [ms]
};

// The stage. `segments` in pixel coordinates of a width x height image. Throws Error on bad
// options (Check, CheckAgainstImage).
ManhattanResult EstimateManhattanFrame(const std::vector<LineSegment>& segments, int width,
                                       int height, const ManhattanOptions& options);

// Smallest angle between two sign-free directions [deg], in [0, 90].
double DirectionAngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace lineseg
