// study::fit_oscillation_growth on sampled closed-form signals w = c + A e^{σt} cos(ωt + φ): the
// half-ranges between neighbouring extremes are exactly exponential in their midpoints
// (study/oscillation_growth.hpp), so the fitted σ is exact up to the parabolic refinement of the
// extremes from samples Δt apart.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "study/oscillation_growth.hpp"

namespace {

using spinflate::study::fit_oscillation_growth;

struct Signal {
  std::vector<double> t, w;
};

Signal sample(double c, double A, double sigma, double omega, double phi, double dt, double duration) {
  Signal s;
  for (int k = 0; k * dt <= duration; ++k) {
    const double t = k * dt;
    s.t.push_back(t);
    s.w.push_back(c + A * std::exp(sigma * t) * std::cos(omega * t + phi));
  }
  return s;
}

TEST(OscillationGrowth, GrowingDecayingAndSteadyOscillationsWithAnOffset) {
  // ω Δt = 0.11 (30 samples per half-cycle, as in scenarios/onset/beck_flutter.yaml): the
  // refined extremes err by a small fraction of the amplitude, nearly the same fraction at every
  // extreme, so the slope of their logarithms is better still: 1e-3 relative allowed.
  const double omega = 5.4, dt = 0.02;
  for (double sigma : {1.77, 0.3, -0.4}) {
    const Signal s = sample(0.7, 1e-4, sigma, omega, 0.3, dt, 6.0);
    const auto g = fit_oscillation_growth(s.t, s.w, 0.5, 0.0);
    EXPECT_NEAR(g.rate, sigma, 1e-3 * std::abs(sigma)) << sigma;
    EXPECT_NEAR(g.angular_frequency, omega, 2e-3 * omega) << sigma;
    EXPECT_GT(g.r_squared, 0.99999);
    EXPECT_GE(g.from, 0.5);
  }
  const Signal steady = sample(-2.0, 3e-3, 0.0, omega, 1.0, dt, 6.0);
  EXPECT_NEAR(fit_oscillation_growth(steady.t, steady.w, 0.0, 0.0).rate, 0.0, 1e-3);
}

TEST(OscillationGrowth, StopsAtTheAmplitudeLimit) {
  // From 1e-4 growing at 1.77/s to past 1: the fit stops before the first half-range above 0.05.
  const Signal s = sample(0.0, 1e-4, 1.77, 5.4, 0.0, 0.01, 6.0);
  const auto g = fit_oscillation_growth(s.t, s.w, 0.0, 0.05);
  EXPECT_LE(g.last_amplitude, 0.05);
  EXPECT_GT(g.last_amplitude, 0.05 * std::exp(-1.77 * 3.1416 / 5.4) * 0.9);  // the last one below the limit
  EXPECT_LT(g.to, std::log(0.05 / 1e-4) / 1.77 + 0.1);
  EXPECT_NEAR(g.rate, 1.77, 2e-3);
}

TEST(OscillationGrowth, TooFewHalfCyclesIsAnErrorThatSaysWhatToChange) {
  const Signal s = sample(0.0, 1.0, 0.0, 5.4, 0.0, 0.02, 1.0);  // less than one period
  try {
    fit_oscillation_growth(s.t, s.w, 0.0, 0.0);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3 are needed"), std::string::npos) << e.what();
  }
  const Signal flat = sample(1.0, 0.0, 0.0, 5.4, 0.0, 0.02, 6.0);  // no oscillation at all
  EXPECT_THROW(fit_oscillation_growth(flat.t, flat.w, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(fit_oscillation_growth({0.0, 1.0}, {0.0}, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(fit_oscillation_growth({0.0, 0.0, 1.0}, {0.0, 1.0, 0.0}, 0.0, 0.0), std::invalid_argument);
}

}  // namespace
