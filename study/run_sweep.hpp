// `type: sweep` of a scenario: options from the spec, the sweep (modal/sweep/sweep.hpp), and the
// result in the writers' container (output::SweepData) plus a summary for people.
#pragma once

#include <functional>
#include <ostream>

#include "core/model/system_model.hpp"
#include "core/output/results.hpp"
#include "core/scenario/scenario_spec.hpp"
#include "modal/sweep/sweep.hpp"

namespace spinflate::study {

modal::ConstrainedEigenOptions::Solver solver_of(scenario::ModalAnalysisSpec::Solver s);

/// Runs the sweep; progress lines go to `log`, the summary (critical points, events, stops) to `out`.
/// `runner` computes the sweep (empty: modal::run_sweep here).
output::SweepData run_sweep_analysis(
    const scenario::SweepAnalysisSpec& spec, const model::SystemModel& system, std::ostream& out, std::ostream& log,
    const std::function<modal::SweepResult(const model::SystemModel&, const modal::SweepOptions&)>& runner = {});

}  // namespace spinflate::study
