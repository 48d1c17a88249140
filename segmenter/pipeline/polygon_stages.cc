#include "segmenter/pipeline/polygon_stages.h"

#include <algorithm>
#include <chrono>

#include "core/error.h"
#include "core/noise.h"
#include "core/timer.h"

namespace lineseg {

bool PolygonStagesOptions::Check(std::string* error) const {
  return arrangement.Check(error) && homogeneity.Check(error) && merge.Check(error) &&
         objects.Check(error);
}

namespace {

// The span of a convex ring along the line through `origin` with unit direction `u`.
AxisSpan RingSpan(const Ring& ring, const Vec2& origin, const Vec2& u) {
  const Vec2 n(-u.y(), u.x());
  AxisSpan span;
  for (size_t i = 0; i < ring.size(); ++i) {
    const Vec2& p = ring[i];
    const Vec2& q = ring[(i + 1) % ring.size()];
    const double sp = (p - origin).dot(n), sq = (q - origin).dot(n);
    if (sp == 0) span.Add((p - origin).dot(u));
    if ((sp < 0 && sq > 0) || (sp > 0 && sq < 0))
      span.Add((p + (q - p) * (sp / (sp - sq)) - origin).dot(u));
  }
  return span;
}

}  // namespace

std::vector<FaceSpans> MeasureFaceSpans(const std::vector<ConvexPolygon>& faces,
                                        const DepthAxes& axes) {
  std::vector<FaceSpans> spans(faces.size());
  for (size_t f = 0; f < faces.size(); ++f) {
    spans[f].horizon = RingSpan(faces[f].ring, axes.origin, axes.horizon);
    spans[f].centre = RingSpan(faces[f].ring, axes.origin, axes.centre);
  }
  return spans;
}

PolygonStagesResult SegmentFromLines(const std::vector<LineSegment>& lines, const cv::Mat& yuv,
                                     const PolygonStagesOptions& options,
                                     const DepthAxes* axes) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  if (yuv.empty() || yuv.type() != CV_8UC3) {
    throw Error("SegmentFromLines: expected a non-empty CV_8UC3 YUV image, got type " +
                std::to_string(yuv.type()));
  }
  PolygonStagesResult r;
  auto t = SteadyClock::now();
  r.arrangement =
      BuildArrangement(lines, yuv.cols, yuv.rows, options.arrangement, &r.arrangement_report);
  r.ms_intersections = MsSince(t);

  t = SteadyClock::now();
  r.faces = BuildFaces(&r.arrangement);
  if (options.validate) {
    ValidateOptions v;
    v.convexity_tolerance_px = 2.0 * options.arrangement.snap_distance_px;
    // Every check, planarity included, on every frame (issue 16): stage 6 snap rounds every
    // partition, so no two edges should meet without a shared vertex, and this is what says
    // so on the user's own images. It costs 21 of 434 million instructions on the worst York
    // photo (segmenter/MEASUREMENTS.md, "Issue 11/13: the improved method's cost").
    // A partition that fails is never passed on as a result: the image fails by name.
    if (!Validate(r.arrangement, &error, v)) {
      throw Error("stage 6: the partition of the " + std::to_string(yuv.cols) + "x" +
                  std::to_string(yuv.rows) + " image from " + std::to_string(lines.size()) +
                  " segments failed validation: " + error);
    }
  }
  r.ms_polygons = MsSince(t);

  t = SteadyClock::now();
  r.homogeneity = TestHomogeneity(r.arrangement, r.faces, yuv, options.homogeneity);
  r.ms_homogeneity = MsSince(t);

  t = SteadyClock::now();
  if (options.merge.rule == MergeRule::kEvidence) {
    const double noise_sigma = options.merge.noise_factor > 0 ? EstimateNoiseSigma(yuv) : 0.0;
    const std::vector<EdgeStep> steps =
        MeasureEdgeSteps(r.arrangement, yuv, options.merge.step, noise_sigma);
    std::vector<FaceSpans> spans;
    if (axes && options.merge.depth_split > 0) spans = MeasureFaceSpans(r.faces, *axes);
    r.merge = MergeFaces(r.arrangement, r.homogeneity.stats, options.merge, &steps,
                         spans.empty() ? nullptr : &spans, yuv.cols);
  } else {
    r.merge = MergeFaces(r.arrangement, r.homogeneity.stats, options.merge);
  }
  r.regions = BuildObjects(r.arrangement, r.faces, r.homogeneity.stats, r.merge, options.objects,
                           &r.region_faces);
  r.ms_merge = MsSince(t);
  return r;
}

}  // namespace lineseg
