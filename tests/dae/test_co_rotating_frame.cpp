// The co-rotating frame's law (integrators/dae/co_rotating_frame.hpp): a re-base keeps Ω and Ω̇
// continuous, reaches the hub's extrapolated rate after the blend, and the angle is ∫Ω.
// References: the rate law in closed form, central differences and Simpson's rule.
#include <gtest/gtest.h>

#include <cmath>

#include "integrators/dae/co_rotating_frame.hpp"

namespace {

using spinflate::integrators::CoRotatingFrame;

double simpson(const CoRotatingFrame& f, double a, double b, int n = 2000) {
  const double h = (b - a) / n;
  double s = f.rate(a) + f.rate(b);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f.rate(a + i * h);
  return s * h / 3.0;
}

TEST(CoRotatingFrame, RebaseIsContinuousInRateAndAccelerationAndReachesTheHub) {
  CoRotatingFrame f;
  f.start(1.0, 0.3, 0.2, 0.05);
  const double tb = 4.0, w = 0.021, a = 0.004, T = 2.0;
  const double r_before = f.rate(tb), a_before = f.acceleration(tb), th_before = f.angle(tb);
  EXPECT_NEAR(r_before, 0.3 + 0.05 * 3.0, 1e-15);
  f.rebase(tb, w, a, T);
  // Continuity at t_b, from both sides.
  EXPECT_NEAR(f.rate(tb), r_before, 1e-15);
  EXPECT_NEAR(f.rate(tb + 1e-9), r_before, 1e-10);
  EXPECT_NEAR(f.acceleration(tb + 1e-9), a_before, 1e-8);
  EXPECT_NEAR(f.angle(tb), th_before, 1e-15);
  // Before t_b the old law still holds (outputs between the last output and t_b).
  EXPECT_NEAR(f.rate(3.5), 0.3 + 0.05 * 2.5, 1e-15);
  // After the blend: the hub's rate extrapolated, Ω(t_b) + w + (Ω̇(t_b) + a)(t − t_b).
  for (double tau : {T, T + 0.7, 3.0 * T})
    EXPECT_NEAR(f.rate(tb + tau), r_before + w + (a_before + a) * tau, 1e-14) << tau;
  // Ω̇ is the derivative of Ω, inside and after the blend.
  for (double tau : {0.3, 1.0, 1.9, 2.5}) {
    const double h = 1e-6, fd = (f.rate(tb + tau + h) - f.rate(tb + tau - h)) / (2 * h);
    EXPECT_NEAR(f.acceleration(tb + tau), fd, 1e-8) << tau;
  }
  // The angle is ∫Ω across the old law, the blend and after it.
  for (double t : {3.0, 4.5, 6.0, 9.0})
    EXPECT_NEAR(f.angle(t) - f.angle(1.0), simpson(f, 1.0, t), 1e-11) << t;
}

TEST(CoRotatingFrame, RebaseDuringABlendComposes) {
  CoRotatingFrame f;
  f.start(0.0, 1.0, 0.0);
  f.rebase(1.0, 0.05, 0.0, 2.0);
  const double r = f.rate(2.0), da = f.acceleration(2.0), th = f.angle(2.0);
  f.rebase(2.0, -0.01, 0.0, 2.0);
  EXPECT_NEAR(f.rate(2.0), r, 1e-15);
  EXPECT_NEAR(f.acceleration(2.0 + 1e-9), da, 1e-8);
  EXPECT_NEAR(f.angle(2.0), th, 1e-15);
  EXPECT_NEAR(f.rate(4.0), r + 2.0 * da - 0.01, 1e-14);
  EXPECT_THROW(f.rebase(5.0, 0.01, 0.0, 0.0), std::invalid_argument);
}

}  // namespace
