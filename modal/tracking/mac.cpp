#include "modal/tracking/mac.hpp"

#include <algorithm>
#include <complex>
#include <stdexcept>
#include <string>

namespace spinflate::modal {

Eigen::MatrixXd mac_matrix(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b,
                           const Eigen::SparseMatrix<double>* M) {
  const Eigen::Index n = a.rows();
  if (b.rows() != n)
    throw std::invalid_argument("mac_matrix: a has " + std::to_string(n) + " rows, b has " +
                                std::to_string(b.rows()));
  if (M && (M->rows() != n || M->cols() != n))
    throw std::invalid_argument("mac_matrix: M is " + std::to_string(M->rows()) + "x" +
                                std::to_string(M->cols()) + ", shapes have " + std::to_string(n) + " rows");

  // M is real, so M x = M Re x + i M Im x; this avoids a complex copy of M.
  const auto weigh = [M](const Eigen::MatrixXcd& x) -> Eigen::MatrixXcd {
    if (!M) return x;
    Eigen::MatrixXcd y(x.rows(), x.cols());
    y.real() = (*M) * x.real();
    y.imag() = (*M) * x.imag();
    return y;
  };
  const Eigen::MatrixXcd Ma = weigh(a);
  const Eigen::MatrixXcd Mb = weigh(b);

  // Cross products a_iᴴ M b_j for all pairs at once; the squared norms are the (real) diagonals
  // aᴴ M a and bᴴ M b, computed column by column.
  const Eigen::MatrixXcd cross = a.adjoint() * Mb;
  Eigen::VectorXd na(a.cols()), nb(b.cols());
  for (Eigen::Index i = 0; i < a.cols(); ++i) na(i) = a.col(i).dot(Ma.col(i)).real();
  for (Eigen::Index j = 0; j < b.cols(); ++j) nb(j) = b.col(j).dot(Mb.col(j)).real();

  Eigen::MatrixXd mac = Eigen::MatrixXd::Zero(a.cols(), b.cols());
  for (Eigen::Index j = 0; j < b.cols(); ++j) {
    if (!(nb(j) > 0.0)) continue;  // zero vector (or in the null space of M): MAC 0
    for (Eigen::Index i = 0; i < a.cols(); ++i) {
      if (!(na(i) > 0.0)) continue;
      // Rounding can push a parallel pair a few ulp above 1; Cauchy–Schwarz says it is ≤ 1.
      mac(i, j) = std::min(1.0, std::norm(cross(i, j)) / (na(i) * nb(j)));
    }
  }
  return mac;
}

}  // namespace spinflate::modal
