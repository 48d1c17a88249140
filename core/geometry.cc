#include "core/geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lineseg {

double LineSegment::AngleRad() const {
  double a = std::atan2(p1.y() - p0.y(), p1.x() - p0.x());
  if (a < 0) a += std::numbers::pi;
  if (a >= std::numbers::pi) a -= std::numbers::pi;
  return a;
}

double SignedArea(const Ring& ring) {
  const size_t n = ring.size();
  if (n < 3) return 0.0;
  double twice_area = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[(i + 1) % n];
    twice_area += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice_area;
}

double Area(const Polygon& polygon) {
  double area = std::abs(SignedArea(polygon.outer));
  for (const Ring& hole : polygon.holes) area -= std::abs(SignedArea(hole));
  return area;
}

double Area(const MultiPolygon& multi_polygon) {
  double area = 0.0;
  for (const Polygon& p : multi_polygon) area += Area(p);
  return area;
}

Ring ImageRectangle(int width, int height) {
  const double x0 = -0.5, y0 = -0.5, x1 = width - 0.5, y1 = height - 0.5;
  // Positive shoelace area in y-down pixel coordinates.
  return {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
}

double AngleBetweenRad(double a_rad, double b_rad) {
  double d = std::fmod(std::abs(a_rad - b_rad), std::numbers::pi);
  return std::min(d, std::numbers::pi - d);
}

double DistancePointToSegment(const Vec2& p, const LineSegment& s) {
  const Vec2 d = s.p1 - s.p0;
  const double len2 = d.squaredNorm();
  if (len2 == 0.0) return (p - s.p0).norm();
  const double t = std::clamp((p - s.p0).dot(d) / len2, 0.0, 1.0);
  return (p - (s.p0 + t * d)).norm();
}

}  // namespace lineseg
