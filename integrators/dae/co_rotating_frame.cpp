#include "integrators/dae/co_rotating_frame.hpp"

#include <algorithm>
#include <stdexcept>

namespace spinflate::integrators {

namespace {
// Smoothstep S(x) = 3x² − 2x³ on [0, 1] and its derivative and integrals.
double S(double x) { return x * x * (3.0 - 2.0 * x); }
double dS(double x) { return 6.0 * x * (1.0 - x); }
double int_S(double x) { return x * x * x * (1.0 - 0.5 * x); }                // ∫₀ˣ S
double int_xS(double x) { return x * x * x * x * (0.75 - 0.4 * x); }          // ∫₀ˣ s S(s) ds
}  // namespace

// The blend's argument x = τ/T clamped to [0, 1]; without a blend (T = 0, and then w = a = 0
// by construction) x = 1 so that the formulas below reduce to the linear law.
double FrameLaw::blend_x(double tau) const {
  if (blend_time <= 0.0) return 1.0;
  return std::clamp(tau / blend_time, 0.0, 1.0);
}

double FrameLaw::rate(double t) const {
  const double tau = t - epoch;
  return rate0 + acceleration * tau + (blend_rate + blend_acceleration * tau) * S(blend_x(tau));
}

double FrameLaw::rate_derivative(double t) const {
  const double tau = t - epoch, x = blend_x(tau);
  // S' vanishes at x = 0 and 1, so the second term only acts inside the blend.
  const double inside = blend_time > 0.0 ? (blend_rate + blend_acceleration * tau) * dS(x) / blend_time : 0.0;
  return acceleration + (blend_acceleration * S(x) + inside);
}

double FrameLaw::angle(double t) const {
  const double tau = t - epoch, T = blend_time;
  double C = 0.0;  // ∫₀^τ (w + a s) S(s/T) ds: the blend, then the full offset beyond it
  if (tau > 0.0) {
    const double x = blend_x(tau);
    C = blend_rate * T * int_S(x) + blend_acceleration * T * T * int_xS(x);
    if (tau > T) C += blend_rate * (tau - T) + 0.5 * blend_acceleration * (tau * tau - T * T);
  }
  return angle0 + (rate0 + 0.5 * acceleration * tau) * tau + C;
}

void CoRotatingFrame::start(double t0, double rate0, double angle0, double acceleration) {
  law_ = FrameLaw{};
  law_.epoch = t0;
  law_.rate0 = rate0;
  law_.angle0 = angle0;
  law_.acceleration = acceleration;
  has_before_ = false;
}

void CoRotatingFrame::rebase(double tb, double w, double a, double blend_time) {
  if (!(blend_time > 0.0)) throw std::invalid_argument("CoRotatingFrame::rebase: blend_time must be > 0");
  FrameLaw next;
  next.epoch = tb;
  next.rate0 = rate(tb);
  next.acceleration = acceleration(tb);
  next.angle0 = angle(tb);
  next.blend_rate = w;
  next.blend_acceleration = a;
  next.blend_time = blend_time;
  before_ = pick(tb);
  law_ = next;
  has_before_ = true;
}

}  // namespace spinflate::integrators
