// Closed-form references for the free-free tube, computed independently of the shell code.
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>
#include <cmath>
#include <vector>

namespace spinflate::testing {

/// Transfer matrix exp(A L) of the harmonic Timoshenko beam equations, state y = [w, ψ, M, V]
/// with V = kGA(w' − ψ) the force and M = EIψ' the moment that the right-hand part exerts
/// across a section:  w' = ψ + V/(kGA),  ψ' = M/(EI),  M' = −V − ω²ρIψ,  V' = −ω²ρA w.
struct TimoshenkoBeam {
  double EI, kGA, rhoA, rhoI, L;
  Eigen::Matrix4d transfer(double w) const {
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    A(0, 1) = 1.0;
    A(0, 3) = 1.0 / kGA;
    A(1, 2) = 1.0 / EI;
    A(2, 3) = -1.0;
    A(2, 1) = -w * w * rhoI;
    A(3, 0) = -w * w * rhoA;
    return (A * L).exp();
  }
};

/// The first `count` sign changes of det(ω) for ω > 0, scanned with `step` and bisected.
template <class Det>
std::vector<double> roots_of(const Det& det, double step, int count) {
  std::vector<double> roots;
  double d0 = det(step);
  for (double w1 = 2 * step; roots.size() < static_cast<size_t>(count) && w1 < 1e5; w1 += step) {
    const double d1 = det(w1);
    if ((d0 < 0) != (d1 < 0)) {
      double lo = w1 - step, hi = w1, dlo = d0;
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

/// Free-free Timoshenko beam natural frequencies (rad/s), the first `count`. Free ends: M = V = 0
/// at both ends, so with y(0) = [w0, ψ0, 0, 0] the 2×2 block of exp(AL) mapping (w0, ψ0) to
/// (M(L), V(L)) must be singular.
inline std::vector<double> timoshenko_free_free(double EI, double kGA, double rhoA, double rhoI, double L, int count) {
  const TimoshenkoBeam beam{EI, kGA, rhoA, rhoI, L};
  return roots_of(
      [&](double w) {
        const Eigen::Matrix4d P = beam.transfer(w);
        return P(2, 0) * P(3, 1) - P(2, 1) * P(3, 0);
      },
      0.25, count);
}

/// Timoshenko cantilever (clamped at x = 0, y(0) = [0, 0, M0, V0]) carrying at x = L a rigid body
/// of mass Mt, rotary inertia Jt about its centroid, the centroid a distance e beyond the tip. The
/// body (displacement w_G = w + eψ, rotation ψ) obeys −ω²Mt w_G = −V(L) and −ω²Jt ψ = −M(L) + eV(L),
/// i.e. V(L) = ω²Mt(w + eψ), M(L) = ω²Jt ψ + eV(L): two homogeneous equations in (M0, V0).
inline std::vector<double> timoshenko_cantilever_tip_body(double EI, double kGA, double rhoA, double rhoI, double L,
                                                          double Mt, double Jt, double e, int count) {
  const TimoshenkoBeam beam{EI, kGA, rhoA, rhoI, L};
  return roots_of(
      [&](double w) {
        const Eigen::Matrix4d P = beam.transfer(w);
        Eigen::Matrix2d D;
        for (int c = 0; c < 2; ++c) {  // columns 2, 3 of P map (M0, V0) to y(L)
          const double wl = P(0, 2 + c), psi = P(1, 2 + c), m = P(2, 2 + c), v = P(3, 2 + c);
          const double v_body = w * w * Mt * (wl + e * psi);
          D(0, c) = v - v_body;
          D(1, c) = m - (w * w * Jt * psi + e * v_body);
        }
        return D.determinant();
      },
      0.01, count);
}

/// Thin-ring in-plane flexural mode n of a long cylindrical shell (plane strain, D = Ec³/12(1−ν²)):
/// ω² = D/(ρcR⁴) · n²(n²−1)²/(n²+1) (Love; Soedel, "Vibrations of Shells and Plates", ring modes).
inline double ring_mode_omega(double E, double nu, double rho, double c, double R, int n) {
  const double D = E * c * c * c / (12.0 * (1.0 - nu * nu));
  const double n2 = n * n;
  return std::sqrt(D / (rho * c * std::pow(R, 4)) * n2 * (n2 - 1) * (n2 - 1) / (n2 + 1));
}

}  // namespace spinflate::testing
