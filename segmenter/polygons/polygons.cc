#include "segmenter/polygons/polygons.h"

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

}  // namespace lineseg
