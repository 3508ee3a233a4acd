// Onset estimators (study/onset_estimates.hpp) on responses whose answer is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "study/onset_estimates.hpp"

namespace {

using namespace spinflate::study;

// Southwell's hyperbola w = δ₀ (p/p_c)/(1 − p/p_c) lies exactly on his line: the fit returns p_c
// and δ₀ to round-off (the window keeps p < p_c; the points past it are ignored).
TEST(OnsetEstimates, SouthwellRecoversTheCriticalLoadOfAnImperfectColumn) {
  const double pc = 38190.0, d0 = 8.5e-4;
  std::vector<double> p, w;
  for (int k = 0; k <= 120; ++k) {
    p.push_back(1.2 * pc * k / 120);
    const double r = p.back() / pc;
    w.push_back(r < 1.0 ? d0 * r / (1.0 - r) : 1.0);
  }
  const SouthwellFit f = southwell_fit(p, w, 0.3 * pc, 0.9 * pc);
  ASSERT_TRUE(f.ok) << f.problem;
  EXPECT_NEAR(f.critical, pc, 1e-9 * pc);
  EXPECT_NEAR(f.imperfection, d0, 1e-9 * d0);
  EXPECT_NEAR(f.r_squared, 1.0, 1e-12);
  EXPECT_EQ(f.points, 61);
}

TEST(OnsetEstimates, SouthwellRefusesWhatIsNoInstability) {
  std::vector<double> p{1, 2, 3, 4, 5}, linear{1e-3, 2e-3, 3e-3, 4e-3, 5e-3};  // w ∝ p: slope 0
  EXPECT_FALSE(southwell_fit(p, linear, 0.0, 10.0).ok);
  EXPECT_FALSE(southwell_fit(p, linear, 4.5, 10.0).ok);  // one frame in the window
  std::vector<double> stiffening{1e-3, 1.5e-3, 1.8e-3, 2e-3, 2.1e-3};
  EXPECT_FALSE(southwell_fit(p, stiffening, 0.0, 10.0).ok);
}

TEST(OnsetEstimates, ThresholdCrossingInterpolatesBetweenFrames) {
  const std::vector<double> p{0, 10, 20, 30}, w{0, 1, 3, 7};
  EXPECT_DOUBLE_EQ(threshold_crossing(p, w, 2.0), 15.0);
  EXPECT_DOUBLE_EQ(threshold_crossing(p, w, 7.0), 30.0);
  EXPECT_LT(threshold_crossing(p, w, 8.0), 0.0);
}

TEST(OnsetEstimates, RateExtrapolationIsTheLinesInterceptAtZeroRate) {
  const RateExtrapolation e = extrapolate_to_zero_rate({1.0, 0.5, 0.25}, {105.0, 102.5, 101.25});
  ASSERT_TRUE(e.fitted);
  EXPECT_NEAR(e.quasi_static, 100.0, 1e-12);
  EXPECT_NEAR(e.slope, 5.0, 1e-12);
  EXPECT_DOUBLE_EQ(extrapolate_to_zero_rate({2.0}, {7.0}).quasi_static, 7.0);
  EXPECT_FALSE(extrapolate_to_zero_rate({}, {}).fitted);
}

}  // namespace

#include "core/model/observables.hpp"
#include "core/scenario/scenario_loader.hpp"
#include "study/build_model.hpp"

namespace {

// The axis deflection of a bowed reference is the bow's amplitude (the middle ring of an even
// mesh sits at the crest); a perfect tube has none.
TEST(OnsetEstimates, AxisDeflectionOfABowIsItsAmplitude) {
  const std::string yaml =
      "scenario: bow\n"
      "tube: {length: 2.0, radius: 0.05, thickness: 1.0e-3, axis: [0, 1, 0],\n"
      "       material: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 1600.0},\n"
      "       mesh: {axial: 10, circumferential: 8},\n"
      "       imperfection: {amplitude: 3.0e-3, harmonic: 1, angle: 1.0}}\n"
      "analyses: [{type: modal}]\n";
  const auto spec = spinflate::scenario::load_scenario_string(yaml, "bow.yaml");
  const auto sys = spinflate::study::build_system(spec);
  EXPECT_NEAR(spinflate::model::axis_deflection(sys, sys.reference_coordinates()), 3.0e-3, 1e-15);
  const auto perfect = spinflate::study::build_system(
      spinflate::scenario::load_scenario_string(yaml, "bow.yaml", {"tube.imperfection.amplitude=0"}));
  EXPECT_LT(spinflate::model::axis_deflection(perfect, perfect.reference_coordinates()), 1e-15);
}

}  // namespace

namespace {

using namespace spinflate::study;

TEST(OnsetEstimates, PeaksExtrapolateInTheSquareRootOfTheRate) {
  // Ω_peak = 2.16 + 1.7 √rate: the intercept is the critical value.
  std::vector<double> rate{0.04, 0.01, 0.0025}, peak;
  for (const double r : rate) peak.push_back(2.16 + 1.7 * std::sqrt(r));
  const RateExtrapolation e = extrapolate_peaks_to_zero_rate(rate, peak);
  ASSERT_TRUE(e.fitted);
  EXPECT_NEAR(e.quasi_static, 2.16, 1e-12);
  EXPECT_NEAR(e.slope, 1.7, 1e-12);
  EXPECT_FALSE(extrapolate_peaks_to_zero_rate({0.01}, {2.2}).fitted);
  // Only a peak the run passed counts.
  const Peak inside = interior_peak({0, 1, 2, 3, 4}, {0, 1, 5, 2, 1});
  EXPECT_EQ(inside.index, 2);
  EXPECT_DOUBLE_EQ(inside.parameter, 2.0);
  EXPECT_DOUBLE_EQ(inside.value, 5.0);
  EXPECT_LT(interior_peak({0, 1, 2, 3}, {0, 1, 2, 3}).index, 0);
  // An overshoot at the end of a ramp that falls back by less than 10 % is no passage.
  EXPECT_LT(interior_peak({0, 1, 2, 3, 4}, {0, 1, 2, 5, 4.9}).index, 0);
  EXPECT_EQ(interior_peak({0, 1, 2, 3, 4}, {0, 1, 2, 5, 4.9}, 0.01).index, 3);
}

}  // namespace
