// Optimal one-to-one assignment of rows to columns maximizing the total weight (the linear
// assignment problem), by the Hungarian method of Kuhn (1955) and Munkres (1957) in its
// shortest-augmenting-path form with dual potentials, O(rows² · cols) for rows ≤ cols.
//
// Used to match tracked modes (rows) to the current roots (columns) by MAC (docs/theory/tracking_and_critical_points.md §2). A greedy
// match (take the largest entry, strike its row and column, repeat) is not optimal: for
// w = [[0.9, 0.8], [0.8, 0.1]] it picks 0.9 + 0.1 = 1.0, the optimum is 0.8 + 0.8 = 1.6.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace spinflate::modal {

/// w: [rows, cols] weights. Returns, for each row, its column, or -1.
///  * rows ≤ cols: every row gets a distinct column, and Σ w(i, result[i]) is maximal;
///  * rows > cols: every column is used by exactly one row, the other rows get -1, and the sum
///    over assigned rows is maximal.
/// Ties are broken arbitrarily (but deterministically). Throws std::invalid_argument when a
/// weight is NaN or infinite.
std::vector<int> max_weight_assignment(const Eigen::MatrixXd& w);

}  // namespace spinflate::modal
