#pragma once
// The steps of BuildArrangement (arrangement.h), in the order it calls them. Each step is a
// function over plain values with a one-line contract, so that it can be tested on its own
// (arrangement_steps_test.cc). Internal to stage 6: everything else calls BuildArrangement.
//
//   CollectLines          the borders, then the detected lines (near-identical ones merged)
//   FindCrossings         every pairwise crossing inside the (snap-expanded) rectangle
//   SnapCrossings         compact clusters of crossings -> vertices, projected onto borders
//   PutVerticesOnNearbyLines   a vertex within snap of a line is on it (shallow crossings,
//                         stretches along a border)
//   BuildEdgesAlongLines  consecutive vertices of a line -> one edge per vertex pair
//   SnapRoundEdges        the edges snap rounded to a fine grid: planar (snap_round.h)
//   AddEdges, LinkTurnRight   the DCEL: half-edge pairs, then next/prev by "turn right"
//
// Ids inside the steps are plain ints: line l is the l-th LineCandidate (= LineId(l) of the
// arrangement), vertex v the v-th vertex (= VertexId(v)).

#include <cmath>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/geometry.h"
#include "segmenter/arrangement/arrangement.h"

namespace lineseg::arrangement_steps {

// Lines 0..3 of every arrangement are the image borders (top, right, bottom, left).
inline constexpr int kNumBorders = 4;

// The closed image rectangle [x0, x1] x [y0, y1] = [-0.5, W-0.5] x [-0.5, H-0.5]
// (core/geometry.h).
struct ImageRect {
  double x0, y0, x1, y1;
  static ImageRect Of(int width, int height) {
    return {-0.5, -0.5, width - 0.5, height - 0.5};
  }
};

// True when p lies in `rect` expanded by `margin` on every side.
inline bool InExpandedRect(const Vec2& p, const ImageRect& rect, double margin) {
  return p.x() >= rect.x0 - margin && p.x() <= rect.x1 + margin && p.y() >= rect.y0 - margin &&
         p.y() <= rect.y1 + margin;
}

// The crossing a.point + *s a.direction of two lines; false when they are parallel
// (|sin angle| < 1e-9: the crossing would lie more than ~1e9 px away, image sides < 1e5 px).
inline bool CrossLines(const ArrangementLine& a, const ArrangementLine& b, double* s) {
  auto cross = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double den = cross(a.direction, b.direction);
  if (std::abs(den) < 1e-9) return false;
  // a.point + s a.dir = b.point + u b.dir  =>  s = cross(b.point - a.point, b.dir) / den.
  *s = cross(b.point - a.point, b.direction) / den;
  return true;
}

// A line of the arrangement with its chord across the image rectangle.
struct LineCandidate {
  ArrangementLine line;
  double t_min = 0.0, t_max = 0.0;  // chord: line.point + t line.direction, t in [t_min, t_max]
  double support_length = 0.0;      // length of the detected segment it was made from
  Vec2 Chord0() const { return line.point + t_min * line.direction; }
  Vec2 Chord1() const { return line.point + t_max * line.direction; }
};

// Step 1. The four borders (lines 0..3), then one line per group of near-identical detected
// segments (both chord ends of each within merge_distance_px of the other line; a line near
// a border joins it), longest segment first, whose geometry the group keeps; the others'
// support is projected onto it. Segments shorter than min_segment_length_px, degenerate or
// non-finite ones and lines whose chord is shorter than merge_distance_px are dropped.
// Support intervals come back sorted and disjoint, segment lists sorted. Past the cap of
// max_segments_per_megapixel only the longest usable segments take part (*left_out: how
// many did not).
std::vector<LineCandidate> CollectLines(const std::vector<LineSegment>& segments,
                                        const ImageRect& rect, const ArrangementOptions& options,
                                        int* left_out = nullptr);

// The part [lo[l], hi[l]] of each line l that the bounded partition keeps (kinetic.h); the
// full arrangement keeps every chord whole.
struct LineExtents {
  std::vector<double> lo, hi;
  bool Holds(int l, double t, double tolerance) const {
    return t >= lo[l] - tolerance && t <= hi[l] + tolerance;
  }
};

// The crossing of lines line_a < line_b.
struct Crossing {
  Vec2 position;
  int line_a, line_b;
};

// Step 2. The crossings of every two non-parallel lines (|sin angle| >= 1e-9) that lie in
// the rectangle expanded by `snap`, in the order (a, b) of the pairs, a < b.
std::vector<Crossing> FindCrossings(const std::vector<LineCandidate>& lines,
                                    const ImageRect& rect, double snap);

// Vertices under construction: position, number of crossings snapped into it (its weight
// when clusters merge) and the sorted ids of the lines through it.
struct VertexBuilds {
  std::vector<Vec2> position;
  std::vector<int> weight;
  std::vector<int> line_offset{0};
  std::vector<int> line_data;

  int Size() const { return static_cast<int>(position.size()); }
  void Reserve(int n) {
    position.reserve(n);
    weight.reserve(n);
    line_offset.reserve(n + 1);
    line_data.reserve(2 * static_cast<size_t>(n));
  }
  void Add(const Vec2& p, const std::vector<int>& lines, int w) {
    position.push_back(p);
    weight.push_back(w);
    line_data.insert(line_data.end(), lines.begin(), lines.end());
    line_offset.push_back(static_cast<int>(line_data.size()));
  }
  const int* LinesBegin(int v) const { return line_data.data() + line_offset[v]; }
  const int* LinesEnd(int v) const { return line_data.data() + line_offset[v + 1]; }
};

// Step 3. One vertex per compact cluster of crossings: crossings within `snap` are united
// closest first while the cluster's bounding box keeps a diagonal <= snap; the vertex is the
// mean, then joined by the borders within `snap` and projected onto them (corners exact).
// Clusters that the projection brought within `snap` of each other are merged (weighted
// mean, projected again; merged groups compact like the clusters, so a vertex is within
// 2 snap of each of its crossings). Vertices are numbered in order of their first crossing.
VertexBuilds SnapCrossings(const std::vector<Crossing>& crossings, const ImageRect& rect,
                           double snap);

// A vertex on a line: its parameter t along the line and its position, kept beside the id
// so the walks read one array. Ordered by (t, vertex).
struct VertexOnLine {
  double t;
  int vertex;
  double x, y;
  bool operator<(const VertexOnLine& o) const {
    return t < o.t || (t == o.t && vertex < o.vertex);
  }
};

// Which vertex lies on which line: the vertices' own lines (from their crossings and
// borders) plus the lines added by PutVerticesOnNearbyLines.
struct LineIncidence {
  VertexBuilds vertices;
  // on_line[l]: the vertices of line l, sorted by (t, vertex), each vertex once.
  std::vector<std::vector<VertexOnLine>> on_line;
  // The few lines a vertex gained beyond its own (has_added_lines[v] says whether any).
  std::unordered_map<int, std::vector<int>> added_lines_of_vertex;
  std::vector<char> has_added_lines;

  bool OnLine(int v, int l) const;
  // Calls fn(l) for every line l of vertex v: its own (ascending), then the added ones.
  template <typename Fn>
  void ForEachLineOf(int v, Fn&& fn) const {
    for (const int* l = vertices.LinesBegin(v); l != vertices.LinesEnd(v); ++l) fn(*l);
    if (has_added_lines[v]) {
      for (int l : added_lines_of_vertex.at(v)) fn(l);
    }
  }
};

// Step 4. Puts every vertex within `snap` of a line onto it, in passes until none is added
// (at most 8): (a) two lines crossing at a shallow angle stay within snap of each other over
// ~2 snap / sin(angle) around their crossing, so a vertex of one there splits the other too
// (found by walking along each line from each of its vertices while the distance to the
// other line of that vertex stays <= snap); (b) two consecutive vertices of a line that are
// both on the same border make the border's vertices between them the line's too. With
// `extents` (the bounded partition), (a) only puts a vertex on a line within its extent.
LineIncidence PutVerticesOnNearbyLines(const std::vector<LineCandidate>& lines,
                                       VertexBuilds vertices, double snap,
                                       const LineExtents* extents = nullptr);

// An edge before it enters the DCEL.
struct EdgeBuild {
  int a, b;  // vertex ids
  int line;
  double support_fraction;
};

// Step 5. An edge between every two consecutive vertices along each line, lines in order;
// a vertex pair reached by several lines gives one edge, on the first of them, with the
// largest support fraction (covered share of its length on the line's support intervals).
std::vector<EdgeBuild> BuildEdgesAlongLines(const std::vector<LineCandidate>& lines,
                                            const LineIncidence& incidence);

// Segments (p, q) listed by the square cells of side kCell [px] that they pass: each is cut
// into pieces at most kCell long and listed in every cell that a piece's bounding box
// touches (cell r * cols + c covers [c kCell - 0.5, (c + 1) kCell - 0.5) in x, likewise in
// y, clamped to the grid). Cell c holds data[offset[c] .. offset[c + 1]), ascending; a
// segment that leaves a cell and comes back is listed there twice. The candidates for a
// crossing are the pairs that share a cell: O(total length / kCell + pairs per cell).
struct SegmentGrid {
  static constexpr double kCell = 4.0;
  int cols = 0, rows = 0;
  std::vector<int> offset, data;
  int NumCells() const { return cols * rows; }
};
SegmentGrid MakeSegmentGrid(const std::vector<std::pair<Vec2, Vec2>>& segments, int width,
                            int height);

// Step 7a. One half-edge pair per edge, in order, with its support (supported when the
// fraction is >= min_support_fraction).
void AddEdges(const std::vector<EdgeBuild>& edges, double min_support_fraction,
              Arrangement* arrangement);

// Step 7b. next(h) = the half-edge leaving dest(h) immediately clockwise (mathematical
// sense) of twin(h), for every half-edge; prev likewise. Needs only vertices and edge pairs.
void LinkTurnRight(Arrangement* arrangement);

// A number in [0, 4) that increases with the counter-clockwise angle of d != 0 from the +x
// axis (like atan2 but without its cost): 0 at +x, 1 at +y, 2 at -x, 3 at -y.
inline double PseudoAngle(const Vec2& d) {
  const double p = d.y() / (std::abs(d.x()) + std::abs(d.y()));
  if (d.x() < 0) return 2.0 - p;
  return d.y() < 0 ? 4.0 + p : p;
}

}  // namespace lineseg::arrangement_steps
