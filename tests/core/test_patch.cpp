// Patch tests on flat plates: states the element represents exactly must give the exact
// resultants at every quadrature point, whatever the quadrature order.
#include <gtest/gtest.h>

#include <cmath>

#include "shell_fixtures.hpp"

namespace sh = spinflate::shell;
namespace st = spinflate::testing;

namespace {
constexpr double kA = 0.3, kB = 0.2;

// r = F X applied to the nodal data of a flat element.
sh::ElementVector homogeneous(const Eigen::Matrix3d& F) {
  auto e = st::flat_element(kA, kB);
  for (int k = 0; k < 4; ++k) {
    e.segment<3>(9 * k) = F * e.segment<3>(9 * k);
    e.segment<3>(9 * k + 3) = F * e.segment<3>(9 * k + 3);
    e.segment<3>(9 * k + 6) = F * e.segment<3>(9 * k + 6);
  }
  return e;
}
}  // namespace

// Uniform stretch λ1, λ2 with in-plane shear γ (r_x = (λ1,0,0), r_y = (γ,λ2,0)):
// Green–Lagrange E11 = (λ1²−1)/2, E22 = (γ²+λ2²−1)/2, 2E12 = λ1γ; N = c E^ε E exactly.
TEST(PatchTest, UniformMembraneStretchGivesExactResultants) {
  const auto mat = st::seed_material(1e-3);
  const double l1 = 1.05, l2 = 0.97, gam = 0.04;
  Eigen::Matrix3d F;
  F << l1, gam, 0, 0, l2, 0, 0, 0, 1;
  const Eigen::Vector3d E(0.5 * (l1 * l1 - 1), 0.5 * (gam * gam + l2 * l2 - 1), l1 * gam);
  const Eigen::Vector3d N_exact = mat.thickness * sh::plane_stress_matrix(mat) * E;
  // A finite rotation on top must not change the (material-frame) resultants.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.8, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (int order : {2, 3, 4, 5}) {
    const auto ref = sh::make_shell_reference(st::flat_element(kA, kB), kA, kB, mat, order);
    for (const Eigen::Matrix3d& Ft : {Eigen::Matrix3d(F), Eigen::Matrix3d(R * F)}) {
      const auto e = homogeneous(Ft);
      for (int g = 0; g < static_cast<int>(ref.gp.size()); ++g) {
        const auto res = sh::shell_resultants(ref, e, g);
        for (int i = 0; i < 3; ++i) {
          EXPECT_NEAR(res.N(i), N_exact(i), 1e-12 * N_exact.norm()) << "order " << order << " gp " << g;
          EXPECT_NEAR(res.M(i), 0.0, 1e-14);
        }
      }
      // The element is in equilibrium: the position forces sum to zero.
      sh::ElementVector f;
      sh::ElementMatrix k;
      sh::shell_force_stiffness(ref, e, f, k);
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int n = 0; n < 4; ++n) sum += f.segment<3>(9 * n);
      EXPECT_LT(sum.norm(), 1e-12 * f.norm());
    }
  }
}

// Cylindrical bending w = κx²/2 lies in the element's cubic space, so it is represented exactly.
// Exact kinematics: n̂ = (−κx, 0, 1)/√(1+κ²x²), so κ11 = κ/√(1+κ²x²), κ22 = κ12 = 0, and
// the membrane strain is ε11 = κ²x²/2. Hence M = D [κ11, νκ11, 0], D = Ec³/(12(1−ν²)).
TEST(PatchTest, ConstantCurvatureBendingGivesExactMoment) {
  const auto mat = st::seed_material(2e-3);
  const double D = mat.youngs_modulus * std::pow(mat.thickness, 3) / (12 * (1 - mat.poisson_ratio * mat.poisson_ratio));
  for (double kappa : {1e-4, 2.0}) {
    auto e = st::flat_element(kA, kB);
    for (int n = 0; n < 4; ++n) {
      const double x = e(9 * n);
      e(9 * n + 2) = 0.5 * kappa * x * x;
      e(9 * n + 5) = kappa * x;  // r_x = (1, 0, κx)
    }
    for (int order : {3, 4, 5}) {
      const auto ref = sh::make_shell_reference(st::flat_element(kA, kB), kA, kB, mat, order);
      for (int g = 0; g < static_cast<int>(ref.gp.size()); ++g) {
        const double x = kA * ref.gp[static_cast<size_t>(g)].xi;
        const double k11 = kappa / std::sqrt(1 + kappa * kappa * x * x);
        const auto res = sh::shell_resultants(ref, e, g);
        EXPECT_NEAR(res.M(0), D * k11, 1e-11 * D * kappa) << "kappa " << kappa << " order " << order;
        EXPECT_NEAR(res.M(1), D * mat.poisson_ratio * k11, 1e-11 * D * kappa);
        EXPECT_NEAR(res.M(2), 0.0, 1e-11 * D * kappa);
        EXPECT_NEAR(res.strain(0), 0.5 * kappa * kappa * x * x, 1e-13 * (1 + kappa * kappa));
      }
    }
  }
}
