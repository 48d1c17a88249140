#include "eval/oracle/frame_oracle.h"

#include <cmath>

#include "core/error.h"
#include "segmenter/preprocess/preprocess.h"

namespace lineseg::eval {
namespace {

// The replay must give the run's regions: same count and, region by region, the same area
// (both are shoelace sums over the same vertices; 1e-9 relative leaves room only for a
// different summation order).
constexpr double kReplayAreaRelativeTolerance = 1e-9;

void CheckReplay(const Segmentation& run, const Segmentation& replay) {
  const std::string what = "oracle: replaying stages 6-10 of " + run.method +
                           " on its own lines does not give its regions: ";
  if (run.regions.size() != replay.regions.size())
    throw Error(what + std::to_string(replay.regions.size()) + " regions, the run gave " +
                std::to_string(run.regions.size()));
  for (size_t k = 0; k < run.regions.size(); ++k) {
    const double a = run.regions[k].area, b = replay.regions[k].area;
    if (std::abs(a - b) > kReplayAreaRelativeTolerance * std::max(1.0, std::abs(a)))
      throw Error(what + "region " + std::to_string(k) + " has area " + std::to_string(b) +
                  ", the run's " + std::to_string(a));
  }
}

}  // namespace

std::vector<GroundTruthObject> MetricObjects(const scenegen::GroundTruth& gt) {
  std::vector<GroundTruthObject> objects;
  for (const scenegen::GtObject& o : gt.objects)
    objects.push_back({o.id, scenegen::ObjectClassName(o.object_class), o.polygons});
  return objects;
}

ArrangementFaces FacesOf(const PolygonStagesResult& stages) {
  ArrangementFaces out;
  out.faces.reserve(stages.faces.size());
  for (size_t f = 0; f < stages.faces.size(); ++f) {
    out.faces.push_back({Polygon{stages.faces[f].ring, {}}});
    out.kept.push_back(f < stages.homogeneity.stats.size() && stages.homogeneity.stats[f].kept);
  }
  return out;
}

RegionScores ScoreFaceOracle(const std::vector<GroundTruthObject>& objects,
                             const ArrangementFaces& faces, bool kept_only,
                             const RegionMetricOptions& scoring) {
  const std::vector<int> owner = AssignFacesToObjects(objects, faces.faces, scoring);
  return ScoreRegions(objects,
                      OracleRegions(objects, faces.faces, owner,
                                    kept_only ? faces.kept : std::vector<bool>{}),
                      scoring);
}

FrameOracle ComputeFrameOracle(const scenegen::GroundTruth& gt, const cv::Mat& image,
                               const Segmentation& actual, const RegionScores& actual_scores,
                               const PaperSegmenterOptions* polygon_options,
                               const RegionMetricOptions& scoring) {
  const std::vector<GroundTruthObject> objects = MetricObjects(gt);
  FrameOracle out;
  out.loss = DecomposeLoss(objects, actual.regions, actual_scores);
  if (polygon_options == nullptr) return out;

  double scale = 1.0;
  LimitImageSize(image, polygon_options->max_megapixels, &scale);
  if (scale != 1.0)
    throw Error("oracle: the method downscales this " + std::to_string(image.cols) + "x" +
                std::to_string(image.rows) +
                " frame (max_megapixels); the oracle replays its stages at input scale only");
  PreprocessOptions pre_options = polygon_options->lines.preprocess;
  pre_options.compute_yuv = true;
  const PreprocessedImage pre = Preprocess(image, pre_options);

  PolygonStagesResult detected;
  // The merge's depth split used the frame the run reports (estimated on the same lines at
  // this scale, before stage 9).
  std::optional<DepthAxes> axes;
  if (polygon_options->polygons.merge.depth_split > 0) axes = FrameDepthAxes(actual.manhattan);
  CheckReplay(actual, SegmentWithLines(actual.lines, pre, polygon_options->polygons, &detected,
                                       axes ? &*axes : nullptr));
  const ArrangementFaces detected_faces = FacesOf(detected);

  std::vector<LineSegment> gt_lines;
  for (const scenegen::GtLine& l : gt.lines) gt_lines.push_back(l.segment);
  const ArrangementFaces gt_faces =
      FacesOf(SegmentFromLines(gt_lines, pre.yuv, polygon_options->polygons));

  // One assignment of the detected faces serves both of their ceilings.
  const std::vector<int> owner = AssignFacesToObjects(objects, detected_faces.faces, scoring);
  OracleCeilings c;
  c.gt_lines = ScoreFaceOracle(objects, gt_faces, /*kept_only=*/false, scoring);
  c.detected_lines = ScoreRegions(
      objects, OracleRegions(objects, detected_faces.faces, owner, {}), scoring);
  c.kept_faces = ScoreRegions(
      objects, OracleRegions(objects, detected_faces.faces, owner, detected_faces.kept),
      scoring);
  c.n_gt_faces = static_cast<int>(gt_faces.faces.size());
  c.n_detected_faces = static_cast<int>(detected_faces.faces.size());
  for (bool k : detected_faces.kept) c.n_kept_faces += k ? 1 : 0;
  out.ceilings = std::move(c);
  return out;
}

}  // namespace lineseg::eval
