#include "core/constraints/constraint_set.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace spinflate::constraints {

namespace {
template <class K>
Eigen::Matrix<double, K::kCoords, 1> gather(const K& k, const Eigen::VectorXd& q) {
  Eigen::Matrix<double, K::kCoords, 1> x;
  for (int i = 0; i < K::kCoords; ++i) x(i) = q(k.coords[static_cast<size_t>(i)]);
  return x;
}
}  // namespace

void ConstraintSet::set_rate(int row, double c) {
  if (row < 0 || row >= m_) throw std::invalid_argument("ConstraintSet::set_rate: no row " + std::to_string(row));
  if (!std::isfinite(c)) throw std::invalid_argument("ConstraintSet::set_rate: a non-finite rate");
  rates_.emplace_back(row, c);
}

Eigen::VectorXd ConstraintSet::rates() const {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(m_);
  for (const auto& [row, rate] : rates_) c(row) = rate;
  return c;
}

const std::string& ConstraintSet::row_owner(int row) const {
  auto it = std::upper_bound(owners_.begin(), owners_.end(), row,
                             [](int r, const std::pair<int, std::string>& o) { return r < o.first; });
  if (it == owners_.begin() || row >= m_) throw std::out_of_range("ConstraintSet::row_owner");
  return std::prev(it)->second;
}

Eigen::VectorXd ConstraintSet::residual(const Eigen::VectorXd& q) const {
  Eigen::VectorXd phi;
  residual(q, phi);
  return phi;
}

void ConstraintSet::residual(const Eigen::VectorXd& q, Eigen::VectorXd& phi) const {
  phi.resize(m_);
  for_each([&](const auto& k, int row) {
    using K = std::decay_t<decltype(k)>;
    Eigen::Matrix<double, K::kEquations, 1> p;
    Eigen::Matrix<double, K::kEquations, K::kCoords> j;
    k.evaluate(gather(k, q), p, j);
    phi.segment<K::kEquations>(row) = p;
  });
}

void ConstraintSet::jacobian(const Eigen::VectorXd& q, SparseMatrix& J) const {
  if (J.rows() == m_ && J.cols() == n_ && J.isCompressed() && fill_jacobian(q, J)) return;
  // Every entry a kernel can touch is stored, numerical zeros included, so the pattern of J does
  // not depend on q: built once from triplets, filled in place afterwards.
  std::vector<Eigen::Triplet<double>> trip;
  for_each([&](const auto& k, int row) {
    using K = std::decay_t<decltype(k)>;
    Eigen::Matrix<double, K::kEquations, 1> p;
    Eigen::Matrix<double, K::kEquations, K::kCoords> j;
    k.evaluate(gather(k, q), p, j);
    for (int r = 0; r < K::kEquations; ++r)
      for (int c = 0; c < K::kCoords; ++c) trip.emplace_back(row + r, k.coords[static_cast<size_t>(c)], j(r, c));
  });
  J.resize(m_, n_);
  J.setFromTriplets(trip.begin(), trip.end());
  J.makeCompressed();
}

bool ConstraintSet::fill_jacobian(const Eigen::VectorXd& q, SparseMatrix& J) const {
  double* values = J.valuePtr();
  const int* outer = J.outerIndexPtr();
  const int* inner = J.innerIndexPtr();
  std::fill(values, values + J.nonZeros(), 0.0);
  bool fits = true;
  for_each([&](const auto& k, int row) {
    using K = std::decay_t<decltype(k)>;
    if (!fits) return;
    Eigen::Matrix<double, K::kEquations, 1> p;
    Eigen::Matrix<double, K::kEquations, K::kCoords> j;
    k.evaluate(gather(k, q), p, j);
    for (int c = 0; c < K::kCoords && fits; ++c) {
      const int col = k.coords[static_cast<size_t>(c)];
      // A kernel's rows are contiguous: find its first row in the column, the others follow.
      const int* it = std::lower_bound(inner + outer[col], inner + outer[col + 1], row);
      if (inner + outer[col + 1] - it < K::kEquations) {
        fits = false;
        break;
      }
      for (int r = 0; r < K::kEquations; ++r) {
        if (it[r] != row + r) {
          fits = false;
          break;
        }
        values[it - inner + r] += j(r, c);
      }
    }
  });
  return fits;
}

void ConstraintSet::hessian_weighted(const Eigen::VectorXd& lambda, std::vector<Eigen::Triplet<double>>& out) const {
  for_each([&](const auto& k, int row) {
    using K = std::decay_t<decltype(k)>;
    Eigen::Matrix<double, K::kCoords, K::kCoords> H;
    k.hessian_weighted(lambda.segment<K::kEquations>(row), H);
    for (int a = 0; a < K::kCoords; ++a)
      for (int b = 0; b < K::kCoords; ++b)
        if (H(a, b) != 0.0) out.emplace_back(k.coords[static_cast<size_t>(a)], k.coords[static_cast<size_t>(b)], H(a, b));
  });
}

}  // namespace spinflate::constraints
