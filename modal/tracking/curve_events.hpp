// Events between two tracked frequency curves of a sweep (docs/theory/tracking_and_critical_points.md §3): crossing, veering, switch.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace spinflate::modal {

/// An interaction of tracked curves a < b (track indices) between two sweep points.
struct CurveEvent {
  /// crossing: the curves cross and each keeps its shape (different symmetry, cross-MAC ≈ 0);
  /// veering: the curves approach to a minimum gap without crossing while their shapes exchange;
  /// switch: the order of the two frequencies changes between two points (same symmetry, or
  /// too coarse to tell) — reported so that the user refines or looks.
  enum class Kind { Crossing, Veering, Switch };
  Kind kind = Kind::Crossing;
  int a = 0, b = 0;           ///< track indices
  int interval = 0;           ///< between points interval and interval+1 (veering: the point of minimum gap)
  double parameter = 0.0;     ///< estimated parameter value of the event (crossing: linear interpolation)
  double frequency_hz = 0.0;  ///< frequency there
  double gap_hz = 0.0;        ///< minimum |f_a − f_b| (0 for a crossing)
};
const char* to_string(CurveEvent::Kind kind);

/// Thresholds of classify_curve_events; each is a MAC or a ratio in [0, 1] except window.
struct CurveEventOptions {
  double cross_mac_small = 0.2;  ///< cross-MACs below this at a sign change: the shapes kept apart (crossing)
  double cross_mac_large = 0.3;  ///< accumulated exchange MAC above this across a minimum gap: veering
  double veering_gap = 0.1;      ///< a veering's gap is below this fraction of the mean frequency
  int window = 3;                ///< points on each side of a minimum gap searched for the exchange (≥ 1)
};

/// Crossings, veerings and switches between every pair of tracks a < b of a tracked sweep.
///
/// Inputs, with P points and T tracks:
///  * parameter: [P] swept values, increasing;
///  * frequency_hz: [P, T] tracked frequencies (column t is track t; real roots as −|r|/2π);
///  * parity: P vectors of [T], the z_parity of each tracked shape (+1, −1, or 0 if mixed/unknown);
///  * step_mac: P − 1 matrices [T, T], MAC between the tracked shapes at point k (rows) and at
///    point k + 1 (columns), in track order; the diagonal is each track's own step MAC.
///
/// With d = f_a − f_b, the rules are:
///  * Sign change. d changes sign from point i to point j > i (j = i + 1, or the points between
///    have d = 0 exactly), and at i and j both frequencies are ≥ 0, or both < 0 (a frequency and
///    a real root are not ordered). The event's interval is i, its parameter is where the linear
///    interpolation of d between i and j vanishes, and its frequency is f_a interpolated there.
///    - Crossing if the two tracks have different nonzero parity at both i and j (modes of
///      different symmetry cannot couple), or if both cross terms step_mac(a, b) and
///      step_mac(b, a) are < cross_mac_small at every step from i to j (each shape went on
///      with its own track).
///    - Switch otherwise: same (or unknown) symmetry and the shapes mixed across the step, so
///      the tracks changed order where the modes may interact; refine the step to tell.
///  * Veering at an interior point k when all of:
///    - f_a and f_b are > 0 at k − 1, k, k + 1 (real roots are ignored) and d keeps one strict
///      sign over those three points;
///    - the gap g = |d| has a local minimum at k: g_k ≤ g_{k−1} and g_k < g_{k+1} (strict to the
///      right, so a flat bottom of two equal points counts once);
///    - g_k / mean(f_a, f_b) < veering_gap at k;
///    - the parities at k are equal, or one of them is 0 (coupled modes share a symmetry);
///    - the shapes exchange across the zone. With c_s = max(step_mac_s(a, b), step_mac_s(b, a))
///      on each step s from k − window to k + window − 1 (clipped to the sweep), each step turns
///      the pair's shapes by θ_s = asin √c_s in their common plane (exact for two real modes,
///      where c_s = sin² θ_s); the exchange MAC, an estimate of MAC(a at k − window, b at
///      k + window), is sin²(min(π/2, Σ θ_s)) and must exceed cross_mac_large. Single steps
///      through a veering rotate the shapes gradually, so each cross term alone can stay small
///      (0.15 for the 2-DOF model of the tests) while their sum reaches a full exchange.
///    The event's interval and parameter are those of point k, gap_hz = g_k, frequency_hz the
///    mean of f_a and f_b at k.
/// Events come sorted by parameter, then by (a, b). Throws std::invalid_argument for
/// inconsistent sizes or out-of-range options.
std::vector<CurveEvent> classify_curve_events(const std::vector<double>& parameter,
                                              const Eigen::MatrixXd& frequency_hz,
                                              const std::vector<Eigen::VectorXi>& parity,
                                              const std::vector<Eigen::MatrixXd>& step_mac,
                                              const CurveEventOptions& options = {});

}  // namespace spinflate::modal
