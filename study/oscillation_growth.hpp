// The exponential growth rate of an oscillation from a sampled response (issue #12: Beck's
// flutter, where the dynamic response must grow at the rate Re r of the modal root).
//
// For w(t) = c + A e^{σt} cos(ωt + φ) the extremes fall half a period apart and the half-range
// between two neighbouring extremes,
//     h_k = |w(t_k) − w(t_{k−1})| / 2 = A cos ψ e^{σ t̄_k} cosh(σπ/(2ω)),   t̄_k = (t_k + t_{k−1})/2,
// (ψ = atan(σ/ω), the shift of the extremes) is exactly exponential in t̄_k, whatever the offset c.
// So σ is the slope of ln h_k over t̄_k (least squares) and ω = π / (mean spacing of the extremes).
// The extremes are refined by the parabola through the three samples around each one.
#pragma once

#include <string>
#include <vector>

namespace spinflate::study {

struct OscillationGrowth {
  double rate = 0.0;               ///< σ (1/s): > 0 grows, < 0 decays
  double angular_frequency = 0.0;  ///< ω (rad/s)
  int half_cycles = 0;             ///< half-ranges fitted
  double r_squared = 0.0;          ///< of the line through ln h_k
  double from = 0.0, to = 0.0;     ///< s: the midpoints of the first and last fitted half-range
  double first_amplitude = 0.0, last_amplitude = 0.0;  ///< h of the first and last fitted half-range
};

/// Fits the half-ranges whose midpoint lies at or after `from` and, when until_amplitude > 0,
/// before the first half-range larger than it (the linear regime ends where the motion is
/// large). `t` increasing, same size as `w`. Throws std::invalid_argument naming what is missing
/// when fewer than 3 half-ranges qualify (no oscillation, or a window too short).
OscillationGrowth fit_oscillation_growth(const std::vector<double>& t, const std::vector<double>& w, double from,
                                         double until_amplitude);

}  // namespace spinflate::study
