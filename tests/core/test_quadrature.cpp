#include <gtest/gtest.h>

#include <cmath>

#include "core/shell/quadrature.hpp"

using spinflate::gauss_legendre_01;

// An n-point rule integrates x^k exactly on [0, 1] for k <= 2n − 1: ∫ x^k = 1/(k+1).
TEST(Quadrature, ExactUpToDegree2nMinus1) {
  for (int n = 1; n <= spinflate::GaussRule01::kMaxPoints; ++n) {
    const auto rule = gauss_legendre_01(n);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double s = 0.0;
      for (int i = 0; i < n; ++i) s += rule.w[i] * std::pow(rule.x[i], k);
      EXPECT_NEAR(s, 1.0 / (k + 1), 1e-14) << "n = " << n << ", degree " << k;
    }
  }
}

// ... and at degree 2n it shows exactly the Gauss–Legendre error term on [0, 1],
// E = (n!)⁴ f⁽²ⁿ⁾ / ((2n+1) ((2n)!)³) with f⁽²ⁿ⁾ = (2n)! for f = x²ⁿ.
TEST(Quadrature, ErrorTermAtDegree2n) {
  for (int n = 1; n <= spinflate::GaussRule01::kMaxPoints; ++n) {
    const auto rule = gauss_legendre_01(n);
    double s = 0.0;
    for (int i = 0; i < n; ++i) s += rule.w[i] * std::pow(rule.x[i], 2 * n);
    const double nf = std::tgamma(n + 1.0), n2f = std::tgamma(2.0 * n + 1.0);
    const double expected_error = std::pow(nf, 4) / ((2 * n + 1) * n2f * n2f);
    EXPECT_NEAR((1.0 / (2 * n + 1) - s) / expected_error, 1.0, 1e-4) << "n = " << n;
  }
}

TEST(Quadrature, RejectsOutOfRange) {
  EXPECT_THROW(gauss_legendre_01(0), std::invalid_argument);
  EXPECT_THROW(gauss_legendre_01(9), std::invalid_argument);
}
