#pragma once
// Plain geometric types shared by every component.
//
// Conventions (one place, used everywhere):
//  * Pixel coordinates: origin at the top-left image corner, x to the right, y down,
//    pixel centres at integer coordinates. Pixel (i, j) covers [i-0.5, i+0.5]x[j-0.5, j+0.5],
//    so the full image of size W x H is the rectangle [-0.5, W-0.5] x [-0.5, H-0.5].
//  * Rings are stored open (the first point is not repeated at the end).
//  * Orientation: the signed area of a ring is the shoelace sum
//        A = 1/2 * sum_i (x_i * y_{i+1} - x_{i+1} * y_i)
//    evaluated in pixel coordinates. Outer rings have A > 0 and holes A < 0. (With y down
//    an outer ring with A > 0 runs clockwise as seen on screen; it is counter-clockwise in
//    the mathematical, y-up sense of the same formula.)
//  * A MultiPolygon is a list of polygons, each an outer ring plus holes, as in GeoJSON.

#include <Eigen/Core>
#include <vector>

namespace lineseg {

using Vec2 = Eigen::Vector2d;

struct LineSegment {
  Vec2 p0 = Vec2::Zero();
  Vec2 p1 = Vec2::Zero();

  double Length() const { return (p1 - p0).norm(); }
  // Direction angle in [0, pi): segments are undirected.
  double AngleRad() const;
};

using Ring = std::vector<Vec2>;

struct Polygon {
  Ring outer;
  std::vector<Ring> holes;
};

using MultiPolygon = std::vector<Polygon>;

// Signed shoelace area (see the convention above).
double SignedArea(const Ring& ring);
// Area of the polygon: |outer| - sum |holes|.
double Area(const Polygon& polygon);
double Area(const MultiPolygon& multi_polygon);

// The axis-aligned rectangle covered by a W x H image in pixel coordinates,
// as an outer ring with positive signed area.
Ring ImageRectangle(int width, int height);

// Smallest angle between two undirected directions, in [0, pi/2].
double AngleBetweenRad(double a_rad, double b_rad);

// Euclidean distance from point p to the closed segment s.
double DistancePointToSegment(const Vec2& p, const LineSegment& s);

}  // namespace lineseg
