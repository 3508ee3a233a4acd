// The rigid–flexible structure: one ANCF shell tube, NCF rigid bodies and the constraints that
// join them (seed Fig. 2, §1.3–1.4). Immutable once built; evaluations are free functions of the
// state. Coordinates: the tube's first (ShellModel layout), then 12 per body in the order of
// `bodies()` (offset in BodyModel::offset).
#pragma once

#include <Eigen/Sparse>
#include <string>
#include <vector>

#include "core/assembly/fixed_pattern.hpp"
#include "core/body/ncf_body.hpp"
#include "core/constraints/constraint_set.hpp"
#include "core/model/analysis_choices.hpp"
#include "core/model/rotating_frame.hpp"
#include "core/model/shell_model.hpp"
#include "core/shell/pressure_load.hpp"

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

/// The load state of the structure in a frame that turns about Z at Ω with rate of change Ω̇,
/// inflated to P (seed §3; docs/theory/rotating_frame_and_linearization.md §1–3). Statics and
/// modal analysis have Ω̇ = 0.
struct LoadState {
  double spin = 0.0;               ///< Ω (rad/s)
  double pressure = 0.0;           ///< P (Pa), gauge pressure inside the tube
  double spin_acceleration = 0.0;  ///< Ω̇ (rad/s²)
};

/// Reused buffers of the tangent assembly (SystemModel::add_tangent): after the first call no
/// evaluation allocates. One per caller (not shared between threads).
struct TangentWorkspace {
  SparseMatrix tube;                     ///< the tube's block, pattern of make_matrix(tube())
  Eigen::VectorXd force;                 ///< the tube's elastic force, computed alongside (unused)
  assembly::Triplets extra;              ///< caps' pressure stiffness, Σλ∇²Φ
  assembly::FixedPatternAssembler::BlockSlots tube_slots, centrifugal_slots, euler_slots;
};

/// A pressurized flat face of a body: the part of the face inside a tube end ring, which closes
/// the gas volume (docs/theory/follower_pressure_and_caps.md §2–3).
struct CapModel {
  std::string name;  ///< e.g. "tube.ends.root on hub"
  int body = 0;      ///< index into bodies()
  shell::PressureCap cap;
};

class SystemModel {
 public:
  SystemModel(ShellModel tube, std::vector<BodyModel> bodies, constraints::ConstraintSet constraints,
              std::vector<CapModel> caps = {}, SolverChoices solver = {});

  /// Which sparse factorizations the solvers of this model use (the scenario's `solver:`).
  const SolverChoices& solver_choices() const { return solver_; }

  const ShellModel& tube() const { return tube_; }
  const std::vector<BodyModel>& bodies() const { return bodies_; }
  const constraints::ConstraintSet& constraints() const { return constraints_; }
  const std::vector<CapModel>& caps() const { return caps_; }
  int n_coordinates() const { return n_; }
  int n_tube_coordinates() const { return tube_.n_coordinates(); }
  /// false for rigid bodies alone (a scenario without `tube:`): the shell has no elements.
  bool has_tube() const { return tube_.n_elements() > 0; }
  const Eigen::VectorXd& reference_coordinates() const { return q0_; }
  double total_mass() const;

  /// M = blockdiag(M_tube, M̂_b ⊗ I3, …).
  /// The constants of the model, built once with it: M (shell + NCF bodies, M = m̂ ⊗ I3), the
  /// rotating-frame matrices G and Pc of M (rotating_frame.hpp), and the stiffness scale
  /// s = mean|diag K(q̄)| that scales the constraint rows of every KKT system (statics, DAE).
  const SparseMatrix& mass_matrix() const { return M_; }
  const RotatingFrameMatrices& frame_matrices() const { return frame_; }
  double stiffness_scale() const { return stiffness_scale_; }
  /// Elastic force F(q) (n; zero on body coordinates).
  Eigen::VectorXd elastic_force(const Eigen::VectorXd& q) const;
  /// Follower pressure load Q(q) (n) for gauge pressure P: tube wall (pressure_load.hpp, P1) plus
  /// the caps (P6).
  Eigen::VectorXd pressure_load(const Eigen::VectorXd& q, double pressure) const;
  /// Gas volume enclosed by the tube wall and the caps (m³; meaningful when both ends are capped).
  double enclosed_volume(const Eigen::VectorXd& q) const;
  /// K_T = F_q − P Q̂_q (+ Σ λ_k ∇²Φ_k when constraint_hessian), docs/theory/rotating_frame_and_linearization.md §3.1:
  /// tangent() at Ω = Ω̇ = 0. `lambda` may be empty (all zero).
  SparseMatrix tangent_stiffness(const Eigen::VectorXd& q, const Eigen::VectorXd& lambda, double pressure = 0.0,
                                 bool constraint_hessian = true) const {
    return tangent(q, lambda, LoadState{0.0, pressure, 0.0}, constraint_hessian);
  }
  /// K_T(q̄) at the reference, unloaded: a constant of the model (the lone tube's modal stiffness,
  /// the Rayleigh damping's K_0).
  const SparseMatrix& reference_stiffness() const { return K0_; }
  /// Φ_q(q) (m × n).
  SparseMatrix constraint_jacobian(const Eigen::VectorXd& q) const;
  /// The same into J, in place (no allocation) once J holds an earlier result.
  void constraint_jacobian(const Eigen::VectorXd& q, SparseMatrix& J) const;

  // The one evaluation of the structure in its frame, read by the statics Newton KKT, the DAE
  // (both formulations, and its consistent initial values) and the modal linearization
  // (docs/architecture.md). Everything that depends on the velocity or on loads other than the
  // pressure (thrusters, gravity, damping: external_loads.hpp) is the DAE's.

  /// R(q) = F(q) − Q_p(q, P) − Ω²Pc q + Ω̇ G q into r (resized): the elastic, pressure and
  /// frame forces that an equilibrium balances with −Φ_qᵀλ and a motion with −M q̈ − 2ΩG q̇
  /// (docs/theory/rotating_frame_and_linearization.md §1–2).
  void residual_force(const Eigen::VectorXd& q, const LoadState& load, Eigen::VectorXd& r) const;
  /// ∂R/∂q + Σλ_k∇²Φ_k = K_T − Ω²Pc + Ω̇G (the Hessian term only with `constraint_hessian`),
  /// times `scale`, added at (r0, c0) of an assembly in progress.
  void add_tangent(const Eigen::VectorXd& q, const Eigen::VectorXd& lambda, const LoadState& load,
                   bool constraint_hessian, assembly::FixedPatternAssembler& into, int r0, int c0,
                   TangentWorkspace& work) const;
  /// The same as a matrix (n × n), for the linearization and the model's own constants.
  SparseMatrix tangent(const Eigen::VectorXd& q, const Eigen::VectorXd& lambda, const LoadState& load,
                       bool constraint_hessian = true) const;

 private:
  ShellModel tube_;
  std::vector<BodyModel> bodies_;
  constraints::ConstraintSet constraints_;
  std::vector<CapModel> caps_;
  SolverChoices solver_;
  std::vector<shell::PressureReference> pressure_refs_;  ///< one per distinct element size
  std::vector<int> pressure_ref_of_;                     ///< element → index into pressure_refs_
  int n_ = 0;
  Eigen::VectorXd q0_;
  SparseMatrix M_;
  RotatingFrameMatrices frame_;
  double stiffness_scale_ = 0.0;
  SparseMatrix K0_;

  SparseMatrix build_mass_matrix() const;
  /// Q += scale · Q_p(q, P), without allocating.
  void add_pressure_load(const Eigen::VectorXd& q, double pressure, double scale, Eigen::VectorXd& Q) const;
};

}  // namespace spinflate::model
