#include "scenegen/groundtruth/groundtruth.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/polygon_ops.h"

namespace lineseg::scenegen {
namespace {

using glm::dvec3;

// Overlaps smaller than this (px^2) are the zero-area slivers of faces sharing an edge.
// Deciding their order wrongly could misplace at most this much area.
constexpr double kMinOverlapAreaPx2 = 1e-6;
// Relative depth difference below which an edge counts as lying ON a face (an edge is the
// border of the faces it bounds; doubles carry ~1e-16, the world's coordinates ~1e2 m).
constexpr double kOnFaceRelDepth = 1e-7;

struct ProjectedFace {
  int object_id = 0;
  Ring ring;                       // convex, positive signed area, inside the image
  double min_x, min_y, max_x, max_y;
  dvec3 normal;                    // plane n . X = offset, camera coordinates
  double offset = 0;
};

// Depth (camera z) where the ray through pixel p meets the plane n . X = offset.
double PlaneDepthAt(const Camera& cam, const ProjectedFace& f, const Vec2& p) {
  const dvec3 dir((p.x() - cam.cx) / cam.fx, (p.y() - cam.cy) / cam.fy, 1.0);
  const double denom = glm::dot(f.normal, dir);
  if (std::abs(denom) < 1e-15) return std::numeric_limits<double>::infinity();
  return f.offset / denom;  // dir.z = 1, so the ray parameter is the depth
}

Vec2 Centroid(const Ring& ring, double* area) {
  double a = 0, cx = 0, cy = 0;
  for (size_t i = 0; i < ring.size(); ++i) {
    const Vec2& p = ring[i];
    const Vec2& q = ring[(i + 1) % ring.size()];
    const double cr = p.x() * q.y() - q.x() * p.y();
    a += cr;
    cx += (p.x() + q.x()) * cr;
    cy += (p.y() + q.y()) * cr;
  }
  *area = a / 2;
  if (std::abs(a) < 1e-300) return ring.empty() ? Vec2::Zero() : ring[0];
  return Vec2(cx / (3 * a), cy / (3 * a));
}

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

glm::dvec3 WorldToCamera(const Camera& camera, const glm::dvec3& p) {
  return dvec3(camera.cam_from_world * glm::dvec4(p, 1.0));
}

Vec2 ProjectToImage(const Camera& camera, const glm::dvec3& p) {
  return Vec2(camera.fx * p.x / p.z + camera.cx, camera.fy * p.y / p.z + camera.cy);
}

std::vector<glm::dvec3> ClipPolygonToNearPlane(const std::vector<glm::dvec3>& poly, double near_m) {
  std::vector<dvec3> out;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const dvec3& a = poly[i];
    const dvec3& b = poly[(i + 1) % n];
    const bool ain = a.z >= near_m, bin = b.z >= near_m;
    if (ain) out.push_back(a);
    if (ain != bin) {
      const double t = (near_m - a.z) / (b.z - a.z);
      dvec3 p = a + t * (b - a);
      p.z = near_m;  // exactly on the plane, whatever the rounding
      out.push_back(p);
    }
  }
  return out;
}

Ring ClipConvex(const Ring& subject, const Ring& clip) {
  Ring out = subject;
  for (size_t i = 0; i < clip.size() && !out.empty(); ++i) {
    const Vec2& a = clip[i];
    const Vec2 e = clip[(i + 1) % clip.size()] - a;
    Ring in = std::move(out);
    out.clear();
    for (size_t k = 0; k < in.size(); ++k) {
      const Vec2& p = in[k];
      const Vec2& q = in[(k + 1) % in.size()];
      const double sp = Cross(e, p - a), sq = Cross(e, q - a);  // >= 0: inside (left)
      if (sp >= 0) out.push_back(p);
      if ((sp >= 0) != (sq >= 0)) out.push_back(p + (sp / (sp - sq)) * (q - p));
    }
  }
  return out.size() >= 3 ? out : Ring{};
}

namespace {

// Step 1 for one face: taken to camera coordinates, kept if front-facing, near-clipped,
// projected and clipped to the image; false when nothing of it is seen (back-facing,
// edge-on, behind the camera, outside the image or of no area).
bool ProjectFace(const WorldFace& wf, const Camera& cam, const Ring& image, ProjectedFace* f) {
  std::vector<dvec3> v;
  v.reserve(wf.vertices.size());
  for (const dvec3& p : wf.vertices) v.push_back(WorldToCamera(cam, p));
  dvec3 n(0.0);  // Newell's normal: robust for any planar polygon
  for (size_t i = 0; i < v.size(); ++i) n += glm::cross(v[i], v[(i + 1) % v.size()]);
  if (glm::length(n) < 1e-15) return false;
  n = glm::normalize(n);
  const double offset = glm::dot(n, v[0]);
  // Faces are one-sided (world.h), as in the GL renderer, which culls back faces. The
  // camera (the origin here) sees the front iff it lies on the normal's side of the
  // plane: n . (0 - v0) > 0, i.e. offset = n . v0 < 0. A face whose plane passes through
  // the camera centre is seen edge-on and has no area.
  if (offset > -1e-12) return false;
  const std::vector<dvec3> clipped = ClipPolygonToNearPlane(v, cam.near_m);
  if (clipped.size() < 3) return false;
  Ring ring;
  for (const dvec3& p : clipped) ring.push_back(ProjectToImage(cam, p));
  if (SignedArea(ring) < 0) std::reverse(ring.begin(), ring.end());
  ring = ClipConvex(ring, image);
  if (ring.empty() || SignedArea(ring) < kMinOverlapAreaPx2) return false;
  f->object_id = wf.object_id;
  f->ring = std::move(ring);
  f->min_x = f->min_y = std::numeric_limits<double>::infinity();
  f->max_x = f->max_y = -f->min_x;
  for (const Vec2& p : f->ring) {
    f->min_x = std::min(f->min_x, p.x()), f->max_x = std::max(f->max_x, p.x());
    f->min_y = std::min(f->min_y, p.y()), f->max_y = std::max(f->max_y, p.y());
  }
  f->normal = n;
  f->offset = offset;
  return true;
}

// Step 1: the seen faces, in world order.
std::vector<ProjectedFace> ProjectFaces(const World& world, const Camera& cam,
                                        const Ring& image) {
  std::vector<ProjectedFace> faces;
  for (const WorldFace& wf : world.faces) {
    ProjectedFace f;
    if (ProjectFace(wf, cam, image, &f)) faces.push_back(std::move(f));
  }
  return faces;
}

// Step 2: in_front[i] = the faces that hide parts of face i (ascending), decided once per
// overlapping pair.
//
// Why one ray per overlap suffices: let faces A and B be convex, planar and not
// intersecting (they may touch along the boundary of at least one of them). Along the
// ray through a pixel p, the depth difference zA(p) - zB(p) is a continuous function
// over the overlap O of the two projections (both planes are in front of the camera
// there, and neither is seen edge-on, or its projection would have no area). It can only
// change sign at pixels where zA = zB, i.e. where the ray meets both planes at the same
// point: a point of the planes' intersection line. At such a pixel inside O that point
// lies in both faces (a point of a face's plane projecting inside the face's projection
// is in the face), so the faces would intersect. Hence the sign is constant over the
// interior of O and the centroid of O (inside it, O being convex) decides for all of it.
std::vector<std::vector<int>> FacesInFront(const std::vector<ProjectedFace>& faces,
                                           const Camera& cam) {
  const size_t nf = faces.size();
  std::vector<std::vector<int>> in_front(nf);
  for (size_t i = 0; i < nf; ++i) {
    for (size_t k = i + 1; k < nf; ++k) {
      const ProjectedFace& a = faces[i];
      const ProjectedFace& b = faces[k];
      if (a.max_x <= b.min_x || b.max_x <= a.min_x || a.max_y <= b.min_y || b.max_y <= a.min_y) continue;
      const Ring overlap = ClipConvex(a.ring, b.ring);
      if (overlap.empty()) continue;
      double area = 0;
      const Vec2 c = Centroid(overlap, &area);
      if (area < kMinOverlapAreaPx2) continue;
      const double za = PlaneDepthAt(cam, a, c), zb = PlaneDepthAt(cam, b, c);
      if (za < zb) {
        in_front[k].push_back(static_cast<int>(i));
      } else if (zb < za) {
        in_front[i].push_back(static_cast<int>(k));
      }
    }
  }
  return in_front;
}

// Step 3: visible part of each face = its projection minus the faces in front; per object
// the union of its faces' parts; objects sorted by id, those of no area omitted.
std::vector<GtObject> VisibleObjects(const World& world, const std::vector<ProjectedFace>& faces,
                                     const std::vector<std::vector<int>>& in_front) {
  std::map<int, std::vector<MultiPolygon>> parts;
  for (size_t i = 0; i < faces.size(); ++i) {
    const MultiPolygon own = {Polygon{faces[i].ring, {}}};
    if (in_front[i].empty()) {
      parts[faces[i].object_id].push_back(own);
      continue;
    }
    std::vector<MultiPolygon> occluders;
    for (int k : in_front[i]) occluders.push_back({Polygon{faces[k].ring, {}}});
    MultiPolygon visible = Difference(own, Union(occluders));
    if (!visible.empty()) parts[faces[i].object_id].push_back(std::move(visible));
  }
  std::map<int, ObjectClass> classes;
  for (const WorldObject& o : world.objects) classes[o.id] = o.object_class;
  std::vector<GtObject> objects;
  for (auto& [id, pieces] : parts) {
    GtObject obj;
    obj.id = id;
    obj.object_class = classes.count(id) ? classes[id] : ObjectClass::kOther;
    obj.polygons = pieces.size() == 1 ? pieces[0] : Union(pieces);
    obj.area = Area(obj.polygons);
    if (obj.area > kMinOverlapAreaPx2) objects.push_back(std::move(obj));
  }
  return objects;
}

// The parameter interval [t0, t1] of pa + t dp, t in [0, 1], inside a convex ring
// (Cyrus-Beck); false when it is empty.
bool IntervalInside(const Ring& ring, const Vec2& pa, const Vec2& dp, double* t0, double* t1) {
  *t0 = 0, *t1 = 1;
  for (size_t i = 0; i < ring.size(); ++i) {
    const Vec2& q = ring[i];
    const Vec2 edge = ring[(i + 1) % ring.size()] - q;
    const double num = Cross(edge, pa - q), den = Cross(edge, dp);  // inside: num + t den >= 0
    if (std::abs(den) < 1e-15) {
      if (num < 0) return false;
      continue;
    }
    const double t = -num / den;
    if (den > 0) *t0 = std::max(*t0, t); else *t1 = std::min(*t1, t);
    if (*t0 >= *t1) return false;
  }
  return true;
}

// Step 4 for one edge: near-clipped, projected, clipped to the image, minus the parts
// inside the projection of a face in front of it; appends the pieces of at least
// kMinLinePx to *lines.
void AppendVisibleLines(const StructuralEdge& e, const Camera& cam, const Ring& image,
                        const std::vector<ProjectedFace>& faces, std::vector<GtLine>* lines) {
  dvec3 a = WorldToCamera(cam, e.a), b = WorldToCamera(cam, e.b);
  if (a.z < cam.near_m && b.z < cam.near_m) return;
  if (a.z < cam.near_m) a = a + ((cam.near_m - a.z) / (b.z - a.z)) * (b - a), a.z = cam.near_m;
  if (b.z < cam.near_m) b = b + ((cam.near_m - b.z) / (a.z - b.z)) * (a - b), b.z = cam.near_m;
  const Vec2 pa = ProjectToImage(cam, a), pb = ProjectToImage(cam, b);
  const Vec2 dp = pb - pa;
  if (dp.norm() < kMinLinePx) return;
  double lo, hi;
  if (!IntervalInside(image, pa, dp, &lo, &hi)) return;
  const double sx0 = std::min(pa.x(), pb.x()), sx1 = std::max(pa.x(), pb.x());
  const double sy0 = std::min(pa.y(), pb.y()), sy1 = std::max(pa.y(), pb.y());
  std::vector<std::pair<double, double>> hidden;
  for (const ProjectedFace& f : faces) {
    if (f.max_x <= sx0 || sx1 <= f.min_x || f.max_y <= sy0 || sy1 <= f.min_y) continue;
    double t0, t1;
    if (!IntervalInside(f.ring, pa, dp, &t0, &t1) || (t1 - t0) * dp.norm() < 1e-9) continue;
    // Same argument as for faces: along the segment the depth order against a face can
    // only flip where the segment crosses the face's plane inside the face.
    const double tm = (t0 + t1) / 2;
    const Vec2 pm = pa + tm * dp;
    // Projective interpolation: the 3D point on a -> b that projects to pm.
    const double s = tm * a.z / (tm * a.z + (1 - tm) * b.z);
    const double z_edge = (1 - s) * a.z + s * b.z;
    const double z_face = PlaneDepthAt(cam, f, pm);
    if (z_face < z_edge * (1 - kOnFaceRelDepth)) hidden.push_back({t0, t1});
  }
  std::sort(hidden.begin(), hidden.end());
  double t = lo;
  auto emit = [&](double u0, double u1) {
    if ((u1 - u0) * dp.norm() >= kMinLinePx) {
      lines->push_back({{pa + u0 * dp, pa + u1 * dp}, e.kind});
    }
  };
  for (const auto& [h0, h1] : hidden) {
    if (h0 > t) emit(t, std::min(h0, hi));
    t = std::max(t, h1);
    if (t >= hi) break;
  }
  if (t < hi) emit(t, hi);
}

}  // namespace

GroundTruth ComputeGroundTruth(const World& world, const Camera& cam) {
  GroundTruth gt;
  gt.width = cam.width;
  gt.height = cam.height;
  gt.K << cam.fx, 0, cam.cx, 0, cam.fy, cam.cy, 0, 0, 1;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) gt.cam_from_world(r, c) = cam.cam_from_world[c][r];
  }
  const Ring image = ImageRectangle(cam.width, cam.height);
  const std::vector<ProjectedFace> faces = ProjectFaces(world, cam, image);
  gt.objects = VisibleObjects(world, faces, FacesInFront(faces, cam));
  for (const StructuralEdge& e : world.edges) {
    AppendVisibleLines(e, cam, image, faces, &gt.lines);
  }
  return gt;
}

}  // namespace lineseg::scenegen
