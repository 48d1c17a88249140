#include "segmenter/semantics/semantics.h"

#include <algorithm>
#include <cmath>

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
  LINESEG_OPTION_IN("semantics", door_min_vertical, 0.0, 1.0);
  LINESEG_OPTION_GT("semantics", door_min_aspect, 0.0);
  LINESEG_OPTION_GT("semantics", door_max_aspect, 0.0);
  LINESEG_OPTION_RULE("semantics", door_max_aspect >= door_min_aspect,
                      "door_max_aspect >= door_min_aspect");
  LINESEG_OPTION_IN("semantics", door_min_fill, 0.0, 1.0);
  LINESEG_OPTION_IN("semantics", door_max_area_fraction, 0.0, 1.0);
  return true;
}

namespace {

using Vec3 = Eigen::Vector3d;

// The horizon as a signed function growing downwards, and the vertical vanishing point.
struct Reference {
  Vec3 horizon;                 // s(p) = h . [x, y, 1], > 0 below
  std::optional<Vec3> vertical; // K d0 (homogeneous), nullopt: image vertical
  bool from_frame = false;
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

RegionLabel Classify(const MultiPolygon& region, int width, int height, const Reference& ref,
                     const SemanticsOptions& o) {
  const double sin_tol = std::sin(o.edge_angle_deg * M_PI / 180.0);
  double area = 0, below = 0, inner = 0, vertical = 0;
  double min_x = 1e300, max_x = -1e300, min_y = 1e300, max_y = -1e300;
  for (const Polygon& p : region) {
    area += std::abs(SignedArea(p.outer));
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
      inner += length;
      if (IsVertical(a, b, ref, sin_tol)) vertical += length;
    }
  }
  RegionLabel label;
  const double scale = ref.from_frame ? 1.0 : 0.5;
  if (area <= 0 || inner <= 0) {
    label.region_class = RegionClass::kOther;
    label.confidence = 0.2 * scale;
    return label;
  }
  const double below_fraction = Clamp01(below / area);
  const double vertical_fraction = vertical / inner;
  const double box_w = max_x - min_x, box_h = max_y - min_y;
  const double aspect = box_w > 0 ? box_h / box_w : 0;
  const double fill = box_w * box_h > 0 ? area / (box_w * box_h) : 0;
  const bool straddles = Side(ref, Vec2(0.5 * (min_x + max_x), min_y)) < 0 &&
                         Side(ref, Vec2(0.5 * (min_x + max_x), max_y)) > 0;
  if (vertical_fraction >= o.door_min_vertical && aspect >= o.door_min_aspect &&
      aspect <= o.door_max_aspect && fill >= o.door_min_fill && straddles &&
      area <= o.door_max_area_fraction * width * height) {
    label.region_class = RegionClass::kDoor;
    const double margin = Clamp01((vertical_fraction - o.door_min_vertical) /
                                  std::max(1e-9, 1 - o.door_min_vertical)) *
                          Clamp01((fill - o.door_min_fill) / std::max(1e-9, 1 - o.door_min_fill));
    label.confidence = scale * (0.5 + 0.5 * margin);
    return label;
  }
  const double flatness =
      o.wall_min_vertical > 0 ? Clamp01(1 - vertical_fraction / o.wall_min_vertical) : 0;
  if (vertical_fraction <= o.wall_min_vertical) {
    if (below_fraction >= 1 - o.plane_tolerance || below_fraction <= o.plane_tolerance) {
      label.region_class =
          below_fraction >= 0.5 ? RegionClass::kFloor : RegionClass::kCeiling;
      label.confidence = scale * (0.5 + 0.5 * std::abs(2 * below_fraction - 1) * flatness);
      return label;
    }
  }
  label.region_class = RegionClass::kWall;
  const bool one_side = below_fraction >= 1 - o.plane_tolerance ||
                        below_fraction <= o.plane_tolerance;
  label.confidence =
      scale * (one_side ? 0.5
                        : std::max(0.5, Clamp01(vertical_fraction /
                                                std::max(1e-9, o.wall_min_vertical))));
  return label;
}

}  // namespace

std::vector<RegionLabel> ClassifyRegions(const std::vector<MultiPolygon>& regions, int width,
                                         int height,
                                         const std::optional<ManhattanFrame>& frame,
                                         const SemanticsOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw Error(error);
  const Reference ref = MakeReference(width, height, frame);
  std::vector<RegionLabel> out;
  out.reserve(regions.size());
  for (const MultiPolygon& r : regions) out.push_back(Classify(r, width, height, ref, options));
  return out;
}

}  // namespace lineseg
