// Onset values from a ramped response, and their quasi-static limit over the ramp rate.
//
// Southwell (1932; Timoshenko & Gere, Theory of Elastic Stability, 2nd ed., §2.17): a column whose
// initial imperfection has the component δ₀ along its buckling mode deflects under a load p below
// the critical p_c by the added amount w = δ₀ (p/p_c) / (1 − p/p_c), i.e.
//     w / p = w / p_c + δ₀ / p_c,
// a straight line in the (w, w/p) plane of slope 1/p_c. Fitted to the pre-buckling part of the
// response it gives the critical load without reaching it — the experimentalists' method, here
// applied to the transient's frames. Components along higher modes bend the line slightly; the
// fit is least squares over the frames in a window of p.
#pragma once

#include <vector>

namespace spinflate::study {

struct SouthwellFit {
  bool ok = false;
  double critical = 0.0;      ///< p_c = 1 / slope (the parameter's unit)
  double imperfection = 0.0;  ///< δ₀ = intercept / slope (m)
  double r_squared = 0.0;     ///< of the line through (w, w/p)
  int points = 0;             ///< frames used
  const char* problem = "";   ///< why not ok
};

/// The fit through the frames with low ≤ p ≤ high (p > 0), w = added deflection (m). Needs at
/// least 3 such frames and a positive slope (the deflection growing faster than the load).
SouthwellFit southwell_fit(const std::vector<double>& p, const std::vector<double>& w, double low, double high);

/// The parameter value where w first reaches `threshold`, linearly between frames; < 0 if never.
double threshold_crossing(const std::vector<double>& p, const std::vector<double>& w, double threshold);

/// The largest w and the parameter value where it occurs, when the run passed it: w falls after
/// it by at least `drop` of its value (a passage through a critical speed, not the overshoot of
/// a still growing response at the end of a ramp); index < 0 otherwise.
struct Peak {
  int index = -1;
  double parameter = 0.0, value = 0.0;
};
Peak interior_peak(const std::vector<double>& p, const std::vector<double>& w, double drop = 0.1);

/// The least-squares line value(rate) = a + b·rate over (rate_k, value_k), as a = the quasi-static
/// value; one point gives that point. Empty input gives 0 with `fitted` false.
struct RateExtrapolation {
  bool fitted = false;
  double quasi_static = 0.0;  ///< a
  double slope = 0.0;         ///< b (value per unit rate)
};
RateExtrapolation extrapolate_to_zero_rate(const std::vector<double>& rate, const std::vector<double>& value);

/// Passage through a resonance or a critical point at a constant rate (Lewis 1932, "Vibration
/// during acceleration through a critical speed", Trans. ASME APM-54): the response peaks past the
/// critical value by an amount ∝ √rate (and its height ∝ 1/√rate); the line a + b √rate through
/// the peaks' positions gives a = the quasi-static critical value. Needs 2 or more points.
RateExtrapolation extrapolate_peaks_to_zero_rate(const std::vector<double>& rate, const std::vector<double>& peak);

}  // namespace spinflate::study
