// Rotating-frame matrices against their definitions: G skew, Pc symmetric; Ω²Pc q is the exact
// centrifugal force (total = Ω² m (x_G, y_G, 0)); the kinetic energy of the motion seen from the
// rotating frame, ½(q̇ + ΩEq)ᵀM(q̇ + ΩEq), has the cross term Ω q̇ᵀ G q.
#include <gtest/gtest.h>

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
