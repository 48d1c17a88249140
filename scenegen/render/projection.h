#pragma once
// The GL projection that reproduces the pinhole camera of scenegen/world/world.h exactly.

#include <glm/glm.hpp>
#include <vector>

#include "scenegen/world/world.h"

namespace lineseg::scenegen {

// clip_from_cam: maps a point in the OpenCV camera frame (x right, y down, z forward) to GL
// clip coordinates such that, after the perspective divide and GL's viewport transform of a
// camera.width x camera.height framebuffer, the point lands at window coordinates
//     x_w = u + 0.5,   y_w = H - (v + 0.5)
// where (u, v) is the world.h projection (pixel centres at integers). Reading the
// framebuffer back (origin bottom-left) and flipping its rows therefore puts GL's sample
// of pixel (i, j) exactly at pixel-centre coordinates (i, j). Depth maps near_m -> -1 and
// far_m -> +1 (GL's default [-1, 1] clip range). Derivation in projection.cc.
glm::dmat4 ClipFromCam(const Camera& camera);

// The world.h projection of a camera-frame point with z > 0 (u, v in pixels).
glm::dvec2 ProjectCamPoint(const Camera& camera, const glm::dvec3& point_in_cam);

// A polygon vertex carried through clipping: the clip is decided in the camera frame, the
// other attributes are interpolated with the same parameter.
struct ClipVertex {
  glm::dvec3 point_in_cam{0.0};
  glm::dvec3 point_in_world{0.0};
  glm::dvec2 uv{0.0};
};

// Clips a convex polygon (camera frame) to the view volume near_m <= z <= far_m and
// -0.5 - margin_px <= u <= W - 0.5 + margin_px (likewise v), in double precision
// (Sutherland-Hodgman, one plane at a time). An edge shared by two faces is cut at
// bitwise the same point in both (the intersection is computed from the edge's endpoints
// in a canonical order), so clipped neighbours stay watertight; GL's own float clipping of
// near-plane vertices does not have that property and leaves background-coloured cracks
// along shared edges that pass behind the camera. Returns fewer than 3 vertices when
// nothing is left.
std::vector<ClipVertex> ClipToViewVolume(const std::vector<ClipVertex>& polygon,
                                         const Camera& camera, double margin_px);

}  // namespace lineseg::scenegen
