#pragma once
// The analytic ground truth of one view: the visible part of every object as a
// MultiPolygon and the visible parts of the structural edges as segments, computed from
// the World's convex faces (no rasterization).
//
//   1. Each face (two-sided, as in the renderer) is taken to camera coordinates (world.h),
//      clipped to the near plane z >= near IN 3D (so faces behind or
//      crossing the camera project correctly), projected, and clipped to the image
//      rectangle (core ImageRectangle).
//   2. For every pair of faces whose projections overlap, the one in front is decided once
//      by casting the ray through the centroid of the overlap against both planes (see
//      visibility.cc for why one ray decides the whole overlap).
//   3. Visible(face) = projection minus the union of the projections of faces in front;
//      Visible(object) = union of its faces' visible parts (core/polygon_ops.h, Clipper).
//   4. Edges: clipped to the near plane, projected, clipped to the image, minus the parts
//      inside the projection of a face in front of them (the same one-test-per-face
//      argument along the segment). Pieces shorter than kMinLinePx are dropped.

#include <glm/glm.hpp>
#include <vector>

#include "core/geometry.h"
#include "scenegen/groundtruth/gt_io.h"
#include "scenegen/world/world.h"

namespace lineseg::scenegen {

// Sub-pixel remnants of clipping carry no line information.
inline constexpr double kMinLinePx = 0.5;

// X_cam = cam_from_world * X (homogeneous).
glm::dvec3 WorldToCamera(const Camera& camera, const glm::dvec3& point_in_world);
// u = fx x/z + cx, v = fy y/z + cy; requires z > 0.
Vec2 ProjectToImage(const Camera& camera, const glm::dvec3& point_in_cam);
// Sutherland-Hodgman clip of a planar polygon (camera coordinates) to the half-space
// z >= near_m. Returns fewer than 3 vertices when nothing remains.
std::vector<glm::dvec3> ClipPolygonToNearPlane(const std::vector<glm::dvec3>& polygon_in_cam,
                                               double near_m);
// Clip of a convex ring to another convex ring (both with positive signed area).
Ring ClipConvex(const Ring& subject, const Ring& convex_clip);

// Objects (sorted by id, empty ones omitted) and lines; width, height, K, cam_from_world set;
// `lighting` left empty for the caller.
GroundTruth ComputeGroundTruth(const World& world, const Camera& camera);

}  // namespace lineseg::scenegen
