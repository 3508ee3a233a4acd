// Relative equilibrium in the rotating frame against closed-form theory.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/scenario/scenario_loader.hpp"
#include "integrators/static_equilibrium.hpp"
#include "support/structure_scenario.hpp"
#include "study/build_model.hpp"

namespace {
const double kPi = std::acos(-1.0);
}

// A radial tube clamped to a fixed hub, with the 5 kg cube at its tip, spinning at Ω about Z:
// axial force N(r) = M Ω² r_G + ρAΩ²(r_e² − r²)/2 and tip displacement u = ∫ N/(EA) dr
// (r from the root r0 to the tip r_e, cube centroid r_G = r_e + 0.2 m).
TEST(StaticEquilibrium, SpinningRadialTubeStretchesAsARod) {
  const auto spec = spinflate::scenario::load_scenario_string(spinflate::testing::structure_yaml("fixed", 30, 8), "t.yaml");
  const auto sys = spinflate::study::build_system(spec);
  spinflate::integrators::StaticOptions opt;
  opt.spin = 2.0;
  const auto r = spinflate::integrators::static_equilibrium(sys, opt);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_FALSE(r.gauge);  // the fixed hub already holds the rotation
  const double r0 = 0.303109, L = 3.0, re = r0 + L, rG = re + 0.2;
  const double A = 2 * kPi * 0.05 * 1e-3, EA = 2e8 * A, rhoA = 1600 * A, W2 = opt.spin * opt.spin;
  const double u = (5.0 * W2 * rG * L + 0.5 * rhoA * W2 * (re * re * L - (re * re * re - r0 * r0 * r0) / 3.0)) / EA;
  const auto& cube = sys.bodies()[1];
  const double ux = r.q(cube.offset) - sys.reference_coordinates()(cube.offset);  // r_i is the centroid
  std::printf("[spinning rod] tip displacement %.6e m, rod theory %.6e m, %d steps, %d Newton iterations\n", ux, u,
              r.steps, r.newton_iterations);
  EXPECT_NEAR(ux / u, 1.0, 5e-3);
  EXPECT_NEAR(r.q(cube.offset + 1), 0.0, 1e-9);  // symmetric: no lateral motion
  EXPECT_LT(r.residual, spinflate::integrators::StaticOptions().tolerance);
}

// With the hub free about Z the equilibrium is defined up to a rotation: the gauge row keeps
// Newton regular, and the converged state has not turned.
TEST(StaticEquilibrium, FreeHubNeedsTheGaugeAndStaysPut) {
  const auto spec = spinflate::scenario::load_scenario_string(
      spinflate::testing::structure_yaml("{type: revolute, axis: [0, 0, 1]}", 20, 6), "t.yaml");
  const auto sys = spinflate::study::build_system(spec);
  spinflate::integrators::StaticOptions opt;
  opt.spin = 5.0;
  const auto r = spinflate::integrators::static_equilibrium(sys, opt);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_TRUE(r.gauge);
  const auto& cube = sys.bodies()[1];
  EXPECT_NEAR(r.q(cube.offset + 1), 0.0, 1e-9);  // the cube did not swing about Z
  EXPECT_GT(r.q(cube.offset) - sys.reference_coordinates()(cube.offset), 0.0);  // but stretched out
}
