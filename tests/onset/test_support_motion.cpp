// Prescribed support motion in time (`support_motion` of `type: transient`): the rings of
// `tube.supports[].displacement` follow μ(t) × their displacement (Φ(q) = μ(t) c, Φ_q v = μ̇ c,
// and the acceleration constraint gains μ̈ c; integrators/dae/multibody_dae.hpp). Checked on a
// bar whose answer is known in closed form: a tube with ν = 0 held at its root ring (`position`)
// whose tip ring is pulled along the axis by δ = 1 mm (`axial`), the factor μ a smooth ramp 0 → 1
// over 0.2 s, 35 periods of the first axial mode (c/2L = 177 Hz, c = √(E/ρ), ρ = 1600 kg/m³):
//  - the tip ring is where the motion puts it, at every frame;
//  - after the ramp the stretch is uniform (the quasi-static bar: u(x) = δ x/L at every ring).
//    The smoothstep's jumps of acceleration, 6δ/T², leave the axial modes ringing at about
//    6δ/(ω1 T)² = 1.2e-4 δ; tolerance 2e-3 δ;
//  - the support's work is the strain energy of the uniform stretch, ½ E A L ε² with the Green
//    strain ε = δ/L + ½(δ/L)² (A = 2πRt), and the run's energy balance closes with it;
//  - the loader refuses a transient that moves supports without `support_motion`, a
//    `support_motion` with nothing to move, and a co-rotating frame with no body to follow.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "core/scenario/scenario_loader.hpp"
#include "study/run_scenario.hpp"
#include "support/run_static_scenario.hpp"

namespace {

constexpr double kPi = 3.141592653589793;
constexpr double E = 2.0e8, R = 0.05, t_wall = 1.0e-3, L = 1.0, delta = 1.0e-3;
constexpr int kAxial = 8, kAround = 6;

std::string bar_yaml(const std::string& transient) {
  return "scenario: pulled\n"
         "tube:\n"
         "  length: 1.0\n  radius: 0.05\n  thickness: 1.0e-3\n  axis: [1.0, 0.0, 0.0]\n"
         "  material: {youngs_modulus: 2.0e8, poisson_ratio: 0.0, density: 1600.0}\n"
         "  mesh: {axial: 8, circumferential: 6}\n"
         "  supports: [{ring: 0, hold: position}, {ring: 8, hold: axial, displacement: [1.0e-3, 0.0, 0.0]}]\n"
         "analyses:\n" +
         transient + "\n";
}

const std::string kPulled =
    "  - {type: transient, duration: 0.3, output_interval: 0.01, formulation: index3, support_motion: {to: 1.0, "
    "duration: 0.2}}";

// The mean axial displacement of ring i (the nodes' r, 9 coordinates per node).
double ring_axial_displacement(const spinflate::output::TransientFrame& f, const Eigen::VectorXd& q0, int i) {
  double sum = 0.0;
  for (int j = 0; j < kAround; ++j) {
    const int o = 9 * (i * kAround + j);
    sum += f.q(o) - q0(o);
  }
  return sum / kAround;
}

TEST(SupportMotion, ATipRingPulledSlowlyStretchesTheTubeUniformlyAndTheWorkIsTheStrainEnergy) {
  const auto spec = spinflate::scenario::load_scenario_string(bar_yaml(kPulled), "pulled.yaml");
  std::vector<spinflate::output::TransientFrame> frames;
  spinflate::study::RunOptions ro;
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("spinflate_support_motion_" + std::to_string(::getpid()) + ".h5");
  ro.output_path = file.string();
  ro.on_frame = [&frames](const spinflate::output::TransientFrame& f) { frames.push_back(f); };
  std::ostringstream out, log;
  const auto summary = spinflate::study::run_scenario(spec, ro, out, log);
  std::filesystem::remove(file);
  std::filesystem::remove(std::filesystem::path(file).replace_extension(".xmf"));
  ASSERT_TRUE(summary.transient);
  ASSERT_EQ(frames.size(), 31u);
  const Eigen::VectorXd q0 = frames.front().q;
  EXPECT_EQ(ring_axial_displacement(frames.front(), q0, kAxial), 0.0);
  double worst_tip = 0.0, worst_line = 0.0;
  for (const auto& f : frames) {
    const double s = std::min(f.time / 0.2, 1.0), mu = s * s * (3.0 - 2.0 * s);
    worst_tip = std::max(worst_tip, std::abs(ring_axial_displacement(f, q0, kAxial) - mu * delta));
    if (f.time < 0.2) continue;
    for (int i = 1; i < kAxial; ++i)
      worst_line = std::max(worst_line, std::abs(ring_axial_displacement(f, q0, i) - delta * i / kAxial));
  }
  const auto& last = frames.back();
  const double eps = delta / L + 0.5 * (delta / L) * (delta / L);
  const double U = 0.5 * E * 2.0 * kPi * R * t_wall * L * eps * eps;
  std::printf("[support motion] tip off by %.2e m, rings off the line by %.2e m (of %.0e); strain %.6e J vs %.6e J, "
              "kinetic %.2e J, support work %.6e J, balance error %.2e J; %ld steps\n",
              worst_tip, worst_line, delta, last.strain, U, last.kinetic, last.external_work, last.balance_error,
              summary.transient->steps);
  // Measured (index 3, 68 steps): tip 1.1e-7 m, rings 8.9e-8 m, strain +1.6e-5, work − energy
  // −5.8e-5 of U. Index 2 resolves the stiff modes' ringing (14 000 steps, 4 s) and closes the
  // balance to 2.4e-6 of U.
  EXPECT_LT(worst_tip, 1e-6);  // m: the constraint, 10 × the integrator's atol_position (1e-7 m)
  EXPECT_LT(worst_line, 2e-3 * delta);
  EXPECT_NEAR(last.strain, U, 1e-3 * U);  // the ringing's share (~2e-4)
  EXPECT_NEAR(last.external_work, last.strain + last.kinetic, 1e-3 * U);
  EXPECT_LT(std::abs(last.balance_error), 1e-3 * U);
}

TEST(SupportMotion, AMovedSupportWithoutAMotionOrAMotionWithoutOneIsRefused) {
  using spinflate::testing::refusal_of;
  EXPECT_EQ(refusal_of(bar_yaml(kPulled)), "");
  const std::string without = refusal_of(bar_yaml("  - {type: transient, duration: 0.3, output_interval: 0.01}"));
  EXPECT_NE(without.find("a transient without support_motion"), std::string::npos) << without;
  EXPECT_NE(without.find("support_motion: {to: 1"), std::string::npos) << without;
  const std::string nothing = refusal_of(
      "scenario: held\n"
      "tube:\n"
      "  length: 1.0\n  radius: 0.05\n  thickness: 1.0e-3\n"
      "  material: {youngs_modulus: 2.0e8, poisson_ratio: 0.0, density: 1600.0}\n"
      "  mesh: {axial: 8, circumferential: 6}\n"
      "  supports: [{ring: 0, hold: position}]\n"
      "analyses:\n" +
      kPulled + "\n");
  EXPECT_NE(nothing.find("a support motion without a support displacement"), std::string::npos) << nothing;
  // A tube on ring supports has no main satellite for a co-rotating frame to follow.
  const std::string follow = refusal_of(bar_yaml(
      "  - {type: transient, duration: 0.3, output_interval: 0.01, frame: co_rotating, spin: 1.0, "
      "support_motion: {to: 1.0, duration: 0.2}}"));
  EXPECT_NE(follow.find("a co-rotating frame without a body to follow"), std::string::npos) << follow;
}

}  // namespace
