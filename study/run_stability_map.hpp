// `type: stability_map` of a scenario: onset studies (study/run_onset.hpp) at each value of the
// parameter held fixed, so that the onsets and the modal critical points of the perfect structure
// trace the stability boundary in the (held, ramped) plane. The points are independent: they are
// dealt out to threads here, and over MPI ranks by spinflate-mpi (study/stability_map_mpi.hpp).
// docs/scenario_reference.md "type: stability_map".
#pragma once

#include <atomic>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "core/model/system_model.hpp"
#include "core/output/results.hpp"
#include "core/output/stability_map_writer.hpp"
#include "core/scenario/scenario_spec.hpp"

namespace spinflate::study {

/// What the map keeps of one point's onset study (the rest is in the point's own file).
struct MapPoint {
  double dynamic_onset = 0.0, modal_critical = 0.0, modal_critical_seed = 0.0, peak_quasi_static = 0.0;  ///< NaN: none
  double seconds = 0.0;
  std::string file, status;  ///< status: "complete", "interrupted", or "failed: why"
};

/// Computes the points 0 … n−1, each by `point(j)`, and returns them all, in order. A point
/// stopped by an interrupt (the flag every point polls) comes back with status "interrupted",
/// and so do the points not begun after it: a runner never throws for one point.
using MapPointFunction = std::function<MapPoint(size_t)>;
using MapPointRunner =
    std::function<std::vector<MapPoint>(size_t n, int threads, const MapPointFunction& point)>;

/// The default runner: `threads` workers (0: one per core), never more than points; each
/// worker's assembly runs serially, or the OpenMP teams of the points would oversubscribe the
/// cores.
std::vector<MapPoint> run_points_on_threads(size_t n, int threads, const MapPointFunction& point);

/// The onset study of point `j`: the map's onset with the held parameter constant at held[j]
/// (spin held: a rotating frame at that rate), from the equilibrium there, and references[j].
scenario::OnsetAnalysisSpec map_point_spec(const scenario::StabilityMapSpec& map, size_t j);

/// The scenario of point `j` of a map over a structure key (`held_key`): `spec` reloaded from its
/// effective text with the key set to held[j], as a --set override. Throws ScenarioError for a key
/// or value the scenario refuses.
scenario::ScenarioSpec map_point_scenario(const scenario::ScenarioSpec& spec, const scenario::StabilityMapSpec& map,
                                          size_t j);

/// The file of point `j` beside the map's file: "<stem>.point<j+1>.h5" (its runs beside it,
/// "<stem>.point<j+1>.ramp<k>.h5", and its log, "<stem>.point<j+1>.log").
std::string map_point_path(const std::string& h5_path, size_t j);

/// Runs the map: every point's onset study (its output to its log file), a line per finished
/// point to `out`, the table of onsets at the end, and `h5_path` (/stability_map) when `writer`.
/// Also on an interrupt the finished points are written before Interrupted is rethrown.
output::StabilityMapData run_stability_map(const scenario::ScenarioSpec& spec, const scenario::StabilityMapSpec& map,
                                           const model::SystemModel& system, const output::RunInfo& info,
                                           const output::MeshData& mesh, const std::string& h5_path, bool xdmf,
                                           std::ostream& out, const std::atomic<int>* interrupt = nullptr,
                                           const MapPointRunner& runner = {}, bool writer = true);

}  // namespace spinflate::study
