#pragma once
// Stages 6-10 of the paper's pipeline from any line source: detected segments + the YUV
// image -> arrangement -> convex faces -> homogeneity -> merge -> objects.
//
// The line source is pluggable: the paper's detector (segmenter/lines/paper_lines.h), a
// Hough / LSD / EDLines / FLD baseline, or ground-truth lines all enter here as a
// std::vector<LineSegment> in pixel coordinates (core/geometry.h).

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "segmenter/arrangement/arrangement.h"
#include "segmenter/homogeneity/homogeneity.h"
#include "segmenter/merge/merge.h"
#include "segmenter/objects/objects.h"
#include "segmenter/polygons/polygons.h"

namespace lineseg {

struct PolygonStagesOptions {
  ArrangementOptions arrangement;
  HomogeneityOptions homogeneity;
  MergeOptions merge;
  ObjectsOptions objects;
  // Run Validate() on the arrangement after the faces are built (O(half-edges)), every
  // check, planarity included. A failure is reported in PolygonStagesResult::validation_error;
  // the later stages still run (they only need each face's cycle).
  bool validate = true;

  bool Check(std::string* error) const;
};

struct PolygonStagesResult {
  Arrangement arrangement;
  std::vector<ConvexPolygon> faces;  // bounded faces, faces[f] for FaceId f
  HomogeneityResult homogeneity;     // labels image and per-face statistics
  MergeResult merge;
  std::vector<Region> regions;
  std::vector<std::vector<FaceId>> region_faces;  // region_faces[id]: its faces, ascending
  std::string validation_error;  // empty when valid (or not validated)
  ArrangementReport arrangement_report;  // which partition stage 6 built
  // Wall-clock milliseconds of each stage.
  double ms_intersections = 0.0;  // stage 6
  double ms_polygons = 0.0;       // stage 7 (+ validation)
  double ms_homogeneity = 0.0;    // stage 8
  double ms_merge = 0.0;          // stages 9 and 10
};

// The two axes through the depth vanishing point, in the image's pixel coordinates, for the
// merge's depth split (segmenter/merge/merge.h): `origin` the depth vanishing point v,
// `horizon` the horizon's unit direction, `centre` the unit direction from v towards the
// vertical vanishing point (the image of the plane through the camera spanned by the
// vertical and the depth directions).
struct DepthAxes {
  Vec2 origin = Vec2::Zero();
  Vec2 horizon = Vec2::UnitX();
  Vec2 centre = Vec2::UnitY();
};

// Each face's spans along the two axes (merge.h, FaceSpans): the extreme t = (p - v) . u over
// the points p where the axis line crosses the face's ring. O(vertices).
std::vector<FaceSpans> MeasureFaceSpans(const std::vector<ConvexPolygon>& faces,
                                        const DepthAxes& axes);

// Throws Error on invalid options or a yuv image that is not CV_8UC3. `axes` (or null) is
// used only by merge.depth_split.
PolygonStagesResult SegmentFromLines(const std::vector<LineSegment>& lines, const cv::Mat& yuv,
                                     const PolygonStagesOptions& options,
                                     const DepthAxes* axes = nullptr);

}  // namespace lineseg
