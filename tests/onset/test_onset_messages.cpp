// What an onset study says when it finds nothing (docs/scenario_reference.md "type: onset"): a
// criterion that never fires names how close each run came, and the summary says what to change;
// the study's file is still written, with NaN for the onset.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "core/scenario/scenario_loader.hpp"
#include "study/run_scenario.hpp"

namespace {

namespace fs = std::filesystem;

// Runs scenarios/onset/NAME.yaml with `overrides` into a fresh folder as study.h5: the summary,
// what it printed, and whether the study's and its first run's files were written.
struct Study {
  spinflate::study::RunSummary summary;
  std::string text;
  bool study_file = false, run_file = false;
};

Study run_study(const std::string& name, const std::string& tag, std::vector<std::string> overrides) {
  const fs::path dir = fs::temp_directory_path() / ("spinflate_onset_" + tag + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  overrides.push_back("output.xdmf=false");
  const auto spec = spinflate::scenario::load_scenario_file(
      std::string(SPINFLATE_SOURCE_DIR) + "/scenarios/onset/" + name + ".yaml", overrides);
  spinflate::study::RunOptions ro;
  ro.output_path = (dir / "study.h5").string();
  std::ostringstream out, log;
  Study s;
  s.summary = spinflate::study::run_scenario(spec, ro, out, log);
  s.text = out.str();
  s.study_file = fs::exists(dir / "study.h5");
  s.run_file = fs::exists(dir / "study.ramp1.h5");
  fs::remove_all(dir);
  return s;
}

}  // namespace

TEST(OnsetMessages, ACriterionThatNeverFiresSaysHowCloseItCame) {
  // The divergence case ramped to 2 kPa only (P_div = 39 kPa): the deflection grows by ~0.05 mm.
  const Study st = run_study("pressure_divergence", "msg",
                             {"tube.mesh.axial=10", "analyses.0.to=2000", "analyses.0.ramp_durations=[2.0]",
                              "analyses.0.criterion=deflection", "analyses.0.deflection=0.01", "analyses.0.modal_points=2"});
  const auto& s = st.summary;
  const std::string& text = st.text;
  ASSERT_TRUE(s.onset.has_value());
  EXPECT_TRUE(std::isnan(s.onset->dynamic_onset));
  EXPECT_NE(text.find("onset: run 1: the axis deflection never grew by 0.01 m (at most "), std::string::npos) << text;
  EXPECT_NE(text.find("no run saw an onset up to 2000 Pa: ramp further (`to`)"), std::string::npos) << text;
  EXPECT_TRUE(st.study_file);
  EXPECT_TRUE(st.run_file);
}

// An onset over thrust on a structure free to turn: the hub on a revolute bearing about Z, so the
// thruster spins it up and there is no static path — the study says so and goes on with the runs;
// a level criterion that does not fire (the slack, ramped to a third of it on a coarse tube) says
// how close the wall came. The seed's structure, 10×8.
TEST(OnsetMessages, ThrustOnAFreeStructureHasNoStaticPath) {
  const Study st = run_study("seed_thrust_slack", "thrust",
                             {"tube.mesh={axial: 10, circumferential: 8}",
                              "bodies.0.support={type: revolute, axis: [0, 0, 1], point: [0, 0, 0]}", "analyses.0.to=0.04",
                              "analyses.0.ramp_durations=[4.0]", "analyses.0.stop_at=0"});
  const auto& s = st.summary;
  const std::string& text = st.text;
  ASSERT_TRUE(s.onset.has_value());
  EXPECT_EQ(s.onset->parameter, "thrust");
  EXPECT_EQ(s.onset->unit, "N");
  EXPECT_TRUE(std::isnan(s.onset->modal_critical));
  EXPECT_NE(text.find("onset: no static critical point: load path: the structure may turn freely about Z"),
            std::string::npos) << text;
  EXPECT_NE(text.find("the runs' onset stands alone"), std::string::npos) << text;
  EXPECT_NE(text.find("onset: run 1: the wall never went slack"), std::string::npos) << text;
  EXPECT_NE(text.find("(closest: most compressive membrane stress "), std::string::npos) << text;
  EXPECT_NE(text.find("no run saw an onset up to 0.04 N"), std::string::npos) << text;
  EXPECT_TRUE(st.study_file);
}
