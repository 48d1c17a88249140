#pragma once
// Image evidence for the decisions of stages 8-9 (issue 11): measurements the paper's
// method does not make, used only by options that are off by default.
//
// Edge step (per arrangement edge, for the merge of stage 9):
//   For an edge from P to Q with unit direction t and left normal n = (-t_y, t_x), take
//   m = max(1, round(|PQ| / spacing)) sample points p_i = P + (i + 1/2) / m (Q - P) and
//   read the YUV pixel (nearest pixel centre) at both sides, at p_i + d n and p_i - d n:
//       s_i  = c(p_i + d n) - c(p_i - d n)                  (a vector in Y, U, V)
//       step = mean over valid i of s_i                       (signed, per channel)
//   A sample is valid when both points lie inside the image. `step` is the colour
//   difference across the edge at distance d on either side of it, averaged along it:
//   - a boundary between two surfaces (wall/floor, wall/door) is a step: |step| is the
//     contrast, whether or not a line was detected on it;
//   - a thin line on one surface (grout between tiles, a seam, wood grain) is a ridge or
//     a valley: the same surface on both sides at distance d, so |step| ~ 0 although the
//     gradient on the line itself is large;
//   - smooth shading (lamp fall-off) changes the colour by its slope times 2d, a level or
//     two, whatever the difference between the two faces' means;
//   - sensor noise of sigma levels averages down to sigma sqrt(2 / m').
//   d must exceed the half-width of the blurred edge plus the position error of a fitted
//   line (about 1 px): 3 px by default.
// Detrended step (detrend, the default): the linear part of the shading is removed with two
// more samples at 3d on either side,
//       s_i = 1.5 (c(p_i + d n) - c(p_i - d n)) - 0.5 (c(p_i + 3d n) - c(p_i - 3d n)),
//   which is c(+d) - c(-d) minus the mean of the two outer differences c(+3d) - c(+d) and
//   c(-d) - c(-3d): 0 on any linear ramp (shading of slope a gives 2da in each difference),
//   h on a step of h at the edge (the outer differences are 0), 0 on a thin line. A sample
//   is then valid when all four points lie inside the image. The price: the outer points
//   reach 3d into the faces, so a second boundary within 3d of the edge disturbs it.
//
// The noise estimate of the adaptive thresholds is core/noise.h.

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "segmenter/arrangement/arrangement.h"

namespace lineseg {

struct EdgeStepOptions {
  // d: distance of the two sample points from the edge [px]. Must exceed the blur of a
  // step (the rendered and photographed edges are 1-2 px wide) plus the fitted line's
  // error (<= 1 px); much larger and the samples leave narrow faces. Typical 3.
  double offset_px = 3.0;
  // Spacing of the samples along the edge [px]. Typical 1 (every pixel along it).
  double spacing_px = 1.0;
  // Remove the linear shading across the edge (above). Typical true.
  bool detrend = true;

  bool Check(std::string* error) const;
};

struct EdgeStep {
  Eigen::Vector3d step = Eigen::Vector3d::Zero();  // mean (Y, U, V) difference, left - right
  int samples = 0;                                 // valid samples (0: no evidence)
  // Standard deviation of step's Y component under white noise of sigma_n per pixel:
  // sigma_n sqrt(5 / samples) detrended (1.5^2 * 2 + 0.5^2 * 2 = 5), sigma_n sqrt(2 /
  // samples) otherwise; 0 when sigma_n is 0 or there are no samples [levels].
  double noise_sd = 0.0;
};

// step[e] for every edge e of `arrangement` (half-edges 2e and 2e+1), measured on `yuv`
// (CV_8UC3, the arrangement's size); noise_sd from the image noise `noise_sigma`
// (core/noise.h; 0 when not measured). O(total edge length / spacing). Throws Error on a
// bad image or options.
std::vector<EdgeStep> MeasureEdgeSteps(const Arrangement& arrangement, const cv::Mat& yuv,
                                       const EdgeStepOptions& options, double noise_sigma = 0.0);

}  // namespace lineseg
