#include "segmenter/arrangement/snap_round.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace lineseg::arrangement_steps {
namespace {

// 100 x 80: SnapGridBits = 18 (102 * 2^18 < 2^25 <= 102 * 2^19), grid step 2^-18 px.
constexpr int kWidth = 100;
constexpr int kHeight = 80;
constexpr int kBits = 18;
const double kUnit = std::ldexp(1.0, -kBits);

std::vector<std::pair<int, int>> Pairs(const SnapRounded& r) {
  std::vector<std::pair<int, int>> pairs;
  for (const EdgeBuild& e : r.edges) pairs.emplace_back(std::min(e.a, e.b), std::max(e.a, e.b));
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

TEST(SnapGridBits, SpansAtMost2To25Steps) {
  EXPECT_EQ(SnapGridBits(kWidth, kHeight), kBits);
  EXPECT_EQ(SnapGridBits(640, 480), 15);   // 642 * 2^15 = 21.0e6 < 33.6e6
  EXPECT_EQ(SnapGridBits(8000, 6000), 12);  // 8002 * 2^12 = 32.8e6 < 33.6e6
  EXPECT_EQ(SnapGridBits(1, 1), kMaxSnapGridBits);
  EXPECT_EQ(SnapGridBits(100000, 10), 8);
}

TEST(SnapRoundEdges, TwoCrossingEdgesMeetAtTheRoundedCrossing) {
  // (0,0)-(10,10) and (0,10)-(10,0.3) cross near (5.07, 5.07), which is no vertex.
  const std::vector<Vec2> positions = {Vec2(0, 0), Vec2(10, 10), Vec2(0, 10), Vec2(10, 0.3)};
  const SnapRounded r =
      SnapRoundEdges(positions, {{0, 1, 4, 1.0}, {2, 3, 5, 0.25}}, kWidth, kHeight, kBits);
  EXPECT_EQ(r.num_hot_crossings, 1);
  ASSERT_EQ(r.positions.size(), 5u);
  ASSERT_EQ(r.edges.size(), 4u);
  // The crossing: s = 10 / 19.7 along both diagonals' first one, x = y = 100 / 19.7.
  const Vec2 crossing = r.positions[1];
  EXPECT_NEAR(crossing.x(), 100 / 19.7, kUnit);
  EXPECT_NEAR(crossing.y(), 100 / 19.7, kUnit);
  EXPECT_EQ(crossing.x(), std::round(crossing.x() / kUnit) * kUnit);  // on the grid
  for (const EdgeBuild& e : r.edges) EXPECT_TRUE(e.a == 1 || e.b == 1);
  // Pieces keep their edge's line and support, in order along it.
  EXPECT_EQ(r.edges[0].a, 0);
  EXPECT_EQ(r.edges[0].line, 4);
  EXPECT_EQ(r.edges[1].b, 2);
  EXPECT_EQ(r.edges[3].line, 5);
  EXPECT_EQ(r.edges[3].support_fraction, 0.25);
}

TEST(SnapRoundEdges, AnEdgePassingWithinHalfAStepOfAVertexGoesThroughIt) {
  // Vertex 2 lies 0.3 grid steps above the edge 0-1: the edge is routed through it.
  const std::vector<Vec2> positions = {Vec2(0, 0), Vec2(10, 0), Vec2(4, 0.3 * kUnit),
                                       Vec2(4, 20)};
  const SnapRounded r =
      SnapRoundEdges(positions, {{0, 1, 4, 1.0}, {2, 3, 5, 1.0}}, kWidth, kHeight, kBits);
  EXPECT_EQ(r.num_hot_crossings, 0);
  // Vertex 2 rounds onto the edge (y = 0): edges 0-2, 2-1, 2-3.
  EXPECT_EQ(Pairs(r), (std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {1, 3}}));
  EXPECT_EQ(r.positions[1], Vec2(4, 0));
}

TEST(SnapRoundEdges, TouchingAndOverlappingEdgesShareTheirFragments) {
  // Edge 0-1 along y = 0 and edge 2-3 along the same line, overlapping over [4, 10]; edge
  // 4-5 ends on 0-1's interior (a T-junction without a shared vertex).
  const std::vector<Vec2> positions = {Vec2(0, 0),  Vec2(10, 0), Vec2(4, 0),
                                       Vec2(14, 0), Vec2(7, 0),  Vec2(7, 9)};
  const SnapRounded r = SnapRoundEdges(
      positions, {{0, 1, 4, 1.0}, {2, 3, 5, 0.5}, {4, 5, 6, 0.0}}, kWidth, kHeight, kBits);
  // Along y = 0 the vertices are x = 0, 4, 7, 10, 14: four fragments, each once, plus 7-(7, 9).
  ASSERT_EQ(r.edges.size(), 5u);
  for (const EdgeBuild& e : r.edges) {
    const Vec2 d = r.positions[e.b] - r.positions[e.a];
    EXPECT_TRUE(d.y() == 0 ? std::abs(d.x()) <= 4 : d.x() == 0) << e.a << "-" << e.b;
  }
  // The shared stretch [4, 10] keeps the first edge's line and the larger support.
  for (const EdgeBuild& e : r.edges) {
    const double x0 = std::min(r.positions[e.a].x(), r.positions[e.b].x());
    if (r.positions[e.a].y() == 0 && r.positions[e.b].y() == 0 && x0 >= 4 && x0 < 10) {
      EXPECT_EQ(e.line, 4);
      EXPECT_EQ(e.support_fraction, 1.0);
    }
  }
}

TEST(SnapRoundEdges, VerticesWithinOneGridPointBecomeOneAndTheirEdgeVanishes) {
  const std::vector<Vec2> positions = {Vec2(1, 1), Vec2(1 + 0.2 * kUnit, 1), Vec2(5, 5)};
  const SnapRounded r =
      SnapRoundEdges(positions, {{0, 1, 4, 1.0}, {1, 2, 4, 1.0}}, kWidth, kHeight, kBits);
  ASSERT_EQ(r.edges.size(), 1u);
  ASSERT_EQ(r.positions.size(), 2u);
  EXPECT_EQ(r.positions[0], Vec2(1, 1));
}

TEST(AngleLess, CounterClockwiseFromPlusX) {
  const std::vector<Vec2> ccw = {Vec2(1, 0), Vec2(1, 1e-9), Vec2(0, 1), Vec2(-1, 0),
                                 Vec2(-1, -1e-9), Vec2(0, -1), Vec2(1, -1e-9)};
  for (size_t i = 0; i < ccw.size(); ++i) {
    for (size_t j = 0; j < ccw.size(); ++j) {
      EXPECT_EQ(AngleLess(ccw[i], ccw[j]), i < j) << i << " " << j;
    }
  }
  // Equal directions of different lengths are neither before nor after each other.
  EXPECT_FALSE(AngleLess(Vec2(2, 3), Vec2(4, 6)));
  EXPECT_FALSE(AngleLess(Vec2(4, 6), Vec2(2, 3)));
}

}  // namespace
}  // namespace lineseg::arrangement_steps
