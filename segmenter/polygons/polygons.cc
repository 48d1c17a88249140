#include "segmenter/polygons/polygons.h"

#include <cmath>
#include <sstream>

namespace lineseg {

std::vector<ConvexPolygon> BuildFaces(Arrangement* arrangement) {
  arrangement->ClearFaces();
  const int n = arrangement->NumHalfEdges();
  // The walk: half-edges were created line by line, so iterating ids follows the lines.
  std::vector<char> used(n, 0);
  struct Cycle {
    HalfEdgeId start;
    double area;
    Ring ring;
  };
  std::vector<Cycle> bounded, unbounded;
  for (int start = 0; start < n; ++start) {
    if (used[start]) continue;
    Cycle cycle{HalfEdgeId(start), 0.0, {}};
    HalfEdgeId h(start);
    // A cycle can never be longer than the number of half-edges; the bound guards the walk
    // on a corrupted structure (the validator then reports it).
    for (int steps = 0; steps < n && !used[h.value]; ++steps) {
      used[h.value] = 1;
      cycle.ring.push_back(arrangement->OriginPosition(h));
      h = arrangement->Next(h);
      if (!h.IsValid()) break;
    }
    cycle.area = SignedArea(cycle.ring);
    (cycle.area > 0 ? bounded : unbounded).push_back(std::move(cycle));
  }
  std::vector<ConvexPolygon> polygons;
  polygons.reserve(bounded.size());
  auto assign = [&](const Cycle& c, bool is_bounded) {
    const FaceId f = arrangement->AddFace(c.start, is_bounded, c.area);
    HalfEdgeId h = c.start;
    for (size_t k = 0; k < c.ring.size(); ++k) {
      arrangement->SetFace(h, f);
      h = arrangement->Next(h);
    }
    return f;
  };
  for (Cycle& c : bounded) {
    const FaceId f = assign(c, true);
    polygons.push_back({f, std::move(c.ring), c.area});
  }
  for (const Cycle& c : unbounded) assign(c, false);
  return polygons;
}

namespace {

bool Fail(std::string* error, const std::string& message) {
  if (error) *error = message;
  return false;
}

}  // namespace

bool Validate(const Arrangement& a, std::string* error, const ValidateOptions& options) {
  std::ostringstream e;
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
    const size_t m = ring.size();
    for (size_t k = 0; k < m; ++k) {
      const Vec2& p = ring[(k + m - 1) % m];
      const Vec2& q = ring[k];
      const Vec2& r = ring[(k + 1) % m];
      const Vec2 pr = r - p;
      const double cross = (q - p).x() * (r - q).y() - (q - p).y() * (r - q).x();
      if (cross >= 0.0) continue;  // a left (convex, positive) turn or straight
      // Reflex: distance of q from the chord p-r.
      const double len = pr.norm();
      const double dist =
          len > 0 ? std::abs(pr.x() * (q - p).y() - pr.y() * (q - p).x()) / len : (q - p).norm();
      if (dist > options.convexity_tolerance_px) {
        e << "not convex at vertex (" << q.x() << ", " << q.y() << "): " << dist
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

}  // namespace lineseg
