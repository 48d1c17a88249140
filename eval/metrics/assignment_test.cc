#include "eval/metrics/assignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <random>
#include <set>

namespace lineseg {
namespace {

// The best total weight over every injective partial map rows -> columns that assigns
// min(n, m) pairs, by exhaustive search (m!/(m-n)! maps; fine for n, m <= 6).
double BruteForceBest(const Eigen::MatrixXd& w) {
  const int n = static_cast<int>(w.rows()), m = static_cast<int>(w.cols());
  if (n > m) return BruteForceBest(w.transpose());
  std::vector<char> used(m, 0);
  double best = -std::numeric_limits<double>::infinity();
  std::function<void(int, double)> recurse = [&](int row, double total) {
    if (row == n) {
      best = std::max(best, total);
      return;
    }
    for (int j = 0; j < m; ++j) {
      if (used[j]) continue;
      used[j] = 1;
      recurse(row + 1, total + w(row, j));
      used[j] = 0;
    }
  };
  recurse(0, 0.0);
  return best;
}

void ExpectValidAssignment(const Eigen::MatrixXd& w, const std::vector<int>& a) {
  ASSERT_EQ(a.size(), static_cast<size_t>(w.rows()));
  std::set<int> cols;
  int assigned = 0;
  for (int c : a) {
    if (c < 0) continue;
    ASSERT_LT(c, w.cols());
    EXPECT_TRUE(cols.insert(c).second) << "column " << c << " assigned twice";
    ++assigned;
  }
  EXPECT_EQ(assigned, std::min(w.rows(), w.cols()));
}

TEST(MaxWeightAssignment, KnownThreeByThree) {
  Eigen::MatrixXd w(3, 3);
  // The greedy choice (0,0)=9 is wrong: the optimum is 8 + 7 + 6 = 21 on (0,1),(1,0),(2,2).
  w << 9, 8, 1,
       7, 1, 1,
       1, 5, 6;
  const std::vector<int> a = MaxWeightAssignment(w);
  EXPECT_EQ(a, (std::vector<int>{1, 0, 2}));
  EXPECT_DOUBLE_EQ(AssignmentWeight(w, a), 21.0);
}

TEST(MaxWeightAssignment, EmptyAndRectangular) {
  EXPECT_TRUE(MaxWeightAssignment(Eigen::MatrixXd(0, 3)).empty());
  EXPECT_EQ(MaxWeightAssignment(Eigen::MatrixXd(2, 0)), (std::vector<int>{-1, -1}));
  Eigen::MatrixXd tall(3, 1);
  tall << 0.1, 0.9, 0.5;
  EXPECT_EQ(MaxWeightAssignment(tall), (std::vector<int>{-1, 0, -1}));
}

TEST(MaxWeightAssignment, MatchesBruteForceOnRandomMatrices) {
  constexpr unsigned kSeed = 20261214;
  std::mt19937 rng(kSeed);
  std::uniform_int_distribution<int> size(1, 6);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::uniform_int_distribution<int> small_int(0, 3);  // many ties
  for (int trial = 0; trial < 500; ++trial) {
    const int n = size(rng), m = size(rng);
    Eigen::MatrixXd w(n, m);
    const bool ties = trial % 2 == 1;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < m; ++j) w(i, j) = ties ? small_int(rng) : value(rng);
    }
    const std::vector<int> a = MaxWeightAssignment(w);
    ExpectValidAssignment(w, a);
    // Sums of up to 6 values in [-1, 1]: rounding differences stay below 1e-12.
    EXPECT_NEAR(AssignmentWeight(w, a), BruteForceBest(w), 1e-12)
        << "trial " << trial << "\n" << w;
  }
}

}  // namespace
}  // namespace lineseg
