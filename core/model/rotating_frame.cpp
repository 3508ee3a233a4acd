#include "core/model/rotating_frame.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace spinflate::model {

RotatingFrameMatrices rotating_frame_matrices(const Eigen::SparseMatrix<double>& M) {
  if (M.rows() != M.cols() || M.rows() % 3 != 0)
    throw std::invalid_argument("rotating_frame_matrices: M must be square with a multiple of 3 rows");
  const Eigen::SparseMatrix<double> Mc = M;  // compressed column-major copy
  std::vector<Eigen::Triplet<double>> g, p;
  double scale = 0.0;
  for (int c = 0; c < Mc.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(Mc, c); it; ++it) scale = std::max(scale, std::abs(it.value()));
  for (int c = 0; c < Mc.outerSize(); ++c) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(Mc, c); it; ++it) {
      const int row = static_cast<int>(it.row()), col = static_cast<int>(it.col());
      const int i = row % 3, l = col % 3;
      const double m = it.value();
      if (i != l) {
        if (std::abs(m) > 1e-14 * scale)
          throw std::invalid_argument("rotating_frame_matrices: M couples components " + std::to_string(i) + " and " +
                                      std::to_string(l) + " at (" + std::to_string(row) + ", " + std::to_string(col) + ")");
        continue;
      }
      if (i == 0) {
        // The block's m̂ entry; check the other two diagonal entries agree.
        const double my = Mc.coeff(row + 1, col + 1), mz = Mc.coeff(row + 2, col + 2);
        if (std::abs(my - m) > 1e-12 * scale || std::abs(mz - m) > 1e-12 * scale)
          throw std::invalid_argument("rotating_frame_matrices: M is not m̂ ⊗ I3 at block (" + std::to_string(row / 3) +
                                      ", " + std::to_string(col / 3) + ")");
        // E = [[0, −1, 0], [1, 0, 0], [0, 0, 0]], P = diag(1, 1, 0).
        g.emplace_back(row, col + 1, -m);
        g.emplace_back(row + 1, col, m);
        p.emplace_back(row, col, m);
        p.emplace_back(row + 1, col + 1, m);
      }
    }
  }
  RotatingFrameMatrices r;
  r.G.resize(M.rows(), M.cols());
  r.Pc.resize(M.rows(), M.cols());
  r.G.setFromTriplets(g.begin(), g.end());
  r.Pc.setFromTriplets(p.begin(), p.end());
  return r;
}

}  // namespace spinflate::model
