// The positive onset case of a pressure divergence (scenarios/onset/pressure_divergence.yaml):
// an open tube held at both ends, bowed by 1 mm, inflated past the pressure where the wall's
// follower load buckles it. Three values of the critical pressure, each from its own side:
//   closed form  P_div = 4π² EI / ((1 − 2ν) π R² L²)   (small strain; effective axial force
//                −(1 − 2ν) P π R² of an open tube with held ends, docs/validation.md "Onset studies");
//   modal        the first divergence of the perfect tube's pressure sweep (correct linearization);
//   dynamic      Southwell's plot of the bowed tube's axis deflection in slow smooth ramps, limit
//                at zero ramp rate (study/onset_estimates.hpp).
// validation: ~1 min on 2 cores.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <unistd.h>

#include "core/scenario/scenario_loader.hpp"
#include "study/run_scenario.hpp"

namespace {

namespace fs = std::filesystem;
const double kPi = std::acos(-1.0);

struct Outcome {
  double dynamic, modal, closed_form;
};

Outcome run(double nu, const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("spinflate_onset_" + tag + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const double R = 0.05, t = 1e-3, L = 5.0, E = 2e8;
  const double EI = E * kPi * R * R * R * t;
  const double closed = 4 * kPi * kPi * EI / ((1 - 2 * nu) * kPi * R * R * L * L);
  std::ostringstream to;
  to.precision(10);
  to << "analyses.0.to=" << 1.2 * closed;
  // Two ramps (60 s, 120 s) instead of the scenario's three: the 30 s ramp moves the limit by 0.1 %.
  const auto spec = spinflate::scenario::load_scenario_file(
      std::string(SPINFLATE_SOURCE_DIR) + "/scenarios/onset/pressure_divergence.yaml",
      {"tube.material.poisson_ratio=" + std::to_string(nu), to.str(), "analyses.0.ramp_durations=[60, 120]",
       "output.xdmf=false"});
  spinflate::study::RunOptions ro;
  ro.output_path = (dir / "onset.h5").string();
  std::ostringstream out, log;
  const auto summary = spinflate::study::run_scenario(spec, ro, out, log);
  std::printf("%s", out.str().c_str());
  EXPECT_TRUE(fs::exists(dir / "onset.h5"));
  EXPECT_TRUE(fs::exists(dir / "onset.ramp1.h5"));
  EXPECT_TRUE(fs::exists(dir / "onset.ramp2.h5"));
  fs::remove_all(dir);
  if (!summary.onset) {
    ADD_FAILURE() << "no onset result";
    return {0, 0, closed};
  }
  const auto& o = *summary.onset;
  EXPECT_EQ(o.run_status, (std::vector<std::string>{"complete", "complete"}));
  return {o.dynamic_onset, o.modal_critical, closed};
}

// ν = 0: no Poisson tension. The modal value is 1.0 % below the small-strain closed form (the
// hoop strain at P_div is 0.4 %; 40 → 160 elements along move it by 0.2 %, 6 → 12 around by
// +0.2 %). Tolerances: modal vs closed 2 %; dynamic vs modal 1 % (Southwell's line bends with the
// bow's components along higher modes and the ramps lag; measured +0.3 … +0.4 %).
TEST(OnsetPressureDivergence, NoPoissonAllThreeAgree) {
  const Outcome r = run(0.0, "nu0");
  EXPECT_NEAR(r.modal, r.closed_form, 0.02 * r.closed_form);
  EXPECT_NEAR(r.dynamic, r.modal, 0.01 * r.modal);
  EXPECT_NEAR(r.dynamic, r.closed_form, 0.02 * r.closed_form);
}

// ν = 0.3 (the seed's wall): the Poisson tension 2ν P π R² offsets most of the compression, so
// the finite hoop strain at P_div (0.9 %) enters amplified by 1/(1 − 2ν) = 2.5: the model's
// critical pressure lies 3.2 % below the small-strain closed form. The same section at L = 10 m
// (hoop strain 4× smaller) is 1.0 % below: the gap follows the pre-buckling strain, not the mesh
// (docs/validation.md "Onset studies"). Dynamic vs modal: 1 % as above; vs closed form: 4 %.
TEST(OnsetPressureDivergence, SeedWallDivergesBelowTheSmallStrainFormula) {
  const Outcome r = run(0.3, "nu3");
  EXPECT_NEAR(r.dynamic, r.modal, 0.01 * r.modal);
  EXPECT_NEAR(r.modal, r.closed_form, 0.04 * r.closed_form);
  EXPECT_LT(r.modal, r.closed_form);
  EXPECT_NEAR(r.dynamic, r.closed_form, 0.04 * r.closed_form);
}

}  // namespace
