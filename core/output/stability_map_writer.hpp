// The /stability_map group of a stability map's result file (docs/output_format.md, "Stability
// map"). One row per `held` value; each point's onset study has its own file (its /onset group and
// the transient files of its runs beside it).
//
// | path                                   | shape | type   | unit            | meaning |
// |----------------------------------------|-------|--------|-----------------|---------|
// | `/stability_map@parameter`, `@unit`    | –     | string | –               | the ramped parameter: `pressure` (Pa), `spin` (rad/s), `thrust` (N) or `load` (1) |
// | `/stability_map@critical_from`         | –     | string | –               | `modal sweep`, or `static load path` (thrust, load: modal_critical is that path's point of the criterion) |
// | `/stability_map@held`, `@held_unit`    | –     | string | –               | the parameter held at each point: the other one, or the structure key of `held_key` (its unit from its name: `m`, `Pa`, `kg`, …, or `SI`) |
// | `/stability_map@criterion`             | –     | string | –               | as `/onset@criterion` |
// | `/stability_map/held_value`            | [N]   | f64    | held unit       | the held parameter at each point |
// | `/stability_map/dynamic_onset`         | [N]   | f64    | parameter's unit| the point's quasi-static onset (NaN: none, or the point failed) |
// | `/stability_map/modal_critical`        | [N]   | f64    | parameter's unit| first critical point, correct linearization, perfect structure |
// | `/stability_map/modal_critical_seed`   | [N]   | f64    | parameter's unit| the same with the seed's linearization |
// | `/stability_map/peak_quasi_static`     | [N]   | f64    | parameter's unit| the deflection peaks extrapolated to zero rate (NaN: fewer than 2) |
// | `/stability_map/reference`             | [N]   | f64    | parameter's unit| the scenario's closed-form values (only when given) |
// | `/stability_map/seconds`               | [N]   | f64    | s               | wall time of the point |
// | `/stability_map/point_file`            | [N]   | string | –               | the point's onset-study file |
// | `/stability_map/point_status`          | [N]   | string | –               | `complete`, or why the point has no result |
#pragma once

#include <string>
#include <vector>

#include "core/output/results.hpp"

namespace spinflate::output {

struct StabilityMapData {
  std::string parameter, unit, held, held_unit, criterion, critical_from = "modal sweep";
  std::vector<double> held_value, dynamic_onset, modal_critical, modal_critical_seed, peak_quasi_static, seconds;
  std::vector<double> reference;  ///< empty: none given
  std::vector<std::string> point_file, point_status;
};

/// Writes `path` atomically: root attributes, /mesh and /stability_map.
void write_stability_map_h5(const std::string& path, const RunInfo& run, const MeshData& mesh,
                            const StabilityMapData& map);

}  // namespace spinflate::output
