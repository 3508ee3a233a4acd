#include "modal/constrained/mode_normalization.hpp"

#include <cmath>
#include <complex>

namespace spinflate::modal {

void normalize_mode(Eigen::VectorXcd& v, const Eigen::SparseMatrix<double>& M) {
  const Eigen::VectorXd a = v.real(), b = v.imag();
  const Eigen::VectorXd Ma = M * a, Mb = M * b;
  const double A = a.dot(Ma), B = b.dot(Mb), C = a.dot(Mb);
  const double mass = A + B;  // vᴴ M v (real for symmetric M)
  const double norm = mass > 0.0 ? std::sqrt(mass) : v.norm();
  if (!(norm > 0.0)) return;
  const double theta = 0.5 * std::atan2(-2.0 * C, A - B);
  v *= std::polar(1.0 / norm, theta);
  Eigen::Index imax = 0;
  v.real().cwiseAbs().maxCoeff(&imax);
  if (v(imax).real() < 0.0) v = -v;
}

}  // namespace spinflate::modal
