#include "eval/metrics/assignment.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace lineseg {
namespace {

// Minimum-cost assignment of every row of `cost` (n <= m) to a distinct column.
// Columns are numbered 1..m internally, column 0 is the virtual start of each augmenting
// search; row_of_col[j] is the row holding column j (or -1).
std::vector<int> MinCostRowsToColumns(const Eigen::MatrixXd& cost) {
  const int n = static_cast<int>(cost.rows());
  const int m = static_cast<int>(cost.cols());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<int> row_of_col(m + 1, -1);  // index 0: the row being inserted
  std::vector<int> previous_col(m + 1, 0);
  std::vector<double> min_slack(m + 1);
  std::vector<char> used(m + 1);
  for (int row = 0; row < n; ++row) {
    row_of_col[0] = row;
    int col = 0;
    std::fill(min_slack.begin(), min_slack.end(), kInf);
    std::fill(used.begin(), used.end(), 0);
    // Grow a tree of tight edges from the new row until it reaches a free column.
    do {
      used[col] = 1;
      const int i = row_of_col[col];
      double delta = kInf;
      int next_col = -1;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double reduced = cost(i, j - 1) - u[i + 1] - v[j];
        if (reduced < min_slack[j]) {
          min_slack[j] = reduced;
          previous_col[j] = col;
        }
        if (min_slack[j] < delta) {
          delta = min_slack[j];
          next_col = j;
        }
      }
      // Shift the potentials so that the cheapest frontier edge becomes tight; reduced
      // costs stay non-negative on every edge and zero on the tree.
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[row_of_col[j] + 1] += delta;
          v[j] -= delta;
        } else {
          min_slack[j] -= delta;
        }
      }
      col = next_col;
    } while (row_of_col[col] != -1);
    // Flip the augmenting path back to the virtual column 0.
    do {
      const int prev = previous_col[col];
      row_of_col[col] = row_of_col[prev];
      col = prev;
    } while (col != 0);
  }
  std::vector<int> col_of_row(n, -1);
  for (int j = 1; j <= m; ++j) {
    if (row_of_col[j] >= 0) col_of_row[row_of_col[j]] = j - 1;
  }
  return col_of_row;
}

}  // namespace

std::vector<int> MaxWeightAssignment(const Eigen::MatrixXd& weights) {
  const int n = static_cast<int>(weights.rows());
  const int m = static_cast<int>(weights.cols());
  if (n == 0 || m == 0) return std::vector<int>(n, -1);
  if (!weights.allFinite()) {
    throw std::invalid_argument("MaxWeightAssignment: weights must be finite");
  }
  // Maximising W is minimising max(W) - W, whose entries are >= 0.
  const Eigen::MatrixXd cost = weights.maxCoeff() - weights.array();
  if (n <= m) return MinCostRowsToColumns(cost);
  const std::vector<int> row_of_col = MinCostRowsToColumns(cost.transpose());
  std::vector<int> col_of_row(n, -1);
  for (int j = 0; j < m; ++j) col_of_row[row_of_col[j]] = j;
  return col_of_row;
}

double AssignmentWeight(const Eigen::MatrixXd& weights, const std::vector<int>& assignment) {
  double total = 0.0;
  for (size_t i = 0; i < assignment.size(); ++i) {
    if (assignment[i] >= 0) total += weights(static_cast<int>(i), assignment[i]);
  }
  return total;
}

}  // namespace lineseg
