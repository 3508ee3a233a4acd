#include "core/model/system_model.hpp"

#include <stdexcept>

namespace spinflate::model {

namespace {
// Appends the values of a sparse matrix as triplets, shifted by `offset` in rows and columns.
void append(const SparseMatrix& A, int offset, std::vector<Eigen::Triplet<double>>& t) {
  for (int c = 0; c < A.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(A, c); it; ++it)
      t.emplace_back(static_cast<int>(it.row()) + offset, static_cast<int>(it.col()) + offset, it.value());
}
}  // namespace

SystemModel::SystemModel(ShellModel tube, std::vector<BodyModel> bodies, constraints::ConstraintSet constraints)
    : tube_(std::move(tube)), bodies_(std::move(bodies)), constraints_(std::move(constraints)) {
  n_ = tube_.n_coordinates() + body::kNcfCoords * static_cast<int>(bodies_.size());
  if (constraints_.n_coordinates() != n_)
    throw std::invalid_argument("SystemModel: the constraint set was built for another coordinate count");
  q0_.resize(n_);
  q0_.head(tube_.n_coordinates()) = tube_.reference_coordinates();
  for (size_t b = 0; b < bodies_.size(); ++b) {
    const int expected = tube_.n_coordinates() + body::kNcfCoords * static_cast<int>(b);
    if (bodies_[b].offset != expected) throw std::invalid_argument("SystemModel: body offsets out of order");
    q0_.segment<body::kNcfCoords>(expected) = body::reference_coordinates(bodies_[b].frame);
  }
}

double SystemModel::total_mass() const {
  double m = tube_.total_mass();
  for (const auto& b : bodies_) m += b.inertia.mass;
  return m;
}

SparseMatrix SystemModel::mass_matrix() const {
  SparseMatrix Mt = make_matrix(tube_);
  assemble_mass(tube_, Mt);
  std::vector<Eigen::Triplet<double>> t;
  append(Mt, 0, t);
  for (const auto& b : bodies_) {
    const body::NcfMatrix mb = body::ncf_mass_matrix(b.mass_scalar);
    for (int i = 0; i < body::kNcfCoords; ++i)
      for (int j = 0; j < body::kNcfCoords; ++j)
        if (mb(i, j) != 0.0) t.emplace_back(b.offset + i, b.offset + j, mb(i, j));
  }
  SparseMatrix M(n_, n_);
  M.setFromTriplets(t.begin(), t.end());
  return M;
}

SparseMatrix SystemModel::tangent_stiffness(const Eigen::VectorXd& q, const Eigen::VectorXd& lambda) const {
  SparseMatrix Kt = make_matrix(tube_);
  Eigen::VectorXd F;
  assemble_elastic_force_stiffness(tube_, q.head(tube_.n_coordinates()), F, Kt);
  std::vector<Eigen::Triplet<double>> t;
  append(Kt, 0, t);
  if (lambda.size() > 0) {
    if (lambda.size() != constraints_.n_equations())
      throw std::invalid_argument("tangent_stiffness: lambda has the wrong size");
    constraints_.hessian_weighted(lambda, t);
  }
  SparseMatrix K(n_, n_);
  K.setFromTriplets(t.begin(), t.end());
  return K;
}

SparseMatrix SystemModel::constraint_jacobian(const Eigen::VectorXd& q) const {
  SparseMatrix J;
  constraints_.jacobian(q, J);
  return J;
}

}  // namespace spinflate::model
