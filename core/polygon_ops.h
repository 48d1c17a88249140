#pragma once
// Exact boolean operations on MultiPolygons (Clipper 1, Angus Johnson, from Debian's
// libpolyclipping-dev) and rasterization of MultiPolygons into label images.
//
// Clipper works on integers: coordinates are scaled by kClipperScale and rounded, so
// results are exact up to 1/kClipperScale px (1/1024 px: far below any tolerance we use,
// and 2^10 * 1e6 px stays far inside Clipper's 2^62 range).

#include <limits>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace lineseg {

constexpr double kClipperScale = 1024.0;

MultiPolygon Union(const MultiPolygon& a, const MultiPolygon& b);
MultiPolygon Union(const std::vector<MultiPolygon>& parts);
MultiPolygon Intersection(const MultiPolygon& a, const MultiPolygon& b);
MultiPolygon Difference(const MultiPolygon& a, const MultiPolygon& b);
// Normalizes an arbitrary set of rings (any orientation, nonzero fill rule) into a
// MultiPolygon with the orientation convention of core/geometry.h.
MultiPolygon FromRings(const std::vector<Ring>& rings);

// Parts of the open polyline segments inside (keep_inside=true) or outside the region.
std::vector<LineSegment> ClipSegments(const std::vector<LineSegment>& segments,
                                      const MultiPolygon& region, bool keep_inside);

// Axis-aligned bounding box of the outer rings, to skip Clipper calls between shapes that
// cannot meet. The box of an empty MultiPolygon is empty (x0 > x1) and overlaps nothing.
struct BoundingBox {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
  double x1 = -x0, y1 = -x0;
  // Closed boxes: touching counts as overlapping.
  bool Overlaps(const BoundingBox& b) const {
    return x0 <= b.x1 && b.x0 <= x1 && y0 <= b.y1 && b.y0 <= y1;
  }
};
BoundingBox BoundsOf(const MultiPolygon& multi_polygon);

// What makes `ring` unusable as a polygon boundary, or "" when it is well formed: fewer than
// 3 distinct points, two of its edges crossing (a proper crossing; touching at a vertex is
// allowed, as Clipper's own output may), or zero area.
std::string RingProblem(const Ring& ring);

// Intersection-over-union of two MultiPolygons; 0 when both are empty.
double IoU(const MultiPolygon& a, const MultiPolygon& b);

// Fills `label` into `image` (CV_16U or CV_32S) at every pixel whose centre lies inside
// the MultiPolygon (holes excluded). A centre exactly on an edge follows the half-open
// rule of GL rasterization: it belongs to the polygon on its right / below.
void RasterizeMultiPolygon(const MultiPolygon& mp, int label, cv::Mat* image);

}  // namespace lineseg
