// spinflate._core: the study layer (study/run_scenario.hpp) for Python. A scenario is loaded
// from a file or a string with --set-style overrides, run exactly as `spinflate run` runs it
// (the same library calls, the same output file), and its results come back as dictionaries of
// numpy arrays. python/spinflate/__init__.py adds the readers of the files (transient frames)
// and the documentation; docs/python.md shows the use.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <iostream>
#include <sstream>
#include <variant>

#include "core/linalg/allocator_tuning.hpp"
#include "core/scenario/scenario_error.hpp"
#include "core/scenario/scenario_loader.hpp"
#include "study/run_scenario.hpp"
#include "study/run_transient.hpp"

namespace py = pybind11;
using namespace spinflate;

namespace {

// Ctrl-C while a run is in C++: Python's own handler only sets a flag that nobody reads until the
// run returns, so during transients, onset studies and maps ours is installed instead; it asks
// the run to stop between two steps (frames and finished runs kept) and KeyboardInterrupt follows.
std::atomic<int> g_interrupt{0};
extern "C" void on_sigint(int sig) { g_interrupt.store(sig); }

py::dict modal_dict(const output::ModalData& m) {
  py::dict d;
  d["frequency_hz"] = m.frequency_hz;
  Eigen::VectorXcd r(m.eigenvalue.rows());
  for (Eigen::Index k = 0; k < r.size(); ++k) r[k] = {m.eigenvalue(k, 0), m.eigenvalue(k, 1)};
  d["eigenvalue"] = r;
  d["label"] = m.label;
  d["label_fraction"] = m.label_fraction;
  d["shape"] = m.shape;
  d["rigid_frequency_hz"] = m.rigid_frequency_hz;
  d["solver"] = m.solver;
  return d;
}

py::dict sweep_dict(const output::SweepData& s) {
  py::dict d;
  d["parameter"] = s.parameter;
  d["linearization"] = s.linearization;
  d["lines"] = s.lines;
  d["modes"] = s.modes;
  d["spin_rad_s"] = s.spin_rad_s;
  d["pressure_pa"] = s.pressure_pa;
  d["line"] = s.line;
  d["frequency_hz"] = s.frequency_hz;
  d["real_part"] = s.real_part;
  d["mac"] = s.mac;
  d["label"] = s.label;
  d["line_message"] = s.line_message;
  py::list events, critical;
  for (const auto& e : s.events)
    events.append(py::dict(py::arg("kind") = e.kind, py::arg("mode_a") = e.mode_a, py::arg("mode_b") = e.mode_b,
                           py::arg("line") = e.line, py::arg("parameter") = e.parameter,
                           py::arg("frequency_hz") = e.frequency_hz, py::arg("gap_hz") = e.gap_hz));
  for (const auto& c : s.critical)
    critical.append(py::dict(py::arg("kind") = c.kind, py::arg("label") = c.label,
                             py::arg("description") = c.description, py::arg("mode") = c.mode, py::arg("line") = c.line,
                             py::arg("parameter") = c.parameter, py::arg("spin_rad_s") = c.spin_rad_s,
                             py::arg("pressure_pa") = c.pressure_pa, py::arg("bracket") = c.bracket));
  d["events"] = events;
  d["critical"] = critical;
  return d;
}

template <class V>
Eigen::VectorXd vec(const V& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

py::dict onset_dict(const output::OnsetData& o) {
  py::dict d;
  d["parameter"] = o.parameter;
  d["unit"] = o.unit;
  d["criterion"] = o.criterion;
  d["dynamic_onset"] = o.dynamic_onset;
  d["modal_critical"] = o.modal_critical;
  d["modal_critical_seed"] = o.modal_critical_seed;
  d["peak_quasi_static"] = o.peak_quasi_static;
  auto optional = [](const std::optional<double>& x) { return x ? py::object(py::float_(*x)) : py::object(py::none()); };
  d["reference"] = optional(o.reference);
  d["critical_from"] = o.critical_from;
  // Thrust only: the static load path's points (None for pressure and spin).
  d["static_limit"] = optional(o.static_limit);
  d["static_slack"] = optional(o.static_slack);
  d["static_buckling"] = optional(o.static_buckling);
  d["static_wrinkle"] = optional(o.static_wrinkle);
  d["ramp_from"] = o.ramp_from;
  d["ramp_to"] = o.ramp_to;
  d["ramp_duration"] = vec(o.ramp_duration);
  d["ramp_rate"] = vec(o.ramp_rate);
  d["run_onset"] = vec(o.run_onset);
  d["southwell_imperfection"] = vec(o.southwell_imperfection);
  d["peak_parameter"] = vec(o.peak_parameter);
  d["peak_deflection"] = vec(o.peak_deflection);
  d["run_file"] = o.run_file;
  d["run_status"] = o.run_status;
  return d;
}

py::dict map_dict(const output::StabilityMapData& m) {
  py::dict d;
  d["parameter"] = m.parameter;
  d["unit"] = m.unit;
  d["held"] = m.held;
  d["held_unit"] = m.held_unit;
  d["criterion"] = m.criterion;
  d["held_value"] = vec(m.held_value);
  d["dynamic_onset"] = vec(m.dynamic_onset);
  d["modal_critical"] = vec(m.modal_critical);
  d["modal_critical_seed"] = vec(m.modal_critical_seed);
  d["peak_quasi_static"] = vec(m.peak_quasi_static);
  d["reference"] = vec(m.reference);
  d["seconds"] = vec(m.seconds);
  d["point_file"] = m.point_file;
  d["point_status"] = m.point_status;
  return d;
}

// `type: static`: the path's arrays as numpy arrays of their /static shapes.
py::dict static_dict(const output::StaticData& s) {
  py::dict d;
  const size_t p = s.load_factor.size();
  auto shaped = [](const std::vector<double>& v, std::vector<size_t> shape) {
    py::array_t<double> a(shape);
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
  };
  d["load_factor"] = vec(s.load_factor);
  d["arc_length"] = vec(s.arc_length);
  d["body_rotation"] = shaped(s.body_rotation, {p, static_cast<size_t>(s.bodies)});
  d["body_displacement"] = shaped(s.body_displacement, {p, static_cast<size_t>(s.bodies), 3});
  d["lowest_frequency_hz"] = shaped(s.lowest_frequency_hz, {p, static_cast<size_t>(s.modes)});
  d["min_membrane_stress"] = vec(s.min_membrane_stress);
  d["span_min_membrane_stress"] = vec(s.span_min_membrane_stress);
  d["buckling_ratio"] = vec(s.buckling_ratio);
  d["limit_factor"] = s.limit_factor;
  d["modal_limit_factor"] = s.modal_limit_factor;
  d["wrinkle_factor"] = s.wrinkle_factor;
  d["span_wrinkle_factor"] = s.span_wrinkle_factor;
  d["buckling_factor"] = s.buckling_factor;
  d["reference"] = s.reference ? py::object(py::float_(*s.reference)) : py::object(py::none());
  d["load_body"] = s.load_body;
  d["node_displacement"] = shaped(s.node_displacement, {p, static_cast<size_t>(s.nodes), 3});
  d["node_load_force"] = shaped(s.node_load_force, {static_cast<size_t>(s.nodes), 3});
  d["node_load_node"] = s.node_load_node;
  d["probe_displacement"] = shaped(s.probe_displacement, {p, s.probe_node.size(), 3});
  d["probe_node"] = s.probe_node;
  d["support_reaction"] = shaped(s.support_reaction, {p, s.support_ring.size(), 3});
  d["support_ring"] = s.support_ring;
  d["gravity"] = std::vector<double>{s.gravity(0), s.gravity(1), s.gravity(2)};
  d["status"] = s.status;
  return d;
}

std::vector<std::string> analysis_types(const scenario::ScenarioSpec& s) {
  std::vector<std::string> types;
  for (const auto& a : s.analyses) types.emplace_back(scenario::analysis_type(a));
  return types;
}

py::dict run(const scenario::ScenarioSpec& spec, const std::string& output, bool quiet, bool resume,
             const std::string& command) {
  study::RunOptions opt;
  opt.output_path = output;
  opt.command = command;
  opt.resume = resume;
  const bool in_time = std::any_of(spec.analyses.begin(), spec.analyses.end(), [](const scenario::AnalysisSpec& a) {
    return !std::holds_alternative<scenario::ModalAnalysisSpec>(a) &&
           !std::holds_alternative<scenario::SweepAnalysisSpec>(a) &&
           !std::holds_alternative<scenario::StaticAnalysisSpec>(a);
  });
  std::ostringstream out_text, log_text;
  study::RunSummary summary;
  struct sigaction previous {};
  g_interrupt = 0;
  if (in_time) {
    struct sigaction sa {};
    sa.sa_handler = on_sigint;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &previous);
    opt.interrupt = &g_interrupt;
  }
  try {
    py::gil_scoped_release unlocked;  // other Python threads run meanwhile (variants side by side)
    summary = study::run_scenario(spec, opt, quiet ? static_cast<std::ostream&>(out_text) : std::cout,
                                  quiet ? static_cast<std::ostream&>(log_text) : std::cerr);
  } catch (const study::Interrupted& e) {
    if (in_time) sigaction(SIGINT, &previous, nullptr);
    PyErr_SetString(PyExc_KeyboardInterrupt, e.what());  // the GIL is held again here
    throw py::error_already_set();
  } catch (...) {
    if (in_time) sigaction(SIGINT, &previous, nullptr);
    throw;
  }
  if (in_time) sigaction(SIGINT, &previous, nullptr);
  py::dict d;
  d["h5_path"] = summary.h5_path;
  d["xmf_path"] = summary.xmf_path;
  d["sweep_xmf_path"] = summary.sweep_xmf_path;
  d["modal"] = summary.has_modal ? py::object(modal_dict(summary.modal)) : py::object(py::none());
  d["sweep"] = summary.sweep ? py::object(sweep_dict(*summary.sweep)) : py::object(py::none());
  d["onset"] = summary.onset ? py::object(onset_dict(*summary.onset)) : py::object(py::none());
  d["stability_map"] = summary.stability_map ? py::object(map_dict(*summary.stability_map)) : py::object(py::none());
  d["static"] = summary.statics ? py::object(static_dict(*summary.statics)) : py::object(py::none());
  d["out"] = out_text.str();
  d["log"] = log_text.str();
  return d;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "spinflate's study layer: load a scenario, run it, get its results as numpy arrays";
  m.attr("__version__") = SPINFLATE_VERSION;
  static py::exception<scenario::ScenarioError> scenario_error(m, "ScenarioError", PyExc_ValueError);
  static py::exception<study::SolverStopped> solver_stopped(m, "SolverStopped", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const scenario::ScenarioError& e) {
      scenario_error(e.what());
    } catch (const study::SolverStopped& e) {
      solver_stopped(e.what());
    }
  });

  py::class_<scenario::ScenarioSpec>(m, "Scenario", "A validated scenario (after overrides); SI units")
      .def_readonly("name", &scenario::ScenarioSpec::name)
      .def_readonly("description", &scenario::ScenarioSpec::description)
      .def_readonly("source_path", &scenario::ScenarioSpec::source_path)
      .def_readonly("yaml", &scenario::ScenarioSpec::effective_yaml, "the effective input (after overrides)")
      .def_property_readonly("analyses", &analysis_types, "the `type:` of each analysis")
      .def_property_readonly("output_file", [](const scenario::ScenarioSpec& s) { return s.output.file; })
      .def_property_readonly("mesh", [](const scenario::ScenarioSpec& s) {
        return py::make_tuple(s.tube.mesh.axial, s.tube.mesh.circumferential);
      }, "(elements along, elements around)")
      .def("__repr__", [](const scenario::ScenarioSpec& s) {
        std::string types;
        for (const auto& t : analysis_types(s)) types += (types.empty() ? "" : ", ") + t;
        return "<spinflate.Scenario '" + s.name + "' (" + types + ") from " + s.source_path + ">";
      });

  m.def("load_scenario", &scenario::load_scenario_file, py::arg("path"), py::arg("overrides") = std::vector<std::string>{},
        "Reads and validates a scenario file; overrides are 'key.path=value' as with --set. Raises ScenarioError "
        "(a ValueError) naming the file, line, key and what is allowed.");
  m.def("load_scenario_string", &scenario::load_scenario_string, py::arg("text"), py::arg("name") = "<string>",
        py::arg("overrides") = std::vector<std::string>{},
        "The same from YAML text; `name` stands for the file in messages.");
  m.def("run", &run, py::arg("scenario"), py::arg("output") = "", py::arg("quiet") = true, py::arg("resume") = false,
        py::arg("command") = "python: spinflate.run",
        "Runs every analysis of the scenario as `spinflate run` does and writes the same file (`output`; default the "
        "scenario's output.file). Returns a dict: h5_path, xmf_path, sweep_xmf_path, modal, sweep, onset, stability_map, static (dicts of "
        "numpy arrays, or None), and the printed text as out and log (quiet=True; else it goes to the terminal). "
        "Raises ScenarioError for bad input, SolverStopped for a transient the integrator could not continue "
        "(frames kept), KeyboardInterrupt on Ctrl-C during a run in time (frames kept).");
  m.def("keep_freed_memory", &linalg::keep_freed_memory,
        "Process-wide: glibc keeps freed large blocks for reuse instead of returning them to the system, so that "
        "repeated sparse factorizations of fine meshes do not page-fault their factors in again (about 2x faster "
        "transients at 60x24; the spinflate command does this itself). The process keeps its peak memory. Returns "
        "False where the C library has no such setting.");
}
