#include "core/disjoint_sets.h"

#include <gtest/gtest.h>

#include <random>

namespace lineseg {
namespace {

TEST(DisjointSets, EveryElementStartsAlone) {
  DisjointSets sets(5);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(sets.Find(i), i);
}

TEST(DisjointSets, TheRootIsTheSmallestElementWhateverTheOrderOfUnions) {
  DisjointSets sets(6);
  EXPECT_EQ(sets.Unite(4, 2), 2);
  EXPECT_EQ(sets.Unite(5, 4), 2);
  EXPECT_EQ(sets.Unite(3, 1), 1);
  EXPECT_EQ(sets.Unite(5, 3), 1);  // {1, 2, 3, 4, 5}
  for (int i : {1, 2, 3, 4, 5}) EXPECT_EQ(sets.Find(i), 1) << i;
  EXPECT_EQ(sets.Find(0), 0);
  EXPECT_EQ(sets.Unite(2, 2), 1);  // uniting a set with itself changes nothing
}

// Against a brute-force labelling: random unions, then every pair is in one set exactly
// when the reference labels agree, and each root is its set's minimum.
TEST(DisjointSets, AgreesWithRelabellingOnRandomUnions) {
  constexpr int kN = 200;
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> pick(0, kN - 1);
  DisjointSets sets(kN);
  std::vector<int> label(kN);
  for (int i = 0; i < kN; ++i) label[i] = i;
  for (int k = 0; k < 150; ++k) {
    const int a = pick(rng), b = pick(rng);
    sets.Unite(a, b);
    const int from = label[b], to = label[a];
    for (int& l : label) if (l == from) l = to;
  }
  for (int i = 0; i < kN; ++i) {
    int min_member = i;
    for (int j = 0; j < kN; ++j) {
      EXPECT_EQ(sets.Find(i) == sets.Find(j), label[i] == label[j]);
      if (label[j] == label[i]) min_member = std::min(min_member, j);
    }
    EXPECT_EQ(sets.Find(i), min_member);
  }
}

}  // namespace
}  // namespace lineseg
