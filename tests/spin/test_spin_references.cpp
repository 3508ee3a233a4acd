// The references of closed_form_spin.hpp against published numbers and against each other, so
// that the tests which use them compare the code with something that is itself checked.
#include <gtest/gtest.h>

#include <cmath>

#include "spin/closed_form_spin.hpp"

namespace cf = spinflate::testing::spin;

// Wright, Smith, Thresher & Wang, J. Appl. Mech. 49:197–202 (1982), Table 1 (zero hub radius,
// first flapwise mode; the same values in Hodges & Rutkowski, AIAA J. 19:1459–1466, 1981).
TEST(SpinReferences, RotatingCantileverFlapwiseMatchesPublishedTable) {
  const double gamma[] = {0, 1, 2, 3, 4};
  const double mu[] = {3.5160, 3.6816, 4.1373, 4.7973, 5.5850};
  for (int k = 0; k < 5; ++k) {
    const auto r = cf::rotating_cantilever_flapwise(gamma[k], 2);
    ASSERT_GE(r.size(), 1u);
    EXPECT_NEAR(r[0], mu[k], 1e-4) << "gamma = " << gamma[k];
  }
  // γ = 0: the second cantilever root 4.69409² = 22.0345.
  EXPECT_NEAR(cf::rotating_cantilever_flapwise(0.0, 2)[1], 22.0345, 1e-3);
  // Southwell's form μ² ≈ μ0² + φ γ² (φ ≈ 1.19 for the first mode) — a sanity check only.
  const double phi = (std::pow(cf::rotating_cantilever_flapwise(1.0)[0], 2) - 3.5160 * 3.5160);
  EXPECT_NEAR(phi, 1.19, 0.02);
}

// Cantilever with a tip mass, (C1). α = 0: λ = 1.875104 (the plain cantilever). For a heavy tip
// mass the Rayleigh estimate with the static deflection shape, k = 3EI/L³ and the beam's effective
// tip mass 33/140 ρAL, is accurate: λ⁴ = 3/(α + 33/140) (Blevins Table 8-? / Rayleigh 1877).
TEST(SpinReferences, CantileverTipMass) {
  EXPECT_NEAR(cf::tip_mass_lambda1(0.0), 1.875104, 1e-5);
  for (double alpha : {1.0, 2.0, 5.0}) {
    const double lam = cf::tip_mass_lambda1(alpha);
    const double rayleigh = std::pow(3.0 / (alpha + 33.0 / 140.0), 0.25);
    EXPECT_NEAR(lam, rayleigh, 1e-3 * rayleigh) << "alpha = " << alpha;
    EXPECT_LT(lam, rayleigh);  // Rayleigh is an upper bound
  }
  EXPECT_NEAR(cf::tip_mass_lambda1(1.0), 1.24792, 1e-4);  // tabulated value for M_t = ρAL
  // Rotary inertia lowers it.
  EXPECT_LT(cf::tip_mass_lambda1(1.0, 0.1), cf::tip_mass_lambda1(1.0));
}

// Beck (1952): flutter of the tangentially loaded cantilever at FL²/EI = 20.05; f = 0 gives the
// cantilever roots μ = 3.5160, 22.0345 as μ² = 12.362, 485.52.
TEST(SpinReferences, BeckColumnFlutterLoad) {
  EXPECT_EQ(cf::beck_real_roots(0.0), 2);
  EXPECT_EQ(cf::beck_real_roots(19.0), 2);
  EXPECT_EQ(cf::beck_real_roots(21.0), 0);
  EXPECT_NEAR(cf::beck_flutter_load(), 20.05, 0.01);
}

// Ring (R1): P = 0 is Love's formula; ω = 0 at P = −3D/R³ for n = 2 (Lévy / Timoshenko & Gere).
TEST(SpinReferences, PressurizedRing) {
  const double E = 2e8, nu = 0.3, rho = 1600, t = 1e-3, R = 0.05;
  const double D = E * t * t * t / (12 * (1 - nu * nu));
  const double w0 = std::sqrt(cf::ring_mode_omega2(E, nu, rho, t, R, 2, 0.0));
  EXPECT_NEAR(w0 / (2 * cf::kPi), 18.28, 0.01);  // docs/theory/corrections_to_seed.md §2.12: 18.28 Hz × (t / 1 mm)
  EXPECT_NEAR(cf::ring_mode_omega2(E, nu, rho, t, R, 2, -3 * D / (R * R * R)), 0.0, 1e-9 * w0 * w0);
  EXPECT_NEAR(cf::ring_mode_omega2(E, nu, rho, t, R, 3, -8 * D / (R * R * R)), 0.0, 1e-9 * w0 * w0);
}

// (H1): N = 0 gives the clamped–clamped bending frequency, λ = 4.730041 (cosh λ cos λ = 1; Blevins,
// Formulas for Natural Frequency and Mode Shape, Table 8-1); near the clamped Euler load 4π²EI/L²
// the critical speed falls to zero, and at N = N_E/2 it follows the one-mode estimate
// Ω² ≈ Ω0² (1 − N / N_E) to within the mode's change of shape (< 1 %).
TEST(SpinReferences, ClampedBeamColumnCriticalSpeed) {
  const double EI = 78.5398, rhoA = 0.502655, L = 5.0;
  const double w0 = 4.730041 * 4.730041 * std::sqrt(EI / rhoA) / (L * L);
  EXPECT_NEAR(cf::clamped_beam_column_critical_speed(EI, rhoA, L, 0.0), w0, 1e-6 * w0);
  const double NE = 4.0 * M_PI * M_PI * EI / (L * L);
  EXPECT_LT(cf::clamped_beam_column_critical_speed(EI, rhoA, L, 0.999 * NE), 0.05 * w0);
  const double half = cf::clamped_beam_column_critical_speed(EI, rhoA, L, 0.5 * NE);
  EXPECT_NEAR(half, w0 * std::sqrt(0.5), 0.01 * w0 * std::sqrt(0.5));
}
