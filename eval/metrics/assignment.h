#pragma once
// Optimal one-to-one assignment (the Hungarian method of Kuhn and Munkres).
//
//   H. W. Kuhn, "The Hungarian method for the assignment problem", Naval Research
//   Logistics Quarterly 2, 1955. J. Munkres, "Algorithms for the assignment and
//   transportation problems", J. SIAM 5(1), 1957.
//
// Given an n x m weight matrix W (any n, m, entries finite), finds an injective partial map
// rows -> columns that maximises the total weight sum_i W(i, a(i)). With n <= m every row
// is assigned; with n > m every column is. The implementation is the O(n^2 m) shortest
// augmenting path form with dual potentials (u for rows, v for columns): rows are added one
// at a time, and each addition runs a Dijkstra-like search over reduced costs
// c(i, j) - u(i) - v(j) >= 0 on the cost c = max(W) - W.

#include <Eigen/Core>
#include <vector>

namespace lineseg {

// assignment[i] is the column assigned to row i, or -1 when row i is unassigned (only when
// rows > cols). Ties between equally good assignments are broken deterministically.
std::vector<int> MaxWeightAssignment(const Eigen::MatrixXd& weights);

// The total weight of an assignment as returned above.
double AssignmentWeight(const Eigen::MatrixXd& weights, const std::vector<int>& assignment);

}  // namespace lineseg
