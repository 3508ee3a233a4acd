// Detection and location of critical points between two points of a sweep line (docs/theory/tracking_and_critical_points.md §5).
//
// Per tracked mode j and point p the driver records
//   f_j(p)  frequency in Hz; a real root (Im r = 0) is stored as −|r|/2π (never as 0 Hz),
//   β_j(p)  Re r,
//   w_j(p)  the whirl sense Im(φᴴGφ)/(φᴴMφ) (G = m̂ ⊗ E, rotating_frame.hpp), whose sign flips
//           when a root r = iω passes through 0 and the reported representative (Im r ≥ 0)
//           becomes the conjugate of the continuing branch.
// Between consecutive points a < b:
//   divergence      f_j(a) > 0 and f_j(b) < 0 (a pair of roots met at 0 and became real),
//   flutter         |β_j(a)| ≤ tol < |β_j(b)| with f_j > 0 (Re r ≠ 0 and Im r ≠ 0; the roots of a
//                   conservative gyroscopic system come as ±β ± iω, so either sign means growth),
//   zero_frequency  f_j > 0 at both and the signed frequency g_j = f_j·sign(w_j) changes sign
//                   (a frequency passes through zero and the roots stay on the imaginary axis:
//                   gyroscopically stable, e.g. a critical speed seen in the rotating frame).
// Each is then located by bisection on the same sign test, warm-starting the equilibrium from
// the left end of the bracket, until the bracket is narrower than tol·|parameter|.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>

#include "modal/sweep/sweep.hpp"

namespace spinflate::modal {

/// What the bisection needs to know about a tracked mode at one parameter value.
struct ModeState {
  double frequency_hz = 0.0;  ///< f (negative for a real root)
  double real_part = 0.0;     ///< Re r (1/s)
  double whirl = 0.0;         ///< Im(φᴴGφ)/(φᴴMφ)
  std::string label;
};

/// Evaluates the tracked mode at a parameter value (equilibrium warm-started inside); nullopt
/// when the point cannot be computed (no equilibrium, eigensolve failure).
using ModeProbe = std::function<std::optional<ModeState>(double parameter)>;

/// Returns the kind of change between a and b, if any. `flutter_tolerance` (1/s): Re r above
/// it counts as growth.
std::optional<CriticalPoint::Kind> critical_change(const ModeState& a, const ModeState& b, double flutter_tolerance);

/// Bisects [pa, pb] (with states sa, sb showing `kind`) to relative width `tolerance`. Returns
/// the located parameter (midpoint of the final bracket) and its width, or nullopt if a probe
/// fails (then the bracket found so far is returned by `bracket`).
/// For ZeroFrequency the located point is also checked: the lowest frequency met on the way must
/// have dropped below 2 % of those at the initial bracket (a V through zero; near zero the root
/// may leave the solver's window as a "zero mode", so the last probes need not show it);
/// otherwise the whirl sense changed without a zero passage and nullopt is returned with
/// `rejected` set.
std::optional<double> locate_critical(CriticalPoint::Kind kind, double pa, const ModeState& sa, double pb,
                                      const ModeState& sb, const ModeProbe& probe, double flutter_tolerance,
                                      double tolerance, double& bracket, bool& rejected);

}  // namespace spinflate::modal
