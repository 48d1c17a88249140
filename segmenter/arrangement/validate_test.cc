#include "segmenter/arrangement/validate.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "segmenter/arrangement/arrangement_steps.h"
#include "segmenter/polygons/polygons.h"

namespace lineseg {
namespace {

// Every case is drawn by hand in a 100 x 80 image, the rectangle [-0.5, 99.5] x [-0.5, 79.5]:
// vertices, edges as vertex pairs, then the turn-right links of stage 6 (LinkTurnRight) and
// the faces of stage 7 (BuildFaces), so that only the broken invariant is wrong.
constexpr int kWidth = 100;
constexpr int kHeight = 80;
const Vec2 kC0(-0.5, -0.5), kC1(99.5, -0.5), kC2(99.5, 79.5), kC3(-0.5, 79.5);

Arrangement HandBuilt(const std::vector<Vec2>& vertices,
                      const std::vector<std::pair<int, int>>& edges) {
  Arrangement a(kWidth, kHeight);
  a.AddLine(ArrangementLine{});
  for (const Vec2& p : vertices) a.AddVertex(p);
  for (const auto& [u, v] : edges) a.AddEdgePair(VertexId(u), VertexId(v), LineId(0));
  arrangement_steps::LinkTurnRight(&a);
  BuildFaces(&a);
  return a;
}

ValidateOptions AllChecks() {
  ValidateOptions o;
  o.check_unique_positions = true;
  o.check_vertex_order = true;
  o.check_planarity = true;
  return o;
}

ValidateOptions NoNewChecks() {
  ValidateOptions o;
  o.check_unique_positions = false;
  o.check_vertex_order = false;
  o.check_planarity = false;
  return o;
}

// The four corners (0..3) and the border split at the vertices 4.. given, in order around.
// "cross": the lines x = 49.5 and y = 39.5 through M = (49.5, 39.5); the border vertices
// A (top), R (right), B (bottom), L (left) are 4..7.
std::vector<Vec2> CrossVertices() {
  return {kC0, kC1, kC2, kC3, Vec2(49.5, -0.5), Vec2(99.5, 39.5), Vec2(49.5, 79.5),
          Vec2(-0.5, 39.5)};
}
std::vector<std::pair<int, int>> CrossBorder() {
  return {{0, 4}, {4, 1}, {1, 5}, {5, 2}, {2, 6}, {6, 3}, {3, 7}, {7, 0}};
}

TEST(Validate, TheHandBuiltCrossPassesEveryCheck) {
  std::vector<Vec2> v = CrossVertices();
  v.push_back(Vec2(49.5, 39.5));  // M = 8
  std::vector<std::pair<int, int>> e = CrossBorder();
  e.insert(e.end(), {{4, 8}, {8, 6}, {7, 8}, {8, 5}});
  const Arrangement a = HandBuilt(v, e);
  std::string error;
  EXPECT_TRUE(Validate(a, &error, AllChecks())) << error;
  EXPECT_EQ(a.NumFaces(), 5);
}

// Check 2. The two lines pass through the same point without sharing a vertex there: one
// vertex of the vertical line (8) and one of the horizontal line (9) at (49.5, 39.5).
TEST(Validate, CatchesTwoVerticesAtTheSamePosition) {
  std::vector<Vec2> v = CrossVertices();
  v.push_back(Vec2(49.5, 39.5));
  v.push_back(Vec2(49.5, 39.5));
  std::vector<std::pair<int, int>> e = CrossBorder();
  e.insert(e.end(), {{4, 8}, {8, 6}, {7, 9}, {9, 5}});
  const Arrangement a = HandBuilt(v, e);
  ValidateOptions only_positions = NoNewChecks();
  only_positions.check_unique_positions = true;
  std::string error;
  EXPECT_FALSE(Validate(a, &error, only_positions));
  EXPECT_NE(error.find("vertices 8 and 9 at the same position (49.5, 39.5)"), std::string::npos)
      << error;
}

// Check 3. The cross with the links at M turning left instead of right: next(h) for every
// h into M is the half-edge leaving M immediately counter-clockwise of twin(h).
TEST(Validate, CatchesHalfEdgesOutOfClockwiseOrderAroundAVertex) {
  std::vector<Vec2> v = CrossVertices();
  v.push_back(Vec2(49.5, 39.5));  // M = 8
  std::vector<std::pair<int, int>> e = CrossBorder();
  e.insert(e.end(), {{4, 8}, {8, 6}, {7, 8}, {8, 5}});
  Arrangement a = HandBuilt(v, e);
  std::string error;
  ASSERT_TRUE(Validate(a, &error, AllChecks())) << error;
  // The half-edges into M and, for each, its twin leaving M.
  std::vector<HalfEdgeId> into_m;
  for (int h = 0; h < a.NumHalfEdges(); ++h) {
    if (a.Dest(HalfEdgeId(h)) == VertexId(8)) into_m.push_back(HalfEdgeId(h));
  }
  ASSERT_EQ(into_m.size(), 4u);
  // Turning right, next(h) = g and then next(twin(g)) = g' go clockwise; turning left
  // reverses the rotation: next(h) = the g with next_right(twin(g)) = twin(h).
  std::vector<std::pair<HalfEdgeId, HalfEdgeId>> left_links;
  for (HalfEdgeId h : into_m) {
    for (HalfEdgeId h2 : into_m) {
      if (a.Next(h2) == Arrangement::Twin(h)) left_links.emplace_back(h, Arrangement::Twin(h2));
    }
  }
  ASSERT_EQ(left_links.size(), 4u);
  for (const auto& [h, g] : left_links) a.SetNext(h, g);
  BuildFaces(&a);
  ValidateOptions only_order = NoNewChecks();
  only_order.check_vertex_order = true;
  EXPECT_FALSE(Validate(a, &error, only_order));
  EXPECT_NE(error.find("vertex 8 at (49.5, 39.5): its half-edges are not in clockwise order"),
            std::string::npos)
      << error;
}

// Check 4, Euler. The York defect in miniature: the vertical line bends through
// P = (49.5, 39.8) and the horizontal one through Q = (49.2, 39.5), so the edge A-P crosses
// the edge Q-R at (49.5, 39.5) with no vertex there. The faces are convex within the 1 px
// tolerance and tile the image, so the old checks (links and faces) pass.
TEST(Validate, CatchesEdgesCrossingWithoutAVertexByEuler) {
  std::vector<Vec2> v = CrossVertices();
  v.push_back(Vec2(49.5, 39.8));  // P = 8
  v.push_back(Vec2(49.2, 39.5));  // Q = 9
  std::vector<std::pair<int, int>> e = CrossBorder();
  e.insert(e.end(), {{4, 8}, {8, 6}, {7, 9}, {9, 5}});
  const Arrangement a = HandBuilt(v, e);
  std::string error;
  EXPECT_TRUE(Validate(a, &error, NoNewChecks())) << "the gap: " << error;
  EXPECT_NE(a.NumVertices() - a.NumEdges() + a.NumFaces(), 2);
  ValidateOptions planarity = NoNewChecks();
  planarity.check_planarity = true;
  EXPECT_FALSE(Validate(a, &error, planarity));
  EXPECT_NE(error.find("is not planar"), std::string::npos) << error;
}

// Check 4, edges meeting. Two components, each planar by Euler: the border, and a triangle
// whose corner (49.5, -0.5) lies on the top border edge without being a vertex of it. A
// check of V - E + F = 2 over the whole graph would fail here; per component it passes, and
// the meeting edges are what is wrong.
TEST(Validate, CatchesEdgesThatMeetWithoutASharedVertex) {
  const std::vector<Vec2> v = {kC0, kC1, kC2, kC3, Vec2(49.5, -0.5), Vec2(40, 20), Vec2(60, 20)};
  const std::vector<std::pair<int, int>> e = {{0, 1}, {1, 2}, {2, 3}, {3, 0},
                                              {4, 5}, {5, 6}, {6, 4}};
  const Arrangement a = HandBuilt(v, e);
  ValidateOptions planarity = NoNewChecks();
  planarity.check_planarity = true;
  std::string error;
  EXPECT_FALSE(Validate(a, &error, planarity));
  EXPECT_NE(error.find("meet without a shared vertex"), std::string::npos) << error;
  EXPECT_EQ(error.find("not planar"), std::string::npos) << error;
}

TEST(Validate, PlanarityHoldsOnBuiltArrangementsInGeneralPosition) {
  // Three lines crossing in three distinct points, no snapping: planar by construction.
  Arrangement a = BuildArrangement({{Vec2(-0.5, 10), Vec2(99.5, 70)},
                                    {Vec2(-0.5, 70), Vec2(99.5, 10)},
                                    {Vec2(20, -0.5), Vec2(30, 79.5)}},
                                   kWidth, kHeight, ArrangementOptions{});
  BuildFaces(&a);
  std::string error;
  EXPECT_TRUE(Validate(a, &error, AllChecks())) << error;
}

}  // namespace
}  // namespace lineseg
