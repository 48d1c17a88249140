#include "segmenter/arrangement/arrangement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/error.h"
#include "segmenter/polygons/polygons.h"

namespace lineseg {
namespace {

// All cases live in a 100 x 80 image: the rectangle [-0.5, 99.5] x [-0.5, 79.5].
constexpr int kWidth = 100;
constexpr int kHeight = 80;

LineSegment Seg(double x0, double y0, double x1, double y1) {
  return {Vec2(x0, y0), Vec2(x1, y1)};
}

// The degenerate-case catalogue: each case is a set of detected segments and the exact
// counts of the arrangement it must produce with the default options. Every case runs in
// four argument orders (as given, reversed list, each segment's endpoints swapped, both).
struct DegenerateCase {
  std::string name;
  std::vector<LineSegment> segments;
  int vertices, edges, bounded_faces;
  int supported_edges;  // edges with >= 50% of their length on a detected segment
};

const std::vector<DegenerateCase>& Catalogue() {
  static const std::vector<DegenerateCase> cases = {
      // Only the image borders: 4 corners, 4 sides, the image as one face.
      {"no_lines", {}, 4, 4, 1, 0},
      // A full-height vertical line splits the image in two; both its ends on the border.
      {"one_vertical", {Seg(49.5, -0.5, 49.5, 79.5)}, 6, 7, 2, 1},
      // Two crossing lines: 4 faces. Each detected line covers both of its edges.
      {"cross", {Seg(-0.5, 39.5, 99.5, 39.5), Seg(49.5, -0.5, 49.5, 79.5)}, 9, 12, 4, 4},
      // Parallel lines never intersect: 3 strips.
      {"parallel", {Seg(29.5, 0, 29.5, 79), Seg(59.5, 0, 59.5, 79)}, 8, 10, 3, 2},
      // Near-parallel, crossing far outside the image: still 3 strips.
      {"near_parallel_outside", {Seg(29.5, 0, 30.5, 79), Seg(59.5, 0, 59.5, 79)}, 8, 10, 3, 2},
      // Near-parallel (5 degrees apart) crossing inside at (49.5, 39.5): 4 faces.
      {"near_parallel_inside",
       {Seg(-0.5, 39.5, 99.5, 39.5), Seg(-0.5, 39.5 - 50 * 0.0874887, 99.5, 39.5 + 50 * 0.0874887)},
       9, 12, 4, 4},
      // Three lines through one point: 6 sectors, one central vertex.
      {"concurrent_three",
       {Seg(-0.5, 39.5, 99.5, 39.5), Seg(49.5, -0.5, 49.5, 79.5), Seg(9.5, -0.5, 89.5, 79.5)},
       11, 16, 6, 6},
      // Three lines through a 0.1 px triangle: snapped into one vertex, as above.
      {"nearly_concurrent_three",
       {Seg(-0.5, 39.5, 99.5, 39.5), Seg(49.55, -0.5, 49.55, 79.5), Seg(9.5, -0.45, 89.5, 79.55)},
       11, 16, 6, 6},
      // A line on the border merges into the border and supports it.
      {"on_border", {Seg(10, -0.5, 90, -0.5)}, 4, 4, 1, 1},
      // A line 0.5 px inside the border (within merge_distance_px) merges into it too.
      {"near_border", {Seg(-0.5, 0.0, 99.5, 0.0)}, 4, 4, 1, 1},
      // A line that only touches the top-left corner adds nothing.
      {"touches_corner", {Seg(-10.5, 9.5, 9.5, -10.5)}, 4, 4, 1, 0},
      // Corner to corner: the diagonal splits the image into two triangles.
      {"diagonal_corners", {Seg(-0.5, -0.5, 99.5, 79.5)}, 4, 5, 2, 1},
      // The same line twice, and once more 0.3 px away: one line.
      {"duplicates",
       {Seg(49.5, 0, 49.5, 79), Seg(49.5, 10, 49.5, 70), Seg(49.8, 0, 49.8, 79)},
       6, 7, 2, 1},
      // T-junction: the horizontal segment stops at the vertical one. Extended, it still
      // makes 4 faces, but only its left edge is supported.
      {"t_junction", {Seg(0, 39.5, 49.5, 39.5), Seg(49.5, -0.5, 49.5, 79.5)}, 9, 12, 4, 3},
      // A segment that covers 40% of its edge does not support it (min_support_fraction).
      {"short_support", {Seg(49.5, 0, 49.5, 31.5)}, 6, 7, 2, 0},
      // A crossing 0.2 px below the top border snaps onto it: no micro-triangle.
      {"crossing_near_border", {Seg(49.5, -0.5, 49.5, 79.5), Seg(49.5, -0.3, 99.5, 24.7)},
       7, 9, 3, 2},
  };
  return cases;
}

void ExpectCase(const DegenerateCase& c, const std::vector<LineSegment>& segments,
                const std::string& order) {
  SCOPED_TRACE(c.name + " (" + order + ")");
  Arrangement a = BuildArrangement(segments, kWidth, kHeight, ArrangementOptions{});
  const std::vector<ConvexPolygon> faces = BuildFaces(&a);
  std::string error;
  ASSERT_TRUE(Validate(a, &error)) << error;
  EXPECT_EQ(a.NumVertices(), c.vertices);
  EXPECT_EQ(a.NumEdges(), c.edges);
  EXPECT_EQ(static_cast<int>(faces.size()), c.bounded_faces);
  // Euler for a connected planar graph, counting the unbounded face: V - E + F = 2.
  EXPECT_EQ(a.NumVertices() - a.NumEdges() + a.NumFaces(), 2);
  int supported = 0;
  for (int e = 0; e < a.NumEdges(); ++e) supported += a.edge(HalfEdgeId(2 * e)).supported;
  EXPECT_EQ(supported, c.supported_edges);
}

TEST(Arrangement, DegenerateCatalogueInEveryArgumentOrder) {
  for (const DegenerateCase& c : Catalogue()) {
    std::vector<LineSegment> s = c.segments;
    ExpectCase(c, s, "as given");
    std::reverse(s.begin(), s.end());
    ExpectCase(c, s, "reversed");
    for (LineSegment& seg : s) std::swap(seg.p0, seg.p1);
    ExpectCase(c, s, "reversed, endpoints swapped");
    std::reverse(s.begin(), s.end());
    ExpectCase(c, s, "endpoints swapped");
  }
}

TEST(Arrangement, TurnRightWalkGivesTheCrossQuadrants) {
  // Cross at (49.5, 39.5): the quadrants are 50 x 40 pixels each.
  Arrangement a = BuildArrangement({Seg(-0.5, 39.5, 99.5, 39.5), Seg(49.5, -0.5, 49.5, 79.5)},
                                   kWidth, kHeight, ArrangementOptions{});
  const std::vector<ConvexPolygon> faces = BuildFaces(&a);
  ASSERT_EQ(faces.size(), 4u);
  for (const ConvexPolygon& f : faces) {
    EXPECT_NEAR(f.area, 50.0 * 40.0, 1e-9);
    EXPECT_GT(SignedArea(f.ring), 0.0);
    EXPECT_EQ(f.ring.size(), 4u);
  }
}

TEST(Arrangement, SupportFractionIsTheCoveredShareOfTheEdge) {
  // Vertical line x = 49.5 with a segment over y in [-0.5, 39.5]: half of the 80 px edge.
  Arrangement a = BuildArrangement({Seg(49.5, -0.5, 49.5, 39.5)}, kWidth, kHeight, {});
  bool found = false;
  for (int e = 0; e < a.NumEdges(); ++e) {
    const HalfEdgeId h(2 * e);
    if (a.line(a.edge(h).line).is_border) continue;
    found = true;
    EXPECT_NEAR(a.edge(h).support_fraction, 0.5, 1e-12);
    EXPECT_TRUE(a.edge(h).supported);  // 0.5 >= min_support_fraction = 0.5
  }
  EXPECT_TRUE(found);
}

TEST(Arrangement, RejectsBadOptionsAndSizes) {
  ArrangementOptions o;
  o.snap_distance_px = 2.0;  // >= merge_distance_px
  std::string error;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("snap_distance_px"), std::string::npos);
  EXPECT_THROW(BuildArrangement({}, 10, 10, o), Error);
  EXPECT_THROW(BuildArrangement({}, 0, 10, ArrangementOptions{}), Error);
}

}  // namespace
}  // namespace lineseg
