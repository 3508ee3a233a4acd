#include "integrators/dae/multibody_dae.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/linalg/sparse_lu.hpp"
#include "core/model/rotating_frame.hpp"

namespace spinflate::integrators {

MultibodyDae::MultibodyDae(const model::SystemModel& sys, MultibodyDaeOptions options)
    : sys_(sys),
      opt_(std::move(options)),
      M_(sys.mass_matrix()),
      G_(sys.frame_matrices().G),
      Pc_(sys.frame_matrices().Pc) {
  n_ = sys.n_coordinates();
  m_ = sys.constraints().n_equations();
  const bool ggl = opt_.formulation == MultibodyDaeOptions::Formulation::Index2;
  size_ = 2 * n_ + (ggl ? 2 : 1) * m_;
  assembler_ = assembly::FixedPatternAssembler(size_, size_);
  for (const auto& th : opt_.thrusters)
    if (th.body < 0 || th.body >= static_cast<int>(sys.bodies().size()) || !th.magnitude)
      throw std::invalid_argument("MultibodyDae: a thruster names no body or has no magnitude");
  for (const auto& l : opt_.space_loads)
    if (l.body < 0 || l.body >= static_cast<int>(sys.bodies().size()) || !l.scale)
      throw std::invalid_argument("MultibodyDae: a body load names no body or has no scale");
  s_ = sys.stiffness_scale();
  D_ = model::rayleigh_damping(sys, opt_.rayleigh_mass, opt_.rayleigh_stiffness);
  J0_ = sys.constraint_jacobian(Eigen::VectorXd::Zero(n_));
  if (opt_.support_motion) {
    rates_ = sys.constraints().rates();
    if (!opt_.support_motion_rate || !opt_.support_motion_acceleration)
      throw std::invalid_argument("MultibodyDae: a support motion needs its rate and acceleration");
  }
  if (opt_.gravity.squaredNorm() > 0.0) Mg_ = M_ * model::uniform_field_coordinates(sys);

  // The pattern: the Jacobian with every structurally possible entry non-zero.
  Eigen::VectorXd y = Eigen::VectorXd::Ones(size_), yp = Eigen::VectorXd::Ones(size_);
  y.head(n_) = sys.reference_coordinates();
  for (int i = 0; i < n_; ++i) y(n_ + i) = 0.5 + 0.001 * i;  // a generic velocity
  const auto saved = opt_;
  opt_.pressure = [](double) { return 1.0; };
  for (auto& th : opt_.thrusters) th.magnitude = [](double) { return 1.0; };
  for (auto& l : opt_.space_loads) l.scale = [](double) { return 1.0; };
  // Frame terms always in the pattern, so that a frame rate can be set later (set_frame_rate).
  opt_.spin_rate = [](double) { return 1.0; };
  opt_.spin_acceleration = [](double) { return 1.0; };
  SparseMatrix full;
  jacobian(0.0, 1.0, y, yp, full);  // the first assembly fixes the pattern
  opt_ = saved;
}

Eigen::VectorXd MultibodyDae::differential_mask() const {
  Eigen::VectorXd id = Eigen::VectorXd::Zero(size_);
  id.head(2 * n_).setOnes();
  return id;
}

Eigen::VectorXd MultibodyDae::thrust_load(double t, const Eigen::VectorXd& q) const {
  Eigen::VectorXd Q = Eigen::VectorXd::Zero(n_);
  add_thrust_load(t, q, Q);
  return Q;
}

void MultibodyDae::add_thrust_load(double t, const Eigen::VectorXd& q, Eigen::VectorXd& Q) const {
  for (const auto& th : opt_.thrusters) {
    const int o = sys_.bodies()[static_cast<size_t>(th.body)].offset;
    Q.segment<body::kNcfCoords>(o) += model::thruster_load(th, q.segment<body::kNcfCoords>(o), th.magnitude(t));
  }
  if (opt_.space_loads.empty()) return;
  const double theta = opt_.frame_angle ? opt_.frame_angle(t) : 0.0;
  for (const auto& l : opt_.space_loads) {
    const int o = sys_.bodies()[static_cast<size_t>(l.body)].offset;
    Q.segment<body::kNcfCoords>(o) += model::space_load(l, q.segment<body::kNcfCoords>(o), l.scale(t), theta);
  }
}

Eigen::VectorXd MultibodyDae::gravity_load(double t) const {
  Eigen::VectorXd Q = Eigen::VectorXd::Zero(n_);
  add_gravity_load(t, Q);
  return Q;
}

void MultibodyDae::add_gravity_load(double t, Eigen::VectorXd& Q) const {
  if (Mg_.size() == 0) return;
  const double a = opt_.frame_angle ? opt_.frame_angle(t) : 0.0;
  Q.noalias() += Mg_ * model::field_in_rotated_frame(opt_.gravity, a);  // g in the frame's axes: turned by −θ about Z
}

double MultibodyDae::frame_power(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
  const double a = spin_acceleration_at(t);
  if (a == 0.0) return 0.0;
  return -a * v.dot(G_ * q) - spin_at(t) * a * q.dot(Pc_ * q);
}

// f = Q_t + Q_g − R(q) − (D + 2ΩG) v, R = F − Q_p − Ω²Pc q + Ω̇Gq the model's residual force
// (SystemModel::residual_force): everything but inertia and constraint forces.
void MultibodyDae::forces(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd& f) const {
  sys_.residual_force(q, load_at(t), f);
  f = -f;
  add_thrust_load(t, q, f);
  add_gravity_load(t, f);
  const double w = spin_at(t);
  if (w != 0.0) f.noalias() -= (2.0 * w) * (G_ * v);
  if (D_.nonZeros() > 0) f.noalias() -= D_ * v;
}

// Both evaluations below work in the members' buffers (q_, v_, f_, phi_, Jq_, Jv_, triplets_):
// once they have their sizes, an evaluation does not allocate (tests/dae/test_no_allocation.cpp).
void MultibodyDae::residual(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, Eigen::VectorXd& r) {
  q_ = y.head(n_);
  v_ = y.segment(n_, n_);
  const auto lh = y.segment(2 * n_, m_);
  sys_.constraint_jacobian(q_, Jq_);
  forces(t, q_, v_, f_);
  sys_.constraints().residual(q_, phi_);
  const bool moving = rates_.size() > 0;
  if (moving) phi_.noalias() -= support_motion_at(t) * rates_;
  r.resize(size_);
  r.head(n_) = yp.head(n_) - v_;
  r.segment(n_, n_).noalias() = M_ * yp.segment(n_, n_);
  r.segment(n_, n_) -= f_;
  r.segment(n_, n_).noalias() += s_ * (Jq_.transpose() * lh);
  if (opt_.formulation == MultibodyDaeOptions::Formulation::Index3) {
    r.segment(2 * n_, m_) = s_ * phi_;
  } else {
    const auto mu = y.segment(2 * n_ + m_, m_);
    r.head(n_).noalias() += Jq_.transpose() * mu;
    r.segment(2 * n_, m_).noalias() = s_ * (Jq_ * v_);
    if (moving) r.segment(2 * n_, m_).noalias() -= (s_ * support_rate_at(t)) * rates_;
    r.segment(2 * n_ + m_, m_) = s_ * phi_;
  }
}

void MultibodyDae::jacobian(double t, double cj, const Eigen::VectorXd& y, const Eigen::VectorXd&, SparseMatrix& Jout) {
  const bool ggl = opt_.formulation == MultibodyDaeOptions::Formulation::Index2;
  q_ = y.head(n_);
  v_ = y.segment(n_, n_);
  lambda_ = s_ * y.segment(2 * n_, m_);
  sys_.constraint_jacobian(q_, Jq_);
  const SparseMatrix& J = Jq_;
  assembly::FixedPatternAssembler& a = assembler_;
  a.begin(Jout);
  // Row block 1: q̇ − v (+ Φ_qᵀμ).
  a.add_identity(0, 0, n_, cj);
  a.add_identity(0, n_, n_, -1.0);
  if (ggl) {
    mu_ = y.segment(2 * n_ + m_, m_);
    triplets_.clear();
    sys_.constraints().hessian_weighted(mu_, triplets_);  // H(μ) into block (0, 0)
    a.add(triplets_, 0, 0);
    a.add(J, 0, 2 * n_ + m_, 1.0, true, slots_.Jt_mu);
  }
  // Row block 2: K_T + sH(λ̂) + Ω̇G − Ω²Pc − ∂Q_t/∂q | c_j M + D + 2ΩG | sΦ_qᵀ.
  sys_.add_tangent(q_, lambda_, load_at(t), true, a, n_, 0, tangent_);
  triplets_.clear();
  for (const auto& th : opt_.thrusters) {
    const int o = sys_.bodies()[static_cast<size_t>(th.body)].offset;
    const body::NcfMatrix k = model::thruster_load_stiffness(th, th.magnitude(t));
    for (int j = 0; j < body::kNcfCoords; ++j)
      for (int i = 0; i < body::kNcfCoords; ++i)
        if (k(i, j) != 0.0) triplets_.emplace_back(o + i, o + j, k(i, j));
  }
  const double theta = opt_.frame_angle ? opt_.frame_angle(t) : 0.0;
  for (const auto& l : opt_.space_loads) {
    if (l.torque.isZero(0.0)) continue;  // a force fixed in space has no stiffness
    const int o = sys_.bodies()[static_cast<size_t>(l.body)].offset;
    const body::NcfMatrix k = model::space_load_stiffness(l, q_.segment<body::kNcfCoords>(o), l.scale(t), theta);
    // The whole block, zeros too: an entry that vanishes at the state that fixed the pattern need
    // not vanish later.
    for (int j = 0; j < body::kNcfCoords; ++j)
      for (int i = 0; i < body::kNcfCoords; ++i) triplets_.emplace_back(o + i, o + j, k(i, j));
  }
  a.add(triplets_, n_, 0);
  const double w = spin_at(t);
  if (w != 0.0) a.add(G_, n_, n_, 2.0 * w, false, slots_.G_v);
  a.add(M_, n_, n_, cj, false, slots_.M);
  if (D_.nonZeros() > 0) a.add(D_, n_, n_, 1.0, false, slots_.D);
  a.add(J, n_, 2 * n_, s_, true, slots_.Jt_lambda);
  // Constraint rows.
  if (ggl) {
    velocity_constraint_derivative(v_, Jv_);
    a.add(Jv_, 2 * n_, 0, s_, false, slots_.Jv);
    a.add(J, 2 * n_, n_, s_, false, slots_.J_v);
    a.add(J, 2 * n_ + m_, 0, s_, false, slots_.J_q);
  } else {
    a.add(J, 2 * n_, 0, s_, false, slots_.J_q);
  }
  a.end(Jout);
}

void MultibodyDae::velocity_constraint_derivative(const Eigen::VectorXd& v, SparseMatrix& Jv) const {
  sys_.constraint_jacobian(v, Jv);
  // Φ_q(v) and Φ_q(0) share the set's pattern (every entry a kernel touches is stored).
  if (Jv.nonZeros() != J0_.nonZeros()) throw std::logic_error("MultibodyDae: Φ_q(v) and Φ_q(0) differ in pattern");
  for (Eigen::Index k = 0; k < Jv.nonZeros(); ++k) Jv.valuePtr()[k] -= J0_.valuePtr()[k];
}

void MultibodyDae::consistent_initial(double t0, const Eigen::VectorXd& q_in, const Eigen::VectorXd& v_in,
                                      Eigen::VectorXd& y0, Eigen::VectorXd& yp0, double position_tolerance) const {
  if (q_in.size() != n_ || v_in.size() != n_) throw std::invalid_argument("consistent_initial: wrong sizes");
  linalg::SparseLu lu(sys_.solver_choices().sparse_lu);
  std::string why;
  // [M, cΦ_qᵀ; cΦ_q, 0], c the scale of the step.
  assembly::FixedPatternAssembler assembler(n_ + m_, n_ + m_);
  assembly::FixedPatternAssembler::BlockSlots s_m, s_j, s_jt;
  SparseMatrix A;
  auto kkt = [&](const Eigen::VectorXd& q, double scale) {
    const SparseMatrix J = sys_.constraint_jacobian(q);
    assembler.begin(A);
    assembler.add(M_, 0, 0, 1.0, false, s_m);
    assembler.add(J, n_, 0, scale, false, s_j);
    assembler.add(J, 0, n_, scale, true, s_jt);
    assembler.end(A);
    if (!lu.factor(A, why)) throw std::runtime_error("consistent initial values: the KKT matrix is singular: " + why);
  };
  const double ms = M_.diagonal().cwiseAbs().mean();
  // 1. Positions onto Φ = 0 by M-orthogonal Newton corrections (none where the drift is within
  //    the caller's tolerance: see the header).
  Eigen::VectorXd q = q_in;
  const bool moving = rates_.size() > 0;
  for (int it = 0; it < 20; ++it) {
    const Eigen::VectorXd phi = position_residual(t0, q);
    if (it == 0 && phi.lpNorm<Eigen::Infinity>() <= position_tolerance) break;
    if (phi.norm() <= 1e-14 * (1.0 + q.norm())) break;
    kkt(q, ms);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n_ + m_);
    b.tail(m_) = -ms * phi;
    lu.solve_in_place(b);
    q += b.head(n_);
  }
  // 2. Velocities onto Φ_q v = 0, M-orthogonally.
  kkt(q, ms);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n_ + m_);
  b.head(n_) = M_ * v_in;
  if (moving) b.tail(m_) = (ms * support_rate_at(t0)) * rates_;  // Φ_q v = μ̇ c
  lu.solve_in_place(b);
  const Eigen::VectorXd v = b.head(n_);
  // 3. Accelerations and multipliers: M v̇ + sΦ_qᵀλ̂ = f, sΦ_q v̇ = −s(Φ_q(v) − Φ_q(0)) v.
  kkt(q, s_);
  Eigen::VectorXd f;
  forces(t0, q, v, f);
  SparseMatrix Jv;
  velocity_constraint_derivative(v, Jv);
  b.head(n_) = f;
  b.tail(m_) = -s_ * (Jv * v);
  if (moving) b.tail(m_) += (s_ * support_acceleration_at(t0)) * rates_;  // Φ_q v̇ + (Φ_q v)_q v = μ̈ c
  lu.solve_in_place(b);
  y0 = Eigen::VectorXd::Zero(size_);
  yp0 = Eigen::VectorXd::Zero(size_);
  y0.head(n_) = q;
  y0.segment(n_, n_) = v;
  y0.segment(2 * n_, m_) = b.tail(m_);
  yp0.head(n_) = v;
  yp0.segment(n_, n_) = b.head(n_);
}

Eigen::VectorXd MultibodyDae::position_residual(double t, const Eigen::VectorXd& q) const {
  Eigen::VectorXd phi = sys_.constraints().residual(q);
  if (rates_.size() > 0) phi -= support_motion_at(t) * rates_;
  return phi;
}

Eigen::VectorXd MultibodyDae::velocity_residual(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
  Eigen::VectorXd r = sys_.constraint_jacobian(q) * v;
  if (rates_.size() > 0) r -= support_rate_at(t) * rates_;
  return r;
}

Eigen::VectorXd MultibodyDae::absolute_tolerances(double position, double time_scale) const {
  Eigen::VectorXd a(size_);
  const bool ggl = opt_.formulation == MultibodyDaeOptions::Formulation::Index2;
  a.head(n_).setConstant(position);
  // Index 3: v is an index-2 variable; a loose tolerance keeps it out of the error test in effect.
  a.segment(n_, n_).setConstant(position / time_scale * (ggl ? 1.0 : 1e3));
  // λ̂ = λ/s has the unit of a length. The algebraic components still enter the Newton test, and
  // their corrections carry round-off amplified by c_j (ida_integrator.hpp). μ below ~1e-9 stalls
  // Newton at rtol 1e-10, so it has that floor. λ̂ at index 3 has none: a floor of 1e-7 (what
  // steps of 1e-6 s need) costs the convergence at rtol 1e-10 (the free rigid body's error ratio
  // per two decades falls from ~50 to 4.5); such steps stop cleanly instead
  // (tests/dae/test_dae_extremes.cpp, test_rigid_body_dae.cpp).
  a.segment(2 * n_, m_).setConstant(position);
  if (ggl) a.segment(2 * n_ + m_, m_).setConstant(std::max(position / time_scale, 1e-9));
  return a;
}

}  // namespace spinflate::integrators
