// `type: static` of a scenario: the load–deflection path of the structure under body loads scaled
// by a load factor, at a held spin and pressure, through its first limit point
// (integrators/load_path.hpp), with the lowest frequencies about the loaded equilibria — the
// stiffness that vanishes at a limit point shows there as the lowest frequency going through zero,
// located between the path points on either side of it (modal_limit_factor).
// docs/scenario_reference.md "type: static".
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "core/model/system_model.hpp"
#include "core/output/results.hpp"
#include "core/output/static_writer.hpp"
#include "core/scenario/scenario_spec.hpp"
#include "integrators/load_path.hpp"

namespace spinflate::study {

/// The load path's options from the scenario: bodies by name, load points as coefficients, the
/// equilibrium at zero load under the held spin and pressure as the start. Throws
/// std::runtime_error when that equilibrium is not found.
/// The node of tube ring `ring` at polar angle `angle` (rad, within 1e-6; mesh::node_angle);
/// throws std::invalid_argument naming `what` and where the nodes lie.
int tube_node_at(const mesh::ShellMesh& mesh, int ring, double angle, const std::string& what);

integrators::LoadPathOptions load_path_options(const scenario::StaticAnalysisSpec& st, const model::SystemModel& system);

/// The load factor where the lowest frequency about the path's points reaches zero. Near a fold the
/// smallest eigenvalue of the tangent, and with it the signed g = f|f| (a real root r counts as
/// f = −|r|/2π, g < 0: a negative stiffness), varies linearly with the arc length s: the first
/// sign change of g is interpolated linearly in s to s*, and μ(s*) is read off the parabola through
/// the three path points nearest s*. NaN when g never changes sign (or too few points). μ(s*) is
/// flat near a maximum, so it says little by itself; `arc_at_zero` (if given) receives s*, to be
/// compared with where μ peaks: a zero frequency *at* the load maximum is a limit point, one
/// before it a bifurcation.
double modal_limit_factor(const std::vector<double>& factor, const std::vector<double>& arc_length,
                          const std::vector<double>& lowest_hz, double* arc_at_zero = nullptr);

/// The first load factor on the rising part of a path (up to its first decrease) where value(k)
/// (per path point k) reaches 0 from below, interpolated linearly between the points; factor[0]
/// when it starts at or above 0; NaN when it never does.
double first_rising_crossing(const std::vector<double>& factor, const std::function<double(size_t)>& value);

/// Traces the path, computes the frequencies, prints a summary to `out` and progress to `log`,
/// writes `h5_path` (/static, docs/output_format.md).
output::StaticData run_static_analysis(const scenario::StaticAnalysisSpec& st, const model::SystemModel& system,
                                       const output::RunInfo& info, const output::MeshData& mesh,
                                       const std::string& h5_path, std::ostream& out, std::ostream& log);

}  // namespace spinflate::study
