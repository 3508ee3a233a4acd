#include "core/output/sweep_writer.hpp"

#include <stdexcept>

#include "core/output/h5_arrays.hpp"

namespace spinflate::output {

namespace {
void mismatch(const std::string& what) { throw std::invalid_argument("sweep results: " + what); }
std::string n(Eigen::Index i) { return std::to_string(static_cast<long long>(i)); }
}  // namespace

void check_consistent(const MeshData& mesh, const SweepData& s) {
  const Eigen::Index points = s.spin_rad_s.size(), modes = s.modes;
  if (s.parameter != "spin_rad_s" && s.parameter != "pressure_pa") mismatch("parameter '" + s.parameter + "'");
  if (s.pressure_pa.size() != points || s.line.size() != points) mismatch("pressure_pa / line sizes differ from spin_rad_s");
  for (const Eigen::MatrixXd* m : {&s.frequency_hz, &s.real_part, &s.mac})
    if (m->rows() != points || m->cols() != modes)
      mismatch("a [points, modes] array is " + n(m->rows()) + " x " + n(m->cols()) + ", expected " + n(points) + " x " + n(modes));
  if (static_cast<Eigen::Index>(s.label.size()) != modes) mismatch(std::to_string(s.label.size()) + " labels for " + n(modes) + " modes");
  if (static_cast<Eigen::Index>(s.point_label.size()) != points * modes) mismatch("point_label size");
  if (s.newton_iterations.size() != points || s.residual.size() != points) mismatch("per-point statistics size");
  if (s.node_displacement.size() > 0 &&
      (s.node_displacement.rows() != points * modes || s.node_displacement.cols() != 3 * mesh.nodes.rows()))
    mismatch("node_displacement is " + n(s.node_displacement.rows()) + " x " + n(s.node_displacement.cols()));
  if (static_cast<int>(s.line_message.size()) != s.lines) mismatch("line_message size");
  for (const auto& e : s.events)
    if (e.mode_a < 0 || e.mode_a >= modes || e.mode_b < 0 || e.mode_b >= modes || e.line < 0 || e.line >= s.lines)
      mismatch("an event refers to a mode or line out of range");
  for (const auto& c : s.critical)
    if (c.mode < 0 || c.mode >= modes || c.line < 0 || c.line >= s.lines)
      mismatch("a critical point refers to a mode or line out of range");
  if (!s.frequency_hz.allFinite() || !s.real_part.allFinite() || !s.mac.allFinite() || !s.spin_rad_s.allFinite() ||
      !s.pressure_pa.allFinite() || !s.residual.allFinite())
    mismatch("non-finite values (a failed point must stop the line, not be written)");
}

void write_sweep(const h5::File& file, const SweepData& s) {
  h5::Group g = h5::Group::create(file, "sweep");
  h5::write_attribute(g, "parameter", s.parameter);
  h5::write_attribute(g, "linearization", s.linearization);
  if (!s.solver_settings.empty()) h5::write_attribute(g, "solver_settings", s.solver_settings);
  h5::write_attribute(g, "lines", s.lines);
  h5::write_attribute(g, "modes", s.modes);
  const Eigen::Index points = s.spin_rad_s.size();
  h5::write_vector(g, "spin_rad_s", s.spin_rad_s, "rad/s");
  h5::write_vector(g, "pressure_pa", s.pressure_pa, "Pa");
  h5::write_index_vector(g, "line", s.line);
  h5::write_matrix(g, "frequency_hz", s.frequency_hz, "Hz");
  h5::write_matrix(g, "real_part", s.real_part, "1/s");
  h5::write_matrix(g, "mac", s.mac, "1");
  h5::write_string_vector(g, "label", s.label);
  {
    h5::Dataset d = h5::write_strings(g, "point_label", s.point_label,
                                      {static_cast<hsize_t>(points), static_cast<hsize_t>(s.modes)});
    h5::write_attribute(d, "units", std::string("1"));
    d.close();
  }
  h5::write_index_vector(g, "newton_iterations", s.newton_iterations);
  h5::write_vector(g, "residual", s.residual, "1");
  if (s.node_displacement.size() > 0)
    h5::write_matrix(g, "node_displacement", s.node_displacement, "kg^-1/2 (mass-normalized)",
                     {static_cast<hsize_t>(points), static_cast<hsize_t>(s.modes),
                      static_cast<hsize_t>(s.node_displacement.cols() / 3), 3},
                     /*single=*/true);  // the sweep keeps them in single precision (SweepLine::node_displacement)
  h5::write_string_vector(g, "line_message", s.line_message);

  h5::Group ev = h5::Group::create(g, "events");
  {
    std::vector<std::string> kind;
    Eigen::VectorXi a(s.events.size()), b(s.events.size()), line(s.events.size());
    Eigen::VectorXd p(s.events.size()), f(s.events.size()), gap(s.events.size());
    for (size_t k = 0; k < s.events.size(); ++k) {
      const auto& e = s.events[k];
      kind.push_back(e.kind);
      const auto i = static_cast<Eigen::Index>(k);
      a(i) = e.mode_a;
      b(i) = e.mode_b;
      line(i) = e.line;
      p(i) = e.parameter;
      f(i) = e.frequency_hz;
      gap(i) = e.gap_hz;
    }
    const std::string pu = s.parameter == "spin_rad_s" ? "rad/s" : "Pa";
    h5::write_string_vector(ev, "kind", kind);
    h5::write_index_vector(ev, "mode_a", a);
    h5::write_index_vector(ev, "mode_b", b);
    h5::write_index_vector(ev, "line", line);
    h5::write_vector(ev, "parameter", p, pu);
    h5::write_vector(ev, "frequency_hz", f, "Hz");
    h5::write_vector(ev, "gap_hz", gap, "Hz");
  }
  ev.close();

  h5::Group cr = h5::Group::create(g, "critical");
  {
    std::vector<std::string> kind, label;
    const auto nc = static_cast<Eigen::Index>(s.critical.size());
    Eigen::VectorXi mode(nc), line(nc);
    Eigen::VectorXd p(nc), w(nc), pa(nc), br(nc);
    for (Eigen::Index k = 0; k < nc; ++k) {
      const auto& c = s.critical[static_cast<size_t>(k)];
      kind.push_back(c.kind);
      label.push_back(c.label);
      mode(k) = c.mode;
      line(k) = c.line;
      p(k) = c.parameter;
      w(k) = c.spin_rad_s;
      pa(k) = c.pressure_pa;
      br(k) = c.bracket;
      h5::write_attribute(cr, "critical_" + std::to_string(k + 1), c.description);
    }
    h5::write_string_vector(cr, "kind", kind);
    h5::write_string_vector(cr, "label", label);
    h5::write_index_vector(cr, "mode", mode);
    h5::write_index_vector(cr, "line", line);
    h5::write_vector(cr, "parameter", p, s.parameter == "spin_rad_s" ? "rad/s" : "Pa");
    h5::write_vector(cr, "spin_rad_s", w, "rad/s");
    h5::write_vector(cr, "pressure_pa", pa, "Pa");
    h5::write_vector(cr, "bracket", br, s.parameter == "spin_rad_s" ? "rad/s" : "Pa");
  }
  cr.close();
  g.close();
}

}  // namespace spinflate::output
