// The /onset group of an onset study's result file (docs/output_format.md, "Onset study"):
//
// | path                              | shape | type   | unit              | meaning |
// |-----------------------------------|-------|--------|-------------------|---------|
// | `/onset@parameter`, `@unit`       | –     | string | –                 | `pressure` (Pa) or `spin` (rad/s) |
// | `/onset@criterion`                | –     | string | –                 | `southwell` or `deflection` |
// | `/onset/dynamic_onset`            | []    | f64    | parameter's unit  | quasi-static onset from the runs (NaN: none) |
// | `/onset/modal_critical`           | []    | f64    | parameter's unit  | first critical point, correct linearization, perfect structure (NaN: none) |
// | `/onset/modal_critical_seed`      | []    | f64    | parameter's unit  | the same with the seed's linearization |
// | `/onset/reference`                | []    | f64    | parameter's unit  | the scenario's closed-form value (only when given) |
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
  std::vector<double> ramp_duration, ramp_rate, run_onset, southwell_imperfection, peak_parameter, peak_deflection;
  std::vector<std::string> run_file, run_status;
};

/// Writes `path` atomically: root attributes, /mesh and /onset.
void write_onset_h5(const std::string& path, const RunInfo& run, const MeshData& mesh, const OnsetData& onset);

}  // namespace spinflate::output
