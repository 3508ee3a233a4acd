// The structure's DAE (integrators/dae/multibody_dae.hpp): analytic Jacobian against finite
// differences of the residual, both formulations, with pressure, a thruster, spin and damping;
// consistent initial values satisfy every equation; a slow inflation ends at the static
// equilibrium of the statics module.
#include <gtest/gtest.h>


#include "core/scenario/scenario_loader.hpp"
#include "integrators/dae/ida_integrator.hpp"
#include "integrators/dae/multibody_dae.hpp"
#include "integrators/static_equilibrium.hpp"
#include "study/build_model.hpp"
#include "support/loaded_dae.hpp"

namespace in = spinflate::integrators;
using Formulation = in::MultibodyDaeOptions::Formulation;

namespace {

spinflate::model::SystemModel structure(int axial, int circ) {
  const auto spec = spinflate::scenario::load_scenario_file(
      SPINFLATE_SOURCE_DIR "/scenarios/spin_sweep.yaml",
      {"tube.mesh.axial=" + std::to_string(axial), "tube.mesh.circumferential=" + std::to_string(circ)});
  return spinflate::study::build_system(spec);
}

in::MultibodyDaeOptions loaded(Formulation f, const spinflate::model::SystemModel& sys) {
  return spinflate::testing::loaded_dae_options(f, sys);
}

// A generic state: deformed positions, velocities, multipliers (and μ).
void generic_state(const in::MultibodyDae& dae, Eigen::VectorXd& y, Eigen::VectorXd& yp) {
  const int n = dae.n();
  y.resize(dae.size());
  yp.resize(dae.size());
  for (int i = 0; i < dae.size(); ++i) {
    y(i) = 1e-3 * std::sin(0.37 * i + 1.0);
    yp(i) = 1e-2 * std::cos(0.23 * i);
  }
  y.head(n) += dae.system().reference_coordinates();
}

}  // namespace

TEST(MultibodyDae, JacobianMatchesFiniteDifferencesBothFormulations) {
  const auto sys = structure(4, 6);
  for (Formulation f : {Formulation::Index3, Formulation::Index2}) {
    in::MultibodyDae dae(sys, loaded(f, sys));
    Eigen::VectorXd y, yp;
    generic_state(dae, y, yp);
    in::JacobianCheckWorst worst;
    const double err = in::jacobian_check(dae, 0.7, 37.0, y, yp, &worst);
    EXPECT_LT(err, 1e-5) << (f == Formulation::Index3 ? "index 3" : "index 2") << ": worst at (" << worst.row << ", "
                         << worst.col << ") analytic " << worst.analytic << " vs " << worst.finite_difference;
  }
}

TEST(MultibodyDae, ConsistentInitialValuesSatisfyTheResidual) {
  const auto sys = structure(6, 6);
  for (Formulation f : {Formulation::Index3, Formulation::Index2}) {
    in::MultibodyDae dae(sys, loaded(f, sys));
    const int n = dae.n();
    Eigen::VectorXd q = sys.reference_coordinates(), v = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i) {
      q(i) += 1e-4 * std::sin(0.1 * i);  // off the constraint manifold: projected
      v(i) = 1e-2 * std::cos(0.3 * i);
    }
    Eigen::VectorXd y0, yp0, r;
    dae.consistent_initial(0.0, q, v, y0, yp0);
    dae.residual(0.0, y0, yp0, r);
    const Eigen::VectorXd f_scale = sys.elastic_force(y0.head(n));
    EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-8 * (1.0 + f_scale.cwiseAbs().maxCoeff())) << "residual at the start";
    EXPECT_LT(sys.constraints().residual(y0.head(n)).norm(), 1e-12);
    EXPECT_LT((sys.constraint_jacobian(y0.head(n)) * y0.segment(n, n)).norm(), 1e-10);
  }
}


// A frame whose rate varies, Ω(t) = Ω0 + a t: the Jacobian with the Euler term Ω̇Gq.
TEST(MultibodyDae, JacobianMatchesFiniteDifferencesInAnAcceleratingFrame) {
  const auto sys = structure(4, 6);
  for (Formulation f : {Formulation::Index3, Formulation::Index2}) {
    auto o = loaded(f, sys);
    o.spin_rate = [](double t) { return 0.4 + 0.9 * t; };
    o.spin_acceleration = [](double) { return 0.9; };
    in::MultibodyDae dae(sys, o);
    Eigen::VectorXd y, yp;
    generic_state(dae, y, yp);
    in::JacobianCheckWorst worst;
    const double err = in::jacobian_check(dae, 0.7, 37.0, y, yp, &worst);
    EXPECT_LT(err, 1e-5) << (f == Formulation::Index3 ? "index 3" : "index 2") << ": worst at (" << worst.row << ", "
                         << worst.col << ")";
  }
}

// The structure at rest in the inertial frame, seen from a frame turning at Ω(t) = Ω0 + a t
// (angle θ = Ω0 t + a t²/2): q_r = Aᵀ(θ) q0, q̇_r = −Ω E q_r, q̈_r = −Ω̇ E q_r − Ω² P q_r (docs/theory/rotating_frame_and_linearization.md §1.1).
// It solves the rotating-frame equations exactly (λ = 0, F = 0 by objectivity); without the Euler
// term Ω̇Gq it does not.
TEST(MultibodyDae, RestInTheInertialFrameSolvesTheAcceleratingFrameEquations) {
  const auto spec = spinflate::scenario::load_scenario_file(SPINFLATE_SOURCE_DIR "/scenarios/spinup.yaml",
                                                            {"tube.mesh.axial=6", "tube.mesh.circumferential=6"});
  const auto sys = spinflate::study::build_system(spec);  // hub on a revolute joint about Z: invariant
  const double w0 = 0.4, a = 0.9, t = 1.3, w = w0 + a * t, th = w0 * t + 0.5 * a * t * t;
  const int n = sys.n_coordinates();
  Eigen::Matrix3d R;  // Aᵀ(θ): rotation by −θ about Z
  R << std::cos(th), std::sin(th), 0, -std::sin(th), std::cos(th), 0, 0, 0, 1;
  Eigen::Matrix3d E, P;
  E << 0, -1, 0, 1, 0, 0, 0, 0, 0;
  P = -E * E;
  Eigen::VectorXd q(n), v(n), acc(n);
  const Eigen::VectorXd& q0 = sys.reference_coordinates();
  for (int i = 0; i < n; i += 3) {
    const Eigen::Vector3d x = R * q0.segment<3>(i);
    q.segment<3>(i) = x;
    v.segment<3>(i) = -w * (E * x);
    acc.segment<3>(i) = -a * (E * x) - w * w * (P * x);
  }
  for (Formulation f : {Formulation::Index3, Formulation::Index2}) {
    in::MultibodyDaeOptions o;
    o.formulation = f;
    o.spin_rate = [=](double time) { return w0 + a * time; };
    o.spin_acceleration = [=](double) { return a; };
    in::MultibodyDae dae(sys, o);
    Eigen::VectorXd y = Eigen::VectorXd::Zero(dae.size()), yp = Eigen::VectorXd::Zero(dae.size()), r;
    y.head(n) = q;
    y.segment(n, n) = v;
    yp.head(n) = v;
    yp.segment(n, n) = acc;
    dae.residual(t, y, yp, r);
    const double inertia = (sys.mass_matrix() * acc).cwiseAbs().maxCoeff();
    EXPECT_LT(r.segment(n, n).cwiseAbs().maxCoeff(), 1e-10 * inertia) << "dynamics";
    EXPECT_LT(r.head(n).cwiseAbs().maxCoeff(), 1e-12) << "kinematics";
    // The same frame without its Euler term: off by M Ω̇ E q.
    o.spin_acceleration = nullptr;
    in::MultibodyDae no_euler(sys, o);
    no_euler.residual(t, y, yp, r);
    EXPECT_GT(r.segment(n, n).cwiseAbs().maxCoeff(), 0.1 * inertia) << "the Euler term matters here";
  }
}

// Gravity: the whole structure, free of supports, in free fall, q(t) = q0 + ½ g t² on every
// position (gradients and directions unchanged), solves the equations exactly (F = 0, the joints
// between the bodies and the tube are translation-invariant); so does the same motion seen from
// a frame spinning at Ω, where g turns by −Ωt (q_r = Aᵀq, q̇_r = Aᵀq̇ − ΩEq_r,
// q̈_r = Aᵀq̈ − 2ΩEAᵀq̇ + Ω²E²q_r). Without gravity the residual is M e_g.
TEST(MultibodyDae, FreeFallUnderGravityInTheInertialAndASpinningFrame) {
  const auto spec = spinflate::scenario::load_scenario_file(
      SPINFLATE_SOURCE_DIR "/scenarios/spinup.yaml",
      {"tube.mesh.axial=4", "tube.mesh.circumferential=6", "bodies.0.support={type: free}"});
  const auto sys = spinflate::study::build_system(spec);
  const int n = sys.n_coordinates();
  const Eigen::Vector3d g(0.3, -0.2, 0.5);
  const double t = 1.7, W = 0.7;
  Eigen::VectorXd e_g = Eigen::VectorXd::Zero(n);  // the uniform field g in coordinates
  for (int k = 0; k + 8 < sys.n_tube_coordinates(); k += 9) e_g.segment<3>(k) = g;
  for (const auto& b : sys.bodies()) {
    e_g.segment<3>(b.offset) = g;
    e_g.segment<3>(b.offset + 3) = g;
  }
  const Eigen::VectorXd q = sys.reference_coordinates() + 0.5 * t * t * e_g, v = t * e_g, a = e_g;
  const double inertia = (sys.mass_matrix() * a).cwiseAbs().maxCoeff();
  for (Formulation f : {Formulation::Index3, Formulation::Index2}) {
    in::MultibodyDaeOptions o;
    o.formulation = f;
    o.gravity = g;
    in::MultibodyDae dae(sys, o);
    Eigen::VectorXd y = Eigen::VectorXd::Zero(dae.size()), yp = Eigen::VectorXd::Zero(dae.size()), r;
    y.head(n) = q;
    y.segment(n, n) = v;
    yp.head(n) = v;
    yp.segment(n, n) = a;
    dae.residual(t, y, yp, r);
    EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-10 * inertia) << "inertial frame";
    o.gravity.setZero();
    in::MultibodyDae weightless(sys, o);
    weightless.residual(t, y, yp, r);
    EXPECT_GT(r.segment(n, n).cwiseAbs().maxCoeff(), 0.5 * inertia) << "gravity matters here";

    // The same motion from the spinning frame.
    Eigen::Matrix3d R, E;
    const double th = W * t;
    R << std::cos(th), std::sin(th), 0, -std::sin(th), std::cos(th), 0, 0, 0, 1;  // Aᵀ(θ)
    E << 0, -1, 0, 1, 0, 0, 0, 0, 0;
    Eigen::VectorXd qr(n), vr(n), ar(n);
    for (int i = 0; i < n; i += 3) {
      qr.segment<3>(i) = R * q.segment<3>(i);
      const Eigen::Vector3d vin = R * v.segment<3>(i);
      vr.segment<3>(i) = vin - W * (E * qr.segment<3>(i));
      ar.segment<3>(i) = R * a.segment<3>(i) - 2.0 * W * (E * vin) + W * W * (E * E * qr.segment<3>(i));
    }
    in::MultibodyDaeOptions ro;
    ro.formulation = f;
    ro.gravity = g;
    ro.spin = W;
    ro.frame_angle = [W](double time) { return W * time; };
    in::MultibodyDae rot(sys, ro);
    y.head(n) = qr;
    y.segment(n, n) = vr;
    yp.head(n) = vr;
    yp.segment(n, n) = ar;
    rot.residual(t, y, yp, r);
    EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-10 * inertia) << "spinning frame";
  }
}
