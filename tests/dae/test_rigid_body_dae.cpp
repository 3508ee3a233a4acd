// A single free NCF rigid body (docs/theory/ncf_bodies_and_constraints.md: 12 natural coordinates, 6 rigidity constraints)
// spinning torque-free about its symmetry axis with a small wobble, integrated with IdaIntegrator
// in both formulations (docs/theory/dae_formulations.md §1 index 3, §2 GGL index 2), against the closed-form motion.
//
// Two DAEs carry the body:
//  - MultibodyDae on a SystemModel whose tube is a dormant 1×3 ring far from the body, joined to
//    nothing and at rest in its reference (F(q̄) = 0, so it stays there). SystemModel needs a
//    tube (mesh_tube: axial ≥ 1, circumferential ≥ 3), and MultibodyDae takes its constraint
//    scale s = mean|diag K| from the tube's stiffness; the body's 12 equations are decoupled
//    from the tube's. The tube's dormant components (108 of 144 in y at index 2) do count in
//    IDA's WRMS error norm, which makes the test on the body ~√(144/36) = 2× looser than with
//    the body alone: at the same rtol the errors below are ~2× those of the body-only DAE.
//  - RigidBodyDae below: the same two residual forms written here for the body alone from the
//    NCF mass matrix and rigidity constraints of core/body (ncf_body.hpp), unscaled (λ in the
//    units of Φ_qᵀλ = force).
//
// Closed form (axisymmetric body, central inertia I = I1 𝟙 + (I3 − I1) a aᵀ, a the symmetry
// axis; the torque-free symmetric top of the textbooks, derived here): H_G = I ω is constant and
// ω3 = ω·a is constant (Euler's third equation with I1 = I2), so from
// H_G = I1 ω + (I3 − I1) ω3 a,
//   ω(t) = Ω_p Ĥ_G + ψ̇ a(t),  Ω_p = |H_G| / I1 = I3 ω3 / (I1 cos θ),  ψ̇ = −(I3 − I1) ω3 / I1,
// θ the constant angle between a and H_G. Hence the rotation from the reference placement is
//   R(t) = Rot(Ĥ_G, Ω_p t) · Rot(a, ψ̇ t)                                                  (E1)
// (check: Ṙ Rᵀ = Ω_p [Ĥ]× + ψ̇ [R a]×, and R a = Rot(Ĥ, Ω_p t) a). The symmetry axis precesses
// about Ĥ_G at Ω_p (space cone), and in the body frame ω's transverse part turns about a at
//   λ_b = (I3 − I1) ω3 / I1   (Euler's equations, the body-frame nutation rate).          (E2)
// The centroid moves uniformly, G(t) = Ḡ + V t, so every coordinate of e is known in closed
// form: points p(t) = G(t) + R(t)(p̄ − Ḡ) (r_i, r_j), vectors w(t) = R(t) w̄ (u, v).
//
// Angular momentum about the origin from the natural coordinates: with a body point
// r = Σ_a c̃_a x_a (x_a the four 3-vectors r_i, r_j, u, v of e, c̃ = [1 − c1, c1, c2, c3]),
//   H = ∫ r × ṙ dm = Σ_a Σ_b (∫ c̃_a c̃_b dm) x_a × ẋ_b = Σ_a Σ_b M̂_ab x_a × ẋ_b,            (E3)
// M̂ the 4×4 scalar mass matrix (M = M̂ ⊗ I3, docs/theory/ncf_bodies_and_constraints.md §2.1). The closed-form value is
// H = I ω + m Ḡ × V (constant for a free body), and T = ½ ω·Iω + ½ m |V|².
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/body/ncf_body.hpp"
#include "core/body/rigid_shapes.hpp"
#include "core/constraints/constraint_set.hpp"
#include "core/mesh/tube_mesh.hpp"
#include "core/model/shell_model.hpp"
#include "core/model/system_model.hpp"
#include "integrators/dae/ida_integrator.hpp"
#include "integrators/dae/multibody_dae.hpp"

namespace {

namespace in = spinflate::integrators;
namespace body = spinflate::body;
namespace model = spinflate::model;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;
using Formulation = in::MultibodyDaeOptions::Formulation;
using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.14159265358979323846;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

Matrix3d rot(const Vector3d& axis, double angle) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

// ---------------------------------------------------------------------------------------------
// The body and its closed-form motion.
struct SpinningBody {
  double m = 5.0, I1 = 6.9, I3 = 11.8;  // kg, kg·m² (the seed's sub-satellite, §3.1: oblate)
  Vector3d a = Vector3d(0.2, -0.3, 1.0).normalized();  // symmetry axis (global, reference)
  Vector3d G0 = Vector3d(0.4, -0.2, 0.3);               // centroid (m)
  Vector3d V = Vector3d(0.05, -0.02, 0.03);             // centroid velocity (m/s)
  double w3 = 2.0, wt = 0.2;                            // spin and wobble (rad/s)
  Vector3d omega0;                                      // ω(0) = ω3 a + ωt b, b ⊥ a
  body::NcfBodyFrame frame;
  body::RigidInertia inertia;
  body::NcfScalarMatrix mhat;
  Vector3d H_G, H_O;  // centroidal / about the origin
  double T0 = 0.0, Omega_p = 0.0, psi_dot = 0.0, lambda_b = 0.0;

  SpinningBody() {
    const Vector3d b = a.cross(Vector3d::UnitX()).normalized();
    omega0 = w3 * a + wt * b;
    // r_i off the centroid, d along x, u and v unit but not orthogonal: the general M̂ (N3).
    frame.ri = G0 + Vector3d(0.05, 0.1, -0.08);
    frame.rj = frame.ri + Vector3d(0.5, 0.0, 0.0);
    frame.u = Vector3d(0.1, 1.0, 0.0).normalized();
    frame.v = Vector3d(0.2, 0.1, 1.0).normalized();
    const Matrix3d I = I1 * Matrix3d::Identity() + (I3 - I1) * a * a.transpose();
    inertia = body::explicit_inertia(m, G0, I);
    mhat = body::ncf_mass_scalar(frame, inertia);
    H_G = I * omega0;
    H_O = H_G + m * G0.cross(V);
    T0 = 0.5 * omega0.dot(I * omega0) + 0.5 * m * V.squaredNorm();
    Omega_p = H_G.norm() / I1;
    psi_dot = -(I3 - I1) * w3 / I1;
    lambda_b = (I3 - I1) * w3 / I1;
  }
  double d_length() const { return (frame.rj - frame.ri).norm(); }
  Matrix3d rotation(double t) const { return rot(H_G, Omega_p * t) * rot(a, psi_dot * t); }  // (E1)
  Vector3d omega(double t) const { return Omega_p * H_G.normalized() + psi_dot * (rotation(t) * a); }
  body::NcfVector exact_e(double t) const {
    const Matrix3d R = rotation(t);
    const Vector3d G = G0 + V * t;
    body::NcfVector e;
    e << G + R * (frame.ri - G0), G + R * (frame.rj - G0), R * frame.u, R * frame.v;
    return e;
  }
  body::NcfVector exact_edot(double t) const {
    const body::NcfVector e = exact_e(t);
    const Vector3d w = omega(t), G = G0 + V * t;
    body::NcfVector ed;
    ed << V + w.cross(e.segment<3>(0) - G), V + w.cross(e.segment<3>(3) - G), w.cross(e.segment<3>(6)),
        w.cross(e.segment<3>(9));
    return ed;
  }
  body::NcfVector initial_velocity() const {
    return body::rigid_motion_velocity(body::reference_coordinates(frame), body::body_point_coefficients(frame, G0), V,
                                       omega0);
  }
};

// (E3): H = Σ_a Σ_b M̂_ab x_a × ẋ_b.
Vector3d angular_momentum(const body::NcfScalarMatrix& mhat, const body::NcfVector& e, const body::NcfVector& ed) {
  Vector3d H = Vector3d::Zero();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) H += mhat(i, j) * e.segment<3>(3 * i).cross(ed.segment<3>(3 * j));
  return H;
}

// ω from the NCF velocities: Ḃ = [ω]× B (B = [d, u, v]), so [ω]× = Ḃ B⁻¹ (its skew part).
Vector3d angular_velocity(const body::NcfVector& e, const body::NcfVector& ed) {
  Matrix3d B, Bd;
  B << e.segment<3>(3) - e.segment<3>(0), e.segment<3>(6), e.segment<3>(9);
  Bd << ed.segment<3>(3) - ed.segment<3>(0), ed.segment<3>(6), ed.segment<3>(9);
  const Matrix3d W = Bd * B.inverse();
  return 0.5 * Vector3d(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1));
}

// R = B X⁻¹ (a rotation when Φ = 0).
Matrix3d rotation_of(const body::NcfBodyFrame& ref, const body::NcfVector& e) {
  Matrix3d B;
  B << e.segment<3>(3) - e.segment<3>(0), e.segment<3>(6), e.segment<3>(9);
  return B * body::frame_basis(ref).inverse();
}

// Φ and Φ_q v made dimensionless: rows 1..6 of (N5) divided by |d̄|², 1, 1, |d̄|, |d̄|, 1 (and
// Φ_q v additionally by |ω0|).
double scaled_phi(const body::NcfBodyFrame& ref, const body::NcfVector& e) {
  const double L = (ref.rj - ref.ri).norm();
  const body::RigidityVector p = body::rigidity_residual(ref, e);
  const double w[6] = {1 / (L * L), 1, 1, 1 / L, 1 / L, 1};
  double worst = 0.0;
  for (int k = 0; k < 6; ++k) worst = std::max(worst, std::abs(w[k] * p(k)));
  return worst;
}
double scaled_phi_dot(const body::NcfBodyFrame& ref, const body::NcfVector& e, const body::NcfVector& ed, double wref) {
  const double L = (ref.rj - ref.ri).norm();
  const body::RigidityVector p = body::rigidity_jacobian(e) * ed;
  const double w[6] = {1 / (L * L), 1, 1, 1 / L, 1 / L, 1};
  double worst = 0.0;
  for (int k = 0; k < 6; ++k) worst = std::max(worst, std::abs(w[k] * p(k)) / wref);
  return worst;
}

// ---------------------------------------------------------------------------------------------
// The body alone as a DAE (docs/theory/dae_formulations.md §1–2 in the inertial frame, no applied forces):
//   index 3,  y = [q, v, λ]:     q̇ − v,  M v̇ + Φ_qᵀλ,  Φ(q)
//   GGL,      y = [q, v, λ, μ]:  q̇ − v + Φ_qᵀμ,  M v̇ + Φ_qᵀλ,  Φ_q v,  Φ(q)
// Φ is quadratic with Φ_q(q) linear in q, so ∂(Φ_q(q) v)/∂q = Φ_q(v) and ∂(Φ_qᵀλ)/∂q = H(λ)
// (ncf_body.hpp, N6). Jacobian (dense pattern):
//   [c_j I + H(μ)   −I      0     Φ_qᵀ]
//   [H(λ)           c_j M   Φ_qᵀ  0   ]
//   [Φ_q(v)         Φ_q     0     0   ]   (index 3: [Φ_q, 0, 0])
//   [Φ_q            0       0     0   ]
class RigidBodyDae : public in::DaeSystem {
 public:
  RigidBodyDae(const body::NcfBodyFrame& frame, const body::NcfScalarMatrix& mhat, bool ggl)
      : frame_(frame), M_(body::ncf_mass_matrix(mhat)), ggl_(ggl), size_(ggl ? 36 : 30) {
    Eigen::MatrixXd ones = Eigen::MatrixXd::Ones(size_, size_);
    pattern_ = ones.sparseView();
    pattern_.makeCompressed();
  }
  int size() const override { return size_; }
  void residual(double, const VectorXd& y, const VectorXd& yp, VectorXd& r) override {
    const body::NcfVector q = y.head<12>(), v = y.segment<12>(12);
    const body::RigidityVector lam = y.segment<6>(24);
    const body::RigidityJacobian J = body::rigidity_jacobian(q);
    r.resize(size_);
    r.head<12>() = yp.head<12>() - v;
    r.segment<12>(12) = M_ * yp.segment<12>(12) + J.transpose() * lam;
    if (ggl_) {
      const body::RigidityVector mu = y.segment<6>(30);
      r.head<12>() += J.transpose() * mu;
      r.segment<6>(24) = J * v;
      r.segment<6>(30) = body::rigidity_residual(frame_, q);
    } else {
      r.segment<6>(24) = body::rigidity_residual(frame_, q);
    }
  }
  const in::SparseMatrix& jacobian_pattern() const override { return pattern_; }
  void jacobian(double, double cj, const VectorXd& y, const VectorXd&, in::SparseMatrix& Jout) override {
    const body::NcfVector q = y.head<12>(), v = y.segment<12>(12);
    const body::RigidityVector lam = y.segment<6>(24);
    const body::RigidityJacobian J = body::rigidity_jacobian(q);
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(size_, size_);
    A.block<12, 12>(0, 0) = cj * body::NcfMatrix::Identity();
    A.block<12, 12>(0, 12) = -body::NcfMatrix::Identity();
    A.block<12, 12>(12, 0) = body::rigidity_hessian_weighted(lam);
    A.block<12, 12>(12, 12) = cj * M_;
    A.block<12, 6>(12, 24) = J.transpose();
    if (ggl_) {
      const body::RigidityVector mu = y.segment<6>(30);
      A.block<12, 12>(0, 0) += body::rigidity_hessian_weighted(mu);
      A.block<12, 6>(0, 30) = J.transpose();
      A.block<6, 12>(24, 0) = body::rigidity_jacobian(v);
      A.block<6, 12>(24, 12) = J;
      A.block<6, 12>(30, 0) = J;
    } else {
      A.block<6, 12>(24, 0) = J;
    }
    for (int c = 0; c < Jout.outerSize(); ++c)
      for (in::SparseMatrix::InnerIterator it(Jout, c); it; ++it) it.valueRef() = A(it.row(), it.col());
  }
  VectorXd differential_mask() const override {
    VectorXd id = VectorXd::Zero(size_);
    id.head(24).setOnes();
    return id;
  }
  /// Consistent y0, y'0 (docs/theory/dae_formulations.md §3) for q0 on Φ = 0 and v0 with Φ_q v0 = 0: μ = 0 and
  /// [M Φ_qᵀ; Φ_q 0][v̇; λ] = [0; −Φ_q(v0) v0].
  void initial(const body::NcfVector& q0, const body::NcfVector& v0, VectorXd& y0, VectorXd& yp0) const {
    const body::RigidityJacobian J = body::rigidity_jacobian(q0);
    Eigen::Matrix<double, 18, 18> K = Eigen::Matrix<double, 18, 18>::Zero();
    K.topLeftCorner<12, 12>() = M_;
    K.topRightCorner<12, 6>() = J.transpose();
    K.bottomLeftCorner<6, 12>() = J;
    Eigen::Matrix<double, 18, 1> b = Eigen::Matrix<double, 18, 1>::Zero();
    b.tail<6>() = -(body::rigidity_jacobian(v0) * v0);
    const Eigen::Matrix<double, 18, 1> x = K.fullPivLu().solve(b);
    y0 = VectorXd::Zero(size_);
    yp0 = VectorXd::Zero(size_);
    y0.head<12>() = q0;
    y0.segment<12>(12) = v0;
    y0.segment<6>(24) = x.tail<6>();
    yp0.head<12>() = v0;
    yp0.segment<12>(12) = x.head<12>();
  }

 private:
  body::NcfBodyFrame frame_;
  body::NcfMatrix M_;
  bool ggl_;
  int size_;
  in::SparseMatrix pattern_;
};

// The SystemModel: a dormant 1×3 tube ring (seed material, 0.3 m long) 10 m away from the body,
// then the body with its six rigidity conditions and no joint.
model::SystemModel body_with_dormant_tube(const SpinningBody& sb) {
  spinflate::mesh::TubeGeometry g;
  g.length = 0.3;
  g.radius = 0.05;
  g.origin = Vector3d(10.0, 10.0, 10.0);
  g.axis = Vector3d::UnitX();
  g.axial = 1;
  g.circumferential = 3;
  const spinflate::shell::ShellMaterial mat{2.0e8, 0.3, 1600.0, 1.0e-3};
  model::ShellModel tube(spinflate::mesh::mesh_tube(g), mat, 3);
  const int nt = tube.n_coordinates();
  model::BodyModel b;
  b.name = "spinner";
  b.frame = sb.frame;
  b.inertia = sb.inertia;
  b.mass_scalar = sb.mhat;
  b.offset = nt;
  spinflate::constraints::ConstraintSet cs(nt + body::kNcfCoords);
  cs.add(spinflate::constraints::BodyRigidity(nt, sb.frame), "spinner rigidity");
  return model::SystemModel(std::move(tube), {b}, std::move(cs));
}

enum class Carrier { MultibodyDae, BodyOnly };

struct RunResult {
  bool ok = true;
  std::string message;
  double state_error = 0.0;  // max over the samples of |e − e_exact|∞ (m; u, v dimensionless)
  double H_drift = 0.0;      // max |H − H_exact| / |H_exact| (about the origin)
  double T_drift = 0.0;      // max |T − T_exact| / T_exact
  double phi = 0.0;          // max scaled |Φ|
  double phi_dot = 0.0;      // max scaled |Φ_q v|
  double precession_rate = 0.0;  // measured Ω_p (space cone)
  double body_rate = 0.0;        // measured λ_b (body frame)
  long steps = 0;
  double seconds = 0.0;
};

// Integrates to t_end with outputs every dt; the unwrapped phases give the two rates.
RunResult run(const SpinningBody& sb, Carrier carrier, Formulation f, double rtol, int max_order, double t_end,
              double dt = 0.05) {
  const auto t0 = Clock::now();
  const bool ggl = f == Formulation::Index2;
  const double L = sb.d_length(), time_scale = 1.0 / sb.w3, atol_q = rtol * L;
  std::unique_ptr<model::SystemModel> sys;
  std::unique_ptr<in::DaeSystem> dae;
  VectorXd y0, yp0;
  in::IdaOptions io;
  io.rtol = rtol;
  int qo = 0, vo = 12;  // where the body's e and ė sit in y
  const body::NcfVector e0 = body::reference_coordinates(sb.frame), v0 = sb.initial_velocity();
  const double v_scale = L / time_scale;   // |ω| L ≈ 1 m/s
  const double out_of_test = 1e3 * v_scale;  // index 3: an atol that keeps v out of the error test
  if (carrier == Carrier::MultibodyDae) {
    sys = std::make_unique<model::SystemModel>(body_with_dormant_tube(sb));
    in::MultibodyDaeOptions o;
    o.formulation = f;
    auto mb = std::make_unique<in::MultibodyDae>(*sys, o);
    VectorXd q = sys->reference_coordinates(), v = VectorXd::Zero(mb->n());
    qo = sys->bodies()[0].offset;
    vo = mb->n() + qo;
    v.segment<12>(qo) = v0;
    mb->consistent_initial(0.0, q, v, y0, yp0);
    io.atol = mb->absolute_tolerances(atol_q, time_scale);
    // absolute_tolerances gives v at index 3 the atol 1e3 × atol_q / time_scale, which scales
    // with the position tolerance: at rtol 1e-8 (1e-5 m/s on a 1 m/s motion) v is back in the
    // error test and the run took 126 187 steps (order 1, h ~ 7e-5 s, 395 s) instead of ~1 000,
    // with no gain in accuracy. The absolute 1e3 × velocity scale (as the pendulum tests in
    // test_ida_integrator.cpp) keeps v out.
    if (!ggl) io.atol.segment(mb->n(), mb->n()).setConstant(out_of_test);
    dae = std::move(mb);
  } else {
    auto rb = std::make_unique<RigidBodyDae>(sb.frame, sb.mhat, ggl);
    rb->initial(e0, v0, y0, yp0);
    const double force = sb.m * sb.w3 * sb.w3 * L;  // the size of Φ_qᵀλ (centripetal)
    io.atol = VectorXd(rb->size());
    io.atol.head(12).setConstant(atol_q);
    io.atol.segment(12, 12).setConstant(ggl ? rtol * v_scale : out_of_test);
    // λ: index 3 keeps it above the Newton round-off floor (~ε c_j², ida_integrator.hpp)
    io.atol.segment(24, 6).setConstant((ggl ? rtol : 1e-6) * force / L);
    if (ggl) io.atol.segment(30, 6).setConstant(atol_q);
    dae = std::move(rb);
  }
  io.max_order = max_order;
  io.initial_step = 1e-5;
  in::IdaIntegrator ida(*dae, 0.0, y0, yp0, io);

  RunResult r;
  const Vector3d Hh = sb.H_G.normalized();
  const Vector3d p1 = (sb.a - sb.a.dot(Hh) * Hh).normalized(), p2 = Hh.cross(p1);
  const Vector3d b1 = (sb.omega0 - sb.omega0.dot(sb.a) * sb.a).normalized(), b2 = sb.a.cross(b1);
  double phase_p = 0.0, phase_b = 0.0, last_p = 0.0, last_b = 0.0;
  auto unwrap = [](double now, double& last, double& acc) {
    double d = now - last;
    while (d > kPi) d -= 2 * kPi;
    while (d < -kPi) d += 2 * kPi;
    acc += d;
    last = now;
  };
  const int outputs = static_cast<int>(std::lround(t_end / dt));
  for (int k = 1; k <= outputs; ++k) {
    const double t = t_end * k / outputs;
    const in::IdaStep s = ida.advance_to(t);
    if (s.status != in::IdaStep::Status::Reached) {
      r.ok = false;
      r.message = s.message;
      break;
    }
    const body::NcfVector e = ida.y().segment<12>(qo), ed = ida.y().segment<12>(vo);
    r.state_error = std::max(r.state_error, (e - sb.exact_e(t)).cwiseAbs().maxCoeff());
    r.H_drift = std::max(r.H_drift, (angular_momentum(sb.mhat, e, ed) - sb.H_O).norm() / sb.H_O.norm());
    r.T_drift = std::max(r.T_drift, std::abs(body::ncf_kinetic_energy(sb.mhat, ed) - sb.T0) / sb.T0);
    r.phi = std::max(r.phi, scaled_phi(sb.frame, e));
    r.phi_dot = std::max(r.phi_dot, scaled_phi_dot(sb.frame, e, ed, sb.omega0.norm()));
    const Matrix3d R = rotation_of(sb.frame, e);
    const Vector3d a_now = R * sb.a;
    unwrap(std::atan2(a_now.dot(p2), a_now.dot(p1)), last_p, phase_p);
    const Vector3d wb = R.transpose() * angular_velocity(e, ed);
    unwrap(std::atan2(wb.dot(b2), wb.dot(b1)), last_b, phase_b);
  }
  r.precession_rate = phase_p / ida.t();
  r.body_rate = phase_b / ida.t();
  r.steps = ida.stats().steps;
  r.seconds = seconds_since(t0);
  return r;
}

const char* name_of(Carrier c) { return c == Carrier::MultibodyDae ? "MultibodyDae" : "body-only DAE"; }
const char* name_of(Formulation f) { return f == Formulation::Index2 ? "GGL index 2" : "index 3"; }

}  // namespace

// ---------------------------------------------------------------------------------------------

// (E3) and ½ėᵀMė from M̂ at the initial rigid velocity equal the rigid-body values from the
// inertia tensor: checks the momentum formula used below and M̂ of the general frame (r_i off
// the centroid, u·v ≠ 0) in one place.
TEST(RigidBodyDae, MomentumAndEnergyFromNaturalCoordinatesMatchTheInertiaTensor) {
  const SpinningBody sb;
  const body::NcfVector e = body::reference_coordinates(sb.frame), ed = sb.initial_velocity();
  const Vector3d H = angular_momentum(sb.mhat, e, ed);
  EXPECT_LT((H - sb.H_O).norm(), 1e-12 * sb.H_O.norm()) << "H = " << H.transpose() << " vs " << sb.H_O.transpose();
  EXPECT_NEAR(body::ncf_kinetic_energy(sb.mhat, ed), sb.T0, 1e-12 * sb.T0);
  // The closed form itself: at t = 0 it is the reference and the initial velocity; the rates
  // satisfy Ω_p = I3 ω3 / (I1 cos θ).
  EXPECT_LT((sb.exact_e(0.0) - e).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((sb.exact_edot(0.0) - ed).cwiseAbs().maxCoeff(), 1e-14);
  const double cos_theta = sb.a.dot(sb.H_G.normalized());
  EXPECT_NEAR(sb.Omega_p, sb.I3 * sb.w3 / (sb.I1 * cos_theta), 1e-12 * sb.Omega_p);
  // The closed-form velocity is the time derivative of the closed-form position (central
  // differences, h = 1e-4: error ~ h² |e'''| / 6 ≈ 1e-8).
  for (double t : {0.7, 3.1}) {
    const body::NcfVector fd = (sb.exact_e(t + 1e-4) - sb.exact_e(t - 1e-4)) / 2e-4;
    EXPECT_LT((fd - sb.exact_edot(t)).cwiseAbs().maxCoeff(), 1e-7) << "t = " << t;
  }
}

TEST(RigidBodyDae, BodyOnlyJacobianMatchesFiniteDifferences) {
  const SpinningBody sb;
  for (bool ggl : {false, true}) {
    RigidBodyDae dae(sb.frame, sb.mhat, ggl);
    VectorXd y = VectorXd::Zero(dae.size()), yp = VectorXd::Zero(dae.size());
    for (int i = 0; i < dae.size(); ++i) {
      y(i) = 0.3 * std::sin(0.7 * i + 0.2);
      yp(i) = 0.5 * std::cos(0.31 * i);
    }
    in::JacobianCheckWorst worst;
    const double err = in::jacobian_check(dae, 0.0, 17.0, y, yp, &worst);
    EXPECT_LT(err, 1e-6) << (ggl ? "GGL" : "index 3") << " at (" << worst.row << ", " << worst.col << ")";
  }
}

struct PrecessionCase {
  Carrier carrier;
  Formulation formulation;
};

class TorqueFreePrecession : public ::testing::TestWithParam<PrecessionCase> {};

// 10 s: 5.4 precession periods (2π/Ω_p = 1.83 s), 2.3 body-frame nutation periods (4.42 s).
//
// GGL index 2 (max_order 2, the structural default): q, v, λ, μ all error-controlled, so the
// global error is tolerance-proportional. Index 3 keeps v out of the error test
// (docs/theory/dae_formulations.md §1), so v, and with it H and T, are not error-controlled; its
// q error is driven by the drift of the invariants (a momentum error δH/H shifts the precession
// phase by ~Ω_p t δH/H) and is NOT monotone in rtol. Measured at max_order 5, rtol 1e-5 … 1e-11
// (AVX2 host): the error falls ~0.7 decades per decade of rtol on average (least squares), but
// single decades scatter by 10× either way (body-only: 7.9e-4 at 1e-7, 2.3e-3 at 1e-8; the
// MultibodyDae carrier: 2.2e-4 → 1.1e-4 from 1e-8 to 1e-10, where an AVX-512 host saw > 10×).
// A pairwise ratio at two rtols is therefore a sample of that scatter, not a property of the
// method, and passes or fails with the host's round-off. What is a property is the trend: the
// least-squares slope of log10(error) against log10(rtol) over a ladder wide enough that the
// scatter averages out. Its standard error with 6 points, 0.5-decade scatter, is
// 0.5/√Σ(x − x̄)² ≈ 0.12; the bounds (0.4 for index 3, 0.5 for GGL, whose scatter is smaller and
// whose measured slopes are 0.68–0.72; index 3 measured 0.70–0.78) sit ≥ 1.5 standard errors
// under the measured slopes.
// The ladders stop at 1e-10 (index 3: past it the corrector's round-off, which grows like 1/h² in the
// multiplier columns of its Newton matrix, approaches the error weights) and at
// 1e-8 (GGL at max_order 2: ~7 000 steps there already).
double convergence_slope(const std::vector<double>& rtols, const std::vector<double>& errors) {
  double mx = 0, my = 0;
  const double k = static_cast<double>(rtols.size());
  for (size_t i = 0; i < rtols.size(); ++i) {
    mx += std::log10(rtols[i]) / k;
    my += std::log10(errors[i]) / k;
  }
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < rtols.size(); ++i) {
    const double dx = std::log10(rtols[i]) - mx;
    sxy += dx * (std::log10(errors[i]) - my);
    sxx += dx * dx;
  }
  return sxy / sxx;
}

TEST_P(TorqueFreePrecession, ConvergesToTheClosedFormAndConservesMomentum) {
  const auto [carrier, f] = GetParam();
  const bool ggl = f == Formulation::Index2;
  const SpinningBody sb;
  const double t_end = 10.0;
  const std::vector<double> rtols = ggl ? std::vector<double>{1e-4, 1e-5, 1e-6, 1e-7, 1e-8}
                                        : std::vector<double>{1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10};
  const int max_order = ggl ? 2 : 5;
  std::vector<RunResult> runs;
  std::vector<double> errors, drifts;
  for (double rtol : rtols) {
    runs.push_back(run(sb, carrier, f, rtol, max_order, t_end));
    const RunResult& r = runs.back();
    std::printf("[precession] %s, %s, rtol %.0e: %s; |e - e_exact| %.3e, H drift %.3e, T drift %.3e, |Phi| %.2e, "
                "|Phi_q v| %.2e, Omega_p %.9f (exact %.9f, rel %.2e), lambda_b %.9f (exact %.9f, rel %.2e); "
                "%ld steps, %.2f s\n",
                name_of(carrier), name_of(f), rtol, r.ok ? "reached" : r.message.c_str(), r.state_error, r.H_drift,
                r.T_drift, r.phi, r.phi_dot, r.precession_rate, sb.Omega_p, r.precession_rate / sb.Omega_p - 1.0,
                r.body_rate, sb.lambda_b, r.body_rate / sb.lambda_b - 1.0, r.steps, r.seconds);
    ASSERT_TRUE(r.ok) << "rtol " << rtol << ": " << r.message;
    errors.push_back(r.state_error);
    drifts.push_back(r.H_drift);
  }
  const double slope = convergence_slope(rtols, errors), drift_slope = convergence_slope(rtols, drifts);
  std::printf("[precession] %s, %s: error slope %.2f, H drift slope %.2f (decades per decade of rtol)\n",
              name_of(carrier), name_of(f), slope, drift_slope);
  // Observed convergence to the closed form (E1), as a trend over the ladder (see above).
  EXPECT_GT(slope, ggl ? 0.5 : 0.4);
  // The two rates of the closed form, (E1) Ω_p and (E2) λ_b, at the tightest rtol: a wrong
  // inertia (e.g. the seed's uncorrected Eq. 16) would be off by O(10 %); the phase error at the
  // tightest rtol is ≲ 1e-5 rad over Ω_p t = 34 rad.
  EXPECT_NEAR(runs.back().precession_rate, sb.Omega_p, 1e-4 * sb.Omega_p);
  EXPECT_NEAR(runs.back().body_rate, sb.lambda_b, 1e-4 * sb.lambda_b);
  for (size_t k = 0; k < runs.size(); ++k) {
    const double rtol = rtols[k];
    // Φ = 0 is an equation of both formulations, solved by Newton at every step: what is left is
    // |Φ_q| × the last Newton correction, which the convergence test bounds by ~the error weights
    // (rtol |q| + atol ≈ rtol on the unit vectors u, v); it does not accumulate. 100 × rtol.
    EXPECT_LT(runs[k].phi, 100 * rtol) << "rtol " << rtol;
    if (ggl) {
      // GGL also solves Φ_q v = 0 at every step: the same bound for the scaled |Φ_q v|.
      EXPECT_LT(runs[k].phi_dot, 100 * rtol) << "rtol " << rtol;
      // H and T are invariants of the exact flow; BDF2 loses them in proportion to the local
      // error, ~rtol per step-size-controlled stretch, over ~5 periods: 1e3 × rtol.
      EXPECT_LT(runs[k].H_drift, 1e3 * rtol) << "rtol " << rtol;
      EXPECT_LT(runs[k].T_drift, 1e3 * rtol) << "rtol " << rtol;
    } else {
      // Index 3: v is not error-controlled, the invariants drift far above rtol (the pendulum of
      // test_ida_integrator.cpp: ~2e5 rtol). Φ_q v is not enforced either (printed only).
      EXPECT_LT(runs[k].H_drift, 1e6 * rtol) << "rtol " << rtol;
      EXPECT_LT(runs[k].T_drift, 1e6 * rtol) << "rtol " << rtol;
    }
  }
  // GGL conserves H in proportion to rtol (measured slopes 0.93–0.97); index 3 does not control it.
  if (ggl) {
    EXPECT_GT(drift_slope, 0.5);
  }
}

INSTANTIATE_TEST_SUITE_P(RigidBodyDae, TorqueFreePrecession,
                         ::testing::Values(PrecessionCase{Carrier::MultibodyDae, Formulation::Index2},
                                           PrecessionCase{Carrier::MultibodyDae, Formulation::Index3},
                                           PrecessionCase{Carrier::BodyOnly, Formulation::Index2},
                                           PrecessionCase{Carrier::BodyOnly, Formulation::Index3}),
                         [](const auto& param_info) {
                           return std::string(param_info.param.carrier == Carrier::MultibodyDae ? "MultibodyDae" : "BodyOnly") +
                                  (param_info.param.formulation == Formulation::Index2 ? "Index2" : "Index3");
                         });
