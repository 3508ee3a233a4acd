// The rigid–flexible structure: one ANCF shell tube, NCF rigid bodies and the constraints that
// join them (seed Fig. 2, §1.3–1.4). Immutable once built; evaluations are free functions of the
// state. Coordinates: the tube's first (ShellModel layout), then 12 per body in the order of
// `bodies()` (offset in BodyModel::offset).
#pragma once

#include <Eigen/Sparse>
#include <string>
#include <vector>

#include "core/body/ncf_body.hpp"
#include "core/constraints/constraint_set.hpp"
#include "core/model/shell_model.hpp"

namespace spinflate::model {

/// A rigid body as the system holds it.
struct BodyModel {
  std::string name;
  body::NcfBodyFrame frame;          ///< reference placement = body frame (ncf_body.hpp)
  body::RigidInertia inertia;
  body::NcfScalarMatrix mass_scalar; ///< M̂ with M = M̂ ⊗ I3
  int offset = 0;                    ///< first global coordinate
  /// Surface for viewing: vertices (reference, global) and quads over them.
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 4>> faces;
};

class SystemModel {
 public:
  SystemModel(ShellModel tube, std::vector<BodyModel> bodies, constraints::ConstraintSet constraints);

  const ShellModel& tube() const { return tube_; }
  const std::vector<BodyModel>& bodies() const { return bodies_; }
  const constraints::ConstraintSet& constraints() const { return constraints_; }
  int n_coordinates() const { return n_; }
  int n_tube_coordinates() const { return tube_.n_coordinates(); }
  const Eigen::VectorXd& reference_coordinates() const { return q0_; }
  double total_mass() const;

  /// M = blockdiag(M_tube, M̂_b ⊗ I3, …).
  SparseMatrix mass_matrix() const;
  /// K_T = ∂F/∂q of the tube (bodies carry no elastic force) + Σ λ_k ∇²Φ_k (THEORY §3.3).
  /// `lambda` may be empty (all multipliers zero, as in the unloaded reference state).
  SparseMatrix tangent_stiffness(const Eigen::VectorXd& q, const Eigen::VectorXd& lambda) const;
  /// Φ_q(q) (m × n).
  SparseMatrix constraint_jacobian(const Eigen::VectorXd& q) const;

 private:
  ShellModel tube_;
  std::vector<BodyModel> bodies_;
  constraints::ConstraintSet constraints_;
  int n_ = 0;
  Eigen::VectorXd q0_;
};

}  // namespace spinflate::model
