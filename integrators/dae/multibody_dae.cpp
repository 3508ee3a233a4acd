#include "integrators/dae/multibody_dae.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/linalg/klu_lu.hpp"
#include "core/model/rotating_frame.hpp"

namespace spinflate::integrators {

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

void add(Triplets& t, const SparseMatrix& A, int row0, int col0, double scale, bool transpose = false) {
  for (int c = 0; c < A.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(A, c); it; ++it) {
      const int r = static_cast<int>(it.row()), cc = static_cast<int>(it.col());
      if (transpose) {
        t.emplace_back(row0 + cc, col0 + r, scale * it.value());
      } else {
        t.emplace_back(row0 + r, col0 + cc, scale * it.value());
      }
    }
}

}  // namespace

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
  for (const auto& th : opt_.thrusters)
    if (th.body < 0 || th.body >= static_cast<int>(sys.bodies().size()) || !th.magnitude)
      throw std::invalid_argument("MultibodyDae: a thruster names no body or has no magnitude");
  s_ = sys.stiffness_scale();
  D_ = model::rayleigh_damping(sys, opt_.rayleigh_mass, opt_.rayleigh_stiffness);
  J0_ = sys.constraint_jacobian(Eigen::VectorXd::Zero(n_));
  if (opt_.gravity.squaredNorm() > 0.0) Mg_ = M_ * model::uniform_field_coordinates(sys);

  // The pattern: the Jacobian with every structurally possible entry non-zero.
  Eigen::VectorXd y = Eigen::VectorXd::Ones(size_), yp = Eigen::VectorXd::Ones(size_);
  y.head(n_) = sys.reference_coordinates();
  for (int i = 0; i < n_; ++i) y(n_ + i) = 0.5 + 0.001 * i;  // a generic velocity
  const auto saved = opt_;
  opt_.pressure = [](double) { return 1.0; };
  for (auto& th : opt_.thrusters) th.magnitude = [](double) { return 1.0; };
  // Frame terms always in the pattern, so that a frame rate can be set later (set_frame_rate).
  opt_.spin_rate = [](double) { return 1.0; };
  opt_.spin_acceleration = [](double) { return 1.0; };
  SparseMatrix full(size_, size_);
  pattern_.resize(size_, size_);
  jacobian(0.0, 1.0, y, yp, full);  // pattern_ empty: jacobian() builds `full` directly
  opt_ = saved;
  pattern_ = full;
  pattern_.makeCompressed();
  std::fill(pattern_.valuePtr(), pattern_.valuePtr() + pattern_.nonZeros(), 0.0);
}

Eigen::VectorXd MultibodyDae::differential_mask() const {
  Eigen::VectorXd id = Eigen::VectorXd::Zero(size_);
  id.head(2 * n_).setOnes();
  return id;
}

Eigen::VectorXd MultibodyDae::thrust_load(double t, const Eigen::VectorXd& q) const {
  Eigen::VectorXd Q = Eigen::VectorXd::Zero(n_);
  for (const auto& th : opt_.thrusters) {
    const int o = sys_.bodies()[static_cast<size_t>(th.body)].offset;
    Q.segment<body::kNcfCoords>(o) += model::thruster_load(th, q.segment<body::kNcfCoords>(o), th.magnitude(t));
  }
  return Q;
}

Eigen::VectorXd MultibodyDae::gravity_load(double t) const {
  if (Mg_.size() == 0) return Eigen::VectorXd::Zero(n_);
  const double a = opt_.frame_angle ? opt_.frame_angle(t) : 0.0;
  return Mg_ * model::field_in_rotated_frame(opt_.gravity, a);  // g in the frame's axes: turned by −θ about Z
}

double MultibodyDae::frame_power(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
  const double a = spin_acceleration_at(t);
  if (a == 0.0) return 0.0;
  return -a * v.dot(G_ * q) - spin_at(t) * a * q.dot(Pc_ * q);
}

// f = Q_p + Q_t − F(q) + Ω²Pc q − Ω̇Gq − (D + 2ΩG) v: everything but inertia and constraint forces.
void MultibodyDae::forces(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd& f) const {
  f = -sys_.elastic_force(q);
  const double P = pressure_at(t);
  if (P != 0.0) f += sys_.pressure_load(q, P);
  if (!opt_.thrusters.empty()) f += thrust_load(t, q);
  if (Mg_.size() > 0) f += gravity_load(t);
  const double w = spin_at(t), a = spin_acceleration_at(t);
  if (w != 0.0) f += (w * w) * (Pc_ * q) - (2.0 * w) * (G_ * v);
  if (a != 0.0) f -= a * (G_ * q);
  if (D_.nonZeros() > 0) f -= D_ * v;
}

void MultibodyDae::residual(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp, Eigen::VectorXd& r) {
  const auto q = y.head(n_), v = y.segment(n_, n_), lh = y.segment(2 * n_, m_);
  const SparseMatrix J = sys_.constraint_jacobian(q);
  Eigen::VectorXd f;
  forces(t, q, v, f);
  r.resize(size_);
  r.head(n_) = yp.head(n_) - v;
  r.segment(n_, n_) = M_ * yp.segment(n_, n_) - f + s_ * (J.transpose() * lh);
  if (opt_.formulation == MultibodyDaeOptions::Formulation::Index3) {
    r.segment(2 * n_, m_) = s_ * sys_.constraints().residual(q);
  } else {
    const auto mu = y.segment(2 * n_ + m_, m_);
    r.head(n_) += J.transpose() * mu;
    r.segment(2 * n_, m_) = s_ * (J * v);
    r.segment(2 * n_ + m_, m_) = s_ * sys_.constraints().residual(q);
  }
}

// Where the Newton matrix's blocks go. Building the pattern (pattern_ empty), every block is
// appended as triplets; afterwards values are added straight into J's value array through slot
// maps cached per block (rebuilt only if a block's own pattern changes), so that no per-call
// triplet list or sort of the ~5e5 stiffness entries is needed.
class MultibodyDae::Sink {
 public:
  Sink(const SparseMatrix& pattern, double* values, Triplets* triplets)
      : P_(pattern), values_(values), triplets_(triplets) {}

  void add(const SparseMatrix& A, int r0, int c0, double scale, bool transpose, BlockMap& map) {
    if (triplets_ != nullptr) {
      ::spinflate::integrators::add(*triplets_, A, r0, c0, scale, transpose);
      return;
    }
    if (!same_pattern(A, map)) {
      map.outer.assign(A.outerIndexPtr(), A.outerIndexPtr() + A.outerSize() + 1);
      map.inner.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
      map.slot.resize(static_cast<size_t>(A.nonZeros()));
      for (int c = 0; c < A.outerSize(); ++c)
        for (int k = A.outerIndexPtr()[c]; k < A.outerIndexPtr()[c + 1]; ++k) {
          const int r = A.innerIndexPtr()[k];
          map.slot[static_cast<size_t>(k)] = transpose ? slot(r0 + c, c0 + r) : slot(r0 + r, c0 + c);
        }
    }
    const double* v = A.valuePtr();
    for (size_t k = 0; k < map.slot.size(); ++k) values_[map.slot[k]] += scale * v[k];
  }

  void add(const Triplets& t, int r0) {
    for (const auto& e : t) {
      if (triplets_ != nullptr) triplets_->emplace_back(r0 + e.row(), e.col(), e.value());
      else values_[slot(r0 + e.row(), e.col())] += e.value();
    }
  }

  void add_identity(int r0, int c0, int n, double value) {
    for (int i = 0; i < n; ++i) {
      if (triplets_ != nullptr) triplets_->emplace_back(r0 + i, c0 + i, value);
      else values_[slot(r0 + i, c0 + i)] += value;
    }
  }

 private:
  static bool same_pattern(const SparseMatrix& A, const BlockMap& map) {
    return !map.outer.empty() && map.outer.size() == static_cast<size_t>(A.outerSize() + 1) &&
           map.inner.size() == static_cast<size_t>(A.nonZeros()) &&
           std::equal(map.outer.begin(), map.outer.end(), A.outerIndexPtr()) &&
           std::equal(map.inner.begin(), map.inner.end(), A.innerIndexPtr());
  }
  int slot(int r, int c) const {
    const int* begin = P_.innerIndexPtr() + P_.outerIndexPtr()[c];
    const int* end = P_.innerIndexPtr() + P_.outerIndexPtr()[c + 1];
    const int* it = std::lower_bound(begin, end, r);
    if (it == end || *it != r) throw std::logic_error("MultibodyDae: Jacobian entry outside the fixed pattern");
    return static_cast<int>(it - P_.innerIndexPtr());
  }
  const SparseMatrix& P_;
  double* values_;
  Triplets* triplets_;
};

void MultibodyDae::jacobian(double t, double cj, const Eigen::VectorXd& y, const Eigen::VectorXd&, SparseMatrix& Jout) {
  const bool ggl = opt_.formulation == MultibodyDaeOptions::Formulation::Index2;
  const bool building = pattern_.nonZeros() == 0;
  const Eigen::VectorXd q = y.head(n_), v = y.segment(n_, n_), lh = y.segment(2 * n_, m_);
  const SparseMatrix J = sys_.constraint_jacobian(q);
  Triplets& small = triplets_;
  Triplets all;
  if (!building) {
    if (Jout.nonZeros() != pattern_.nonZeros() || Jout.rows() != size_) Jout = pattern_;
    std::fill(Jout.valuePtr(), Jout.valuePtr() + Jout.nonZeros(), 0.0);
  }
  Sink sink(pattern_, building ? nullptr : Jout.valuePtr(), building ? &all : nullptr);
  // Row block 1: q̇ − v (+ Φ_qᵀμ).
  sink.add_identity(0, 0, n_, cj);
  sink.add_identity(0, n_, n_, -1.0);
  if (ggl) {
    const Eigen::VectorXd mu = y.segment(2 * n_ + m_, m_);
    small.clear();
    sys_.constraints().hessian_weighted(mu, small);  // H(μ) into block (0, 0)
    sink.add(small, 0);
    sink.add(J, 0, 2 * n_ + m_, 1.0, true, maps_.Jt_mu);
  }
  // Row block 2: K_T + sH(λ̂) + Ω̇G − Ω²Pc − ∂Q_t/∂q | c_j M + D + 2ΩG | sΦ_qᵀ.
  small.clear();
  sys_.tangent_stiffness_parts(q, s_ * lh, pressure_at(t), true, Kt_, small);
  sink.add(Kt_, n_, 0, 1.0, false, maps_.K);
  for (const auto& th : opt_.thrusters) {
    const int o = sys_.bodies()[static_cast<size_t>(th.body)].offset;
    const body::NcfMatrix k = model::thruster_load_stiffness(th, th.magnitude(t));
    for (int j = 0; j < body::kNcfCoords; ++j)
      for (int i = 0; i < body::kNcfCoords; ++i)
        if (k(i, j) != 0.0) small.emplace_back(o + i, o + j, k(i, j));
  }
  sink.add(small, n_);
  const double w = spin_at(t), a = spin_acceleration_at(t);
  if (w != 0.0) {
    sink.add(Pc_, n_, 0, -w * w, false, maps_.Pc);
    sink.add(G_, n_, n_, 2.0 * w, false, maps_.G_v);
  }
  if (a != 0.0) sink.add(G_, n_, 0, a, false, maps_.G_q);
  sink.add(M_, n_, n_, cj, false, maps_.M);
  if (D_.nonZeros() > 0) sink.add(D_, n_, n_, 1.0, false, maps_.D);
  sink.add(J, n_, 2 * n_, s_, true, maps_.Jt_lambda);
  // Constraint rows.
  if (ggl) {
    const SparseMatrix Jv = sys_.constraint_jacobian(v) - J0_;
    sink.add(Jv, 2 * n_, 0, s_, false, maps_.Jv);
    sink.add(J, 2 * n_, n_, s_, false, maps_.J_v);
    sink.add(J, 2 * n_ + m_, 0, s_, false, maps_.J_q);
  } else {
    sink.add(J, 2 * n_, 0, s_, false, maps_.J_q);
  }
  if (building) {
    Jout.resize(size_, size_);
    Jout.setFromTriplets(all.begin(), all.end());
  }
}

void MultibodyDae::consistent_initial(double t0, const Eigen::VectorXd& q_in, const Eigen::VectorXd& v_in,
                                      Eigen::VectorXd& y0, Eigen::VectorXd& yp0, double position_tolerance) const {
  if (q_in.size() != n_ || v_in.size() != n_) throw std::invalid_argument("consistent_initial: wrong sizes");
  linalg::KluLu lu;
  std::string why;
  auto kkt = [&](const Eigen::VectorXd& q, double scale) {
    const SparseMatrix J = sys_.constraint_jacobian(q);
    Triplets t;
    add(t, M_, 0, 0, 1.0);
    add(t, J, n_, 0, scale);
    add(t, J, 0, n_, scale, true);
    SparseMatrix A(n_ + m_, n_ + m_);
    A.setFromTriplets(t.begin(), t.end());
    A.makeCompressed();
    if (!lu.factor(A, why)) throw std::runtime_error("consistent initial values: the KKT matrix is singular: " + why);
  };
  const double ms = M_.diagonal().cwiseAbs().mean();
  // 1. Positions onto Φ = 0 by M-orthogonal Newton corrections (none where the drift is within
  //    the caller's tolerance: see the header).
  Eigen::VectorXd q = q_in;
  for (int it = 0; it < 20; ++it) {
    const Eigen::VectorXd phi = sys_.constraints().residual(q);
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
  lu.solve_in_place(b);
  const Eigen::VectorXd v = b.head(n_);
  // 3. Accelerations and multipliers: M v̇ + sΦ_qᵀλ̂ = f, sΦ_q v̇ = −s(Φ_q(v) − Φ_q(0)) v.
  kkt(q, s_);
  Eigen::VectorXd f;
  forces(t0, q, v, f);
  const SparseMatrix Jv = sys_.constraint_jacobian(v) - J0_;
  b.head(n_) = f;
  b.tail(m_) = -s_ * (Jv * v);
  lu.solve_in_place(b);
  y0 = Eigen::VectorXd::Zero(size_);
  yp0 = Eigen::VectorXd::Zero(size_);
  y0.head(n_) = q;
  y0.segment(n_, n_) = v;
  y0.segment(2 * n_, m_) = b.tail(m_);
  yp0.head(n_) = v;
  yp0.segment(n_, n_) = b.head(n_);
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
