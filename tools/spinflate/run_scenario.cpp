#include "tools/spinflate/run_scenario.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <stdexcept>

#include "core/output/h5_writer.hpp"
#include "core/output/xdmf_writer.hpp"
#include "core/shell/shape_functions.hpp"
#include "modal/free_vibration.hpp"
#include "modal/tube_mode_labels.hpp"

namespace spinflate::app {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Displacement of the viewing surface for a vector of generalized coordinates: r = S e per element.
Eigen::VectorXd vis_field(const model::ShellModel& model, int k, const Eigen::VectorXd& q) {
  const int per = (k + 1) * (k + 1);
  Eigen::VectorXd out(3 * per * model.n_elements());
  for (int e = 0; e < model.n_elements(); ++e) {
    const shell::ElementVector ev = model.gather(e, q);
    const auto& ref = model.element_reference(e);
    for (int i = 0; i <= k; ++i)
      for (int j = 0; j <= k; ++j) {
        const auto s = shell::shape_functions(static_cast<double>(i) / k, static_cast<double>(j) / k, ref.a, ref.b);
        Eigen::Vector3d r = Eigen::Vector3d::Zero();
        for (int v = 0; v < 12; ++v) r += s(v, shell::kS) * ev.segment<3>(3 * v);
        out.segment<3>(3 * (e * per + i * (k + 1) + j)) = r;
      }
  }
  return out;
}

std::string replace_extension(const std::string& path, const std::string& ext) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + ext;
  return path.substr(0, dot) + ext;
}

std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

output::ModalData run_modal(const scenario::ScenarioSpec& spec, const scenario::ModalAnalysisSpec& ms,
                            const model::ShellModel& model, std::ostream& out, std::ostream& log) {
  const auto t0 = Clock::now();
  auto K = model::make_matrix(model), M = model::make_matrix(model);
  Eigen::VectorXd F;
  model::assemble_mass(model, M);
  model::assemble_elastic_force_stiffness(model, model.reference_coordinates(), F, K);
  log << "spinflate: assembled M and K (" << model.n_coordinates() << " coordinates, " << K.nonZeros()
      << " non-zeros) in " << std::fixed << std::setprecision(3) << seconds_since(t0) << " s\n";

  modal::FreeVibrationOptions opt;
  opt.modes = ms.modes;
  if (ms.shift) opt.shift = -(*ms.shift) * (*ms.shift);  // K + α²M = K − σM with σ = −α²
  opt.solver = ms.solver == scenario::ModalAnalysisSpec::Solver::Dense ? modal::FreeVibrationOptions::Solver::Dense
                                                                        : modal::FreeVibrationOptions::Solver::Krylov;
  const auto t1 = Clock::now();
  const auto r = modal::free_vibration(K, M, opt);
  log << "spinflate: " << r.solver << " eigensolve in " << seconds_since(t1) << " s";
  if (r.solver == "krylov") log << " (shift " << std::scientific << std::setprecision(3) << r.shift << " rad^2/s^2, "
                                << r.operator_applications << " solves)";
  log << "\n" << std::defaultfloat;

  output::ModalData d;
  d.solver = r.solver;
  d.frequency_hz = r.frequency_hz();
  const int n = static_cast<int>(d.frequency_hz.size());
  d.eigenvalue.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    // r = ±iω for the undamped problem; a negative ω² (unstable) is a real pair ±√|ω²|.
    const double w2 = r.omega2(i);
    d.eigenvalue(i, 0) = w2 < 0 ? std::sqrt(-w2) : 0.0;
    d.eigenvalue(i, 1) = w2 < 0 ? 0.0 : std::sqrt(w2);
  }
  d.shape = r.shapes.transpose();
  d.rigid_frequency_hz = r.rigid_frequency_hz();
  d.rigid_shape = r.rigid_shapes.transpose();
  const int k = spec.output.vis_subdivision;
  const Eigen::VectorXd vis0 = vis_field(model, k, Eigen::VectorXd::Zero(model.n_coordinates()));
  d.vis_displacement.resize(n, vis0.size());
  std::vector<modal::TubeModeLabel> labels;
  for (int i = 0; i < n; ++i) {
    labels.push_back(modal::label_tube_mode(model.mesh(), r.shapes.col(i)));
    d.label.push_back(labels.back().label);
    d.vis_displacement.row(i) = vis_field(model, k, r.shapes.col(i)).transpose();
  }

  // Results table on stdout.
  out << "rigid-body modes: " << d.rigid_frequency_hz.size();
  if (d.rigid_frequency_hz.size() > 0)
    out << " (|f| <= " << std::scientific << std::setprecision(1) << d.rigid_frequency_hz.cwiseAbs().maxCoeff()
        << " Hz)" << std::defaultfloat;
  out << "\n mode  frequency_hz  label        share\n";
  for (int i = 0; i < n; ++i) {
    char line[128];
    std::snprintf(line, sizeof line, "%5d  %12.5f  %-11s  %5.2f\n", i + 1, d.frequency_hz(i), d.label[static_cast<size_t>(i)].c_str(),
                  labels[static_cast<size_t>(i)].fraction);
    out << line;
  }
  return d;
}

}  // namespace

model::ShellModel build_model(const scenario::ScenarioSpec& spec) {
  mesh::TubeGeometry g;
  g.length = spec.tube.length;
  g.radius = spec.tube.radius;
  g.origin = spec.tube.origin;
  g.axis = spec.tube.axis;
  g.axial = spec.tube.mesh.axial;
  g.circumferential = spec.tube.mesh.circumferential;
  g.tangent_scaling = spec.tube.mesh.tangent_scaling == scenario::TubeMeshSpec::TangentScaling::ArcLength
                          ? mesh::TangentScaling::ArcLength
                          : mesh::TangentScaling::Tangent4;
  const shell::ShellMaterial mat{spec.tube.material.youngs_modulus, spec.tube.material.poisson_ratio,
                                 spec.tube.material.density, spec.tube.thickness};
  return model::ShellModel(mesh::mesh_tube(g), mat, spec.element.quadrature);
}

output::MeshData mesh_data(const model::ShellModel& model, int k) {
  output::MeshData m;
  const auto& mesh = model.mesh();
  m.nodes.resize(mesh.n_nodes, 3);
  for (int n = 0; n < mesh.n_nodes; ++n) m.nodes.row(n) = mesh.node_coords[static_cast<size_t>(n)].head<3>().transpose();
  m.quads.resize(static_cast<Eigen::Index>(mesh.elements.size()), 4);
  for (size_t e = 0; e < mesh.elements.size(); ++e)
    for (int c = 0; c < 4; ++c) m.quads(static_cast<Eigen::Index>(e), c) = mesh.elements[e][static_cast<size_t>(c)];
  m.coords_per_node = 9;
  const Eigen::VectorXd p = vis_field(model, k, model.reference_coordinates());
  const int per = (k + 1) * (k + 1);
  m.vis_points = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(p.data(), p.size() / 3, 3);
  m.vis_quads.resize(model.n_elements() * k * k, 4);
  int cell = 0;
  for (int e = 0; e < model.n_elements(); ++e)
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) {
        const int base = e * per;
        auto id = [&](int a, int b) { return base + a * (k + 1) + b; };
        m.vis_quads.row(cell++) << id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1);
      }
  return m;
}

RunSummary run_scenario(const scenario::ScenarioSpec& spec, const RunOptions& options, std::ostream& out,
                        std::ostream& log) {
  const auto t0 = Clock::now();
  const model::ShellModel model = build_model(spec);
  out << "spinflate: " << spec.name << ": tube " << spec.tube.mesh.axial << "x" << spec.tube.mesh.circumferential
      << " elements, " << model.n_coordinates() << " coordinates, quadrature " << spec.element.quadrature << "x"
      << spec.element.quadrature << ", mass " << std::setprecision(6) << model.total_mass() << " kg\n";

  RunSummary summary;
  bool have_modal = false;
  for (const auto& a : spec.analyses) {
    if (a.type == "modal") {
      if (have_modal) throw std::runtime_error("more than one modal analysis in one scenario is not supported yet");
      summary.modal = run_modal(spec, a.modal, model, out, log);
      have_modal = true;
    } else {
      throw std::runtime_error("analysis type '" + a.type + "' is not implemented");
    }
  }

  summary.h5_path = options.output_path.empty() ? spec.output.file : options.output_path;
  output::RunInfo info;
  info.scenario_yaml = spec.effective_yaml;
  info.version = SPINFLATE_VERSION;
  info.command = options.command;
  const output::MeshData mesh = mesh_data(model, spec.output.vis_subdivision);
  output::write_modal_h5(summary.h5_path, info, mesh, summary.modal);
  if (spec.output.xdmf) {
    summary.xmf_path = replace_extension(summary.h5_path, ".xmf");
    try {
      output::write_modal_xdmf(summary.xmf_path, base_name(summary.h5_path), mesh, summary.modal);
    } catch (...) {
      std::remove(summary.h5_path.c_str());  // nothing half-written stays behind
      throw;
    }
  }
  out << "wrote " << summary.h5_path;
  if (!summary.xmf_path.empty()) out << " and " << summary.xmf_path;
  out << " (" << std::fixed << std::setprecision(2) << seconds_since(t0) << " s)\n" << std::defaultfloat;
  return summary;
}

}  // namespace spinflate::app
