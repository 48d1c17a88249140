#pragma once
// The ISSA-style line source: an orientation-selective Hough transform over Canny edges.
//
// ISSA (M. Rous et al., "indoor-space scene analysis", 2005) is known to us only through
// the related-work section of Wang et al.'s paper (see segmenter/README.md, "Baselines"):
// lines came from an "orientation-selective Hough transformation", were extended across the
// image and intersected, and all polygons of that grid were tested for colour homogeneity.
// Everything below that is more specific than that sentence is our choice, documented here.
//
// Conventions.
//  * Pixel coordinates as in core/geometry.h (origin top-left, y down, centres at integers).
//  * A Hough line is OpenCV's normal form  rho = x cos(theta) + y sin(theta),
//    theta in [0, pi), rho in px (may be negative).
//  * The *direction angle* alpha of a line is the angle of its direction vector from the +x
//    axis, in [0, 180) degrees, y down (LineSegment::AngleRad() * 180/pi). Since the
//    direction is (-sin theta, cos theta), alpha = theta + 90 deg (mod 180). Orientation
//    bands are given in alpha: 90 is vertical, 0 horizontal; with y down a line rising to the
//    right on screen has alpha in (90, 180).

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "segmenter/edges/edges.h"

namespace lineseg {

// A closed interval of direction angles [min_deg, max_deg], 0 <= min_deg <= max_deg <= 180.
// A band that wraps through 0/180 (near-horizontal lines) is written as two bands.
struct AngleBand {
  double min_deg = 0.0;
  double max_deg = 0.0;
  bool Contains(double alpha_deg) const { return alpha_deg >= min_deg && alpha_deg <= max_deg; }
};

// The default bands, for a forward-looking robot camera with small roll (|roll| < ~5 deg)
// in a corridor. Reasons (camera height h above the floor, lateral distance d to a wall):
//  * vertical [82, 98]: door jambs, wall corners, cabinet sides. Vertical world lines stay
//    within a few degrees of the image vertical when roll and pitch are small; the +-8 deg
//    leaves room for roll and for lens distortion towards the image border.
//  * horizontal [0, 8] and [172, 180]: lines across the corridor (door lintels, the floor
//    and ceiling boundary of the far wall, skirting boards seen face on). They are parallel
//    to the image plane when the camera looks along the corridor, so they project near
//    horizontal.
//  * oblique [20, 70] and [110, 160]: the floor/wall and ceiling/wall boundaries along the
//    corridor, which run to its vanishing point at angles atan(h / d) from the horizontal.
//    For a robot camera (h = 0.4-1.5 m) and a corridor wall at d = 0.5-2 m (floor) or a
//    ceiling 1-2 m above the camera, atan(h / d) lies in about 20..70 deg.
// The gaps (8..20 and 70..82 deg) are where this corridor model puts no structure; in a
// corridor they hold mostly texture, reflections and perspective clutter, the "false lines"
// that the paper says inflate ISSA's grid. Users with other cameras change the bands.
std::vector<AngleBand> DefaultIssaBands();

// Band membership is decided in double precision on the exact Hough grid angles; this is
// the rounding allowed at a band's ends (a few ulps of angles up to 180 deg).
constexpr double kIssaBandToleranceDeg = 1e-9;
// True when direction alpha_deg (in [0, 180)) lies in one of the bands, within
// kIssaBandToleranceDeg; directions just below 180 deg count as 0 deg.
bool LiesInBands(double alpha_deg, const std::vector<AngleBand>& bands);

struct IssaLineOptions {
  // Canny edges: the paper pipeline's stage 2 and its options (segmenter/edges/edges.h),
  // so that ISSA and the paper's method start from the same edge map. The methods layer
  // (baselines/registry/registry.h) sets these to the paper's edges options.
  EdgeOptions edges;

  // Accumulator resolution. rho in px, theta in degrees. 1 px and 1 deg are the classic
  // choice: a 1-deg step moves the end of a 384-px line by 3.4 px, which is the price of the
  // Hough quantization (ISSA had no refinement step that we know of; neither do we).
  double rho_step_px = 1.0;
  double theta_step_deg = 1.0;

  // A line needs at least this many edge pixels voting for its (rho, theta) cell. 30 px is
  // ~10% of the 288-px image height: a door jamb of a door 4 m away is about that long.
  int min_votes = 30;

  // Orientation bands in direction angle (see the conventions above). Only these ranges of
  // theta are accumulated (cv::HoughLines' min_theta/max_theta), so the cost of the
  // transform is proportional to the total band width. Must be non-empty.
  std::vector<AngleBand> bands = DefaultIssaBands();

  // Non-maximum suppression in (rho, theta): cells are taken strongest first (most votes,
  // cv::HoughLines' local maxima above min_votes), and a candidate is dropped when an
  // accepted line lies within nms_rho_px in rho AND nms_theta_deg in theta. rho is measured
  // here from the image centre, not the corner (see CentredRho in the .cc), and (rho, theta)
  // is also compared with (-rho, theta - 180) so lines near theta = 0/180 are compared
  // correctly. One straight edge spreads its votes over neighbouring cells: a 1-deg step
  // about the edge's middle moves the centred rho by up to half the image diagonal times
  // 1 deg (4.2 px at 384x288), so 8 px and 3 deg remove those echoes, while the two jambs
  // of a door frame, or a skirting board's two edges (>= 8 px apart), both survive.
  double nms_rho_px = 8.0;
  double nms_theta_deg = 3.0;

  // Cap on the number of lines returned (the strongest survive). ISSA's cost grows with the
  // square of the line count (every pair of lines may meet); 40 lines give at most ~800
  // intersections. Must be >= 1.
  int max_lines = 40;

  // Supported extent. ISSA lines are infinite, but the merge test downstream needs to know
  // where a line is backed by edges. An edge pixel supports a line when its centre is
  // within support_distance_px of the line (1.5 px: Canny's pixels of a straight edge sit
  // within +-1 px of it, plus the Hough quantization). The supported segment is the longest
  // run of support pixels along the line in which consecutive pixels (projected on the
  // line) are at most max_gap_px apart (5 px: bridges Canny dropouts and small occluders,
  // does not bridge a doorway). A line whose longest run is shorter than
  // min_segment_length_px is dropped: it is collinear clutter rather than an edge.
  // Second suppression rule (on support, after the NMS): a candidate is also dropped when
  // fewer than min_votes pixels of its run are not already in the run of a stronger
  // accepted line. This removes the classic Hough false line that crosses a strong edge at
  // a small angle and re-counts that edge's pixels (a staircase edge of a digital line
  // votes for cells up to a few degrees off); each edge pixel can make one line.
  double support_distance_px = 1.5;
  double max_gap_px = 5.0;
  double min_segment_length_px = 20.0;

  // Refit each accepted line to the pixels of its supported run by total least squares
  // (the line through their centroid along the principal axis of their scatter). Ours, in
  // the baseline's favour: Canny puts the pixels of a noisy step edge on both sides of it,
  // so the strongest 1 px x 1 deg cell is often 1-2 deg off (a tilted cell collects the
  // pixels of both rows); the refit removes that quantization error, which would otherwise
  // put a sliver of the neighbouring surface into every face along the line and fail its
  // homogeneity test. A refit that would leave the bands is not applied (the Hough line is
  // kept), so every line still lies in its bands. false gives the raw Hough lines.
  bool refine = true;

  bool Check(std::string* error) const;
};

// One detected line: the infinite Hough line and its supported segment.
struct IssaLine {
  double rho_px = 0.0;       // normal form, see above (after refinement, if any)
  double theta_rad = 0.0;    // in [0, pi)
  int votes = 0;             // accumulator value of the Hough cell
  LineSegment segment;       // supported extent, lying exactly on the Hough line
  int support_pixels = 0;    // edge pixels in the supported run
  double DirectionDeg() const;  // alpha, in [0, 180)
};

// Lines from an edge map (CV_8U, non-zero = edge pixel), strongest first.
std::vector<IssaLine> DetectIssaLinesFromEdges(const cv::Mat& edges,
                                               const IssaLineOptions& options);
// DetectEdges(grey, options.edges) on `grey` (CV_8U, 1 channel), then
// DetectIssaLinesFromEdges.
std::vector<IssaLine> DetectIssaLinesDetailed(const cv::Mat& grey,
                                              const IssaLineOptions& options);
// The supported segments of DetectIssaLinesDetailed, strongest first. Throws Error when the
// options fail Check() or `grey` is not CV_8UC1.
std::vector<LineSegment> DetectIssaLines(const cv::Mat& grey, const IssaLineOptions& options);

}  // namespace lineseg
