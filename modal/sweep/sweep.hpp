// Parameter sweeps of the spinning, inflated structure: Campbell diagrams over Ω or P, mode
// tracking, crossing / veering / switch events and critical points (docs/theory/tracking_and_critical_points.md).
//
// Each line of a sweep varies one parameter (Ω or P) with the other fixed; several lines (a grid)
// run in parallel threads, each line continuing its equilibrium from point to point (warm start).
// At every point the lowest `track` roots are computed; the `modes` lowest at the first point are
// followed by mass-weighted MAC with optimal assignment, and a step whose assignment is ambiguous
// is halved (up to max_refinements times). Critical points — a tracked frequency reaching zero,
// a real (divergent) root appearing, or Re r turning positive with Im r ≠ 0 (flutter) — are
// located by bisection on the parameter to critical_tolerance (relative).
#pragma once

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "modal/sweep/operating_point.hpp"
#include "modal/tracking/curve_events.hpp"

namespace spinflate::modal {

using model::SweepParameter;

/// Roots computed per point for `modes` tracked modes: `track` when set (> 0), else modes +
/// max(4, modes / 2) — the spare roots absorb modes entering and leaving the window.
inline int tracked_roots(int modes, int track) { return track > 0 ? track : modes + std::max(4, modes / 2); }

struct SweepOptions {
  SweepParameter parameter = SweepParameter::Spin;
  std::vector<double> values;        ///< the swept parameter, strictly increasing (rad/s or Pa)
  std::vector<double> lines{0.0};    ///< fixed values of the other parameter, one line each
  int modes = 10;                    ///< tracked modes reported
  int track = 0;                     ///< roots computed per point (0: modes + max(4, modes / 2): spare roots absorb modes entering and leaving the window)
  OperatingPointOptions point;       ///< linearization, statics, eigen (eigen.modes is set to track)
  double critical_tolerance = 1e-3;  ///< relative bracket width of a located critical point
  double mac_ambiguous = 0.8;        ///< a tracked MAC below this refines the step
  int max_refinements = 3;           ///< halvings of a step for ambiguous tracking
  int threads = 0;                   ///< lines in parallel (0: hardware concurrency)
  bool keep_shapes = true;           ///< keep node displacements of the tracked modes per point
  std::function<void(const std::string&)> progress;  ///< one line per point; may be empty
};

/// A point where the structure's stability changes along a line.
struct CriticalPoint {
  /// divergence: a pair of roots became real (static instability, Im r = 0, Re r > 0);
  /// flutter: Re r > 0 with Im r ≠ 0; zero_frequency: a frequency passes through zero and the
  /// roots stay on the imaginary axis (e.g. a critical speed seen in the rotating frame,
  /// gyroscopically stable).
  enum class Kind { Divergence, Flutter, ZeroFrequency };
  Kind kind = Kind::Divergence;
  int line = 0;
  int mode = 0;            ///< tracked mode index
  std::string label;       ///< its label just before the point
  double parameter = 0.0;  ///< located value (rad/s or Pa)
  double spin = 0.0, pressure = 0.0;
  double bracket = 0.0;    ///< width of the final bracket
  std::string description; ///< one line for people
};
const char* to_string(CriticalPoint::Kind kind);

struct SweepLine {
  double fixed = 0.0;                     ///< the other parameter's value
  std::vector<double> parameter;          ///< points actually computed (after refinement)
  Eigen::MatrixXd frequency_hz;           ///< [points, modes], tracked; real roots as −|r|/2π
  Eigen::MatrixXd real_part;              ///< [points, modes] Re r (1/s)
  Eigen::MatrixXd mac;                    ///< [points, modes] MAC to the same track's previous point
  std::vector<std::vector<std::string>> labels;  ///< [points][modes]
  std::vector<int> newton_iterations;     ///< per point
  std::vector<double> residual;           ///< per point
  std::vector<Eigen::MatrixXf> node_displacement;  ///< per point: [modes, 3·tube nodes] (keep_shapes)
  std::vector<CurveEvent> events;         ///< crossings, veerings, switches
  bool complete = false;                  ///< every requested value was reached
  std::string message;                    ///< why the line stopped early
};

struct SweepResult {
  SweepParameter parameter = SweepParameter::Spin;
  model::Linearization linearization = model::Linearization::Correct;
  std::vector<SweepLine> lines;
  std::vector<CriticalPoint> critical;
  double seconds = 0.0;
};

SweepResult run_sweep(const model::SystemModel& system, const SweepOptions& options);

}  // namespace spinflate::modal
