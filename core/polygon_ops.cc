#include "core/polygon_ops.h"

#include <polyclipping/clipper.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace lineseg {
namespace {

namespace cl = ClipperLib;

cl::IntPoint ToInt(const Vec2& p) {
  return cl::IntPoint(static_cast<cl::cInt>(std::llround(p.x() * kClipperScale)),
                      static_cast<cl::cInt>(std::llround(p.y() * kClipperScale)));
}

Vec2 ToVec(const cl::IntPoint& p) { return Vec2(p.X / kClipperScale, p.Y / kClipperScale); }

cl::Path ToPath(const Ring& ring) {
  cl::Path path;
  path.reserve(ring.size());
  for (const Vec2& p : ring) path.push_back(ToInt(p));
  return path;
}

Ring ToRing(const cl::Path& path) {
  Ring ring;
  ring.reserve(path.size());
  for (const cl::IntPoint& p : path) ring.push_back(ToVec(p));
  return ring;
}

cl::Paths ToPaths(const MultiPolygon& mp) {
  cl::Paths paths;
  for (const Polygon& poly : mp) {
    // Force outer rings positive and holes negative in Clipper's orientation, so the
    // nonzero fill rule reproduces the MultiPolygon whatever the caller's orientation.
    cl::Path outer = ToPath(poly.outer);
    if (!cl::Orientation(outer)) cl::ReversePath(outer);
    paths.push_back(std::move(outer));
    for (const Ring& hole : poly.holes) {
      cl::Path h = ToPath(hole);
      if (cl::Orientation(h)) cl::ReversePath(h);
      paths.push_back(std::move(h));
    }
  }
  return paths;
}

// Clipper's Orientation() is true when the shoelace area of the integer path is positive,
// which matches our convention for outer rings (core/geometry.h).
void AddOuter(const cl::PolyNode* node, MultiPolygon* out);

void AddHoleChildren(const cl::PolyNode* hole_node, MultiPolygon* out) {
  for (const cl::PolyNode* child : hole_node->Childs) AddOuter(child, out);
}

void AddOuter(const cl::PolyNode* node, MultiPolygon* out) {
  Polygon poly;
  poly.outer = ToRing(node->Contour);
  if (SignedArea(poly.outer) < 0) std::reverse(poly.outer.begin(), poly.outer.end());
  for (const cl::PolyNode* hole : node->Childs) {
    Ring h = ToRing(hole->Contour);
    if (SignedArea(h) > 0) std::reverse(h.begin(), h.end());
    poly.holes.push_back(std::move(h));
  }
  out->push_back(std::move(poly));
  for (const cl::PolyNode* hole : node->Childs) AddHoleChildren(hole, out);
}

MultiPolygon FromTree(const cl::PolyTree& tree) {
  MultiPolygon out;
  for (const cl::PolyNode* node : tree.Childs) AddOuter(node, &out);
  return out;
}

MultiPolygon Execute(cl::ClipType type, const cl::Paths& subject, const cl::Paths& clip) {
  cl::Clipper clipper;
  clipper.AddPaths(subject, cl::ptSubject, true);
  if (!clip.empty()) clipper.AddPaths(clip, cl::ptClip, true);
  cl::PolyTree tree;
  clipper.Execute(type, tree, cl::pftNonZero, cl::pftNonZero);
  return FromTree(tree);
}

}  // namespace

MultiPolygon Union(const MultiPolygon& a, const MultiPolygon& b) {
  return Execute(cl::ctUnion, ToPaths(a), ToPaths(b));
}

MultiPolygon Union(const std::vector<MultiPolygon>& parts) {
  cl::Paths all;
  for (const MultiPolygon& p : parts) {
    cl::Paths paths = ToPaths(p);
    all.insert(all.end(), paths.begin(), paths.end());
  }
  return Execute(cl::ctUnion, all, {});
}

MultiPolygon Intersection(const MultiPolygon& a, const MultiPolygon& b) {
  return Execute(cl::ctIntersection, ToPaths(a), ToPaths(b));
}

MultiPolygon Difference(const MultiPolygon& a, const MultiPolygon& b) {
  return Execute(cl::ctDifference, ToPaths(a), ToPaths(b));
}

MultiPolygon FromRings(const std::vector<Ring>& rings) {
  cl::Paths paths;
  for (const Ring& r : rings) paths.push_back(ToPath(r));
  return Execute(cl::ctUnion, paths, {});
}

std::vector<LineSegment> ClipSegments(const std::vector<LineSegment>& segments,
                                      const MultiPolygon& region, bool keep_inside) {
  cl::Clipper clipper;
  for (const LineSegment& s : segments) {
    cl::Path path{ToInt(s.p0), ToInt(s.p1)};
    if (path[0] == path[1]) continue;
    clipper.AddPath(path, cl::ptSubject, false);
  }
  const cl::Paths clip = ToPaths(region);
  if (!clip.empty()) clipper.AddPaths(clip, cl::ptClip, true);
  cl::PolyTree tree;
  clipper.Execute(keep_inside ? cl::ctIntersection : cl::ctDifference, tree, cl::pftNonZero,
                  cl::pftNonZero);
  cl::Paths open;
  cl::OpenPathsFromPolyTree(tree, open);
  std::vector<LineSegment> out;
  for (const cl::Path& path : open) {
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      out.push_back({ToVec(path[i]), ToVec(path[i + 1])});
    }
  }
  return out;
}

BoundingBox BoundsOf(const MultiPolygon& multi_polygon) {
  BoundingBox b;
  for (const Polygon& p : multi_polygon) {
    for (const Vec2& v : p.outer) {
      b.x0 = std::min(b.x0, v.x());
      b.y0 = std::min(b.y0, v.y());
      b.x1 = std::max(b.x1, v.x());
      b.y1 = std::max(b.y1, v.y());
    }
  }
  return b;
}

double IoU(const MultiPolygon& a, const MultiPolygon& b) {
  const double inter = Area(Intersection(a, b));
  const double uni = Area(a) + Area(b) - inter;
  return uni > 0.0 ? inter / uni : 0.0;
}

namespace {
// Sign of the cross product (b - a) x (c - a): +1, -1 or 0.
int Orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double v = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  return (v > 0) - (v < 0);
}
}  // namespace

std::string RingProblem(const Ring& ring) {
  const size_t n = ring.size();
  size_t distinct = 0;
  for (size_t i = 0; i < n; ++i) distinct += ring[i] != ring[(i + 1) % n];
  if (distinct < 3) return "fewer than 3 distinct points";
  for (size_t i = 0; i < n; ++i) {
    const Vec2 &a = ring[i], &b = ring[(i + 1) % n];
    for (size_t k = i + 2; k < n; ++k) {
      if (i == 0 && k == n - 1) continue;  // adjacent through the closing edge
      const Vec2 &c = ring[k], &d = ring[(k + 1) % n];
      if (Orientation(a, b, c) * Orientation(a, b, d) < 0 &&
          Orientation(c, d, a) * Orientation(c, d, b) < 0) {
        return "edges " + std::to_string(i) + " and " + std::to_string(k) + " cross";
      }
    }
  }
  if (SignedArea(ring) == 0.0) return "zero area (its points are collinear)";
  return "";
}

}  // namespace lineseg
