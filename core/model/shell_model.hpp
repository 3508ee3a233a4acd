// A shell structure ready for analysis: mesh, material, per-element reference data and the
// sparsity pattern, immutable once built. Evaluations take the state and caller-owned outputs
// (Pinocchio-style free functions); nothing is cached inside, so threads may share one model.
//
// Coordinate layout: node n owns the 3-vectors r, r_x, r_y at global 3-vector indices 3n, 3n+1,
// 3n+2, i.e. scalar coordinates 9n .. 9n+8. Global M = M̄ ⊗ I3 in this 3-vector order.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/assembly/block_pattern.hpp"
#include "core/mesh/tube_mesh.hpp"
#include "core/shell/ancf_reduced_shell.hpp"

namespace spinflate::model {

using assembly::SparseMatrix;

class ShellModel {
 public:
  ShellModel(mesh::ShellMesh mesh, const shell::ShellMaterial& material, int quadrature);

  const mesh::ShellMesh& mesh() const { return mesh_; }
  const shell::ShellMaterial& material() const { return material_; }
  int quadrature() const { return quadrature_; }
  int n_coordinates() const { return static_cast<int>(q0_.size()); }
  const Eigen::VectorXd& reference_coordinates() const { return q0_; }
  const assembly::BlockPattern& pattern() const { return pattern_; }
  const shell::ShellElementReference& element_reference(int e) const { return refs_[static_cast<size_t>(e)]; }
  int n_elements() const { return static_cast<int>(refs_.size()); }

  /// Element coordinates gathered from the global vector.
  shell::ElementVector gather(int e, const Eigen::VectorXd& q) const;

  /// Total mass (kg), from the reference area.
  double total_mass() const;

 private:
  mesh::ShellMesh mesh_;
  shell::ShellMaterial material_;
  int quadrature_;
  Eigen::VectorXd q0_;
  std::vector<shell::ShellElementReference> refs_;
  assembly::BlockPattern pattern_;
};

/// A zero matrix with the model's pattern, to be filled by the assemble_* functions.
SparseMatrix make_matrix(const ShellModel& model);

/// M = Σ_e m̂_e ⊗ I3 into A (values overwritten; A must have the model's pattern).
void assemble_mass(const ShellModel& model, SparseMatrix& A);

/// Elastic energy U(q) (J).
double elastic_energy(const ShellModel& model, const Eigen::VectorXd& q);

/// Elastic force F(q) = ∂U/∂q (N) into force (resized).
void assemble_elastic_force(const ShellModel& model, const Eigen::VectorXd& q, Eigen::VectorXd& force);
/// The same added into the first n_coordinates() entries of `force`, without allocating; q and
/// force may be a system's vectors, the tube's coordinates first (system_model.hpp).
void add_elastic_force(const ShellModel& model, const Eigen::VectorXd& q, Eigen::Ref<Eigen::VectorXd> force);

/// Elastic force and tangent K_T = ∂F/∂q (values of K overwritten; K must have the model's
/// pattern). Elements are evaluated in parallel by colour when built with OpenMP. q may be a
/// system's coordinates, the tube's first.
void assemble_elastic_force_stiffness(const ShellModel& model, const Eigen::VectorXd& q, Eigen::VectorXd& force,
                                      SparseMatrix& K);

}  // namespace spinflate::model
