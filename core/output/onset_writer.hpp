// The /onset group of an onset study's result file (docs/output_format.md, "Onset study"):
//
// | path                              | shape | type   | unit              | meaning |
// |-----------------------------------|-------|--------|-------------------|---------|
// | `/onset@parameter`, `@unit`       | –     | string | –                 | `pressure` (Pa), `spin` (rad/s), `thrust` (N) or `load` (1) |
// | `/onset@criterion`                | –     | string | –                 | `southwell`, `deflection`, `slack`, `buckling` or `wrinkle` |
// | `/onset@critical_from`            | –     | string | –                 | `modal sweep` (pressure, spin) or `static load path` (thrust, load) |
// | `/onset/dynamic_onset`            | []    | f64    | parameter's unit  | quasi-static onset from the runs (NaN: none) |
// | `/onset/modal_critical`           | []    | f64    | parameter's unit  | first critical point, correct linearization, perfect structure (NaN: none); for thrust and load the static path's point of the criterion |
// | `/onset/modal_critical_seed`      | []    | f64    | parameter's unit  | the same with the seed's linearization (NaN for thrust and load) |
// | `/onset/static_limit`, `static_slack`, `static_buckling`, `static_wrinkle` | [] | f64 | parameter's unit | thrust and load only: along the static path (the thrusters as follower loads, or the loads) its limit point, where the wall goes slack, reaches the local buckling stress, the wrinkle indicator reaches 1 (NaN: not on the path) |
// | `/onset@static_file`              | –     | string | –                 | thrust and load only: that path's own file (`type: static` layout) |
// | `/onset/reference`                | []    | f64    | parameter's unit  | the scenario's closed-form value (only when given) |
// | `/onset/ramp_from`, `ramp_to`     | []    | f64    | parameter's unit  | the runs' smooth ramp from → to over each ramp_duration (`to` shortened by stop_at) |
// | `/onset/ramp_duration`            | [R]   | f64    | s                 | per run |
// | `/onset/ramp_rate`                | [R]   | f64    | unit/s            | (to − from) / duration |
// | `/onset/run_onset`                | [R]   | f64    | parameter's unit  | the criterion's value in that run (NaN: none) |
// | `/onset/southwell_imperfection`   | [R]   | f64    | m                 | δ₀ of the fit (NaN: other criterion or no fit) |
// | `/onset/peak_parameter`           | [R]   | f64    | parameter's unit  | where the axis deflection peaked within the run (NaN: still growing at its end) |
// | `/onset/peak_deflection`          | [R]   | f64    | m                 | that peak's added deflection |
// | `/onset/peak_quasi_static`        | []    | f64    | parameter's unit  | the peaks extrapolated as a + b √rate to zero rate (NaN: fewer than 2 peaks) |
// | `/onset/run_file`                 | [R]   | string | –                 | the run's own transient file |
// | `/onset/run_status`               | [R]   | string | –                 | `complete` or why the run stopped |
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/output/results.hpp"

namespace spinflate::output {

struct OnsetData {
  std::string parameter, unit, criterion;
  double dynamic_onset = 0.0, modal_critical = 0.0, modal_critical_seed = 0.0;  ///< NaN: none
  double peak_quasi_static = 0.0;                                                ///< NaN: none
  std::optional<double> reference;
  double ramp_from = 0.0, ramp_to = 0.0;  ///< the runs' ramp (`to` shortened by stop_at)
  std::string critical_from = "modal sweep";
  /// Thrust and load only (the static load path's points; NaN: not on it) and the path's file.
  std::optional<double> static_limit, static_slack, static_buckling, static_wrinkle;
  std::string static_file;
  std::vector<double> ramp_duration, ramp_rate, run_onset, southwell_imperfection, peak_parameter, peak_deflection;
  std::vector<std::string> run_file, run_status;
};

/// Writes `path` atomically: root attributes, /mesh and /onset.
void write_onset_h5(const std::string& path, const RunInfo& run, const MeshData& mesh, const OnsetData& onset);

}  // namespace spinflate::output
