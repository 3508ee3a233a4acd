// Gauss–Legendre rules on the unit interval [0, 1], the parameter domain of the shell element.
#pragma once

#include <array>

namespace spinflate {

/// An n-point Gauss–Legendre rule on [0, 1]; exact for polynomials of degree 2n − 1.
struct GaussRule01 {
  static constexpr int kMaxPoints = 8;
  int n = 0;
  std::array<double, kMaxPoints> x{};  ///< abscissae in (0, 1)
  std::array<double, kMaxPoints> w{};  ///< weights, summing to 1
};

/// Returns the n-point rule, 1 <= n <= GaussRule01::kMaxPoints; throws std::invalid_argument otherwise.
GaussRule01 gauss_legendre_01(int n);

}  // namespace spinflate
