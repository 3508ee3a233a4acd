// Rotating-frame matrices against their definitions: G skew, Pc symmetric; Ω²Pc q is the exact
// centrifugal force (total = Ω² m (x_G, y_G, 0)); the kinetic energy of the motion seen from the
// rotating frame, ½(q̇ + ΩEq)ᵀM(q̇ + ΩEq), has the cross term Ω q̇ᵀ G q.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/mesh/tube_mesh.hpp"
#include "core/model/rotating_frame.hpp"
#include "core/model/shell_model.hpp"
#include "shell_fixtures.hpp"

namespace {
spinflate::model::ShellModel tube() {
  spinflate::mesh::TubeGeometry g;
  g.length = 1.0;
  g.radius = 0.05;
  g.origin = Eigen::Vector3d(0.3, 0.1, 0.2);
  g.axis = Eigen::Vector3d(1, 0.2, 0.1);
  g.axial = 4;
  g.circumferential = 6;
  return spinflate::model::ShellModel(spinflate::mesh::mesh_tube(g), spinflate::testing::seed_material(), 3);
}
}  // namespace

TEST(RotatingFrame, StructureAndCentrifugalForce) {
  const auto model = tube();
  auto M = spinflate::model::make_matrix(model);
  spinflate::model::assemble_mass(model, M);
  const auto rf = spinflate::model::rotating_frame_matrices(M);
  const Eigen::MatrixXd G(rf.G), Pc(rf.Pc);
  EXPECT_LT((G + G.transpose()).norm(), 1e-15 * G.norm());
  EXPECT_LT((Pc - Pc.transpose()).norm(), 1e-15 * Pc.norm());
  // Total centrifugal force of the tube: Σ over nodes' position rows of Ω²Pc q = Ω² m (x_G, y_G, 0).
  const Eigen::VectorXd q = model.reference_coordinates();
  const Eigen::VectorXd f = Pc * q;
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (int n = 0; n < model.mesh().n_nodes; ++n) total += f.segment<3>(9 * n);
  // Translation t: tᵀ M q = m x_G·t, so the mass centre is read from M itself.
  Eigen::VectorXd tx = Eigen::VectorXd::Zero(q.size()), ty = tx;
  for (int n = 0; n < model.mesh().n_nodes; ++n) {
    tx(9 * n) = 1.0;
    ty(9 * n + 1) = 1.0;
  }
  EXPECT_NEAR(total.x(), tx.dot(M * q), 1e-14);
  EXPECT_NEAR(total.y(), ty.dot(M * q), 1e-14);
  EXPECT_EQ(total.z(), 0.0);
  const double m = tx.dot(M * tx);
  EXPECT_NEAR(total.x() / m, 0.3 + 0.5 / std::sqrt(1.05), 1e-3);  // centroid of the skewed tube
  // Kinetic-energy cross term: with v = q̇ + ΩEq, ½vᵀMv − ½q̇ᵀMq̇ − ½Ω²(Eq)ᵀM(Eq) = Ω q̇ᵀ G q.
  Eigen::VectorXd qd(q.size());
  for (int i = 0; i < q.size(); ++i) qd(i) = std::sin(0.7 * i);
  Eigen::VectorXd Eq(q.size());
  for (int b = 0; b < q.size() / 3; ++b) Eq.segment<3>(3 * b) = Eigen::Vector3d(-q(3 * b + 1), q(3 * b), 0.0);
  const double Omega = 1.7;
  const Eigen::VectorXd v = qd + Omega * Eq;
  const double cross = 0.5 * v.dot(M * v) - 0.5 * qd.dot(M * qd) - 0.5 * Omega * Omega * Eq.dot(M * Eq);
  EXPECT_NEAR(cross, Omega * qd.dot(G * q), 1e-12 * std::abs(cross));
  // −E² = P, so (Eq)ᵀM(Eq) = qᵀPc q.
  EXPECT_NEAR(Eq.dot(M * Eq), q.dot(Pc * q), 1e-13 * q.dot(Pc * q));
}

TEST(RotatingFrame, RejectsMassNotOfKroneckerForm) {
  Eigen::SparseMatrix<double> M(3, 3);
  M.insert(0, 0) = 1.0;
  M.insert(1, 1) = 2.0;
  M.insert(2, 2) = 1.0;
  EXPECT_THROW(spinflate::model::rotating_frame_matrices(M), std::invalid_argument);
  Eigen::SparseMatrix<double> C(3, 3);
  C.insert(0, 0) = C.insert(1, 1) = C.insert(2, 2) = 1.0;
  C.insert(0, 1) = 0.5;
  EXPECT_THROW(spinflate::model::rotating_frame_matrices(C), std::invalid_argument);
}

// Centrifugal and gyroscopic matrices against finite differences of the inertial equations
// (docs/theory/rotating_frame_and_linearization.md §1). A smooth relative motion q_r(t) is carried into inertial space by q = A(θ) q_r,
// A = I ⊗ A0(θ) (every 3-vector — positions and both gradients — turned about Z). The inertial
// inertia force M q̈ is differentiated numerically from q(t) alone (no rotating-frame algebra), and
// pulled back with Aᵀ. Kinematics (θ̇ = Ω(t), θ̈ = Ω̇) give
//   Aᵀ M q̈ = M q̈_r + 2Ω G q̇_r − Ω² Pc q_r + Ω̇ G q_r,
// which is checked for steady spin (θ = Ωt) and spin-up (θ = Ω₀t + ½Ω̇t², Ω = Ω₀ + Ω̇t at time t).
// The second difference is Richardson-extrapolated (O(h⁴)); q̇_r, q̈_r are analytic.
TEST(RotatingFrame, CentrifugalAndGyroscopicMatricesAgainstFiniteDifferencesOfTheInertialEquations) {
  const auto model = tube();
  auto M = spinflate::model::make_matrix(model);
  spinflate::model::assemble_mass(model, M);
  const auto rf = spinflate::model::rotating_frame_matrices(M);
  const Eigen::VectorXd q0 = model.reference_coordinates();
  const Eigen::Index n = q0.size();
  ASSERT_EQ(n % 3, 0);
  Eigen::VectorXd d1(n), d2(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    d1(i) = 0.02 * std::sin(0.7 * i + 0.3);
    d2(i) = 0.015 * std::cos(1.3 * i - 0.2);
  }
  const double a = 1.0, b = 1.0, w1 = 2.3, w2 = 3.1;
  auto qr = [&](double t) -> Eigen::VectorXd { return q0 + a * std::sin(w1 * t) * d1 + b * std::cos(w2 * t) * d2; };
  auto qr_dot = [&](double t) -> Eigen::VectorXd {
    return a * w1 * std::cos(w1 * t) * d1 - b * w2 * std::sin(w2 * t) * d2;
  };
  auto qr_ddot = [&](double t) -> Eigen::VectorXd {
    return -a * w1 * w1 * std::sin(w1 * t) * d1 - b * w2 * w2 * std::cos(w2 * t) * d2;
  };
  auto rotate = [&](const Eigen::VectorXd& x, double theta, bool transpose) {
    const double c = std::cos(theta), s = transpose ? -std::sin(theta) : std::sin(theta);
    Eigen::VectorXd y(x.size());
    for (Eigen::Index k = 0; k < x.size() / 3; ++k) {
      y(3 * k) = c * x(3 * k) - s * x(3 * k + 1);
      y(3 * k + 1) = s * x(3 * k) + c * x(3 * k + 1);
      y(3 * k + 2) = x(3 * k + 2);
    }
    return y;
  };

  struct Case {
    const char* name;
    double Omega0, Omega_dot;
  };
  for (const Case& cs : {Case{"steady spin", 1.7, 0.0}, Case{"spin-up", 1.7, 0.9}}) {
    SCOPED_TRACE(cs.name);
    auto theta = [&](double t) { return cs.Omega0 * t + 0.5 * cs.Omega_dot * t * t; };
    auto q = [&](double t) { return rotate(qr(t), theta(t), false); };
    for (double t : {0.37, 1.21}) {
      auto second = [&](double h) -> Eigen::VectorXd { return (q(t + h) - 2.0 * q(t) + q(t - h)) / (h * h); };
      const double h = 1e-3;
      const Eigen::VectorXd qdd = (4.0 * second(h) - second(2.0 * h)) / 3.0;  // Richardson, O(h⁴)
      const Eigen::VectorXd lhs = rotate(M * qdd, theta(t), true);             // Aᵀ M q̈
      const double Om = cs.Omega0 + cs.Omega_dot * t;
      const Eigen::VectorXd x = qr(t), xd = qr_dot(t), xdd = qr_ddot(t);
      const Eigen::VectorXd spin_up = cs.Omega_dot * (rf.G * x);
      const Eigen::VectorXd rhs = M * xdd + 2.0 * Om * (rf.G * xd) - Om * Om * (rf.Pc * x) + spin_up;
      const double err = (lhs - rhs).norm() / lhs.norm();
      std::printf("[rotating frame FD] %s, t = %.2f: |A^T M qdd - rhs| / |A^T M qdd| = %.3e\n", cs.name, t, err);
      EXPECT_LT(err, 1e-7);
      // The test discriminates: each term is far above the tolerance (a sign slip or a missing
      // factor 2 in any of them would fail).
      EXPECT_GT((2.0 * Om * (rf.G * xd)).norm() / lhs.norm(), 1e-3);
      EXPECT_GT((Om * Om * (rf.Pc * x)).norm() / lhs.norm(), 1e-3);
      if (cs.Omega_dot != 0.0) {
        EXPECT_GT(spin_up.norm() / lhs.norm(), 1e-3);
      }
    }
  }
}
