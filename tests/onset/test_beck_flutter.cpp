// Beck's column in time (scenarios/onset/beck_flutter.yaml; docs/validation.md "Onset studies"):
// an open tube clamped at its root and free at its tip, whose wall pressure acts as a compressive
// follower load P·πR² on its tip. Closed form: flutter at F L²/EI = 20.05 (Beck 1952), P_F =
// 20.05 EI/(πR²L²) = 8 020 Pa. Located three ways:
//  - modal: the pressure sweep of the perfect tube reports flutter (Re r > 0, Im r ≠ 0);
//  - dynamic, above P_F: the tip's oscillation grows at the rate Re r of the modal root at the
//    same pressure (study/oscillation_growth.hpp: slope of the log half-ranges);
//  - dynamic, below P_F: it does not grow;
//  - dynamic onset: near a Hopf point Re r² is linear in P − P_F, so the line through the growth
//    rates² at two held pressures meets zero at the dynamic flutter pressure.
// validation: ~30 s on 2 cores.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "core/scenario/scenario_loader.hpp"
#include "study/run_scenario.hpp"

namespace {

namespace fs = std::filesystem;
const double kPi = std::acos(-1.0);

spinflate::study::RunSummary run(const std::string& tag, std::vector<std::string> overrides, std::string& printed) {
  const fs::path dir = fs::temp_directory_path() / ("spinflate_beck_" + tag + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  overrides.push_back("output.xdmf=false");
  const auto spec = spinflate::scenario::load_scenario_file(
      std::string(SPINFLATE_SOURCE_DIR) + "/scenarios/onset/beck_flutter.yaml", overrides);
  spinflate::study::RunOptions ro;
  ro.output_path = (dir / "beck.h5").string();
  std::ostringstream out, log;
  auto summary = spinflate::study::run_scenario(spec, ro, out, log);
  printed = out.str();
  std::printf("%s", printed.c_str());
  fs::remove_all(dir);
  return summary;
}

std::string pressure(double p) {
  std::ostringstream s;
  s.precision(10);
  s << "analyses.0.pressure.to=" << p;
  return s.str();
}

// The dynamic growth rate at a held pressure (the scenario's transient, bowed tube).
double dynamic_rate(double p, double duration) {
  std::string printed;
  const auto s = run("t" + std::to_string(static_cast<int>(p)), {pressure(p), "analyses.0.duration=" + std::to_string(duration)}, printed);
  EXPECT_TRUE(s.transient.has_value());
  if (!s.transient || !s.transient->growth) {
    ADD_FAILURE() << "no growth fit at " << p << " Pa:\n" << printed;
    return NAN;
  }
  const auto& g = *s.transient->growth;
  EXPECT_GE(g.half_cycles, 4) << p << " Pa";
  return g.rate;
}

// The largest Re r of the perfect tube's modes at a held pressure.
double modal_rate(double p) {
  std::ostringstream a;
  a << "analyses=[{type: modal, modes: 4, pressure: " << p << "}]";
  std::string printed;
  const auto s = run("m" + std::to_string(static_cast<int>(p)), {a.str(), "tube.imperfection.amplitude=0"}, printed);
  EXPECT_TRUE(s.has_modal);
  double worst = -INFINITY;
  for (Eigen::Index i = 0; i < s.modal.eigenvalue.rows(); ++i) worst = std::max(worst, s.modal.eigenvalue(i, 0));
  return worst;
}

TEST(OnsetBeckFlutter, GrowthAboveTheFlutterPressureIsTheModalRootsAndNoneBelow) {
  const double E = 2e8, R = 0.05, t = 1e-3, L = 5.0;
  const double EI = E * kPi * R * R * R * t;
  const double closed = 20.05 * EI / (kPi * R * R * L * L);  // 8 020 Pa

  // Modal flutter point of the perfect tube (a pressure sweep): −0.9 % of the closed form
  // measured (7 949 Pa; the hoop strain at P_F, 0.2 %, grows R and EI, and the shell's shear);
  // 2 % allowed (the cantilever's test in tests/spin/test_spin_critical.cpp allows the same).
  std::string printed;
  const auto sweep = run("sweep", {"analyses=[{type: sweep, parameter: pressure, from: 7000, to: 9000, points: 5, modes: 4}]",
                                   "tube.imperfection.amplitude=0"},
                         printed);
  ASSERT_TRUE(sweep.sweep.has_value());
  double modal_pf = NAN;
  for (const auto& c : sweep.sweep->critical)
    if (c.kind == "flutter" && !(modal_pf <= c.parameter)) modal_pf = c.parameter;
  ASSERT_TRUE(std::isfinite(modal_pf)) << printed;
  EXPECT_NEAR(modal_pf, closed, 0.02 * closed);

  // Above P_F: the response grows at the modal root's rate. Measured −0.2 % at 9 000 Pa; allowed
  // 5 %: the fit sees the unstable pair plus what is left of the stable modes the start excited,
  // which fades relative to it as e^{−σt} over the ~3 s fitted, and the 10 µm bow's own (tiny) shift.
  const double pressures[2] = {8500.0, 9000.0};
  double sigma2[2];
  for (int k = 0; k < 2; ++k) {
    const double dyn = dynamic_rate(pressures[k], 6.0), mod = modal_rate(pressures[k]);
    std::printf("[Beck] P = %.0f Pa: dynamic growth %.4f 1/s, modal Re r %.4f 1/s\n", pressures[k], dyn, mod);
    ASSERT_GT(mod, 0.0);
    EXPECT_NEAR(dyn, mod, 0.05 * mod) << pressures[k] << " Pa";
    sigma2[k] = dyn * dyn;
  }
  // The dynamic flutter pressure: σ² linear in P near the Hopf point, extrapolated to σ = 0.
  // Measured against the modal point: the curvature of σ²(P) over 8 500 … 9 000 Pa (from the
  // sweep's roots, σ² = 1.636 and 3.155 1/s²) puts the line's zero 0.2 % above it; 1 % allowed.
  const double dynamic_pf = pressures[0] - sigma2[0] * (pressures[1] - pressures[0]) / (sigma2[1] - sigma2[0]);
  std::printf("[Beck] flutter pressure: closed form %.0f Pa, modal %.0f Pa, dynamic %.0f Pa\n", closed, modal_pf, dynamic_pf);
  EXPECT_NEAR(dynamic_pf, modal_pf, 0.01 * modal_pf);
  EXPECT_NEAR(dynamic_pf, closed, 0.025 * closed);

  // Below P_F (0.87 of it): the oscillation the start excited neither grows nor dies (there is no
  // damping but the integrator's own): |σ| < 5 % of the rate at 9 000 Pa (measured −0.03 1/s,
  // the beating of the two bending modes excited, against 1.77).
  const double below = dynamic_rate(7000.0, 8.0);
  std::printf("[Beck] P = 7000 Pa: dynamic growth %.4f 1/s\n", below);
  EXPECT_LT(std::abs(below), 0.05 * std::sqrt(sigma2[1]));
}

}  // namespace
