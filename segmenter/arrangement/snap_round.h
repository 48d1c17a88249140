#pragma once
// Step 6 of BuildArrangement (arrangement_steps.h): snap rounding of the edges to a fine grid,
// which makes the partition planar by construction.
//
// Why. The vertices of steps 3-4 are snapped clusters of crossings that sit up to the snap
// distance off their lines, so in knots of nearly concurrent lines two edges between such
// vertices can cross without a shared vertex (V - E + F < 2 on most York Urban photographs
// before this step; faces overlapping by pixels).
//
// What. Snap rounding (J. D. Hobby, "Practical segment intersection with finite precision
// output", Computational Geometry 13(4), 1999; L. Guibas and D. Marimont, "Rounding
// arrangements dynamically", IJCGA 8(2), 1998): on the grid of spacing u = 2^-bits px,
//   1. every vertex is rounded to its nearest grid point (vertices rounding to one point
//      become one vertex, an edge whose ends do becomes nothing);
//   2. every proper crossing of two of the rounded edges (exact integer predicates) makes
//      the grid point nearest to it a HOT pixel, as do the rounded vertices;
//   3. every edge is replaced by the polyline through the centres of the hot pixels whose
//      closed u x u square it meets, in order along the edge.
// The resulting fragments (between consecutive centres) pairwise either coincide (kept once)
// or meet only at a shared end: the graph is planar, and every point moves by at most
// u / sqrt(2) (Hobby, Lemma 1). With the grid chosen by SnapGridBits every coordinate is an
// integer multiple of u below 2^25 u in magnitude, so the predicates are exact in 64-bit
// integers and stay exact in double (products < 2^51) in the validator and LinkTurnRight.
//
// Cost. Candidate pairs share a cell of a 4 px grid (like SegmentGrid): O(total edge length
// / 4 px + pairs per cell + edge-hot-pixel pairs per cell).

#include <cstdint>
#include <vector>

#include "core/geometry.h"
#include "segmenter/arrangement/arrangement_steps.h"

namespace lineseg::arrangement_steps {

// The largest bits in [0, kMaxSnapGridBits] such that the image rectangle, expanded by one
// pixel, spans at most 2^25 grid steps: 15 for 640 x 480 (u = 1/32768 px), 12 for 8000 x 6000.
inline constexpr int kMaxSnapGridBits = 20;
int SnapGridBits(int width, int height);

// The planar edges and their vertices after snap rounding.
struct SnapRounded {
  std::vector<Vec2> positions;  // grid points (multiples of 2^-bits px), each used by an edge
  std::vector<EdgeBuild> edges;  // fragments a < b or a > b, each vertex pair once
  int64_t num_hot_crossings = 0;  // hot pixels made by crossings that were not vertices
};

// Snap rounds `edges` (ids into `positions`) on the grid of SnapGridBits-like `bits`.
// Fragments keep their edge's line and support fraction; a fragment reached by several
// edges keeps the first one's line and the largest fraction (as BuildEdgesAlongLines).
// Vertices are numbered in order of first use by the output edges, edges in input order.
SnapRounded SnapRoundEdges(const std::vector<Vec2>& positions,
                           const std::vector<EdgeBuild>& edges, int width, int height,
                           int bits);

// Exact counter-clockwise angular order of directions (mathematical sense, starting at +x):
// true when d1 comes before d2. Exact when the components are integer multiples of one
// power of two below 2^26 of it (snap-rounded edges): the cross product is then exact.
inline bool AngleLess(const Vec2& d1, const Vec2& d2) {
  auto half = [](const Vec2& d) { return d.y() < 0 || (d.y() == 0 && d.x() < 0); };
  const bool h1 = half(d1), h2 = half(d2);
  if (h1 != h2) return h2;
  return d1.x() * d2.y() - d1.y() * d2.x() > 0;
}

}  // namespace lineseg::arrangement_steps
