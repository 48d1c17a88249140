#include "segmenter/arrangement/validate.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "core/disjoint_sets.h"
#include "segmenter/arrangement/arrangement_steps.h"
#include "segmenter/arrangement/snap_round.h"

namespace lineseg {
namespace {

bool Fail(std::string* error, const std::string& message) {
  if (error) *error = message;
  return false;
}

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

std::string Point(const Vec2& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

// Check 1: the links of every half-edge and every vertex's incident half-edge.
bool CheckLinks(const Arrangement& a, std::string* error) {
  const int n = a.NumHalfEdges();
  if (n % 2 != 0) return Fail(error, "odd number of half-edges");
  auto valid_h = [&](HalfEdgeId h) { return h.value >= 0 && h.value < n; };
  for (int i = 0; i < n; ++i) {
    const HalfEdgeId h(i);
    const HalfEdge& he = a.half_edge(h);
    auto fail = [&](const char* what) {
      return Fail(error, "half-edge " + std::to_string(i) + ": " + what);
    };
    if (!valid_h(he.twin) || he.twin == h || a.half_edge(he.twin).twin != h) {
      return fail("twin(twin(h)) != h");
    }
    if (!he.origin.IsValid() || he.origin.value >= a.NumVertices()) {
      return fail("invalid origin");
    }
    if (!valid_h(he.next) || !valid_h(he.prev)) return fail("next/prev unset");
    if (a.Prev(he.next) != h || a.Next(he.prev) != h) {
      return fail("prev(next(h)) != h or next(prev(h)) != h");
    }
    if (a.Origin(he.next) != a.Dest(h)) return fail("origin(next) != dest");
    if (a.Origin(h) == a.Dest(h) || (a.OriginPosition(h) - a.DestPosition(h)).norm() == 0.0) {
      return fail("zero-length edge");
    }
    if (!he.face.IsValid() || he.face.value >= a.NumFaces()) {
      return fail("no face");
    }
    if (a.Face(he.next) != he.face) return fail("face(next(h)) != face(h)");
  }
  for (int v = 0; v < a.NumVertices(); ++v) {
    const HalfEdgeId inc = a.vertex(VertexId(v)).incident;
    if (!valid_h(inc) || a.Origin(inc) != VertexId(v)) {
      return Fail(error, "vertex " + std::to_string(v) + ": incident half-edge does not leave it");
    }
  }
  return true;
}

// Check 2: no two vertices at the same position (sorted by (x, y, id), neighbours compared).
bool CheckUniquePositions(const Arrangement& a, std::string* error) {
  struct Entry {
    double x, y;
    int v;
    bool operator<(const Entry& o) const {
      return x < o.x || (x == o.x && (y < o.y || (y == o.y && v < o.v)));
    }
  };
  std::vector<Entry> sorted(a.NumVertices());
  for (int v = 0; v < a.NumVertices(); ++v) {
    const Vec2& p = a.vertex(VertexId(v)).position;
    sorted[v] = {p.x(), p.y(), v};
  }
  std::sort(sorted.begin(), sorted.end());
  for (size_t k = 1; k < sorted.size(); ++k) {
    if (sorted[k - 1].x == sorted[k].x && sorted[k - 1].y == sorted[k].y) {
      return Fail(error, "vertices " + std::to_string(sorted[k - 1].v) + " and " +
                             std::to_string(sorted[k].v) + " at the same position " +
                             Point(a.vertex(VertexId(sorted[k].v)).position));
    }
  }
  return true;
}

// Check 3: around each vertex v, g -> next(twin(g)) visits every half-edge leaving v and
// turns clockwise through exactly one full turn. In counter-clockwise order from +x
// (AngleLess, exact on the snap-rounded grid) the sequence strictly decreases except for
// exactly one step up (the wrap through the +x axis); a degree-1 vertex has nothing to order.
bool CheckVertexOrder(const Arrangement& a, std::string* error) {
  using arrangement_steps::AngleLess;
  const int n = a.NumHalfEdges();
  std::vector<int> degree(a.NumVertices(), 0);
  std::vector<Vec2> direction(n);
  for (int h = 0; h < n; ++h) {
    const HalfEdgeId g(h);
    ++degree[a.Origin(g).value];
    direction[h] = a.DestPosition(g) - a.OriginPosition(g);
  }
  for (int v = 0; v < a.NumVertices(); ++v) {
    auto fail = [&](const std::string& what) {
      return Fail(error, "vertex " + std::to_string(v) + " at " +
                             Point(a.vertex(VertexId(v)).position) + ": " + what);
    };
    if (degree[v] < 2) continue;
    const HalfEdgeId first = a.vertex(VertexId(v)).incident;
    HalfEdgeId g = first;
    int visited = 0, steps_up = 0;
    do {
      const HalfEdgeId following = a.Next(Arrangement::Twin(g));
      const Vec2& from = direction[g.value];
      const Vec2& to = direction[following.value];
      const bool up = AngleLess(from, to);
      if (!up && !AngleLess(to, from)) return fail("two half-edges leave it in the same direction");
      steps_up += up;
      g = following;
      if (++visited > degree[v]) break;
    } while (g != first);
    if (visited != degree[v]) {
      return fail("next(twin(g)) visits " + std::to_string(visited) + " of its " +
                  std::to_string(degree[v]) + " half-edges");
    }
    if (steps_up != 1) {
      return fail("its half-edges are not in clockwise order (" + std::to_string(steps_up) +
                  " turns)");
    }
  }
  return true;
}

// Check 4a: V - E + F = 2 for every connected component, F = its cycles of next.
bool CheckEulerPerComponent(const Arrangement& a, std::string* error) {
  const int nv = a.NumVertices(), n = a.NumHalfEdges();
  DisjointSets components(nv);
  for (int h = 0; h < n; h += 2) components.Unite(a.Origin(HalfEdgeId(h)).value,
                                                  a.Dest(HalfEdgeId(h)).value);
  // euler[root] accumulates V - E + F of the component.
  std::vector<int> euler(nv, 0);
  for (int v = 0; v < nv; ++v) ++euler[components.Find(v)];
  for (int h = 0; h < n; h += 2) --euler[components.Find(a.Origin(HalfEdgeId(h)).value)];
  std::vector<char> on_cycle(n, 0);
  for (int start = 0; start < n; ++start) {
    if (on_cycle[start]) continue;
    ++euler[components.Find(a.Origin(HalfEdgeId(start)).value)];
    HalfEdgeId h(start);
    for (int steps = 0; steps < n && !on_cycle[h.value]; ++steps) {
      on_cycle[h.value] = 1;
      h = a.Next(h);
    }
  }
  for (int v = 0; v < nv; ++v) {
    if (components.Find(v) != v || euler[v] == 2) continue;
    return Fail(error, "the component of vertex " + std::to_string(v) + " has V - E + F = " +
                           std::to_string(euler[v]) +
                           ", not 2: it is not planar (edges cross without a shared vertex)");
  }
  return true;
}

// True when x, on the line through p and q, lies within the segment's bounding box.
bool WithinBox(const Vec2& p, const Vec2& q, const Vec2& x) {
  return std::min(p.x(), q.x()) <= x.x() && x.x() <= std::max(p.x(), q.x()) &&
         std::min(p.y(), q.y()) <= x.y() && x.y() <= std::max(p.y(), q.y());
}

// True when the closed segments pq and rs have a point in common (a proper crossing, an end
// on the other segment, or a collinear overlap).
bool SegmentsMeet(const Vec2& p, const Vec2& q, const Vec2& r, const Vec2& s) {
  const double o1 = Cross(q - p, r - p), o2 = Cross(q - p, s - p);
  const double o3 = Cross(s - r, p - r), o4 = Cross(s - r, q - r);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) {
    return true;
  }
  return (o1 == 0 && WithinBox(p, q, r)) || (o2 == 0 && WithinBox(p, q, s)) ||
         (o3 == 0 && WithinBox(r, s, p)) || (o4 == 0 && WithinBox(r, s, q));
}

// The closed bounding box of a segment.
struct Box {
  double x0, y0, x1, y1;
};

Box BoxOf(const Vec2& p, const Vec2& q) {
  return {std::min(p.x(), q.x()), std::min(p.y(), q.y()), std::max(p.x(), q.x()),
          std::max(p.y(), q.y())};
}

bool BoxesMeet(const Box& a, const Box& b) {
  return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

// Check 4b: no two edges without a shared vertex meet; candidates are the pairs of edges
// sharing a cell of a SegmentGrid.
bool CheckNoEdgesMeet(const Arrangement& a, std::string* error) {
  const int num_edges = a.NumEdges();
  std::vector<std::pair<Vec2, Vec2>> segments;
  segments.reserve(num_edges);
  for (int e = 0; e < num_edges; ++e) {
    segments.emplace_back(a.OriginPosition(HalfEdgeId(2 * e)), a.DestPosition(HalfEdgeId(2 * e)));
  }
  const arrangement_steps::SegmentGrid grid =
      arrangement_steps::MakeSegmentGrid(segments, a.width(), a.height());
  std::vector<Box> box;
  box.reserve(num_edges);
  for (const auto& [p, q] : segments) box.push_back(BoxOf(p, q));
  for (int c = 0; c < grid.NumCells(); ++c) {
    for (int x = grid.offset[c]; x < grid.offset[c + 1]; ++x) {
      const int e = grid.data[x];
      const VertexId ea = a.Origin(HalfEdgeId(2 * e)), eb = a.Dest(HalfEdgeId(2 * e));
      for (int y = x + 1; y < grid.offset[c + 1]; ++y) {
        const int f = grid.data[y];
        // Closed segments meet only where their boxes do (the cheaper test first).
        if (f == e || !BoxesMeet(box[e], box[f])) continue;
        const VertexId fa = a.Origin(HalfEdgeId(2 * f)), fb = a.Dest(HalfEdgeId(2 * f));
        if (ea == fa || ea == fb || eb == fa || eb == fb) continue;
        if (!SegmentsMeet(segments[e].first, segments[e].second, segments[f].first,
                          segments[f].second)) {
          continue;
        }
        return Fail(error, "edges " + std::to_string(e) + " " + Point(segments[e].first) + "-" +
                               Point(segments[e].second) + " and " + std::to_string(f) + " " +
                               Point(segments[f].first) + "-" + Point(segments[f].second) +
                               " meet without a shared vertex");
      }
    }
  }
  return true;
}

// Distance [px] by which ring[k] lies on the reflex side of the chord of its neighbours
// (0 for a left turn or straight on).
double ReflexDistance(const Ring& ring, size_t k) {
  const size_t m = ring.size();
  const Vec2& p = ring[(k + m - 1) % m];
  const Vec2& q = ring[k];
  const Vec2& r = ring[(k + 1) % m];
  const Vec2 pr = r - p;
  const double cross = (q - p).x() * (r - q).y() - (q - p).y() * (r - q).x();
  if (cross >= 0.0) return 0.0;  // a left (convex, positive) turn or straight
  const double len = pr.norm();
  return len > 0 ? std::abs(pr.x() * (q - p).y() - pr.y() * (q - p).x()) / len : (q - p).norm();
}

// Check 5: the face cycles, their areas and convexity, one unbounded face.
bool CheckFaces(const Arrangement& a, const ValidateOptions& options, std::string* error) {
  std::ostringstream e;
  const int n = a.NumHalfEdges();
  auto valid_h = [&](HalfEdgeId h) { return h.value >= 0 && h.value < n; };
  const double image_area = static_cast<double>(a.width()) * a.height();
  const double area_tol = options.area_relative_tolerance * image_area;
  int cycle_total = 0, num_unbounded = 0;
  double bounded_sum = 0.0;
  Ring ring;
  for (int fi = 0; fi < a.NumFaces(); ++fi) {
    const FaceId f(fi);
    const ArrangementFace& face = a.face(f);
    auto fail = [&](const std::string& what) {
      return Fail(error, "face " + std::to_string(fi) + ": " + what);
    };
    if (!valid_h(face.outer)) return fail("no boundary half-edge");
    ring.clear();
    HalfEdgeId h = face.outer;
    do {
      if (a.Face(h) != f) return fail("cycle half-edge has another face");
      ring.push_back(a.OriginPosition(h));
      h = a.Next(h);
      if (static_cast<int>(ring.size()) > n) return fail("cycle not closed");
    } while (h != face.outer);
    cycle_total += static_cast<int>(ring.size());
    const double area = SignedArea(ring);
    if (!face.bounded) {
      ++num_unbounded;
      if (std::abs(area + image_area) > area_tol) {
        e << "unbounded face area " << area << " != -" << image_area;
        return fail(e.str());
      }
      continue;
    }
    if (!(area > 0.0)) {
      e << "bounded face with area " << area << " <= 0";
      return fail(e.str());
    }
    bounded_sum += area;
    for (size_t k = 0; k < ring.size(); ++k) {
      const double dist = ReflexDistance(ring, k);
      if (dist > options.convexity_tolerance_px) {
        e << "not convex at vertex (" << ring[k].x() << ", " << ring[k].y() << "): " << dist
          << " px on the reflex side";
        return fail(e.str());
      }
    }
  }
  if (cycle_total != n) {
    return Fail(error, "face cycles hold " + std::to_string(cycle_total) + " half-edges, not " +
                           std::to_string(n));
  }
  if (num_unbounded != 1 || !a.OuterFace().IsValid() || a.face(a.OuterFace()).bounded) {
    return Fail(error, std::to_string(num_unbounded) + " unbounded faces, expected 1");
  }
  if (std::abs(bounded_sum - image_area) > area_tol) {
    e.str("");
    e << "bounded face areas sum to " << bounded_sum << ", image area " << image_area;
    return Fail(error, e.str());
  }
  return true;
}

}  // namespace

bool Validate(const Arrangement& a, std::string* error, const ValidateOptions& options) {
  if (!CheckLinks(a, error)) return false;
  if (options.check_unique_positions && !CheckUniquePositions(a, error)) return false;
  if (options.check_vertex_order && !CheckVertexOrder(a, error)) return false;
  if (options.check_planarity &&
      !(CheckEulerPerComponent(a, error) && CheckNoEdgesMeet(a, error))) {
    return false;
  }
  return CheckFaces(a, options, error);
}

}  // namespace lineseg
