#include "study/run_sweep.hpp"

#include <algorithm>
#include "study/solver_settings.hpp"

#include <cstdio>
#include <iomanip>

namespace spinflate::study {

modal::ConstrainedEigenOptions::Solver solver_of(scenario::ModalAnalysisSpec::Solver s) {
  using S = scenario::ModalAnalysisSpec::Solver;
  return s == S::Dense       ? modal::ConstrainedEigenOptions::Solver::DenseQZ
         : s == S::NullSpace ? modal::ConstrainedEigenOptions::Solver::NullSpaceDense
                             : modal::ConstrainedEigenOptions::Solver::Krylov;
}

output::SweepData run_sweep_analysis(
    const scenario::SweepAnalysisSpec& spec, const model::SystemModel& sys, std::ostream& out, std::ostream& log,
    const std::function<modal::SweepResult(const model::SystemModel&, const modal::SweepOptions&)>& runner) {
  const bool spin = spec.parameter == model::SweepParameter::Spin;
  modal::SweepOptions opt;
  opt.parameter = spec.parameter;
  opt.values = spec.values;
  opt.lines = spec.lines;
  opt.modes = spec.modes;
  opt.track = spec.track;
  opt.point.linearization = spec.linearization;
  opt.point.eigen.solver = solver_of(spec.solver);
  opt.point.eigen.shift_alpha = spec.shift;
  opt.critical_tolerance = spec.critical_tolerance;
  opt.threads = spec.threads;
  opt.progress = [&log](const std::string& s) { log << "spinflate: " << s << "\n" << std::flush; };
  log << "spinflate: sweep over " << (spin ? "spin" : "pressure") << ", " << spec.values.size() << " points x "
      << spec.lines.size() << " line(s), " << spec.modes << " tracked modes, linearization "
      << (spec.linearization == scenario::LinearizationSpec::Seed ? "seed" : "correct") << "\n";
  const modal::SweepResult r = runner ? runner(sys, opt) : modal::run_sweep(sys, opt);

  output::SweepData d;
  d.parameter = spin ? "spin_rad_s" : "pressure_pa";
  d.linearization = spec.linearization == scenario::LinearizationSpec::Seed ? "seed" : "correct";
  modal::OperatingPointOptions point = opt.point;
  point.eigen.modes = modal::tracked_roots(opt.modes, opt.track);  // as run_sweep sets it
  d.solver_settings = describe(point);
  d.lines = static_cast<int>(r.lines.size());
  d.modes = spec.modes;
  int points = 0;
  for (const auto& l : r.lines) points += static_cast<int>(l.parameter.size());
  d.spin_rad_s.resize(points);
  d.pressure_pa.resize(points);
  d.line.resize(points);
  d.frequency_hz.resize(points, d.modes);
  d.real_part.resize(points, d.modes);
  d.mac.resize(points, d.modes);
  d.newton_iterations.resize(points);
  d.residual.resize(points);
  const int nodes = sys.tube().mesh().n_nodes;
  const bool shapes = !r.lines.empty() && !r.lines[0].node_displacement.empty();
  if (shapes) d.node_displacement.resize(static_cast<Eigen::Index>(points) * d.modes, 3 * nodes);
  int row = 0;
  for (size_t li = 0; li < r.lines.size(); ++li) {
    const auto& l = r.lines[li];
    if (!l.parameter.empty() && l.frequency_hz.cols() != d.modes)
      throw std::runtime_error("sweep line " + std::to_string(li + 1) + ": only " + std::to_string(l.frequency_hz.cols()) +
                               " roots found for " + std::to_string(d.modes) + " tracked modes");
    d.line_message.push_back(l.complete ? "" : l.message);
    for (size_t k = 0; k < l.parameter.size(); ++k, ++row) {
      const auto ki = static_cast<Eigen::Index>(k);
      d.spin_rad_s(row) = spin ? l.parameter[k] : l.fixed;
      d.pressure_pa(row) = spin ? l.fixed : l.parameter[k];
      d.line(row) = static_cast<int>(li);
      d.frequency_hz.row(row) = l.frequency_hz.row(ki);
      d.real_part.row(row) = l.real_part.row(ki);
      d.mac.row(row) = l.mac.row(ki);
      d.newton_iterations(row) = l.newton_iterations[k];
      d.residual(row) = l.residual[k];
      for (int j = 0; j < d.modes; ++j) d.point_label.push_back(l.labels[k][static_cast<size_t>(j)]);
      if (shapes)
        d.node_displacement.middleRows(static_cast<Eigen::Index>(row) * d.modes, d.modes) =
            l.node_displacement[k].cast<double>();
    }
    for (const auto& e : l.events)
      d.events.push_back({modal::to_string(e.kind), e.a, e.b, static_cast<int>(li), e.parameter, e.frequency_hz, e.gap_hz});
  }
  if (points > 0) d.label.assign(d.point_label.begin(), d.point_label.begin() + d.modes);
  else d.label.assign(static_cast<size_t>(d.modes), "");
  for (const auto& c : r.critical)
    d.critical.push_back({modal::to_string(c.kind), c.label, c.description, c.mode, c.line, c.parameter, c.spin,
                          c.pressure, c.bracket});

  out << "sweep: " << points << " points in " << std::fixed << std::setprecision(1) << r.seconds << " s ("
      << std::setprecision(3) << r.seconds / std::max(points, 1) << " s per point)\n" << std::defaultfloat;
  for (size_t li = 0; li < r.lines.size(); ++li)
    if (!r.lines[li].complete) out << "  line " << li + 1 << " stopped early: " << r.lines[li].message << "\n";
  if (d.critical.empty()) out << "  no critical point in the swept range\n";
  for (const auto& c : d.critical) out << "  critical (line " << c.line + 1 << "): " << c.description << "\n";
  int counts[3] = {0, 0, 0};
  for (const auto& e : d.events) ++counts[e.kind == "crossing" ? 0 : e.kind == "veering" ? 1 : 2];
  out << "  events: " << counts[0] << " crossings, " << counts[1] << " veerings, " << counts[2] << " switches\n";
  for (const auto& e : d.events) {
    char b[200];
    std::snprintf(b, sizeof b, "    %-8s modes %d/%d (%s / %s) at %.4g %s, %.4g Hz%s", e.kind.c_str(), e.mode_a + 1,
                  e.mode_b + 1, d.label[static_cast<size_t>(e.mode_a)].c_str(), d.label[static_cast<size_t>(e.mode_b)].c_str(),
                  spin ? e.parameter : e.parameter, spin ? "rad/s" : "Pa", e.frequency_hz,
                  e.kind == "veering" ? (", gap " + std::to_string(e.gap_hz) + " Hz").c_str() : "");
    out << b << "\n";
  }
  return d;
}

}  // namespace spinflate::study
