// Closed-form and semi-analytic references for the spinning, inflated structure (tests/spin).
//
// Everything here is computed independently of the code under test: closed forms derived in the
// comments, or ordinary differential equations of classical beam/ring theory solved here by
// Runge–Kutta shooting or by exact transfer matrices. Where a published number exists, the tests
// check these routines against it first (so a slip here cannot pass silently).
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>
#include <cmath>
#include <complex>
#include <functional>
#include <stdexcept>
#include <vector>

namespace spinflate::testing::spin {

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
// (a) Torque-free rigid body spinning about a principal axis.
//
// Body frame: principal axes 1, 2, 3 with moments I1, I2, I3; steady spin ω = Ω e3 about the
// centre of mass. Frame rotating at Ω about inertial e3, body attitude R = A0(Ωt)(𝟙 + [θ]×) with
// θ small. Then [ω_b]× = RᵀṘ = ΩE + Ω(Eθ̂ − θ̂E) + θ̂' ⇒ ω1 = θ1' − Ωθ2, ω2 = θ2' + Ωθ1,
// ω3 = Ω + θ3'. Euler's equations (Goldstein, Classical Mechanics, §5.6; Landau & Lifshitz,
// Mechanics §37) linearized about ω = Ωe3:
//   I1 ω1' = (I2 − I3) Ω ω2,   I2 ω2' = (I3 − I1) Ω ω1,   I3 ω3' = 0.
// With e^{st}: either ω1 = ω2 = 0 (θ' = −Ω e3 × θ ⇒ s = ±iΩ: a fixed tilt of the spin axis in
// inertial space, seen turning at −Ω in the rotating frame), or
//   s² = Ω² (I2 − I3)(I3 − I1) / (I1 I2)                                              (E1)
// — the nutation as seen in the body (= rotating) frame: for I3 the largest or the smallest,
// s = ±iΩ√((I3−I1)(I3−I2)/(I1I2)); for I3 intermediate, s = ±Ω√((I3−I1)(I2−I3)/(I1I2)) is real
// (the tennis-racket / Dzhanibekov instability). θ3 gives s = 0 twice (free spin angle).
// Seed sub-satellite (docs/theory/rotating_frame_and_linearization.md §3.3): I = (6.9, 6.9, 11.8), Ω = 2 ⇒ s = ±2·4.9/6.9 i = ±1.42029i.
inline std::complex<double> euler_nutation_root(double I1, double I2, double I3, double spin) {
  const double s2 = spin * spin * (I2 - I3) * (I3 - I1) / (I1 * I2);
  return s2 >= 0.0 ? std::complex<double>(std::sqrt(s2), 0.0) : std::complex<double>(0.0, std::sqrt(-s2));
}

// ---------------------------------------------------------------------------------------------
// Root finding helpers.

/// Bisection of a sign change of f on [lo, hi] to a relative width tol.
inline double bisect(const std::function<double(double)>& f, double lo, double hi, double tol = 1e-13) {
  double flo = f(lo);
  for (int it = 0; it < 200 && (hi - lo) > tol * std::abs(hi); ++it) {
    const double mid = 0.5 * (lo + hi), fm = f(mid);
    if ((fm < 0) == (flo < 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

/// The first `count` sign changes of f on (from, to], scanned with `step` and bisected.
inline std::vector<double> sign_changes(const std::function<double(double)>& f, double from, double to, double step,
                                        int count) {
  std::vector<double> roots;
  double x0 = from, f0 = f(from);
  for (double x1 = from + step; x1 <= to && static_cast<int>(roots.size()) < count; x1 += step) {
    const double f1 = f(x1);
    if ((f0 < 0) != (f1 < 0)) roots.push_back(bisect(f, x0, x1));
    x0 = x1;
    f0 = f1;
  }
  return roots;
}

// ---------------------------------------------------------------------------------------------
// (b) Rotating uniform Euler–Bernoulli cantilever, root on the spin axis (zero hub radius).
//
// Flapwise (out of the plane of rotation) small vibration w(x) e^{iωt} about the stretched state:
//   EI w'''' − (T w')' = ρA ω² w,   T(x) = ∫_x^L ρAΩ² s ds = ½ ρAΩ² (L² − x²)
// (centrifugal tension; Hodges & Rutkowski, AIAA J. 19:1459–1466, 1981; Wright, Smith, Thresher &
// Wang, J. Appl. Mech. 49:197–202, 1982). With ξ = x/L, μ = ω√(ρAL⁴/EI), γ = Ω√(ρAL⁴/EI):
//   w'''' = γ² [½(1 − ξ²) w'' − ξ w'] + μ² w,  w(0) = w'(0) = 0,  w''(1) = 0,  w'''(1) = 0  (B1)
// (the free-end shear EI w''' − T w' vanishes because T(1) = 0). Shooting from ξ = 0 with
// [w'', w'''](0) = e1, e2 (RK4, fixed step) gives D(μ) = det of [w'', w'''](1) for the two
// starts; its zeros are the eigenvalues. Published first flapwise values (zero hub radius):
//   γ = 0, 1, 2, 3, 4 → μ = 3.5160, 3.6816, 4.1373, 4.7973, 5.5850 (Wright et al. 1982, Table 1;
//   the non-rotating one is 1.8751² = 3.5160).
// Chordwise (in the plane of rotation), the centrifugal force also has a component along the
// lateral displacement v: ρAΩ²v appears as a negative stiffness, (B1) with μ² → μ² + γ², so
//   μ_c² = μ_f² − γ²,  i.e. ω_c² = ω_f² − Ω²                                              (B2)
// (Coriolis coupling to axial stretching neglected: it is of order (Ω/ω_axial)²).
inline double rotating_cantilever_det(double mu, double gamma, int steps = 400) {
  const double g2 = gamma * gamma, m2 = mu * mu, h = 1.0 / steps;
  auto rhs = [&](double x, const Eigen::Vector4d& y) {
    return Eigen::Vector4d(y(1), y(2), y(3), g2 * (0.5 * (1.0 - x * x) * y(2) - x * y(1)) + m2 * y(0));
  };
  Eigen::Matrix2d end;
  for (int c = 0; c < 2; ++c) {
    Eigen::Vector4d y(0.0, 0.0, c == 0 ? 1.0 : 0.0, c == 1 ? 1.0 : 0.0);
    double x = 0.0;
    for (int i = 0; i < steps; ++i, x += h) {
      const Eigen::Vector4d k1 = rhs(x, y), k2 = rhs(x + h / 2, y + h / 2 * k1), k3 = rhs(x + h / 2, y + h / 2 * k2),
                            k4 = rhs(x + h, y + h * k3);
      y += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    end.col(c) = y.tail<2>();
  }
  return end.determinant();
}

/// The first `count` nondimensional flapwise frequencies μ_k(γ) of (B1).
inline std::vector<double> rotating_cantilever_flapwise(double gamma, int count = 1) {
  return sign_changes([gamma](double mu) { return rotating_cantilever_det(mu, gamma); }, 0.5, 200.0, 0.05, count);
}

// ---------------------------------------------------------------------------------------------
// (c) Euler–Bernoulli cantilever with a tip point mass M_t (and optional tip rotary inertia J_t).
//
// EI w'''' = ρAω² w, w = C1 cos βx + C2 sin βx + C3 cosh βx + C4 sinh βx, β⁴ = ρAω²/EI.
// Root: w(0) = w'(0) = 0 ⇒ w = A(cos βx − cosh βx) + B(sin βx − sinh βx). Tip: the mass moves
// with w(L) and needs the shear force −M_t ω² w(L) = −EI w'''(L) ⇒ EI w''' (L) = −M_t ω² w(L);
// the rotary inertia needs EI w''(L) = J_t ω² w'(L). With λ = βL, α = M_t/(ρAL) and
// j = J_t/(ρAL³) the 2×2 determinant in (A, B) vanishes; for j = 0 it reduces to the classical
//   1 + cos λ cosh λ + αλ (cos λ sinh λ − sin λ cosh λ) = 0                              (C1)
// (Blevins, Formulas for Natural Frequency and Mode Shape, Table 8-? "cantilever with tip mass";
// Laura, Pombo & Susemihl, J. Sound Vib. 37:161–168, 1974). α = 0: λ1 = 1.87510.
inline double tip_mass_det(double lam, double alpha, double j) {
  const double c = std::cos(lam), s = std::sin(lam), ch = std::cosh(lam), sh = std::sinh(lam);
  // w, w', w'', w''' at ξ = 1 (per unit L, derivatives in λ units) for the two shapes.
  const double wA = c - ch, dA = -s - sh, ddA = -c - ch, dddA = s - sh;
  const double wB = s - sh, dB = c - ch, ddB = -s - sh, dddB = -c - ch;
  const double l4 = lam * lam * lam * lam;
  // λ³ w''' + α λ⁴ w = 0 (shear), λ² w'' − j λ⁴ λ w' = 0 (moment), in ξ-derivatives × λ^k.
  const double r1A = dddA + alpha * lam * wA, r1B = dddB + alpha * lam * wB;
  const double r2A = ddA - j * l4 / lam * dA, r2B = ddB - j * l4 / lam * dB;
  return r1A * r2B - r1B * r2A;
}

/// First λ = βL of (C1) with rotary inertia j; ω = λ² √(EI/(ρA L⁴)).
inline double tip_mass_lambda1(double alpha, double j = 0.0) {
  const auto r = sign_changes([&](double l) { return tip_mass_det(l, alpha, j); }, 0.05, 10.0, 0.001, 1);
  if (r.empty()) throw std::runtime_error("tip_mass_lambda1: no root");
  return r.front();
}

// ---------------------------------------------------------------------------------------------
// (d) Beck's column: cantilever under a tangential (follower) end force F.
//
// EI w'''' + F w'' + ρA w_tt = 0 (the axial force is −F along the whole length), w(0) = w'(0) = 0,
// w''(L) = 0 and, the force staying tangent, no transverse end shear: w'''(L) = 0.
// Nondimensional f = FL²/EI, μ² = ρAω²L⁴/EI: y = [w, w', w'', w'''], y' = A y with
// w'''' = −f w'' + μ² w; D(μ², f) = det of the [w'', w'''](1) rows for the starts e3, e4 of
// exp(A). For f below the critical value the two lowest roots μ1² < μ2² are real; they approach,
// merge and leave the real axis (flutter) at f = 20.05 (Beck, Z. angew. Math. Phys. 3:225–228,
// 1952; Bolotin, Nonconservative Problems of the Theory of Elastic Stability, 1963). No static
// (μ² = 0) root exists for any f: at μ = 0, u = w'' obeys u'' = −f u with u(1) = u'(1) = 0, so
// u ≡ 0 and w ≡ 0 — D(0, f) = 1 (the determinant of a rotation-like transfer): no divergence.
inline double beck_det(double mu2, double f) {
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A(0, 1) = A(1, 2) = A(2, 3) = 1.0;
  A(3, 2) = -f;
  A(3, 0) = mu2;
  const Eigen::Matrix4d P = A.exp();
  return P(2, 2) * P(3, 3) - P(2, 3) * P(3, 2);
}

/// Number of sign changes of D(μ², f) for μ² ∈ (0, mu2_max].
inline int beck_real_roots(double f, double mu2_max = 700.0, double step = 0.05) {
  int n = 0;
  double d0 = beck_det(step, f);
  for (double x = 2 * step; x <= mu2_max; x += step) {
    const double d1 = beck_det(x, f);
    if ((d0 < 0) != (d1 < 0)) ++n;
    d0 = d1;
  }
  return n;
}

/// f_cr = F L²/EI where the two lowest frequencies of Beck's column merge (≈ 20.05).
inline double beck_flutter_load() {
  double lo = 15.0, hi = 25.0;  // the first pair is real at lo (both below 700), gone at hi
  const int below = beck_real_roots(lo);
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (beck_real_roots(mid) == below)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

// ---------------------------------------------------------------------------------------------
// (e) Thin-walled closed cylinder under internal pressure P (membrane state far from the ends;
// Timoshenko & Woinowsky-Krieger, Theory of Plates and Shells, §114; any pressure-vessel text).
// Hoop σ_θ = PR/t; axial σ_x = P πR²/(2πRt) = PR/(2t) (the caps' load); plane stress, Hooke:
//   ε_θ = (σ_θ − νσ_x)/E = PR/(Et) (1 − ν/2),   ε_x = (σ_x − νσ_θ)/E = PR/(2Et) (1 − 2ν)   (P1)
inline double closed_cylinder_hoop_strain(double P, double R, double t, double E, double nu) {
  return P * R / (E * t) * (1.0 - nu / 2.0);
}
inline double closed_cylinder_axial_strain(double P, double R, double t, double E, double nu) {
  return P * R / (2.0 * E * t) * (1.0 - 2.0 * nu);
}

// ---------------------------------------------------------------------------------------------
// (f) Inextensional ring mode n of a pressurized ring (per unit length of a long cylinder).
//
// Radial w = A cos nθ, tangential v = −(A/n) sin nθ (v' + w = 0: no first-order stretch). Hoop
// prestress N = PR (equilibrium), follower pressure P. Kinetic energy ½ρtRπ Ȧ²(n²+1)/n²;
// bending ½(D/R³)πA²(n²−1)², D = Et³/(12(1−ν²)). Pressure: with the rotation φ = (w' − v)/R the
// hoop strain is ε = (v' + w)/R + ½φ²; the enclosed area of r = (R+w)e_r + v e_θ is
// A = ½∫[(R+w)² + 2wv' + v²]dθ. The second variation of N∫εR dθ − P·A with N = PR is
//   (P/2)∫[(w' − v)² − w² − 2wv' − v²] dθ = (P/2)∫(w'² − w²) dθ = ½ P πA² (n² − 1)
// (the first-order terms cancel at equilibrium). Rayleigh:
//   ω² = n²(n²−1) [D(n²−1)/R³ + P] / (ρ t R (n²+1))                                     (R1)
// At P = 0 this is Love's ring formula (Soedel, Vibrations of Shells and Plates, §ring modes);
// setting ω = 0 with P → −p gives Lévy's buckling pressure of a ring under normal (follower)
// pressure p_cr = (n²−1)D/R³ = 3D/R³ for n = 2 (Timoshenko & Gere, Theory of Elastic Stability,
// §7.5), which is the check on the pressure term. The increase is material-independent:
//   ω²(P) − ω²(0) = P n²(n²−1) / (ρ t R (n²+1))                                          (R2)
inline double ring_mode_omega2(double E, double nu, double rho, double t, double R, int n, double P) {
  const double D = E * t * t * t / (12.0 * (1.0 - nu * nu));
  const double n2 = n * n;
  return n2 * (n2 - 1) * (D * (n2 - 1) / (R * R * R) + P) / (rho * t * R * (n2 + 1));
}

// ---------------------------------------------------------------------------------------------
// (h) Clamped–clamped beam-column spinning about its own axis, seen in the turning frame.
//
// A static bend w(x) of a shaft turning at Ω about its straight axis, compressed by N, is held by
// its own centrifugal load ρAΩ² w (Euler–Bernoulli, no rotary inertia):
//   EI w'''' + N w'' − ρA Ω² w = 0,   w = w' = 0 at x = 0, L.
// With w = A cosh αx + B sinh αx + C cos βx + D sin βx and α², −β² the roots of
// EI s² + N s − ρAΩ² = 0, the four end conditions have a non-zero solution where
//   D(Ω) = 2αβ (1 − cosh αL cos βL) + (α² − β²) sinh αL sin βL = 0                      (H1)
// (the clamped beam-column frequency equation, with the turning frame's −ρAΩ² w in place of the
// inertia −ρAω² w). N = 0: cosh λ cos λ = 1, λ = 4.730041, Ω = λ² √(EI/ρA)/L²; Ω → 0: N → the
// clamped Euler load 4π² EI/L². The lowest root is the rotor's critical speed.
inline double clamped_beam_column_D(double omega, double EI, double rhoA, double L, double N) {
  const double s = std::sqrt(N * N + 4.0 * EI * rhoA * omega * omega);
  const double a = std::sqrt((s - N) / (2.0 * EI)), b = std::sqrt((s + N) / (2.0 * EI));
  return 2.0 * a * b * (1.0 - std::cosh(a * L) * std::cos(b * L)) + (a * a - b * b) * std::sinh(a * L) * std::sin(b * L);
}

/// The lowest root Ω > 0 of (H1) (rad/s), for N below the Euler load (past it the lowest root is
/// the next mode's); throws where none is found up to twice the unloaded value.
inline double clamped_beam_column_critical_speed(double EI, double rhoA, double L, double N) {
  const double top = 2.0 * 4.730041 * 4.730041 * std::sqrt(EI / rhoA) / (L * L);
  const auto r = sign_changes([&](double w) { return clamped_beam_column_D(w, EI, rhoA, L, N); }, 1e-6 * top, top,
                              1e-3 * top, 1);
  if (r.empty()) throw std::runtime_error("clamped_beam_column_critical_speed: no root");
  return r[0];
}

}  // namespace spinflate::testing::spin
