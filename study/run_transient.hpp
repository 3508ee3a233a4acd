// `type: transient` of a scenario: the structure's nonlinear DAE (integrators/dae/multibody_dae.hpp)
// integrated with IDAS + KLU from rest or from the static equilibrium, with energies, constraint
// norms, spin rate and the wrinkle indicator written as it goes (a killed run keeps its frames).
#pragma once

#include <atomic>
#include <functional>
#include <optional>

#include <ostream>
#include <stdexcept>
#include <string>

#include "core/model/system_model.hpp"
#include "core/output/results.hpp"
#include "core/output/transient_writer.hpp"
#include "core/scenario/scenario_spec.hpp"
#include "study/oscillation_growth.hpp"
#include "core/model/observables.hpp"

namespace spinflate::study {

/// The integrator stopped (an IDAS failure, typically at an instability): everything up to `time`
/// is in the file, the reason in its /transient@status. spinflate exits with code 3.
struct SolverStopped : std::runtime_error {
  SolverStopped(const std::string& what, double t) : std::runtime_error(what), time(t) {}
  double time;
};

struct TransientSummary {
  double end_time = 0.0;
  int frames = 0;
  double wrinkle_time = -1.0, wrinkle_spin = 0.0, wrinkle_pressure = 0.0;  ///< first wrinkle (time < 0: none)
  double buckling_time = -1.0, buckling_spin = 0.0;  ///< membrane stress at the local buckling stress (time < 0: never)
  double max_spin = 0.0;
  long steps = 0;
  double seconds = 0.0;  ///< wall time of the integration
  std::string timing;    ///< its split: residual, Jacobian, factorization, solve
  std::optional<OscillationGrowth> growth;  ///< `growth_fit`, where the fit could be made
};

/// Sees every frame as it is written (the onset study collects its series through it).
using FrameCallback = std::function<void(const output::TransientFrame&)>;

/// The run was asked to stop (a signal; spinflate exits with 128 + signal): every frame up to
/// `time` is in the file, its /transient@status "interrupted: <signal> at t = …"; --resume goes on.
struct Interrupted : std::runtime_error {
  Interrupted(const std::string& what, int sig, double t) : std::runtime_error(what), signal(sig), time(t) {}
  int signal;
  double time;
};

/// What a caller may hang on a run besides its spec.
struct TransientHooks {
  FrameCallback on_frame;
  /// Polled between integrator steps; a non-zero value (the signal number) ends the run cleanly
  /// with Interrupted. Written by a signal handler: hence the lock-free atomic.
  const std::atomic<int>* interrupt = nullptr;
};

/// Runs the transient, writing `h5_path` (and the .xmf beside it when `xdmf`). `resume`: go on
/// from the last frame saved in `h5_path` (a killed or stopped run), appending to it.
TransientSummary run_transient_analysis(const scenario::ScenarioSpec& spec, const scenario::TransientAnalysisSpec& t,
                                        const model::SystemModel& system, const output::RunInfo& info,
                                        const output::MeshData& mesh, const std::string& h5_path,
                                        const std::string& xmf_path, std::ostream& out, std::ostream& log,
                                        bool resume = false, const TransientHooks& hooks = {});

}  // namespace spinflate::study
