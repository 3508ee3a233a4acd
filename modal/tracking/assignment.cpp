#include "modal/tracking/assignment.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace spinflate::modal {

namespace {

// Minimum-cost assignment of every row of `cost` [n, m], n ≤ m, to a distinct column.
//
// Dual form: find potentials u (rows) and v (columns) with u_i + v_j ≤ c_ij for all pairs; an
// assignment using only "tight" pairs (u_i + v_j = c_ij) is then optimal, since its cost equals
// Σu + Σv, a lower bound on every assignment. Rows are added one at a time. For a new row, a
// Dijkstra-like search grows an alternating tree over columns (free row → column → the row
// assigned to it → column …) using reduced costs c_ij − u_i − v_j ≥ 0; each time the cheapest
// slack `delta` is spent, the potentials on the tree move by delta so that a new pair becomes
// tight and all others stay feasible. When the search reaches a free column, flipping the path
// gives one more assigned row. Column m is a virtual column that holds the new row during its
// search, which keeps the loop uniform.
std::vector<int> min_cost_rows_to_columns(const Eigen::MatrixXd& cost) {
  const int n = static_cast<int>(cost.rows());
  const int m = static_cast<int>(cost.cols());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n, 0.0), v(m + 1, 0.0);
  std::vector<int> row_of(m + 1, -1);  // row assigned to each column, -1 if free
  std::vector<int> parent(m + 1, m);   // previous column on the alternating path

  for (int r = 0; r < n; ++r) {
    row_of[m] = r;
    int col = m;
    std::vector<double> slack(m + 1, inf);  // least reduced cost from the tree to each column
    std::vector<char> in_tree(m + 1, 0);
    while (row_of[col] != -1) {
      in_tree[col] = 1;
      const int i = row_of[col];
      double delta = inf;
      int next = -1;
      for (int j = 0; j < m; ++j) {
        if (in_tree[j]) continue;
        const double reduced = cost(i, j) - u[i] - v[j];
        if (reduced < slack[j]) {
          slack[j] = reduced;
          parent[j] = col;
        }
        if (slack[j] < delta) {
          delta = slack[j];
          next = j;
        }
      }
      // n ≤ m guarantees a column outside the tree, so next ≥ 0 and delta is finite.
      for (int j = 0; j <= m; ++j) {
        if (in_tree[j]) {
          u[row_of[j]] += delta;
          v[j] -= delta;
        } else {
          slack[j] -= delta;
        }
      }
      col = next;
    }
    // col is free: shift the assignments back along the path to the virtual column.
    while (col != m) {
      const int p = parent[col];
      row_of[col] = row_of[p];
      col = p;
    }
  }

  std::vector<int> column_of(n, -1);
  for (int j = 0; j < m; ++j)
    if (row_of[j] >= 0) column_of[row_of[j]] = j;
  return column_of;
}

}  // namespace

std::vector<int> max_weight_assignment(const Eigen::MatrixXd& w) {
  for (Eigen::Index j = 0; j < w.cols(); ++j)
    for (Eigen::Index i = 0; i < w.rows(); ++i)
      if (!std::isfinite(w(i, j)))
        throw std::invalid_argument("max_weight_assignment: weight (" + std::to_string(i) + ", " +
                                    std::to_string(j) + ") is " + std::to_string(w(i, j)));
  const int rows = static_cast<int>(w.rows());
  const int cols = static_cast<int>(w.cols());
  if (rows == 0) return {};
  if (cols == 0) return std::vector<int>(rows, -1);

  // Maximizing Σw is minimizing Σ(−w). With more rows than columns, assign columns to rows on
  // the transpose and invert the result; the unmatched rows keep -1.
  if (rows <= cols) return min_cost_rows_to_columns(-w);
  const std::vector<int> row_of_column = min_cost_rows_to_columns(-w.transpose());
  std::vector<int> result(rows, -1);
  for (int j = 0; j < cols; ++j) result[row_of_column[j]] = j;
  return result;
}

}  // namespace spinflate::modal
