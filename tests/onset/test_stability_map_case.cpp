// The stability map of docs/validation.md "Onset studies" (scenarios/onset/spinning_tube_map.yaml):
// the open tube held at both ends, spun about its own axis, the spin ramped past the critical
// speed at four inflation pressures. Each point is located three ways: the Euler–Bernoulli
// beam-column root (tests/spin/closed_form_spin.hpp (H1), with N = (1 − 2ν) P πR²), the modal
// critical point of the perfect shell model, and the dynamic onset of the bowed tube.
// validation: ~105 s on 2 cores (the four points on two threads).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <unistd.h>

#include "core/scenario/scenario_loader.hpp"
#include "spin/closed_form_spin.hpp"
#include "study/run_scenario.hpp"

namespace {

namespace fs = std::filesystem;

TEST(OnsetStabilityMap, CriticalSpeedOverPressure) {
  const fs::path dir = fs::temp_directory_path() / ("spinflate_map_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto spec = spinflate::scenario::load_scenario_file(
      std::string(SPINFLATE_SOURCE_DIR) + "/scenarios/onset/spinning_tube_map.yaml", {"output.xdmf=false"});
  spinflate::study::RunOptions ro;
  ro.output_path = (dir / "map.h5").string();
  std::ostringstream out, log;
  const auto summary = spinflate::study::run_scenario(spec, ro, out, log);
  std::printf("%s", out.str().c_str());
  ASSERT_TRUE(summary.stability_map.has_value());
  const auto& m = *summary.stability_map;
  EXPECT_TRUE(fs::exists(dir / "map.h5"));
  const size_t n = m.held_value.size();
  ASSERT_EQ(n, 4u);
  for (size_t j = 0; j < n; ++j) {
    const std::string stem = (dir / ("map.point" + std::to_string(j + 1))).string();
    EXPECT_TRUE(fs::exists(stem + ".h5")) << stem;
    EXPECT_TRUE(fs::exists(stem + ".log")) << stem;
    EXPECT_TRUE(fs::exists(stem + ".ramp2.h5")) << stem;
  }
  fs::remove_all(dir);

  const double E = 2e8, nu = 0.3, rho = 1600.0, R = 0.05, t = 1e-3, L = 5.0;
  const double EI = E * M_PI * R * R * R * t, rhoA = rho * 2.0 * M_PI * R * t;
  const double P_div = 4.0 * M_PI * M_PI * EI / ((1.0 - 2.0 * nu) * M_PI * R * R * L * L);
  for (size_t j = 0; j < n; ++j) {
    const double P = m.held_value[j];
    EXPECT_EQ(m.point_status[j], "complete") << "P = " << P;
    const double closed = spinflate::testing::spin::clamped_beam_column_critical_speed(
        EI, rhoA, L, (1.0 - 2.0 * nu) * P * M_PI * R * R);
    // The scenario's references are this closed form (to the 5 digits written there).
    ASSERT_EQ(m.reference.size(), n);
    EXPECT_NEAR(m.reference[j], closed, 1e-4 * closed);
    // Modal vs closed form. Unpressurized the shell's bending frequency lies 0.8 % below Euler–
    // Bernoulli (shear and the section's ring flexibility; 6 → 12 around moves it by +0.2 %). Under
    // pressure the model's effective compression exceeds the small-strain (1 − 2ν) P πR² by the
    // hoop strain's share (3.2 % at P_div, pressure_divergence.yaml), growing as P; near P_div it
    // moves Ω_cr by δΩ/Ω = ½ (P/P_div)/(1 − P/P_div) · δN/N: 0.8, 1.6 and 3.8 % at 10, 20, 30 kPa.
    // Allowed: 1.5 % + 1.25 × that estimate (measured −0.8, −0.8, −1.4, −4.6 %).
    const double x = P / P_div;
    const double tol = 0.015 + 1.25 * 0.5 * x / (1.0 - x) * 0.032 * x;
    EXPECT_NEAR(m.modal_critical[j], closed, tol * closed) << "P = " << P;
    EXPECT_LT(m.modal_critical[j], closed) << "P = " << P;
    // Both linearizations agree here (the constraint-Hessian term has no share in a bend held by
    // fixed bodies).
    EXPECT_NEAR(m.modal_critical_seed[j], m.modal_critical[j], 1e-3 * m.modal_critical[j]);
    // Dynamic vs modal: the extrapolated onset within 1.5 % of the modal critical speed where the
    // ramps are slow against the bend's own frequency (up to 20 kPa: −0.3 … −0.1 % measured); at
    // 30 kPa that frequency is half as high, the two ramps' onsets differ by 3.3 % and their
    // straight-line limit is +2.7 % off: allowed 4 % there.
    const double dyn_tol = x < 0.6 ? 0.015 : 0.04;
    EXPECT_NEAR(m.dynamic_onset[j], m.modal_critical[j], dyn_tol * m.modal_critical[j]) << "P = " << P;
  }
  // The boundary falls with pressure in every domain.
  for (size_t j = 1; j < n; ++j) {
    EXPECT_LT(m.modal_critical[j], m.modal_critical[j - 1]);
    EXPECT_LT(m.dynamic_onset[j], m.dynamic_onset[j - 1]);
  }
}

// A map over a structure key (scenarios/onset/thickness_map.yaml, `held_key: tube.thickness`),
// made cheap: 20×6, two thicknesses, one 60 s ramp each (~15 s on 2 cores). Each point's model is
// rebuilt with its thickness. The closed form P_div = 4π² E R t / ((1 − 2ν) L²) is linear in t,
// and so must be the model's divergence: the modal and the dynamic onsets scale as the thickness
// (1.5625) to the hoop strain's share, which at P_div is the same at every t (P_div R/(E t)
// does not depend on t): 0.1 % measured, 1 % allowed. Dynamic vs modal as in the divergence
// case (+0.5 % measured, one ramp here so no extrapolation over the rate: 1.5 % allowed).
TEST(OnsetStabilityMap, DivergenceOverWallThicknessIsLinear) {
  const fs::path dir = fs::temp_directory_path() / ("spinflate_tmap_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto spec = spinflate::scenario::load_scenario_file(
      std::string(SPINFLATE_SOURCE_DIR) + "/scenarios/onset/thickness_map.yaml",
      {"output.xdmf=false", "tube.mesh.axial=20", "analyses.0.held=[0.8e-3, 1.25e-3]",
       "analyses.0.references=[31583, 49348]", "analyses.0.ramp_durations=[60]", "analyses.0.modal_points=6"});
  spinflate::study::RunOptions ro;
  ro.output_path = (dir / "tmap.h5").string();
  std::ostringstream out, log;
  const auto summary = spinflate::study::run_scenario(spec, ro, out, log);
  std::printf("%s", out.str().c_str());
  fs::remove_all(dir);
  ASSERT_TRUE(summary.stability_map.has_value());
  const auto& m = *summary.stability_map;
  EXPECT_EQ(m.held, "tube.thickness");
  EXPECT_EQ(m.held_unit, "m");
  ASSERT_EQ(m.held_value.size(), 2u);
  for (const auto& status : m.point_status) EXPECT_EQ(status, "complete");
  const double ratio = 1.25 / 0.8;
  EXPECT_NEAR(m.modal_critical[1] / m.modal_critical[0], ratio, 0.01 * ratio);
  EXPECT_NEAR(m.dynamic_onset[1] / m.dynamic_onset[0], ratio, 0.01 * ratio);
  for (size_t j = 0; j < 2; ++j) {
    EXPECT_NEAR(m.dynamic_onset[j], m.modal_critical[j], 0.015 * m.modal_critical[j]) << j;
    // Modal vs closed form: −3.3 % at 1 mm (the small-strain closed form, docs/validation.md §7).
    EXPECT_NEAR(m.modal_critical[j], m.reference[j], 0.04 * m.reference[j]) << j;
  }
}

}  // namespace
