// From a validated scenario to results on disk: build only what the scenario names, run each
// listed analysis, write HDF5 (+ XDMF). The command-line front end is main.cpp; tests call
// run_scenario directly.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

#include "core/output/onset_writer.hpp"
#include "core/output/results.hpp"
#include "core/scenario/scenario_spec.hpp"
#include "modal/sweep/sweep.hpp"
#include "study/run_stability_map.hpp"
#include "study/run_static.hpp"
#include "study/run_transient.hpp"

namespace spinflate::study {

struct RunOptions {
  std::string output_path;  ///< HDF5 file; empty: spec.output.file
  std::string command;      ///< stored as the root attribute `command`
  /// Runs a sweep; empty: modal::run_sweep in this process. spinflate-mpi passes the task farm.
  std::function<modal::SweepResult(const model::SystemModel&, const modal::SweepOptions&)> sweep_runner;
  /// Deals out the points of a stability map; empty: threads in this process
  /// (run_points_on_threads). spinflate-mpi passes the MPI farm.
  MapPointRunner map_runner;
  /// false on the MPI ranks other than 0: compute, but write no file and print nothing.
  bool writer = true;
  /// A transient scenario goes on from the last frame of its output file (killed or stopped runs).
  bool resume = false;
  /// Transient and onset runs poll it between steps; non-zero (the signal number, set by the
  /// CLI's signal handler) ends them cleanly with study::Interrupted, frames kept.
  const std::atomic<int>* interrupt = nullptr;
  /// A `type: transient` hands every frame to it as it is written (a front end's live plot, a
  /// test's series).
  FrameCallback on_frame;
};

struct RunSummary {
  std::string h5_path, xmf_path;
  std::string sweep_xmf_path;  ///< `<file>_sweep.xmf` of a sweep that kept its shapes ("" if none)
  bool has_modal = false;
  output::ModalData modal;
  std::optional<output::SweepData> sweep;
  std::optional<TransientSummary> transient;  ///< `type: transient`
  std::optional<output::OnsetData> onset;  ///< `type: onset`
  std::optional<output::StabilityMapData> stability_map;  ///< `type: stability_map`
  std::optional<output::StaticData> statics;  ///< `type: static`
};

/// Runs every analysis of `spec`; the results table goes to `out`, progress to `log`.
/// Throws on failure; no output file is left behind then.
RunSummary run_scenario(const scenario::ScenarioSpec& spec, const RunOptions& options, std::ostream& out,
                        std::ostream& log);

}  // namespace spinflate::study
