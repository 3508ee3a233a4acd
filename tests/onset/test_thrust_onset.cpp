// An onset over thrust (docs/validation.md §7, "Onset over thrust"): the seed's structure with
// its hub held, inflated to 2000 Pa, the sub-satellite's thruster ramped until the wall goes
// slack (scenarios/onset/seed_thrust_slack.yaml, 60×16 graded toward the root). Three ways: the closed form of
// Comer & Levy (AIAA J. 1, 1963) — the axial membrane force pR/2 − M/(πR) of a bent pressurized
// tube vanishes at M = πpR³/2, here at the root ring, M = F·3.2 m; a static load path of the
// thruster as a follower load; and the runs' onsets extrapolated to a quasi-static ramp.
// validation: ~30 s on 2 cores.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <unistd.h>

#include "core/scenario/scenario_loader.hpp"
#include "study/run_scenario.hpp"

namespace {

// Runs scenarios/onset/NAME.yaml as shipped (no XDMF) into a fresh folder, prints what it said;
// `static_file`: whether the study's static path was written beside it.
spinflate::study::RunSummary run_shipped(const std::string& name, bool* static_file = nullptr) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("spinflate_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto spec = spinflate::scenario::load_scenario_file(
      std::string(SPINFLATE_SOURCE_DIR) + "/scenarios/onset/" + name + ".yaml", {"output.xdmf=false"});
  spinflate::study::RunOptions ro;
  ro.output_path = (dir / "study.h5").string();
  std::ostringstream out, log;
  const auto s = spinflate::study::run_scenario(spec, ro, out, log);
  std::printf("%s", out.str().c_str());
  if (static_file) *static_file = fs::exists(dir / "study.static.h5");
  fs::remove_all(dir);
  return s;
}

}  // namespace

TEST(OnsetThrust, SeedStructureGoesSlackWhereTheStaticPathSays) {
  bool static_file = false;
  const auto s = run_shipped("seed_thrust_slack", &static_file);
  ASSERT_TRUE(s.onset.has_value());
  const auto& o = *s.onset;
  EXPECT_TRUE(static_file);
  for (const auto& status : o.run_status) EXPECT_EQ(status, "complete");
  const double pi = std::acos(-1.0), p = 2000.0, R = 0.05, arm = 3.2;
  const double comer_levy = pi * p * R * R * R / 2.0 / arm;
  ASSERT_TRUE(o.static_slack.has_value());
  EXPECT_EQ(o.modal_critical, *o.static_slack);
  // The static path against the closed form: +0.6 % measured at 60×16 graded 20:1 toward the root
  // (16 → 24 around −0.1 %, 60 → 90 rows +0.02 %); the follower force tilts as the tip turns
  // (0.3 % at 0.12 N) and the caps act on the inflated radius. On uniform 50 mm rows the slack
  // comes 6 % early: the ring's boundary layer, √(Rt) = 7 mm, is not resolved. 2 % allowed.
  EXPECT_NEAR(*o.static_slack, comer_levy, 0.02 * comer_levy);
  // The runs lag the load: the slower the ramp the earlier the onset, and the lag shrinks with
  // the rate (measured 0.12458, 0.12402, 0.12370 N at 5, 2.5, 1.25 mN/s).
  ASSERT_EQ(o.run_onset.size(), 3u);
  EXPECT_GT(o.run_onset[0], o.run_onset[1]);
  EXPECT_GT(o.run_onset[1], o.run_onset[2]);
  // Extrapolated to a quasi-static ramp: +0.03 % of the static path measured. What is left is the
  // linear interpolation of the stress between frames 0.5 s apart (the thrust moves by 0.6 … 2.5 mN
  // between them; the stress is smooth in it, so the error is second order) and the curvature of
  // the lag in the rate; 0.5 % allowed.
  EXPECT_NEAR(o.dynamic_onset, *o.static_slack, 5e-3 * *o.static_slack);
  // Nothing else is reached up to the end of the runs.
  EXPECT_TRUE(std::isnan(*o.static_limit));
}

// The same onset over a second parameter (scenarios/onset/seed_thrust_map.yaml: a stability map
// over pressure × thrust, 1, 2, 4 kPa, two ramps each): Comer–Levy's slack thrust is linear in p.
// Measured: static +0.39 … +0.77 % of the closed form (its excess grows with the inflated radius
// under the caps), dynamic −0.28 … +0.08 % of static; 2 % and 1 % allowed.
TEST(OnsetThrust, SlackThrustOverPressureIsComerLevysLine) {
  const auto s = run_shipped("seed_thrust_map");
  ASSERT_TRUE(s.stability_map.has_value());
  const auto& m = *s.stability_map;
  ASSERT_EQ(m.held_value.size(), 3u);
  EXPECT_EQ(m.critical_from, "static load path");
  const double pi = std::acos(-1.0), R = 0.05, arm = 3.2;
  for (size_t j = 0; j < 3; ++j) {
    EXPECT_EQ(m.point_status[j], "complete");
    const double closed = pi * m.held_value[j] * R * R * R / 2.0 / arm;
    EXPECT_NEAR(m.modal_critical[j], closed, 0.02 * closed) << "p = " << m.held_value[j];
    EXPECT_NEAR(m.dynamic_onset[j], m.modal_critical[j], 0.01 * m.modal_critical[j]) << "p = " << m.held_value[j];
  }
}
