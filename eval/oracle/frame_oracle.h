#pragma once
// The oracle ceilings of one frame and one method (eval/oracle/oracle.h for the rules),
// from the stages the method really ran:
//
//   gt_lines        faces of the arrangement of the ground-truth segments (gt.json lines),
//                   built by the method's own stage 6-7 options, all faces given perfectly
//   detected_lines  faces of the arrangement of the method's own segments (the paper's,
//                   ISSA's, LSD's, ... whatever its line source), all faces
//   kept_faces      the same faces, only those stage 8 keeps (the others are holes)
//   actual          the method's regions (its usual score)
//
// The arrangement of the method's segments is rebuilt by replaying stages 6-10 on
// Segmentation::lines over the frame's stage-1 image: the methods are deterministic, and
// the replay is checked against the run (same number of regions with the same areas),
// so the oracle's faces are the faces the method's regions were made of. Pixel methods
// (felzenszwalb, meanshift) have no arrangement: only the loss decomposition applies.

#include <optional>
#include <opencv2/core.hpp>
#include <vector>

#include "eval/metrics/region_metrics.h"
#include "eval/oracle/oracle.h"
#include "scenegen/groundtruth/gt_io.h"
#include "segmenter/pipeline/pipeline.h"

namespace lineseg::eval {

// The metric's objects: gt.json's objects (all of them, with class names). The regions are
// a segmentation's own (Segmentation::regions).
std::vector<GroundTruthObject> MetricObjects(const scenegen::GroundTruth& gt);

// Faces of an arrangement as the oracle reads them: faces[f] is bounded face f (stage 7),
// kept[f] its stage-8 decision.
struct ArrangementFaces {
  std::vector<MultiPolygon> faces;
  std::vector<bool> kept;
};
ArrangementFaces FacesOf(const PolygonStagesResult& stages);

struct OracleCeilings {
  RegionScores gt_lines, detected_lines, kept_faces;
  int n_gt_faces = 0, n_detected_faces = 0, n_kept_faces = 0;
};

struct FrameOracle {
  std::optional<OracleCeilings> ceilings;  // empty for methods without an arrangement
  std::vector<ObjectLoss> loss;            // of the actual regions, per scored object
};

// `polygon_options`: the method's options when it is a polygon method (its stage 1 and
// stages 6-10 are replayed), nullptr for a pixel method. `actual_scores` =
// ScoreRegions(MetricObjects(gt), actual.regions, scoring). `image` is the frame
// the method ran on. Throws Error when the replay differs from the run, or when the method
// downscaled the frame (max_megapixels; the replay works at input scale only).
FrameOracle ComputeFrameOracle(const scenegen::GroundTruth& gt, const cv::Mat& image,
                               const Segmentation& actual, const RegionScores& actual_scores,
                               const PaperSegmenterOptions* polygon_options,
                               const RegionMetricOptions& scoring);

// The oracle of given faces: ScoreRegions of OracleRegions (all faces, or only kept ones).
RegionScores ScoreFaceOracle(const std::vector<GroundTruthObject>& objects,
                             const ArrangementFaces& faces, bool kept_only,
                             const RegionMetricOptions& scoring);

}  // namespace lineseg::eval
