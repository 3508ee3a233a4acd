// Invariants of the shell element before any golden number: strain-free reference, objectivity
// under finite rigid motion, symmetric tangent, six zero modes of a free tube.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "core/model/shell_model.hpp"
#include "shell_fixtures.hpp"

namespace sh = spinflate::shell;
namespace st = spinflate::testing;

namespace {
Eigen::Matrix3d finite_rotation() {
  return (Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()) *
          Eigen::AngleAxisd(-0.7, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}
}  // namespace

TEST(ShellInvariants, ReferenceIsStrainFreeFlatAndCurved) {
  const auto flat = st::flat_element(0.3, 0.2);
  const auto curved = st::curved_element();
  for (int order : {3, 4, 5}) {
    const auto rf = sh::make_shell_reference(flat, 0.3, 0.2, st::seed_material(), order);
    const auto rc = sh::make_shell_reference(curved.e0, curved.a, curved.b, st::seed_material(), order);
    EXPECT_EQ(sh::shell_energy(rf, flat), 0.0);
    EXPECT_EQ(sh::shell_energy(rc, curved.e0), 0.0);
    sh::ElementVector f;
    sh::ElementMatrix k;
    sh::shell_force_stiffness(rc, curved.e0, f, k);
    EXPECT_LT(f.norm(), 1e-12) << "order " << order;
  }
}

TEST(ShellInvariants, FiniteRigidMotionLeavesEnergyUnchanged) {
  const auto curved = st::curved_element();
  const auto ref = sh::make_shell_reference(curved.e0, curved.a, curved.b, st::seed_material(), 4);
  const Eigen::Matrix3d R = finite_rotation();
  const Eigen::Vector3d t(0.4, -1.2, 2.5);
  for (unsigned seed : {1u, 2u, 3u}) {
    const auto e = st::perturbed(curved.e0, curved.a, 0.1, seed);
    const double u = sh::shell_energy(ref, e);
    ASSERT_GT(u, 0.0);
    EXPECT_NEAR(sh::shell_energy(ref, st::rigid_motion(e, R, t)), u, 1e-11 * u);
    EXPECT_NEAR(sh::shell_energy(ref, st::rigid_motion(e, Eigen::Matrix3d::Identity(), t)), u, 1e-11 * u);
  }
}

TEST(ShellInvariants, RigidlyMovedReferenceGivesZeroForceAndRotatedForceOtherwise) {
  const auto curved = st::curved_element();
  const auto ref = sh::make_shell_reference(curved.e0, curved.a, curved.b, st::seed_material(), 4);
  const Eigen::Matrix3d R = finite_rotation();
  const Eigen::Vector3d t(1.0, 2.0, -3.0);
  sh::ElementVector f;
  sh::ElementMatrix k;
  sh::shell_force_stiffness(ref, st::rigid_motion(curved.e0, R, t), f, k);
  const auto mat = st::seed_material();
  const double force_scale = mat.youngs_modulus * mat.thickness * curved.a;  // N
  EXPECT_LT(f.norm(), 1e-13 * force_scale);
  // Objectivity: F(R e + t) = R F(e) block-wise.
  const auto e = st::perturbed(curved.e0, curved.a, 0.1, 7);
  sh::ElementVector f0, f1;
  sh::shell_force_stiffness(ref, e, f0, k);
  sh::shell_force_stiffness(ref, st::rigid_motion(e, R, t), f1, k);
  const auto f0r = st::rigid_motion(f0, R, Eigen::Vector3d::Zero());
  EXPECT_LT((f1 - f0r).norm(), 1e-10 * f0.norm());
}

TEST(ShellInvariants, TangentIsSymmetric) {
  const auto curved = st::curved_element();
  const auto ref = sh::make_shell_reference(curved.e0, curved.a, curved.b, st::seed_material(5e-3), 4);
  sh::ElementVector f;
  sh::ElementMatrix k;
  sh::shell_force_stiffness(ref, st::perturbed(curved.e0, curved.a, 0.2, 11), f, k);
  EXPECT_LT((k - k.transpose()).norm(), 1e-12 * k.norm());
}

// The assembled stiffness of an unsupported tube has exactly six zero modes (three translations,
// three rotations): six generalized eigenvalues of (K, M) vanish, with a clear gap to the first
// elastic one.
class FreeTubeZeroModes : public ::testing::TestWithParam<int> {};

TEST_P(FreeTubeZeroModes, ExactlySix) {
  spinflate::mesh::TubeGeometry g;
  g.length = 0.6;
  g.radius = 0.05;
  g.axial = 3;
  g.circumferential = 6;
  const spinflate::model::ShellModel model(spinflate::mesh::mesh_tube(g), st::seed_material(), GetParam());
  auto K = spinflate::model::make_matrix(model), M = spinflate::model::make_matrix(model);
  Eigen::VectorXd F;
  spinflate::model::assemble_elastic_force_stiffness(model, model.reference_coordinates(), F, K);
  spinflate::model::assemble_mass(model, M);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es{Eigen::MatrixXd(K), Eigen::MatrixXd(M)};
  const Eigen::VectorXd ev = es.eigenvalues().cwiseAbs();
  std::vector<double> sorted(ev.data(), ev.data() + ev.size());
  std::sort(sorted.begin(), sorted.end());
  const double lmax = sorted.back();
  for (int i = 0; i < 6; ++i) EXPECT_LT(sorted[static_cast<size_t>(i)], 1e-12 * lmax) << "zero mode " << i;
  EXPECT_GT(sorted[6], 1e-8 * lmax) << "a seventh zero mode (mechanism)";
}

// Order 2 (4 points × 6 strains = 24 < 30 deformation modes of an element) is rank-deficient and
// is not offered; 3 and up are checked.
INSTANTIATE_TEST_SUITE_P(QuadratureOrders, FreeTubeZeroModes, ::testing::Values(3, 4, 5, 6));
