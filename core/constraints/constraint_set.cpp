#include "core/constraints/constraint_set.hpp"

#include <algorithm>

namespace spinflate::constraints {

namespace {
template <class K>
Eigen::Matrix<double, K::kCoords, 1> gather(const K& k, const Eigen::VectorXd& q) {
  Eigen::Matrix<double, K::kCoords, 1> x;
  for (int i = 0; i < K::kCoords; ++i) x(i) = q(k.coords[static_cast<size_t>(i)]);
  return x;
}
}  // namespace

const std::string& ConstraintSet::row_owner(int row) const {
  auto it = std::upper_bound(owners_.begin(), owners_.end(), row,
                             [](int r, const std::pair<int, std::string>& o) { return r < o.first; });
  if (it == owners_.begin() || row >= m_) throw std::out_of_range("ConstraintSet::row_owner");
  return std::prev(it)->second;
}

Eigen::VectorXd ConstraintSet::residual(const Eigen::VectorXd& q) const {
  Eigen::VectorXd phi(m_);
  for_each([&](const auto& k, int row) {
    using K = std::decay_t<decltype(k)>;
    Eigen::Matrix<double, K::kEquations, 1> p;
    Eigen::Matrix<double, K::kEquations, K::kCoords> j;
    k.evaluate(gather(k, q), p, j);
    phi.segment<K::kEquations>(row) = p;
  });
  return phi;
}

void ConstraintSet::jacobian(const Eigen::VectorXd& q, SparseMatrix& J) const {
  // Every entry a kernel can touch is stored, numerical zeros included, so the pattern of J does
  // not depend on q. Rebuilt from triplets: the constraints touch few coordinates.
  std::vector<Eigen::Triplet<double>> trip;
  for_each([&](const auto& k, int row) {
    using K = std::decay_t<decltype(k)>;
    Eigen::Matrix<double, K::kEquations, 1> p;
    Eigen::Matrix<double, K::kEquations, K::kCoords> j;
    k.evaluate(gather(k, q), p, j);
    for (int r = 0; r < K::kEquations; ++r)
      for (int c = 0; c < K::kCoords; ++c) trip.emplace_back(row + r, k.coords[static_cast<size_t>(c)], j(r, c));
  });
  if (J.rows() != m_ || J.cols() != n_) J.resize(m_, n_);
  J.setFromTriplets(trip.begin(), trip.end());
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
