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
//
// The evidence rule (rule = kEvidence, issue 11; not the paper's, off by default): the
// decision for an edge is taken from the image along the edge itself, and each region
// adapts its tolerance to its own variation, in the spirit of Felzenszwalb-Huttenlocher
// ("Efficient graph-based image segmentation", IJCV 59(2), 2004) over faces instead of
// pixels:
//   w(e)   = max(0, sqrt( w_Y s_Y^2 + w_U s_U^2 + w_V s_V^2 ) - noise_factor * s_n),
//            s = the edge's colour step (segmenter/evidence/evidence.h: the mean colour
//            difference at d px on either side of the edge), s_n its standard deviation
//            under the image's measured noise (EdgeStep::noise_sd), so that a short edge
//            in a noisy frame is judged by its step beyond the noise; +inf for an edge
//            without a valid sample.
//   Int(C) = the largest w of the edges merged into region C (0 for a single face),
//   tau(C) = region_scale / |C|,  |C| = pixels of C,
//   merge the regions A, B of an edge e, edges taken in increasing w (ties by edge id), when
//       w(e) <= max( min_step, min( Int(A) + tau(A), Int(B) + tau(B) ) )
//                                                  (FH's MInt over faces, with a floor)
//       and w(e) <= max_step                                     (an absolute cap)
//       and, when e is supported (a detected segment lies on it), w(e) <= max_supported_step
//       and D(region means) <= max_region_distance (off at its default 500).
// Pooled boundaries (pool_boundaries, issue 11; off by default): FH decides on the one
// weakest edge between two regions, so a door or a floor leaks into the wall through the one
// short edge of its boundary where the contrast is low (a door frame no line found). With
// pooling the decision is on everything the two regions' shared edges say:
//   S(A, B) = sum over the edges e between A and B of m_e s_e (oriented from A to B),
//   M(A, B) = sum of m_e (m_e the valid samples of e),
//   w(A, B) = max(0, |S / M| - noise_factor * sqrt(sum m_e^2 sd_e^2) / M)  (| | as in w(e)),
// the mean step over all samples of the boundary. Repeatedly the adjacent pair with the
// smallest w(A, B) is taken (a min-heap; ties by the ids of a face of each) and merged when
// it passes the same tests as an edge above, with the supported edges' own pooled step
// against max_supported_step; merging pools the two regions' boundaries with every common
// neighbour. A rejected pair is looked at again only when its pooled boundary changes.
// The signed sum matters: a surface boundary's step has one sign all along it, so it stays;
// noise and texture along it average out. O(E log E) (small-to-large neighbour maps, lazy
// heap).
// A detected line with the same surface on both sides (grout, a seam) has w ~ 0 and is
// merged across; an undetected surface boundary has w = its contrast and is not; shading
// changes w by its slope over 2d, not by the difference of the faces' means.
// Faces that fail the homogeneity test with at least min_pixels pixels ("failed") take part
// like kept faces when include_failed_faces; faces below min_pixels ("small": slivers, whose
// mean says little and which must not bridge two objects) and failed faces when not
// included are attached afterwards (attach_small_faces) to the adjacent region whose mean
// colour is closest to theirs (D; by w for a face without pixels), in passes until no face
// changes; a face with no assigned neighbour left becomes a region of its own. So with the
// evidence rule no face is left in no region unless attach_small_faces is off.
// O(E log E) for the sort, O(E alpha(F)) for the unions (E edges, F faces).
//
// The depth split (depth_split > 0, issue 11; off by default; evidence rule only): where
// two surfaces of one paint meet at an edge no line separates (a wall and the ceiling, the
// two side walls through the small faces at the corridor's end, where tau(C) is large and
// every step is small), the merge joins them. The Manhattan frame tells them apart before
// any colour does. Two lines through the depth vanishing point v (Manhattan direction 1):
// the horizon (the image of the camera's plane spanned by the depth and the lateral
// directions) and the centre line from v towards the vertical vanishing point (the image of
// the camera's plane spanned by the depth and the vertical directions). A side wall is
// parallel to the second plane and the floor and the ceiling to the first, so in the image a
// side wall crosses only the horizon, on its own side of v (left wall t < 0, right wall
// t > 0), and the floor and the ceiling only the centre line, below and above v; only
// surfaces facing the depth direction (the end wall around v, its door) cross both, near
// v at the corridor's end. Each face's span along an axis is the interval [t0, t1] of
//   t = (p - v) . u,  u the axis's unit direction,
// over the points p where the axis crosses the face (empty when it misses the face), a
// region's span the hull of its faces' spans; the region "reaches" a half-axis (left, right,
// up, down) when its span passes beyond m = depth_split * W on that side (W the image
// width). No merge (main pass, pooled pass) makes a region that reaches two half-axes or
// more: a side wall reaches one, the floor one, the ceiling one, the faces at the corridor's
// end none, and a wall joined with the other side wall, the floor or the ceiling two. (A face
// that reaches two by itself stays a region of its own; the attach pass of small faces
// ignores the rule.) Needs the frame: without face spans the rule is off. O(1) per merge.
#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "segmenter/arrangement/arrangement.h"
#include "segmenter/evidence/evidence.h"
#include "segmenter/homogeneity/homogeneity.h"

namespace lineseg {

enum class MergeRule {
  kPaper,     // colour distance of means, never across a supported edge (the paper's)
  kEvidence,  // edge steps + region-adaptive tolerance (above)
};

struct MergeOptions {
  // Which rule decides a merge (above). Default kPaper.
  MergeRule rule = MergeRule::kPaper;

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

  // ---- Evidence rule only (rule = kEvidence). ----
  // Where the edge steps are sampled (segmenter/evidence/evidence.h): offset d 3 px, every
  // 1 px along the edge.
  EdgeStepOptions step;
  // FH's k over faces [levels x pixels]: a region of |C| pixels accepts steps up to
  // Int(C) + region_scale / |C|. Range [0, 1e9].
  double region_scale = 2000.0;
  // Steps up to this always pass the region test [levels]: the noise of a mean step over a
  // short edge and what is left of smooth shading. Range [0, 500].
  double min_step = 3.0;
  // No edge with w above this is merged across [8-bit levels]. Range [0, 500].
  double max_step = 12.0;
  // A supported edge (a detected segment on it) is merged across only when w is at most
  // this [levels]: texture lines have the same surface on both sides. Range [0, 500];
  // 0 keeps the paper's "never across a detected segment".
  double max_supported_step = 4.0;
  // noise_factor above (dimensionless, [0, 20]; 0 = off, no noise measured). Typical 2.
  double noise_factor = 0.0;
  // A guard against leaks: no merge of two regions whose means differ by more than this
  // (D, as in the paper's rule) [levels]. 500 (default) is off: a shaded wall's ends
  // differ by more than any useful value. Range [0, 500].
  double max_region_distance = 500.0;
  // Decide on the pooled boundary of two regions instead of on single edges (above).
  bool pool_boundaries = false;
  // Faces that fail the homogeneity test (with >= min_pixels pixels) take part in the
  // merge like kept faces (true), or are attached afterwards like small faces (false).
  bool include_failed_faces = true;
  // Attach faces that took no part in the merge to their closest-coloured neighbour
  // region afterwards (true), or leave them in no region (false).
  bool attach_small_faces = true;
  // The depth split's margin m / W (above) [fraction of the image width]; 0 (default) is
  // off. Range [0, 10]. The preset's 0.075 was chosen on the training seeds and scenes/.
  double depth_split = 0.0;

  bool Check(std::string* error) const;
};

struct MergeResult {
  // region_of_face[f] for every bounded face: a region index in [0, num_regions), or -1 for
  // a face that was not kept. Regions are numbered by their smallest face id.
  std::vector<int> region_of_face;
  int num_regions = 0;
  int num_merges = 0;  // unions performed
  // Faces (and their pixels) left in no region: the holes of the segmentation.
  int num_unassigned_faces = 0;
  int64_t unassigned_pixels = 0;
};

// An interval t0 <= t1 along an axis [px]; empty (t0 > t1) when the axis misses the face.
struct AxisSpan {
  double t0 = std::numeric_limits<double>::infinity();
  double t1 = -std::numeric_limits<double>::infinity();
  bool Empty() const { return t0 > t1; }
  void Add(double t) { t0 = std::min(t0, t), t1 = std::max(t1, t); }
  void Add(const AxisSpan& o) { t0 = std::min(t0, o.t0), t1 = std::max(t1, o.t1); }
};

// A face's spans along the two axes through the depth vanishing point (the depth split).
struct FaceSpans {
  AxisSpan horizon, centre;
};

double ColourDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      const MergeOptions& options);

// Merges the faces. `steps` (one per edge, MeasureEdgeSteps) is required by the evidence
// rule and ignored by the paper's. `spans` (one per face, or null: the depth split off) and
// `image_width` are for the depth split. Throws Error on bad options or missing steps.
MergeResult MergeFaces(const Arrangement& arrangement, const std::vector<FaceStats>& stats,
                       const MergeOptions& options,
                       const std::vector<EdgeStep>* steps = nullptr,
                       const std::vector<FaceSpans>* spans = nullptr, int image_width = 0);

// w(e) of the evidence rule for one edge step (+inf without samples).
double StepWeight(const EdgeStep& step, const MergeOptions& options);

}  // namespace lineseg
