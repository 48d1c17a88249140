#include "segmenter/arrangement/arrangement_steps.h"

#include <gtest/gtest.h>

#include <vector>

namespace lineseg::arrangement_steps {
namespace {

// All cases live in a 100 x 80 image: the rectangle [-0.5, 99.5] x [-0.5, 79.5].
constexpr int kWidth = 100;
constexpr int kHeight = 80;
const ImageRect kRect = ImageRect::Of(kWidth, kHeight);
constexpr double kSnap = 0.5;  // ArrangementOptions::snap_distance_px

LineSegment Seg(double x0, double y0, double x1, double y1) {
  return {Vec2(x0, y0), Vec2(x1, y1)};
}

// A hand-made line (not a border) through p with direction d.
LineCandidate Line(const Vec2& p, const Vec2& d) {
  LineCandidate c;
  c.line.point = p;
  c.line.direction = d.normalized();
  return c;
}

TEST(CollectLines, BordersFirstThenMergedLinesLongestFirst) {
  ArrangementOptions options;
  options.min_segment_length_px = 5.0;
  const std::vector<LineCandidate> lines = CollectLines(
      {Seg(49.5, 10, 49.5, 70),      // 0: 60 px, merged into 1 (0.3 px away)
       Seg(49.8, 0, 49.8, 79),       // 1: 79 px, the longest of its group
       Seg(-10.5, 9.5, 9.5, -10.5),  // 2: touches the top-left corner only
       Seg(10, 39.5, 13, 39.5),      // 3: shorter than 5 px
       Seg(10, 20, 90, 20)},         // 4: 80 px, the longest: first after the borders
      kRect, options);
  ASSERT_EQ(lines.size(), 6u);
  for (int b = 0; b < kNumBorders; ++b) EXPECT_TRUE(lines[b].line.is_border) << b;
  EXPECT_EQ(lines[4].line.segments, (std::vector<int>{4}));
  EXPECT_NEAR(lines[4].t_max - lines[4].t_min, 100.0, 1e-9);  // the chord across the image
  EXPECT_EQ(lines[5].line.segments, (std::vector<int>{0, 1}));
  EXPECT_NEAR(lines[5].line.point.x(), 49.8, 1e-12);  // the longest segment's geometry
  ASSERT_EQ(lines[5].line.support.size(), 1u);        // [0, 79] and [10, 70] -> one interval
  EXPECT_NEAR(lines[5].line.support[0].second - lines[5].line.support[0].first, 79.0, 1e-9);
}

TEST(FindCrossings, EveryNonParallelPairInsideTheRectangle) {
  const std::vector<LineCandidate> lines =
      CollectLines({Seg(-0.5, 39.5, 99.5, 39.5), Seg(49.5, -0.5, 49.5, 79.5),
                    Seg(29.5, 0, 29.5, 79)},
                   kRect, ArrangementOptions{});
  ASSERT_EQ(lines.size(), 7u);
  // 4 corners; each vertical line meets top, bottom and the horizontal one (2 x 3); the
  // horizontal one meets left and right (2). Parallel pairs never cross.
  const std::vector<Crossing> crossings = FindCrossings(lines, kRect, kSnap);
  EXPECT_EQ(crossings.size(), 4u + 6u + 2u);
  for (const Crossing& x : crossings) EXPECT_LT(x.line_a, x.line_b);
}

TEST(SnapCrossings, CompactClustersOnlyAndBorderProjection) {
  // Three crossings in a 0.1 px triangle -> one vertex of weight 3 on lines 4, 5, 6.
  // A chain of crossings 0.375 px apart (exact in binary, so the distances tie and the
  // pairs unite in index order) over 1.125 px -> two vertices, not one 1.125 px cluster.
  // A crossing 0.3 px below the top border -> on the border, with line 0.
  const std::vector<Crossing> crossings = {
      {Vec2(20.0, 40.0), 4, 5}, {Vec2(20.1, 40.0), 4, 6}, {Vec2(20.05, 40.08), 5, 6},
      {Vec2(60.0, 40.0), 7, 8}, {Vec2(60.375, 40.0), 7, 9}, {Vec2(60.75, 40.0), 7, 10},
      {Vec2(61.125, 40.0), 7, 11}, {Vec2(80.0, -0.2), 4, 7}};
  const VertexBuilds v = SnapCrossings(crossings, kRect, kSnap);
  ASSERT_EQ(v.Size(), 4);
  EXPECT_EQ(v.weight[0], 3);
  EXPECT_EQ(std::vector<int>(v.LinesBegin(0), v.LinesEnd(0)), (std::vector<int>{4, 5, 6}));
  EXPECT_EQ(v.position[1].x(), 60.1875);
  EXPECT_EQ(v.position[2].x(), 60.9375);
  EXPECT_EQ(v.position[3], Vec2(80.0, -0.5));
  EXPECT_EQ(std::vector<int>(v.LinesBegin(3), v.LinesEnd(3)), (std::vector<int>{0, 4, 7}));
}

TEST(PutVerticesOnNearbyLines, AVertexNearAShallowCrossingSplitsTheOtherLine) {
  // Line 4 is y = 40; line 5 crosses it at (50, 40) with slope 0.03. Vertex 1 lies on line 5
  // at x = 54, 0.12 px from line 4: the walk along line 5 from vertex 0 puts it on line 4.
  std::vector<LineCandidate> lines = CollectLines({}, kRect, ArrangementOptions{});
  lines.push_back(Line(Vec2(0, 40), Vec2(1, 0)));
  lines.push_back(Line(Vec2(50, 40), Vec2(1, 0.03)));
  VertexBuilds v;
  v.Add(Vec2(50, 40), {4, 5}, 1);
  v.Add(Vec2(54, 40.12), {5}, 1);
  v.Add(Vec2(70, 40.6), {5}, 1);  // 0.6 px from line 4: stays off it
  const LineIncidence inc = PutVerticesOnNearbyLines(lines, v, kSnap);
  EXPECT_TRUE(inc.OnLine(1, 4));
  EXPECT_FALSE(inc.OnLine(2, 4));
  ASSERT_EQ(inc.on_line[4].size(), 2u);
  EXPECT_EQ(inc.on_line[4][0].vertex, 0);
  EXPECT_EQ(inc.on_line[4][1].vertex, 1);
  EXPECT_TRUE(inc.has_added_lines[1]);
  EXPECT_FALSE(inc.has_added_lines[0]);
}

TEST(PutVerticesOnNearbyLines, TheBorderBetweenTwoProjectedVerticesJoinsTheLine) {
  // Line 4 runs 0.7 px below the top border; vertices 0 and 2 were projected onto the top
  // border (line 0) and are consecutive on line 4; vertex 1 lies on the border between them,
  // farther than the snap distance from line 4, so no walk finds it.
  std::vector<LineCandidate> lines = CollectLines({}, kRect, ArrangementOptions{});
  lines.push_back(Line(Vec2(0, 0.2), Vec2(1, 0)));
  VertexBuilds v;
  v.Add(Vec2(10, -0.5), {0, 4}, 1);
  v.Add(Vec2(50, -0.5), {0}, 1);
  v.Add(Vec2(90, -0.5), {0, 4}, 1);
  const LineIncidence inc = PutVerticesOnNearbyLines(lines, v, kSnap);
  EXPECT_TRUE(inc.OnLine(1, 4));
}

TEST(BuildEdgesAlongLines, OneEdgePerVertexPairWithTheLargestSupport) {
  // Lines 4 and 5 both run through vertices 0 and 1; only line 5 has support there.
  std::vector<LineCandidate> lines = CollectLines({}, kRect, ArrangementOptions{});
  lines.push_back(Line(Vec2(0, 40), Vec2(1, 0)));
  lines.push_back(Line(Vec2(0, 40), Vec2(1, 0)));
  lines[5].line.support = {{15.0, 25.0}};
  LineIncidence inc;
  inc.vertices.Add(Vec2(10, 40), {4, 5}, 1);
  inc.vertices.Add(Vec2(30, 40), {4, 5}, 1);
  inc.has_added_lines = {0, 0};
  inc.on_line.resize(lines.size());
  for (int l : {4, 5}) inc.on_line[l] = {{10.0, 0, 10, 40}, {30.0, 1, 30, 40}};
  const std::vector<EdgeBuild> edges = BuildEdgesAlongLines(lines, inc);
  ASSERT_EQ(edges.size(), 1u);
  EXPECT_EQ(edges[0].line, 4);
  EXPECT_DOUBLE_EQ(edges[0].support_fraction, 0.5);
}

TEST(SegmentGrid, ListsASegmentInEveryCellItPasses) {
  // A 12 px horizontal segment from x = 1 to 13 at y = 1 passes cells 0..3 of row 0.
  const SegmentGrid grid = MakeSegmentGrid({{Vec2(1, 1), Vec2(13, 1)}}, kWidth, kHeight);
  for (int c = 0; c < grid.NumCells(); ++c) {
    EXPECT_EQ(grid.offset[c + 1] - grid.offset[c], c < 4 ? 1 : 0) << "cell " << c;
  }
}

TEST(LinkTurnRight, NextIsTheSharpestRightTurnOnScreen) {
  // A star: centre 0 and its neighbours east 1, up on screen 2 (y smaller), west 3, down 4.
  Arrangement a(kWidth, kHeight);
  for (const Vec2& p : {Vec2(50, 40), Vec2(60, 40), Vec2(50, 30), Vec2(40, 40), Vec2(50, 50)}) {
    a.AddVertex(p);
  }
  AddEdges({{0, 1, 0, 1.0}, {0, 2, 0, 0.2}, {0, 3, 0, 0.0}, {0, 4, 0, 0.0}},
           /*min_support_fraction=*/0.5, &a);
  EXPECT_TRUE(a.edge(HalfEdgeId(0)).supported);
  EXPECT_FALSE(a.edge(HalfEdgeId(2)).supported);
  LinkTurnRight(&a);
  // Arriving at the centre from the east (walking west on screen), the sharpest right turn
  // on screen (y down) is up: next(1 -> 0) = 0 -> 2. Clockwise in the mathematical sense.
  const HalfEdgeId east_to_centre(1), centre_to_up(2);
  EXPECT_EQ(a.Next(east_to_centre), centre_to_up);
  EXPECT_EQ(a.Prev(centre_to_up), east_to_centre);
  // At a leaf the walk turns back: next(0 -> 1) = 1 -> 0.
  EXPECT_EQ(a.Next(HalfEdgeId(0)), HalfEdgeId(1));
}

}  // namespace
}  // namespace lineseg::arrangement_steps
