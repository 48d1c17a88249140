#pragma once
// Stage 9 of the paper (Section IV.E, law 2 and equation 7): adjacent kept faces are merged
// when their mean colours are similar and no detected line segment separates them.
//
// Adjacent: the two faces of one edge (a half-edge pair). Separated: the edge is SUPPORTED
// (ArrangementEdge::supported: at least min_support_fraction of it lies on a detected
// segment). Colour distance (the paper's equation 7 is missing; our definition):
//   D(a, b) = sqrt( w_Y (Y_a - Y_b)^2 + w_U (U_a - U_b)^2 + w_V (V_a - V_b)^2 )
// over mean YUV colours (8-bit levels). Merge when D <= max_colour_distance.
//
// Order and drift: candidate edges are processed in increasing D of their two faces' means
// (ties by edge id, so the result is deterministic). With compare_region_means (default)
// D is evaluated between the pixel-weighted means of the two regions grown so far, so a
// slow colour gradient cannot chain a whole image into one region through many small
// steps; without it, D is between the two faces only (the paper's literal pairwise rule,
// union-find over all passing pairs).

#include <string>
#include <vector>

#include "segmenter/arrangement/arrangement.h"
#include "segmenter/homogeneity/homogeneity.h"

namespace lineseg {

struct MergeOptions {
  // Channel weights in D (dimensionless, >= 0, not all 0). Typical 1, 1, 1.
  double weight_y = 1.0;
  double weight_u = 1.0;
  double weight_v = 1.0;
  // Merge when D <= this [8-bit levels]. Default 40, measured on the rendered suites
  // (segmenter/README.md, "Merge threshold"): a wall lit by ceiling lamps darkens by far
  // more than 12 levels from the camera to the corridor's end, so 12 left every wall in
  // 5-10 pieces (wall IoU 0.27 on scenes/); faces that should stay apart are mostly
  // separated by a detected line (a supported edge is never merged across), so the colour
  // test only has to stop leaks through undetected boundaries. Range [0, 500].
  double max_colour_distance = 40.0;
  // Compare the merged regions' means (true) or only the two faces' means (false).
  bool compare_region_means = true;

  bool Check(std::string* error) const;
};

struct MergeResult {
  // region_of_face[f] for every bounded face: a region index in [0, num_regions), or -1 for
  // a face that was not kept. Regions are numbered by their smallest face id.
  std::vector<int> region_of_face;
  int num_regions = 0;
  int num_merges = 0;  // unions performed
};

double ColourDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      const MergeOptions& options);

MergeResult MergeFaces(const Arrangement& arrangement, const std::vector<FaceStats>& stats,
                       const MergeOptions& options);

}  // namespace lineseg
