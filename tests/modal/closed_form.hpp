// Closed-form references for the free-free tube, computed independently of the shell code.
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>
#include <cmath>
#include <vector>

namespace spinflate::testing {

/// Free-free Timoshenko beam natural frequencies (rad/s), the first `count` roots.
/// Harmonic Timoshenko equations with V = kGA(w' − ψ), M = EIψ':
///   w' = ψ + V/(kGA),  ψ' = M/(EI),  M' = −V − ω²ρIψ,  V' = −ω²ρA w.
/// Free ends: M = V = 0 at x = 0 and x = L, so with y(L) = exp(A L) y(0), y(0) = [w0, ψ0, 0, 0],
/// the 2×2 block of exp(AL) mapping (w0, ψ0) to (M(L), V(L)) must be singular.
inline std::vector<double> timoshenko_free_free(double EI, double kGA, double rhoA, double rhoI, double L, int count) {
  auto det = [&](double w) {
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    A(0, 1) = 1.0;
    A(0, 3) = 1.0 / kGA;
    A(1, 2) = 1.0 / EI;
    A(2, 3) = -1.0;
    A(2, 1) = -w * w * rhoI;
    A(3, 0) = -w * w * rhoA;
    const Eigen::Matrix4d P = (A * L).exp();
    return P(2, 0) * P(3, 1) - P(2, 1) * P(3, 0);
  };
  std::vector<double> roots;
  double w0 = 0.5, d0 = det(w0);
  for (double w1 = w0 + 0.25; roots.size() < static_cast<size_t>(count) && w1 < 1e5; w1 += 0.25) {
    const double d1 = det(w1);
    if ((d0 < 0) != (d1 < 0)) {
      double lo = w1 - 0.25, hi = w1, dlo = d0;
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi), dm = det(mid);
        if ((dm < 0) == (dlo < 0)) {
          lo = mid;
          dlo = dm;
        } else {
          hi = mid;
        }
      }
      roots.push_back(0.5 * (lo + hi));
    }
    d0 = d1;
  }
  return roots;
}

/// Thin-ring in-plane flexural mode n of a long cylindrical shell (plane strain, D = Ec³/12(1−ν²)):
/// ω² = D/(ρcR⁴) · n²(n²−1)²/(n²+1) (Love; Soedel, "Vibrations of Shells and Plates", ring modes).
inline double ring_mode_omega(double E, double nu, double rho, double c, double R, int n) {
  const double D = E * c * c * c / (12.0 * (1.0 - nu * nu));
  const double n2 = n * n;
  return std::sqrt(D / (rho * c * std::pow(R, 4)) * n2 * (n2 - 1) * (n2 - 1) / (n2 + 1));
}

}  // namespace spinflate::testing
