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

/// The operating point of the spinning, inflated structure: the frame turns about Z at Ω and the
/// tube is inflated to P (seed §3; docs/theory/rotating_frame_and_linearization.md §1–3).
struct LoadState {
  double spin = 0.0;      ///< Ω (rad/s)
  double pressure = 0.0;  ///< P (Pa), gauge pressure inside the tube
};

/// Which stiffness the linearization uses (docs/theory/model_facts.md §4.2). Correct: K_T = F_q − Q_q − Ω²Pc + Σλ∇²Φ
/// (docs/theory/rotating_frame_and_linearization.md §3). Seed: the seed's Eq. (28) as written, without the constraint-Hessian term.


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
              std::vector<CapModel> caps = {});

  const ShellModel& tube() const { return tube_; }
  const std::vector<BodyModel>& bodies() const { return bodies_; }
  const constraints::ConstraintSet& constraints() const { return constraints_; }
  const std::vector<CapModel>& caps() const { return caps_; }
  int n_coordinates() const { return n_; }
  int n_tube_coordinates() const { return tube_.n_coordinates(); }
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
  /// K_T = F_q − P Q̂_q (+ Σ λ_k ∇²Φ_k when constraint_hessian), docs/theory/rotating_frame_and_linearization.md §3.1; the centrifugal
  /// −Ω²Pc is added by the caller (rotating_frame.hpp). `lambda` may be empty (all zero).
  SparseMatrix tangent_stiffness(const Eigen::VectorXd& q, const Eigen::VectorXd& lambda, double pressure = 0.0,
                                 bool constraint_hessian = true) const;
  /// The same K_T in two parts, for callers that scatter into a fixed pattern: the tube's block
  /// (n_tube × n_tube, always the pattern of make_matrix(tube())) in `tube`, and the rest (cap
  /// pressure stiffness, Σλ∇²Φ) appended to `extra` as global triplets. tangent_stiffness is
  /// their sum.
  void tangent_stiffness_parts(const Eigen::VectorXd& q, const Eigen::VectorXd& lambda, double pressure,
                               bool constraint_hessian, SparseMatrix& tube,
                               std::vector<Eigen::Triplet<double>>& extra) const;
  /// Φ_q(q) (m × n).
  SparseMatrix constraint_jacobian(const Eigen::VectorXd& q) const;

 private:
  ShellModel tube_;
  std::vector<BodyModel> bodies_;
  constraints::ConstraintSet constraints_;
  std::vector<CapModel> caps_;
  std::vector<shell::PressureReference> pressure_refs_;  ///< one per distinct element size
  std::vector<int> pressure_ref_of_;                     ///< element → index into pressure_refs_
  int n_ = 0;
  Eigen::VectorXd q0_;
  SparseMatrix M_;
  RotatingFrameMatrices frame_;
  double stiffness_scale_ = 0.0;

  SparseMatrix build_mass_matrix() const;
};

}  // namespace spinflate::model
