// `type: onset` of a scenario: where does the structure go unstable, found in time and checked
// against the eigenvalues. One transient per ramp duration (the parameter ramped smoothly from
// rest, each run in its own file beside the study's), an onset value per run from its response
// (study/onset_estimates.hpp), their limit at zero ramp rate, and beside it the first critical
// point of modal sweeps of the *perfect* structure (imperfection removed; both linearizations)
// and the scenario's closed-form reference. docs/scenario_reference.md "type: onset".
#pragma once

#include <atomic>
#include <ostream>
#include <string>

#include "core/model/system_model.hpp"
#include "core/output/onset_writer.hpp"
#include "core/output/results.hpp"
#include "core/scenario/scenario_spec.hpp"

namespace spinflate::study {

/// "pressure", "spin", "thrust"; their SI units "Pa", "rad/s", "N"; the criterion's word.
const char* onset_parameter_name(scenario::OnsetAnalysisSpec::Parameter parameter);
const char* onset_parameter_unit(scenario::OnsetAnalysisSpec::Parameter parameter);
const char* onset_criterion_name(scenario::OnsetAnalysisSpec::Criterion criterion);

/// The transient of run `k` (0-based) of an onset study: the study's run keys, the ramp over
/// ramp_durations[k] from t = 0, and that duration.
scenario::TransientAnalysisSpec onset_run_spec(const scenario::OnsetAnalysisSpec& onset, size_t k);

/// The file of run `k` beside the study's file: "<stem>.ramp<k+1>.h5".
std::string onset_run_path(const std::string& h5_path, size_t k);

/// Runs the study and writes `h5_path` (/onset, docs/output_format.md) after the runs; a run that
/// stops (an integrator failure past the onset) keeps its frames and counts with what it saw; an
/// interrupt (`interrupt`, as for run_transient_analysis) ends the study with Interrupted, the
/// finished runs' files complete and the current one's frames kept.
output::OnsetData run_onset_analysis(const scenario::ScenarioSpec& spec, const scenario::OnsetAnalysisSpec& onset,
                                     const model::SystemModel& system, const output::RunInfo& info,
                                     const output::MeshData& mesh, const std::string& h5_path, bool xdmf,
                                     std::ostream& out, std::ostream& log,
                                     const std::atomic<int>* interrupt = nullptr);

}  // namespace spinflate::study
