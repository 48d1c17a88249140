#pragma once
// Stage 8 of the paper (Section IV.E, law 1 and equation 6): the colour statistics of the
// pixels inside every convex face, and the homogeneity test that keeps a face.
//
// Pixels of a face: those whose centre lies inside it, with the half-open rule of
// core/polygon_ops.h (a centre exactly on an edge belongs to the face to its right, on a
// horizontal edge to the face below), so every pixel of the image belongs to exactly one
// face. All faces are rasterized into one label image and every face's statistics are
// gathered in the same single pass over the pixels: O(pixels + sum over edges of the rows
// they span), instead of visiting the image once per polygon.
//
// Homogeneity (the paper's equation 6 is missing from the text; our definition):
//   sigma_c  = standard deviation of channel c in {Y, U, V} over the face's pixels
//   sigma_w  = sqrt( (w_Y sigma_Y^2 + w_U sigma_U^2 + w_V sigma_V^2) / (w_Y + w_U + w_V) )
//   H        = k * f(sigma_w),   f(sigma) = 1 / (1 + sigma / sigma_0)
// so H = k for a constant face and falls off as the colour spread grows past sigma_0.
// A face is kept when H >= min_homogeneity and it holds at least min_pixels pixels.
// Only the ratio min_homogeneity / k matters; with k = 1, H is in (0, 1], and the test is
// equivalent to sigma_w <= sigma_0 (1 / min_homogeneity - 1).

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "segmenter/arrangement/arrangement.h"
#include "segmenter/polygons/polygons.h"

namespace lineseg {

struct HomogeneityOptions {
  // Channel weights in sigma_w (dimensionless, >= 0, not all 0). Y, U and V are all 8-bit
  // channels of OpenCV's COLOR_BGR2YUV; U and V span a smaller range than Y for real
  // colours, so equal weights already favour brightness. Typical 1, 1, 1.
  double weight_y = 1.0;
  double weight_u = 1.0;
  double weight_v = 1.0;
  // The paper's constant k: H of a perfectly constant face. Typical 1.
  double k = 1.0;
  // sigma_0 of f [8-bit grey levels]: the spread at which H has fallen to k / 2. Typical 8:
  // the noise plus shading of a matte wall in an indoor photo is a few grey levels.
  // (12 keeps more shaded York ceilings but on the rendered suite it lets faces that
  // straddle a door edge in dim light pass, and merges doors into walls: measured with
  // `lineseg golden check`, dim wall IoU 0.64 -> 0.21, so 8 stays the default.)
  double sigma_scale = 8.0;
  // Faces with H >= this are homogeneous. Default 0.5 (with k = 1, sigma_0 = 8): keep faces
  // whose weighted standard deviation is at most 8 grey levels.
  double min_homogeneity = 0.5;
  // Faces with fewer pixels are never kept [pixels]: their standard deviation says little
  // and they are slivers between lines. Typical 20.
  int min_pixels = 20;
  // Noise-adaptive scale (issue 11; 0 = off, the default): with sigma_n the noise of the Y
  // channel (core/noise.h), sigma_0 is replaced by
  //     sigma_0' = sqrt(sigma_0^2 + (noise_factor * sigma_n)^2),
  // so a face of a noisy frame is judged by its spread beyond the noise: a uniform face
  // of noise sigma_n has sigma_w ~ sigma_n (per channel; U and V carry less noise), which
  // passes when noise_factor >= 1 / (1 / min_homogeneity - 1). Dimensionless, [0, 100].
  double noise_factor = 0.0;

  bool Check(std::string* error) const;
};

struct FaceStats {
  int64_t count = 0;                               // pixels in the face
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();   // sum of (Y, U, V)
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  // mean (Y, U, V); 0 when count = 0
  Eigen::Vector3d variance = Eigen::Vector3d::Zero();  // population variance per channel
  double sigma_w = 0.0;      // weighted RMS standard deviation (see above)
  double homogeneity = 0.0;  // H
  bool kept = false;
  bool too_small = false;    // count < min_pixels (never kept, whatever H)
};

struct HomogeneityResult {
  // CV_32S, one value per pixel: the bounded FaceId whose face holds the pixel centre.
  cv::Mat labels;
  // stats[f] for every bounded face f (polygons[f]).
  std::vector<FaceStats> stats;
  int num_kept = 0;
  double sigma_scale = 0.0;  // sigma_0 in effect (sigma_0' with the noise-adaptive rule)
};

// Rasterizes every bounded face of `arrangement` (faces built by BuildFaces) into one
// CV_32S label image of the arrangement's size; pixels of no face stay -1 (none, for a
// valid arrangement).
cv::Mat RasterizeFaces(const Arrangement& arrangement, int num_bounded_faces);

// Statistics and the homogeneity test for every face over `yuv` (CV_8UC3, Y U V channels,
// the arrangement's size). Throws Error on a bad image or options.
HomogeneityResult TestHomogeneity(const Arrangement& arrangement,
                                  const std::vector<ConvexPolygon>& polygons,
                                  const cv::Mat& yuv, const HomogeneityOptions& options);

// H and sigma_w for given per-channel variances (the formula above).
double WeightedSigma(const Eigen::Vector3d& variance, const HomogeneityOptions& options);
double Homogeneity(double sigma_w, const HomogeneityOptions& options);
// sigma_0' for a measured noise sigma_n (the rule above; sigma_0 when noise_factor is 0).
double EffectiveSigmaScale(double sigma_n, const HomogeneityOptions& options);

}  // namespace lineseg
