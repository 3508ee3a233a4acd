// Events between two tracked frequency curves of a sweep (THEORY §5): crossing, veering, switch.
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

}  // namespace spinflate::modal
