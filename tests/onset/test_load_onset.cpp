// An onset over load (`parameter: load`): the runs ramp the factor on their `loads`, fixed in
// space, and the critical points come from a static load path of the same loads. The seed's
// structure with its hub held, inflated to 2000 Pa, a 1 N reference force along +Y on the
// sub-satellite (scenarios/onset/seed_thrust_slack.yaml with the thruster swapped for the load),
// on a coarse tube graded toward the root (30×8, 20:1), two ramps: ~4 s. Reference: Comer & Levy,
// the wall goes slack at the root ring where πpR³/2 = F · 3.2 m (0.12272 N).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <unistd.h>

#include "core/scenario/scenario_loader.hpp"
#include "study/run_scenario.hpp"

TEST(OnsetLoad, ATipLoadFixedInSpaceGoesSlackWhereItsStaticPathSays) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("spinflate_load_onset_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto spec = spinflate::scenario::load_scenario_file(
      std::string(SPINFLATE_SOURCE_DIR) + "/scenarios/onset/seed_thrust_slack.yaml",
      {"analyses.0.parameter=load", "analyses.0.thrusters=[]", "analyses.0.loads=[{body: sub_satellite, force: [0, 1, 0]}]",
       "tube.mesh={axial: 30, circumferential: 8, grading: {ratio: 20, toward: root}}", "analyses.0.ramp_durations=[60, 120]",
       "output.xdmf=false"});
  spinflate::study::RunOptions ro;
  ro.output_path = (dir / "study.h5").string();
  std::ostringstream out, log;
  const auto s = spinflate::study::run_scenario(spec, ro, out, log);
  const bool static_file = fs::exists(dir / "study.static.h5");
  fs::remove_all(dir);
  ASSERT_TRUE(s.onset.has_value()) << out.str();
  const auto& o = *s.onset;
  EXPECT_EQ(o.parameter, "load");
  EXPECT_EQ(o.unit, "1");
  EXPECT_EQ(o.critical_from, "static load path");
  EXPECT_TRUE(static_file);
  ASSERT_TRUE(o.static_slack.has_value());
  const double comer_levy = std::acos(-1.0) * 2000.0 * 0.05 * 0.05 * 0.05 / 2.0 / 3.2;  // N, at 1 N per unit factor
  // The static path: +0.7 % measured on this coarse tube (+0.55 % converged, test_thrust_onset);
  // 2 % allowed. The runs: +0.07 % of it (frames 0.5 s apart, the lag extrapolated); 1 % allowed.
  EXPECT_NEAR(*o.static_slack, comer_levy, 0.02 * comer_levy);
  EXPECT_NEAR(o.dynamic_onset, *o.static_slack, 0.01 * *o.static_slack);
  ASSERT_EQ(o.run_onset.size(), 2u);
  EXPECT_GT(o.run_onset[0], o.run_onset[1]);  // the faster ramp lags more
}
