// The rigid–flexible structure as a DAE for IDAS (docs/theory/dae_formulations.md §1–2), in the inertial frame or in a
// frame spinning about Z at a rate Ω(t) (constant, prescribed, or re-based by the caller to follow
// the hub: the co-rotating frame of run_transient):
//
//   index 3,  y = [q, v, λ̂]:        F1 = q̇ − v
//                                   F2 = M v̇ + (D + 2ΩG) v + (Ω̇G − Ω²Pc) q + F(q) − Q_p(q, t) − Q_t(q, t) + sΦ_qᵀλ̂
//                                   F3 = s Φ(q)
//   index 2 (GGL), y = [q, v, λ̂, μ]: F1 = q̇ − v + Φ_qᵀ μ,  F2 as above,  F3 = s Φ_q v,  F4 = s Φ(q)
//
// λ = s λ̂ with s = mean|diag K| at the reference (the scaling of the statics and the eigensolver,
// docs/theory/rotating_frame_and_linearization.md §4.2), which keeps the constraint rows and columns of the Newton matrix the size of the
// stiffness ones. Ω̇Gq is the Euler term of a frame that accelerates (docs/theory/rotating_frame_and_linearization.md §1.2: AᵀMÄ =
// Ω̇ m̂⊗E − Ω² m̂⊗P). Q_p: follower pressure P(t) on the wall and caps; Q_t: the body loads —
// thrusters (body-fixed forces at body points) and forces and torques fixed in inertial space; D = α_M M + β_K K_0 Rayleigh damping (K_0 the tangent at the reference).
// All our constraints are affine or quadratic in q, so ∂(Φ_q v)/∂q = Φ_q(v) − Φ_q(0) exactly.
//
// Jacobian ∂F/∂y + c_j ∂F/∂ẏ (blocks; H(w) = Σ w_k∇²Φ_k, K_T = F_q − ∂Q_p/∂q − ∂Q_t/∂q):
//   [c_j I + H(μ)    −I                    0        Φ_qᵀ ]
//   [K_T + sH(λ̂) + Ω̇G − Ω²Pc   c_j M + D + 2ΩG   sΦ_qᵀ   0   ]
//   [s(Φ_q(v) − Φ_q(0))   sΦ_q               0        0   ]     (index 3: F3 = sΦ has the row [sΦ_q, 0, 0])
//   [sΦ_q            0                     0        0    ]
// assembled into a pattern fixed at construction (the union over all values), so KLU's symbolic
// analysis is done once.
#pragma once

#include <functional>
#include <vector>

#include "core/model/external_loads.hpp"
#include "core/model/system_model.hpp"
#include "integrators/dae/ida_integrator.hpp"

namespace spinflate::integrators {

/// Thrusters are loads of the model (core/model/external_loads.hpp).
using Thruster = model::Thruster;

struct MultibodyDaeOptions {
  using Formulation = model::DaeFormulation;
  Formulation formulation = Formulation::Index2;
  double spin = 0.0;                          ///< Ω of the frame (rad/s) when `spin_rate` is empty; 0: inertial frame
  std::function<double(double t)> spin_rate;          ///< Ω(t) (rad/s) of the frame; empty: the constant `spin`
  std::function<double(double t)> spin_acceleration;  ///< Ω̇(t) (rad/s²), the derivative of spin_rate; empty: 0
  std::function<double(double t)> pressure;   ///< P(t) (Pa); empty: 0
  std::vector<Thruster> thrusters;
  std::vector<model::SpaceLoad> space_loads;  ///< forces and torques fixed in inertial space
  double rayleigh_mass = 0.0;                 ///< α_M (1/s)
  double rayleigh_stiffness = 0.0;            ///< β_K (s)
  /// Uniform gravity g (m/s², inertial axes); in a spinning frame it turns by −θ(t) about Z,
  /// θ = frame_angle(t) (empty: 0). Q_g = M e_g with e_g the coordinates of the uniform field g
  /// (g on every position, 0 on gradients and directions): ∫ρSᵀg dV for ANCF and NCF alike.
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
  std::function<double(double t)> frame_angle;
  /// Event functions g(t, q) for IDAS root finding (e.g. wrinkle indicator − 1).
  std::vector<std::function<double(double t, const Eigen::VectorXd& q)>> events;
  /// Prescribed support motion (tube.supports[].displacement): the constraint rows with a rate c
  /// (ConstraintSet::set_rate) follow Φ(q) = μ(t) c, so that Φ_q v = μ̇ c and the acceleration
  /// constraint gains μ̈ c. μ, μ̇, μ̈ (empty: μ = 0, every support holds in place).
  std::function<double(double t)> support_motion, support_motion_rate, support_motion_acceleration;
};

class MultibodyDae : public DaeSystem {
 public:
  MultibodyDae(const model::SystemModel& system, MultibodyDaeOptions options);

  int size() const override { return size_; }
  void residual(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, Eigen::VectorXd& r) override;
  const SparseMatrix& jacobian_pattern() const override { return assembler_.pattern(); }
  void jacobian(double t, double cj, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, SparseMatrix& J) override;
  Eigen::VectorXd differential_mask() const override;
  int n_roots() const override { return static_cast<int>(opt_.events.size()); }
  /// Index 3: the first n rows are q̇ − v and F3 = sΦ(q) touches q only (reduced_newton_solver.hpp).
  int velocity_rows() const override {
    return opt_.formulation == MultibodyDaeOptions::Formulation::Index3 ? n_ : 0;
  }
  void roots(double t, const Eigen::VectorXd& y, const Eigen::VectorXd&, Eigen::Ref<Eigen::VectorXd> g) override {
    for (size_t k = 0; k < opt_.events.size(); ++k) g(static_cast<Eigen::Index>(k)) = opt_.events[k](t, y.head(n_));
  }

  int n() const { return n_; }
  int m() const { return m_; }
  double constraint_scale() const { return s_; }
  const MultibodyDaeOptions& options() const { return opt_; }
  const model::SystemModel& system() const { return sys_; }

  /// Consistent y0, ẏ0 from positions and velocities (docs/theory/dae_formulations.md §3): q projected onto Φ = 0, v
  /// M-orthogonally onto Φ_q v = 0, μ = 0, and [v̇; λ] from the KKT system with the acceleration
  /// constraint (with a support motion: Φ = μ(t0) c, Φ_q v = μ̇ c, and μ̈ c in the acceleration rows).
  ///
  /// `position_tolerance`: q is left as it is where max |Φ_i(q0)| is at most this (Φ in metres
  /// for joints, dimensionless for the unit-vector rigidity conditions; the bodies are ~1 m).
  /// A restart from an integrated state passes the integrator's own tolerance: projecting a
  /// drift that is within it moves the constrained nodes against their elastic neighbours by
  /// the drift (4e-6 m at index 2, rtol 1e-3), a kick into the stiffest membrane modes that the
  /// error control then resolves with microsecond steps for thousands of steps.
  void consistent_initial(double t0, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0, Eigen::VectorXd& y0,
                          Eigen::VectorXd& yp0, double position_tolerance = 0.0) const;

  /// Per-component absolute tolerances with physical scales: `position` (m) on q, `position`/T
  /// on v (index 3: ×1e3, docs/theory/dae_formulations.md §1.2: v out of the error test in effect), force scale on λ̂, μ.
  Eigen::VectorXd absolute_tolerances(double position, double time_scale) const;

  double pressure_at(double t) const { return opt_.pressure ? opt_.pressure(t) : 0.0; }
  /// μ(t), μ̇(t), μ̈(t) of the prescribed support motion (0 without one).
  double support_motion_at(double t) const { return opt_.support_motion ? opt_.support_motion(t) : 0.0; }
  double support_rate_at(double t) const { return opt_.support_motion_rate ? opt_.support_motion_rate(t) : 0.0; }
  double support_acceleration_at(double t) const {
    return opt_.support_motion_acceleration ? opt_.support_motion_acceleration(t) : 0.0;
  }
  /// Φ(q) − μ(t) c: what the constraints leave of the positions, the prescribed motion taken off.
  Eigen::VectorXd position_residual(double t, const Eigen::VectorXd& q) const;
  /// Φ_q(q) v − μ̇(t) c: the same of the velocities.
  Eigen::VectorXd velocity_residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;
  /// The power of the moving supports' reaction −Φ_qᵀλ on Φ_q v = μ̇ c: −μ̇ λᵀc, λ = s λ̂ from y
  /// (0 without a support motion).
  double support_power(double t, const Eigen::VectorXd& y) const {
    return rates_.size() > 0 ? -support_rate_at(t) * s_ * y.segment(2 * n_, m_).dot(rates_) : 0.0;
  }
  double spin_at(double t) const { return opt_.spin_rate ? opt_.spin_rate(t) : opt_.spin; }
  double spin_acceleration_at(double t) const { return opt_.spin_acceleration ? opt_.spin_acceleration(t) : 0.0; }
  /// A new frame rate Ω(t), Ω̇(t) (the pattern holds the frame terms whatever the rate). The
  /// caller restarts the integrator: the state is that of the old frame.
  void set_frame_rate(std::function<double(double)> rate, std::function<double(double)> acceleration) {
    opt_.spin_rate = std::move(rate);
    opt_.spin_acceleration = std::move(acceleration);
  }
  /// The frame angle θ(t) (rad) that turns the gravity field (MultibodyDaeOptions::frame_angle).
  void set_frame_angle(std::function<double(double)> angle) { opt_.frame_angle = std::move(angle); }
  /// Power of the frame's fictitious loads that the Jacobi integral T + U − ½Ω²qᵀPc q does not
  /// absorb when Ω varies: −Ω̇ vᵀGq − ΩΩ̇ qᵀPc q (W).
  double frame_power(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;
  /// Power dissipated by the Rayleigh damping, vᵀDv (W).
  double damping_power(const Eigen::VectorXd& v) const { return D_.nonZeros() > 0 ? v.dot(D_ * v) : 0.0; }
  /// Power of the damping force −Dv against the velocity w (the inertial one in a moving frame): wᵀDv (W).
  double damping_power(const Eigen::VectorXd& v, const Eigen::VectorXd& w) const {
    return D_.nonZeros() > 0 ? w.dot(D_ * v) : 0.0;
  }
  /// Generalized force of the body loads (thrusters and loads fixed in space) at (t, q) (n).
  Eigen::VectorXd thrust_load(double t, const Eigen::VectorXd& q) const;
  /// Generalized gravity force at t (n; zero without gravity).
  Eigen::VectorXd gravity_load(double t) const;

 private:
  void forces(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd& f) const;
  void add_thrust_load(double t, const Eigen::VectorXd& q, Eigen::VectorXd& Q) const;
  void add_gravity_load(double t, Eigen::VectorXd& Q) const;
  /// ∂(Φ_q v)/∂q = Φ_q(v) − Φ_q(0) into Jv (in place once Jv holds an earlier result).
  void velocity_constraint_derivative(const Eigen::VectorXd& v, SparseMatrix& Jv) const;
  model::LoadState load_at(double t) const { return {spin_at(t), pressure_at(t), spin_acceleration_at(t)}; }
  /// Value slots of the Newton matrix's blocks other than the tangent's (fixed_pattern.hpp).
  struct BlockSlots {
    assembly::FixedPatternAssembler::BlockSlots Jt_mu, G_v, M, D, Jt_lambda, Jv, J_v, J_q;
  };

  const model::SystemModel& sys_;
  MultibodyDaeOptions opt_;
  int n_ = 0, m_ = 0, size_ = 0;
  double s_ = 1.0;
  const SparseMatrix &M_, &G_, &Pc_;  // the model's constants (SystemModel::mass_matrix, frame_matrices)
  SparseMatrix D_;                     // constant
  Eigen::MatrixXd Mg_;           // [n, 3]: M times the coordinates of a unit uniform field along X, Y, Z
  SparseMatrix J0_;              // Φ_q(0): Φ_q(v) − Φ_q(0) = ∂(Φ_q v)/∂q for affine and quadratic Φ
  assembly::FixedPatternAssembler assembler_;     // the Newton matrix, pattern fixed at construction
  assembly::Triplets triplets_;                   // reused buffer (small blocks)
  // Buffers of residual() and jacobian(): sized on the first call, reused after.
  Eigen::VectorXd q_, v_, f_, phi_, lambda_, mu_;
  Eigen::VectorXd rates_;  ///< c of the prescribed support motion (m per unit μ); empty: none
  SparseMatrix Jq_, Jv_;
  model::TangentWorkspace tangent_;
  BlockSlots slots_;
};

}  // namespace spinflate::integrators
