#include "scenegen/render/projection.h"

#include <array>
#include <tuple>

namespace lineseg::scenegen {

// Derivation. GL rasterizes at window coordinates (x_w, y_w) with pixel (i, r) (column i,
// row r counted from the bottom) sampled at its centre (i + 0.5, r + 0.5), and maps
// normalized device coordinates to the window by
//     x_w = (x_ndc + 1) * W / 2,      y_w = (y_ndc + 1) * H / 2.
// Our pixel (u, v) has its centre at integer u, v with v counted from the top, and image
// row v is framebuffer row r = H - 1 - v after the readback flip. So we need
//     x_w = u + 0.5                  =>  x_ndc = 2 (u + 0.5) / W - 1
//     y_w = (H - 1 - v) + 0.5        =>  y_ndc = 1 - 2 (v + 0.5) / H.
// With u = fx x/z + cx, v = fy y/z + cy and clip w = z (so x_ndc = x_clip / z):
//     x_clip = (2 fx / W) x + (2 (cx + 0.5) / W - 1) z
//     y_clip = -(2 fy / H) y + (1 - 2 (cy + 0.5) / H) z
// For depth, z_clip = A z + B with z_ndc = A + B / z equal to -1 at z = n and +1 at z = f:
//     A = (f + n) / (f - n),   B = -2 f n / (f - n).
// GL clips against -w <= x, y, z <= w, i.e. exactly the image rectangle
// [-0.5, W - 0.5] x [-0.5, H - 0.5] in pixel coordinates and the slab n <= z <= f, which is
// the clipping the analytic ground truth performs. Winding: the y-down image flip and the
// y-up window flip cancel, so a polygon counter-clockwise as seen by the camera (world.h's
// front) is counter-clockwise in window coordinates, GL's default front face.
glm::dmat4 ClipFromCam(const Camera& camera) {
  const double w = camera.width, h = camera.height;
  const double n = camera.near_m, f = camera.far_m;
  glm::dmat4 m(0.0);  // glm is column-major: m[column][row]
  m[0][0] = 2.0 * camera.fx / w;
  m[2][0] = 2.0 * (camera.cx + 0.5) / w - 1.0;
  m[1][1] = -2.0 * camera.fy / h;
  m[2][1] = 1.0 - 2.0 * (camera.cy + 0.5) / h;
  m[2][2] = (f + n) / (f - n);
  m[3][2] = -2.0 * f * n / (f - n);
  m[2][3] = 1.0;
  return m;
}

glm::dvec2 ProjectCamPoint(const Camera& camera, const glm::dvec3& p) {
  return {camera.fx * p.x / p.z + camera.cx, camera.fy * p.y / p.z + camera.cy};
}

namespace {

// Lexicographic order of camera-frame points, to cut each edge from a canonical endpoint.
bool Before(const glm::dvec3& a, const glm::dvec3& b) {
  return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
}

ClipVertex Lerp(const ClipVertex& a, const ClipVertex& b, double t) {
  return {a.point_in_cam + t * (b.point_in_cam - a.point_in_cam),
          a.point_in_world + t * (b.point_in_world - a.point_in_world), a.uv + t * (b.uv - a.uv)};
}

}  // namespace

std::vector<ClipVertex> ClipToViewVolume(const std::vector<ClipVertex>& polygon,
                                         const Camera& camera, double margin_px) {
  // Each plane as a linear form d(p) = dot(n, p) + w, kept where d >= 0:
  //   z >= near, z <= far, u >= u_min <=> fx x + (cx - u_min) z >= 0,
  //   u <= u_max <=> (u_max - cx) z - fx x >= 0, and likewise for v with fy, cy.
  const double u_min = -0.5 - margin_px, u_max = camera.width - 0.5 + margin_px;
  const double v_min = -0.5 - margin_px, v_max = camera.height - 0.5 + margin_px;
  const std::array<glm::dvec4, 6> planes = {
      glm::dvec4(0, 0, 1, -camera.near_m),
      glm::dvec4(0, 0, -1, camera.far_m),
      glm::dvec4(camera.fx, 0, camera.cx - u_min, 0),
      glm::dvec4(-camera.fx, 0, u_max - camera.cx, 0),
      glm::dvec4(0, camera.fy, camera.cy - v_min, 0),
      glm::dvec4(0, -camera.fy, v_max - camera.cy, 0)};
  std::vector<ClipVertex> current = polygon, next;
  for (const glm::dvec4& plane : planes) {
    if (current.size() < 3) break;
    auto d = [&](const ClipVertex& v) {
      return glm::dot(glm::dvec3(plane), v.point_in_cam) + plane.w;
    };
    next.clear();
    for (size_t i = 0; i < current.size(); ++i) {
      const ClipVertex& a = current[i];
      const ClipVertex& b = current[(i + 1) % current.size()];
      const double da = d(a), db = d(b);
      if (da >= 0.0) next.push_back(a);
      if ((da >= 0.0) != (db >= 0.0)) {
        // Cut from the canonical endpoint so both faces sharing this edge agree exactly.
        if (Before(a.point_in_cam, b.point_in_cam)) {
          next.push_back(Lerp(a, b, da / (da - db)));
        } else {
          next.push_back(Lerp(b, a, db / (db - da)));
        }
      }
    }
    std::swap(current, next);
  }
  if (current.size() < 3) current.clear();
  return current;
}

}  // namespace lineseg::scenegen
