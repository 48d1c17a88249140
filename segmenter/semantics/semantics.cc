#include "segmenter/semantics/semantics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <Eigen/LU>

#include "core/error.h"
#include "core/option_checks.h"

namespace lineseg {

const char* RegionClassName(RegionClass c) {
  switch (c) {
    case RegionClass::kFloor: return "floor";
    case RegionClass::kCeiling: return "ceiling";
    case RegionClass::kWall: return "wall";
    case RegionClass::kDoor: return "door";
    case RegionClass::kOther: return "other";
  }
  return "other";
}

RegionClass RegionClassFromName(const std::string& name, const std::string& where) {
  for (RegionClass c : {RegionClass::kFloor, RegionClass::kCeiling, RegionClass::kWall,
                        RegionClass::kDoor, RegionClass::kOther}) {
    if (name == RegionClassName(c)) return c;
  }
  throw Error(where + ": class \"" + name + "\" is not one of floor, ceiling, wall, door, other");
}

bool SemanticsOptions::Check(std::string* error) const {
  LINESEG_OPTION_IN_OPEN_BELOW("semantics", edge_angle_deg, 0.0, 30.0);
  LINESEG_OPTION_IN("semantics", plane_tolerance, 0.0, 0.5);
  LINESEG_OPTION_IN("semantics", outline_tolerance_px, 0.0, 10.0);
  LINESEG_OPTION_IN("semantics", pixel_outline_tolerance_px, 0.0, 10.0);
  LINESEG_OPTION_IN("semantics", wall_min_vertical, 0.0, 1.0);
  LINESEG_OPTION_IN("semantics", front_floor_max_vertical, 0.0, 1.0);
  LINESEG_OPTION_IN("semantics", door_min_vertical, 0.0, 1.0);
  LINESEG_OPTION_GT("semantics", door_min_aspect, 0.0);
  LINESEG_OPTION_GT("semantics", door_max_aspect, 0.0);
  LINESEG_OPTION_RULE("semantics", door_max_aspect >= door_min_aspect,
                      "door_max_aspect >= door_min_aspect");
  LINESEG_OPTION_IN("semantics", door_min_fill, 0.0, 1.0);
  LINESEG_OPTION_IN("semantics", door_max_area_fraction, 0.0, 1.0);
  LINESEG_OPTION_GT("semantics", door_min_plane_aspect, 0.0);
  LINESEG_OPTION_GT("semantics", door_max_plane_aspect, 0.0);
  LINESEG_OPTION_RULE("semantics", door_max_plane_aspect >= door_min_plane_aspect,
                      "door_max_plane_aspect >= door_min_plane_aspect");
  LINESEG_OPTION_IN("semantics", door_min_plane_fill, 0.0, 1.0);
  LINESEG_OPTION_IN("semantics", door_min_contrast, 0.0, 442.0);
  LINESEG_OPTION_IN("semantics", door_max_below, 0.0, 1.0);
  return true;
}

namespace {

using Vec3 = Eigen::Vector3d;

// The horizon as a signed function growing downwards, and the vertical vanishing point.
struct Reference {
  Vec3 horizon;                 // s(p) = h . [x, y, 1], > 0 below
  std::optional<Vec3> vertical; // K d0 (homogeneous), nullopt: image vertical
  bool from_frame = false;
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity(), K_inv = Eigen::Matrix3d::Identity();
  std::array<Vec3, 3> directions;  // the frame's (from_frame only)
};

Reference MakeReference(int width, int height, const std::optional<ManhattanFrame>& frame) {
  Reference r;
  r.horizon = Vec3(0, 1, -0.5 * (height - 1));
  if (frame && frame->horizon) {
    Vec3 h = *frame->horizon;
    if (h.y() < 0) h = -h;
    if (h.y() >= 0.1) {
      r.horizon = h;
      r.vertical = frame->K * frame->directions[0];
      r.from_frame = true;
      r.K = frame->K;
      r.K_inv = frame->K.inverse();
      r.directions = frame->directions;
    }
  }
  (void)width;
  return r;
}

double Side(const Reference& r, const Vec2& p) {
  return r.horizon.x() * p.x() + r.horizon.y() * p.y() + r.horizon.z();
}

// Area of the part of `ring` with Side > 0 (Sutherland-Hodgman against one half-plane).
double AreaBelow(const Ring& ring, const Reference& r) {
  Ring clipped;
  const size_t n = ring.size();
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[(i + 1) % n];
    const double sa = Side(r, a), sb = Side(r, b);
    if (sa > 0) clipped.push_back(a);
    if ((sa > 0) != (sb > 0)) clipped.push_back(a + (b - a) * (sa / (sa - sb)));
  }
  return clipped.size() >= 3 ? std::abs(SignedArea(clipped)) : 0.0;
}

bool OnBorder(const Vec2& a, const Vec2& b, int width, int height) {
  constexpr double kTol = 1.0;  // px: outlines run along the rectangle [-0.5, W - 0.5]
  const double x0 = -0.5, y0 = -0.5, x1 = width - 0.5, y1 = height - 0.5;
  return (std::abs(a.x() - x0) < kTol && std::abs(b.x() - x0) < kTol) ||
         (std::abs(a.x() - x1) < kTol && std::abs(b.x() - x1) < kTol) ||
         (std::abs(a.y() - y0) < kTol && std::abs(b.y() - y0) < kTol) ||
         (std::abs(a.y() - y1) < kTol && std::abs(b.y() - y1) < kTol);
}

bool IsVertical(const Vec2& a, const Vec2& b, const Reference& r, double sin_tol) {
  const Vec2 d = (b - a).normalized();
  Vec2 u(0, 1);
  if (r.vertical) {
    const Vec2 m = 0.5 * (a + b);
    const Vec3& v = *r.vertical;
    u = Vec2(v.x() - v.z() * m.x(), v.y() - v.z() * m.y());
    if (u.norm() < 1e-12) return false;
    u.normalize();
  }
  return std::abs(d.x() * u.y() - d.y() * u.x()) < sin_tol;
}

double Clamp01(double v) { return std::max(0.0, std::min(1.0, v)); }

// Douglas-Peucker on the open chain ring[first..last] (indices mod n): keeps the vertices
// farther than `tolerance` from the chord of their sub-chain.
void SimplifyChain(const Ring& ring, size_t first, size_t last, double tolerance,
                   std::vector<bool>* keep) {
  const size_t n = ring.size();
  const Vec2& a = ring[first % n];
  const Vec2& b = ring[last % n];
  const Vec2 d = b - a;
  const double len = d.norm();
  double worst = -1;
  size_t at = first;
  for (size_t k = first + 1; k < last; ++k) {
    const Vec2 p = ring[k % n] - a;
    const double dist = len > 0 ? std::abs(d.x() * p.y() - d.y() * p.x()) / len : p.norm();
    if (dist > worst) {
      worst = dist;
      at = k;
    }
  }
  if (worst <= tolerance) return;
  (*keep)[at % n] = true;
  SimplifyChain(ring, first, at, tolerance, keep);
  SimplifyChain(ring, at, last, tolerance, keep);
}

// The ring with its pixel staircases straightened: Douglas-Peucker at `tolerance` px on
// the two chains between vertex 0 and the vertex farthest from it. An outline of a line
// method (straight edges) keeps its corners; a pixel method's outline (steps along pixel
// borders) becomes the straight boundary it traces, so that its edge directions mean the
// same as a line method's.
Ring Straightened(const Ring& ring, double tolerance) {
  const size_t n = ring.size();
  if (n < 4 || tolerance <= 0) return ring;
  size_t far = 0;
  for (size_t k = 1; k < n; ++k) {
    if ((ring[k] - ring[0]).squaredNorm() > (ring[far] - ring[0]).squaredNorm()) far = k;
  }
  std::vector<bool> keep(n, false);
  keep[0] = keep[far] = true;
  SimplifyChain(ring, 0, far, tolerance, &keep);
  SimplifyChain(ring, far, n, tolerance, &keep);
  Ring out;
  for (size_t k = 0; k < n; ++k) {
    if (keep[k]) out.push_back(ring[k]);
  }
  return out.size() >= 3 ? out : ring;
}

// The wall-plane coordinates (u along `along`, v along d0) of image point p on the plane
// n . X = 1 (n = `normal`): X = r / (n . r), r = K^-1 [p; 1]; *side = n . r. False when the
// ray is within kMinPlaneCos of parallel to the plane.
bool OnWallPlane(const Vec2& p, const Reference& r, const Vec3& normal, const Vec3& along,
                 Vec2* uv, double* side) {
  constexpr double kMinPlaneCos = 0.02;  // ~1 degree: farther than ~50 plane distances
  const Vec3 ray = r.K_inv * Vec3(p.x(), p.y(), 1.0);
  const double d = normal.dot(ray);
  if (std::abs(d) < kMinPlaneCos * ray.norm()) return false;
  const Vec3 x = ray / d;
  *uv = Vec2(x.dot(along), x.dot(r.directions[0]));
  *side = d;
  return true;
}

// The wall-plane features of a region (RegionFeatures' definition): `toward[k]` is the
// length of its non-vertical inner edges pointing at direction k's vanishing point.
void MeasureWallPlane(const MultiPolygon& region, const Reference& r, const double toward[3],
                      RegionFeatures* f) {
  if (!r.from_frame || toward[1] + toward[2] <= 0) return;
  f->wall_direction = toward[1] >= toward[2] ? 1 : 2;
  const Vec3& along = r.directions[f->wall_direction];
  const Vec3& normal = r.directions[3 - f->wall_direction];
  double min_u = 1e300, max_u = -1e300, min_v = 1e300, max_v = -1e300, area = 0;
  double first_side = 0;
  for (const Polygon& p : region) {
    Ring plane;
    for (const Vec2& q : p.outer) {
      Vec2 uv;
      double side = 0;
      if (!OnWallPlane(q, r, normal, along, &uv, &side)) return;
      if (first_side == 0) first_side = side;
      if ((side > 0) != (first_side > 0)) return;  // the ring crosses the plane's horizon
      plane.push_back(uv);
      min_u = std::min(min_u, uv.x());
      max_u = std::max(max_u, uv.x());
      min_v = std::min(min_v, uv.y());
      max_v = std::max(max_v, uv.y());
    }
    area += std::abs(SignedArea(plane));
  }
  const double w = max_u - min_u, h = max_v - min_v;
  if (w <= 0 || h <= 0) return;
  f->rectified = true;
  f->plane_aspect = h / w;
  f->plane_fill = area / (w * h);
}

// Which direction's vanishing point the edge a-b points at: 0, 1, 2 (the smallest angle,
// within sin_tol for 0; the closer of 1 and 2 otherwise), or -1 without a frame for a
// non-vertical edge.
int EdgeDirection(const Vec2& a, const Vec2& b, const Reference& r, double sin_tol) {
  if (IsVertical(a, b, r, sin_tol)) return 0;
  if (!r.from_frame) return -1;
  const Vec2 d = (b - a).normalized();
  const Vec2 m = 0.5 * (a + b);
  double best = 2;
  int at = -1;
  for (int k = 1; k <= 2; ++k) {
    const Vec3 v = r.K * r.directions[k];
    Vec2 u(v.x() - v.z() * m.x(), v.y() - v.z() * m.y());
    if (u.norm() < 1e-12) continue;
    u.normalize();
    const double sin_angle = std::abs(d.x() * u.y() - d.y() * u.x());
    if (sin_angle < best) {
      best = sin_angle;
      at = k;
    }
  }
  return at;
}

RegionFeatures Measure(const MultiPolygon& region, int width, int height, const Reference& ref,
                       const SemanticsOptions& o) {
  const double sin_tol = std::sin(o.edge_angle_deg * M_PI / 180.0);
  RegionFeatures f;
  double below = 0, vertical = 0, toward[3] = {0, 0, 0};
  double min_x = 1e300, max_x = -1e300, min_y = 1e300, max_y = -1e300;
  for (const Polygon& p : region) {
    f.area += std::abs(SignedArea(p.outer));
    below += AreaBelow(p.outer, ref);
    const Ring outline = Straightened(p.outer, o.outline_tolerance_px);
    const size_t n = outline.size();
    for (size_t i = 0; i < n; ++i) {
      const Vec2& a = outline[i];
      const Vec2& b = outline[(i + 1) % n];
      min_x = std::min(min_x, a.x());
      max_x = std::max(max_x, a.x());
      min_y = std::min(min_y, a.y());
      max_y = std::max(max_y, a.y());
      const double length = (b - a).norm();
      if (length <= 0 || OnBorder(a, b, width, height)) continue;
      f.inner_length += length;
      const int k = EdgeDirection(a, b, ref, sin_tol);
      if (k == 0) vertical += length;
      if (k > 0) toward[k] += length;
    }
  }
  if (f.area <= 0) return f;
  f.below = Clamp01(below / f.area);
  f.vertical = f.inner_length > 0 ? vertical / f.inner_length : 0;
  const double box_w = max_x - min_x, box_h = max_y - min_y;
  f.box_aspect = box_w > 0 ? box_h / box_w : 0;
  f.box_fill = box_w * box_h > 0 ? f.area / (box_w * box_h) : 0;
  f.straddles = Side(ref, Vec2(0.5 * (min_x + max_x), min_y)) < 0 &&
                Side(ref, Vec2(0.5 * (min_x + max_x), max_y)) > 0;
  f.area_fraction = f.area / (static_cast<double>(width) * height);
  f.touches_bottom = max_y >= height - 1.5;
  MeasureWallPlane(region, ref, toward, &f);
  return f;
}

// The first pass: floor, ceiling, wall or other from the horizon and the vertical edges.
RegionLabel PlaneLabel(const RegionFeatures& f, double scale, const SemanticsOptions& o) {
  RegionLabel label;
  if (f.area <= 0 || f.inner_length <= 0) {
    label.region_class = RegionClass::kOther;
    label.confidence = 0.2 * scale;
    return label;
  }
  const double flatness =
      o.wall_min_vertical > 0 ? Clamp01(1 - f.vertical / o.wall_min_vertical) : 0;
  const bool one_side = f.below >= 1 - o.plane_tolerance || f.below <= o.plane_tolerance;
  const bool floor_in_front = f.touches_bottom && f.below >= 1 - o.plane_tolerance &&
                              f.vertical <= o.front_floor_max_vertical;
  if ((f.vertical <= o.wall_min_vertical && one_side) || floor_in_front) {
    label.region_class = f.below >= 0.5 ? RegionClass::kFloor : RegionClass::kCeiling;
    label.confidence = scale * (0.5 + 0.5 * std::abs(2 * f.below - 1) * flatness);
    return label;
  }
  label.region_class = RegionClass::kWall;
  label.confidence =
      scale * (one_side ? 0.5
                        : std::max(0.5, Clamp01(f.vertical /
                                                std::max(1e-9, o.wall_min_vertical))));
  return label;
}

// The neighbour features (touches_ceiling, wall_contrast) from the first pass's labels.
void AddNeighbourFeatures(const std::vector<Region>& regions,
                          const std::vector<RegionLabel>& labels,
                          std::vector<RegionFeatures>* features) {
  std::map<int, size_t> index;
  for (size_t i = 0; i < regions.size(); ++i) index[regions[i].id] = i;
  for (size_t i = 0; i < regions.size(); ++i) {
    RegionFeatures& f = (*features)[i];
    Vec3 wall_sum = Vec3::Zero();
    double wall_area = 0;
    bool coloured = !regions[i].mean_yuv.isZero();
    for (const int id : regions[i].neighbours) {
      const auto it = index.find(id);
      if (it == index.end()) continue;
      const size_t j = it->second;
      if (labels[j].region_class == RegionClass::kCeiling) f.touches_ceiling = true;
      if (labels[j].region_class == RegionClass::kFloor) f.touches_floor = true;
      if (labels[j].region_class != RegionClass::kWall) continue;
      const double a = (*features)[j].area;
      wall_sum += a * regions[j].mean_yuv;
      wall_area += a;
      coloured = coloured || !regions[j].mean_yuv.isZero();
    }
    if (wall_area > 0 && coloured)
      f.wall_contrast = (regions[i].mean_yuv - wall_sum / wall_area).norm();
  }
}

// How far inside [lo, hi] v lies, 0 at a bound and 1 at the middle.
double Inside(double v, double lo, double hi) {
  return hi > lo ? Clamp01(1 - std::abs(2 * (v - lo) / (hi - lo) - 1)) : 0;
}

// The door test (RegionFeatures and SemanticsOptions state each part); the confidence is
// the mean of how far inside its bounds each measured quantity lies, at least 0.5.
std::optional<double> DoorConfidence(const RegionFeatures& f, const SemanticsOptions& o) {
  if (f.area <= 0 || f.vertical < o.door_min_vertical || !f.straddles ||
      f.area_fraction > o.door_max_area_fraction || f.below > o.door_max_below)
    return std::nullopt;
  double margin = 0;
  if (f.rectified) {
    if (f.plane_aspect < o.door_min_plane_aspect || f.plane_aspect > o.door_max_plane_aspect ||
        f.plane_fill < o.door_min_plane_fill)
      return std::nullopt;
    margin = Inside(f.plane_aspect, o.door_min_plane_aspect, o.door_max_plane_aspect) +
             Clamp01((f.plane_fill - o.door_min_plane_fill) / std::max(1e-9, 1 - o.door_min_plane_fill));
  } else {
    if (f.box_aspect < o.door_min_aspect || f.box_aspect > o.door_max_aspect ||
        f.box_fill < o.door_min_fill)
      return std::nullopt;
    margin = Inside(f.box_aspect, o.door_min_aspect, o.door_max_aspect) +
             Clamp01((f.box_fill - o.door_min_fill) / std::max(1e-9, 1 - o.door_min_fill));
  }
  if (!std::isnan(f.wall_contrast) && f.wall_contrast < o.door_min_contrast) return std::nullopt;
  return 0.5 + 0.25 * margin;
}

}  // namespace

std::vector<RegionFeatures> MeasureRegions(const std::vector<MultiPolygon>& regions, int width,
                                           int height,
                                           const std::optional<ManhattanFrame>& frame,
                                           const SemanticsOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  const Reference ref = MakeReference(width, height, frame);
  std::vector<RegionFeatures> out;
  out.reserve(regions.size());
  for (const MultiPolygon& r : regions) out.push_back(Measure(r, width, height, ref, options));
  return out;
}

std::vector<RegionLabel> ClassifyRegions(const std::vector<Region>& regions, int width,
                                         int height,
                                         const std::optional<ManhattanFrame>& frame,
                                         const SemanticsOptions& options,
                                         std::vector<RegionFeatures>* features_out) {
  std::vector<MultiPolygon> outlines;
  outlines.reserve(regions.size());
  for (const Region& r : regions) outlines.push_back(r.polygons);
  std::vector<RegionFeatures> features = MeasureRegions(outlines, width, height, frame, options);
  const double scale = MakeReference(width, height, frame).from_frame ? 1.0 : 0.5;
  std::vector<RegionLabel> labels;
  labels.reserve(regions.size());
  for (const RegionFeatures& f : features) labels.push_back(PlaneLabel(f, scale, options));
  AddNeighbourFeatures(regions, labels, &features);
  for (size_t i = 0; i < regions.size(); ++i) {
    if (const std::optional<double> c = DoorConfidence(features[i], options)) {
      labels[i].region_class = RegionClass::kDoor;
      labels[i].confidence = scale * std::min(1.0, *c);
    }
  }
  if (features_out) *features_out = std::move(features);
  return labels;
}

std::vector<RegionLabel> ClassifyRegions(const std::vector<MultiPolygon>& outlines, int width,
                                         int height,
                                         const std::optional<ManhattanFrame>& frame,
                                         const SemanticsOptions& options) {
  std::vector<Region> regions(outlines.size());
  for (size_t i = 0; i < outlines.size(); ++i) {
    regions[i].id = static_cast<int>(i);
    regions[i].polygons = outlines[i];
  }
  return ClassifyRegions(regions, width, height, frame, options);
}

}  // namespace lineseg
