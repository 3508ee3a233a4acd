// `type: transient` of a scenario: the structure's nonlinear DAE (integrators/dae/multibody_dae.hpp)
// integrated with IDAS + KLU from rest or from the static equilibrium, with energies, constraint
// norms, spin rate and the wrinkle indicator written as it goes (a killed run keeps its frames).
#pragma once

#include <ostream>
#include <stdexcept>
#include <string>

#include "core/model/system_model.hpp"
#include "core/output/results.hpp"
#include "core/scenario/scenario_spec.hpp"

namespace spinflate::app {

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
  double max_spin = 0.0;
  long steps = 0;
};

/// Runs the transient, writing `h5_path` (and the .xmf beside it when `xdmf`).
TransientSummary run_transient_analysis(const scenario::ScenarioSpec& spec, const scenario::TransientAnalysisSpec& t,
                                        const model::SystemModel& system, const output::RunInfo& info,
                                        const output::MeshData& mesh, const std::string& h5_path,
                                        const std::string& xmf_path, std::ostream& out, std::ostream& log);

/// Wrinkle indicator of a state (THEORY §6, criterion 3): the largest n ≥ 2 Fourier amplitude of a
/// ring's radius about its centroid, over the rings, divided by the ring radius and by `threshold`
/// (≥ 1: wrinkled / ovalized beyond the threshold).
double wrinkle_indicator(const model::SystemModel& system, const Eigen::VectorXd& q, double threshold);

}  // namespace spinflate::app
