// Derivative checks: F = ∂U/∂e by forward-mode AD (Eigen::AutoDiffScalar) and by central
// differences; K_T = ∂F/∂e by central differences — at random, strongly deformed states of flat
// and curved elements, for quadrature orders 3–5, thin (membrane-dominated) and thick walls.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "core/shell/ancf_reduced_shell_kinematics.hpp"
#include "shell_fixtures.hpp"

namespace sh = spinflate::shell;
namespace st = spinflate::testing;

namespace {

struct Case {
  const char* name;
  bool curved;
  double thickness;
  int order;
};

sh::ShellElementReference reference_for(const Case& c, sh::ElementVector& e0, double& size) {
  if (c.curved) {
    const auto ce = st::curved_element();
    e0 = ce.e0;
    size = ce.a;
    return sh::make_shell_reference(ce.e0, ce.a, ce.b, st::seed_material(c.thickness), c.order);
  }
  e0 = st::flat_element(0.3, 0.2);
  size = 0.3;
  return sh::make_shell_reference(e0, 0.3, 0.2, st::seed_material(c.thickness), c.order);
}

class ShellDerivatives : public ::testing::TestWithParam<Case> {};

TEST_P(ShellDerivatives, ForceIsAutodiffGradientOfEnergy) {
  sh::ElementVector e0;
  double size;
  const auto ref = reference_for(GetParam(), e0, size);
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 36, 1>>;
  for (unsigned seed : {1u, 2u}) {
    const auto e = st::perturbed(e0, size, 0.25, seed);
    Eigen::Matrix<AD, 36, 1> ead;
    for (int i = 0; i < 36; ++i) ead(i) = AD(e(i), 36, i);
    const AD u = sh::shell_energy(ref, ead);
    sh::ElementVector f;
    sh::ElementMatrix k;
    sh::shell_force_stiffness(ref, e, f, k);
    EXPECT_LT((f - u.derivatives()).norm(), 1e-9 * f.norm()) << GetParam().name << " seed " << seed;
    // The templated force agrees with the force of the force+stiffness kernel.
    sh::ElementVector f2;
    sh::shell_force(ref, e, f2);
    EXPECT_LT((f - f2).norm(), 1e-12 * f.norm());
  }
}

TEST_P(ShellDerivatives, ForceMatchesCentralDifferencesOfEnergy) {
  sh::ElementVector e0;
  double size;
  const auto ref = reference_for(GetParam(), e0, size);
  const auto e = st::perturbed(e0, size, 0.25, 5);
  sh::ElementVector f;
  sh::ElementMatrix k;
  sh::shell_force_stiffness(ref, e, f, k);
  sh::ElementVector fd;
  const double h = 1e-6;
  for (int i = 0; i < 36; ++i) {
    sh::ElementVector ep = e, em = e;
    ep(i) += h;
    em(i) -= h;
    fd(i) = (sh::shell_energy(ref, ep) - sh::shell_energy(ref, em)) / (2 * h);
  }
  EXPECT_LT((f - fd).norm(), 1e-6 * f.norm()) << GetParam().name;
}

TEST_P(ShellDerivatives, StiffnessMatchesCentralDifferencesOfForce) {
  sh::ElementVector e0;
  double size;
  const auto ref = reference_for(GetParam(), e0, size);
  for (unsigned seed : {3u, 4u}) {
    const auto e = st::perturbed(e0, size, 0.25, seed);
    sh::ElementVector f;
    sh::ElementMatrix k;
    sh::shell_force_stiffness(ref, e, f, k);
    sh::ElementMatrix kfd;
    const double h = 1e-6;
    for (int i = 0; i < 36; ++i) {
      sh::ElementVector ep = e, em = e, fp, fm;
      ep(i) += h;
      em(i) -= h;
      sh::shell_force(ref, ep, fp);
      sh::shell_force(ref, em, fm);
      kfd.col(i) = (fp - fm) / (2 * h);
    }
    EXPECT_LT((k - kfd).norm(), 1e-6 * k.norm()) << GetParam().name << " seed " << seed;
  }
}

// K_T against forward-mode AD of the templated force: no step-size error, so a tight tolerance.
TEST_P(ShellDerivatives, StiffnessMatchesAutodiffOfForce) {
  sh::ElementVector e0;
  double size;
  const auto ref = reference_for(GetParam(), e0, size);
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 36, 1>>;
  const auto e = st::perturbed(e0, size, 0.25, 9);
  Eigen::Matrix<AD, 36, 1> ead, fad;
  for (int i = 0; i < 36; ++i) ead(i) = AD(e(i), 36, i);
  sh::shell_force(ref, ead, fad);
  sh::ElementMatrix kad;
  for (int i = 0; i < 36; ++i) kad.row(i) = fad(i).derivatives().transpose();
  sh::ElementVector f;
  sh::ElementMatrix k;
  sh::shell_force_stiffness(ref, e, f, k);
  EXPECT_LT((k - kad).norm(), 1e-10 * k.norm()) << GetParam().name;
}

INSTANTIATE_TEST_SUITE_P(
    FlatAndCurved, ShellDerivatives,
    ::testing::Values(Case{"flat_thin_q3", false, 1e-3, 3}, Case{"flat_thick_q4", false, 2e-2, 4},
                      Case{"curved_thin_q4", true, 1e-3, 4}, Case{"curved_thick_q5", true, 1e-2, 5},
                      Case{"curved_thin_q3", true, 1e-3, 3}),
    [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.name); });

}  // namespace
