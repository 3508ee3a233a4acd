#include "core/model/shell_model.hpp"

#include <stdexcept>

#include "core/shell/ancf_reduced_shell_kinematics.hpp"

namespace spinflate::model {

namespace {

std::vector<int> element_vector_indices(const mesh::ShellMesh& m) {
  std::vector<int> ev;
  ev.reserve(m.elements.size() * shell::kVectorsPerElement);
  for (const auto& el : m.elements)
    for (int ln = 0; ln < shell::kNodesPerElement; ++ln)
      for (int k = 0; k < 3; ++k) ev.push_back(3 * el[static_cast<size_t>(ln)] + k);
  return ev;
}

Eigen::VectorXd stack_coordinates(const mesh::ShellMesh& m) {
  Eigen::VectorXd q(9 * m.n_nodes);
  for (int n = 0; n < m.n_nodes; ++n) q.segment<9>(9 * n) = m.node_coords[static_cast<size_t>(n)];
  return q;
}

}  // namespace

ShellModel::ShellModel(mesh::ShellMesh mesh, const shell::ShellMaterial& material, int quadrature)
    : mesh_(std::move(mesh)),
      material_(material),
      quadrature_(quadrature),
      q0_(stack_coordinates(mesh_)),
      pattern_(3 * mesh_.n_nodes, shell::kVectorsPerElement, element_vector_indices(mesh_)) {
  refs_.reserve(mesh_.elements.size());
  for (int e = 0; e < pattern_.n_elements(); ++e) {
    refs_.push_back(shell::make_shell_reference(gather(e, q0_), mesh_.element_a[static_cast<size_t>(e)],
                                                mesh_.element_b[static_cast<size_t>(e)], material_, quadrature_));
  }
}

shell::ElementVector ShellModel::gather(int e, const Eigen::VectorXd& q) const {
  shell::ElementVector ev;
  const int* vec = pattern_.element_vectors(e);
  for (int j = 0; j < shell::kVectorsPerElement; ++j) ev.segment<3>(3 * j) = q.segment<3>(3 * vec[j]);
  return ev;
}

double ShellModel::total_mass() const {
  double area = 0.0;
  for (const auto& r : refs_) area += r.area;
  return area * material_.density * material_.thickness;
}

SparseMatrix make_matrix(const ShellModel& model) { return model.pattern().make_matrix(); }

void assemble_mass(const ShellModel& model, SparseMatrix& A) {
  std::fill(A.valuePtr(), A.valuePtr() + A.nonZeros(), 0.0);
  shell::ElementMatrix me;
  for (int e = 0; e < model.n_elements(); ++e) {
    const auto& ms = model.element_reference(e).mass_scalar;
    me.setZero();
    for (int j = 0; j < shell::kVectorsPerElement; ++j)
      for (int k = 0; k < shell::kVectorsPerElement; ++k)
        for (int i = 0; i < 3; ++i) me(3 * j + i, 3 * k + i) = ms(j, k);
    model.pattern().scatter(e, me.data(), A);
  }
}

double elastic_energy(const ShellModel& model, const Eigen::VectorXd& q) {
  double u = 0.0;
  for (int e = 0; e < model.n_elements(); ++e) u += shell::shell_energy(model.element_reference(e), model.gather(e, q));
  return u;
}

void assemble_elastic_force(const ShellModel& model, const Eigen::VectorXd& q, Eigen::VectorXd& force) {
  force.setZero(model.n_coordinates());
  add_elastic_force(model, q, force);
}

void add_elastic_force(const ShellModel& model, const Eigen::VectorXd& q, Eigen::Ref<Eigen::VectorXd> force) {
  if (force.size() < model.n_coordinates() || q.size() < model.n_coordinates())
    throw std::invalid_argument("add_elastic_force: q or force is shorter than the tube's coordinates");
  shell::ElementVector fe;
  for (int e = 0; e < model.n_elements(); ++e) {
    shell::shell_force(model.element_reference(e), model.gather(e, q), fe);
    const int* vec = model.pattern().element_vectors(e);
    for (int j = 0; j < shell::kVectorsPerElement; ++j) force.segment<3>(3 * vec[j]) += fe.segment<3>(3 * j);
  }
}

void assemble_elastic_force_stiffness(const ShellModel& model, const Eigen::VectorXd& q, Eigen::VectorXd& force,
                                      SparseMatrix& K) {
  if (K.nonZeros() != model.pattern().nnz() || K.rows() != model.n_coordinates())
    throw std::invalid_argument("assemble_elastic_force_stiffness: K does not have the model's pattern");
  force.setZero(model.n_coordinates());
  std::fill(K.valuePtr(), K.valuePtr() + K.nonZeros(), 0.0);
  for (const auto& colour : model.pattern().colours()) {
    const int n = static_cast<int>(colour.size());
#if defined(SPINFLATE_HAVE_OPENMP)
#pragma omp parallel for schedule(static)
#endif
    for (int idx = 0; idx < n; ++idx) {
      const int e = colour[static_cast<size_t>(idx)];
      shell::ElementVector fe;
      shell::ElementMatrix ke;
      shell::shell_force_stiffness(model.element_reference(e), model.gather(e, q), fe, ke);
      model.pattern().scatter(e, ke.data(), K);
      const int* vec = model.pattern().element_vectors(e);
      for (int j = 0; j < shell::kVectorsPerElement; ++j) force.segment<3>(3 * vec[j]) += fe.segment<3>(3 * j);
    }
  }
}

}  // namespace spinflate::model
