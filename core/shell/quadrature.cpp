#include "core/shell/quadrature.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace spinflate {

// The abscissae are the roots of the Legendre polynomial P_n on [−1, 1], found by Newton's
// method from the Chebyshev-like starting guess cos(π(i − 1/4)/(n + 1/2)); weights
// 2/((1 − x²) P_n'(x)²). Both are then mapped to [0, 1] (x → (x + 1)/2, w → w/2).
GaussRule01 gauss_legendre_01(int n) {
  if (n < 1 || n > GaussRule01::kMaxPoints) {
    throw std::invalid_argument("gauss_legendre_01: n = " + std::to_string(n) + " outside [1, " +
                                std::to_string(GaussRule01::kMaxPoints) + "]");
  }
  GaussRule01 rule;
  rule.n = n;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      // Three-term recurrence for P_n(x) and its derivative.
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double pk = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = pk;
      }
      const double pn = (n == 1) ? x : p1;
      const double pnm1 = (n == 1) ? 1.0 : p0;
      dp = n * (x * pn - pnm1) / (x * x - 1.0);
      const double dx = pn / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    rule.x[i] = 0.5 * (x + 1.0);
    rule.w[i] = 1.0 / ((1.0 - x * x) * dp * dp);  // = (2/((1−x²)P'²)) / 2
  }
  return rule;
}

}  // namespace spinflate
