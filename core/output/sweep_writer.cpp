#include "core/output/sweep_writer.hpp"

#include <stdexcept>

#include "core/output/h5_arrays.hpp"
#include "core/output/h5_writer.hpp"

namespace spinflate::output {

namespace {
void mismatch(const std::string& what) { throw std::invalid_argument("sweep results: " + what); }
std::string n(Eigen::Index i) { return std::to_string(static_cast<long long>(i)); }

// One field of a list of records (events, critical points) as a column to write.
template <class Row, class T>
std::vector<T> column(const std::vector<Row>& rows, T Row::*field) {
  std::vector<T> c;
  c.reserve(rows.size());
  for (const Row& r : rows) c.push_back(r.*field);
  return c;
}
template <class Row>
Eigen::VectorXi int_column(const std::vector<Row>& rows, int Row::*field) {
  const std::vector<int> c = column(rows, field);
  return Eigen::Map<const Eigen::VectorXi>(c.data(), static_cast<Eigen::Index>(c.size()));
}
template <class Row>
Eigen::VectorXd double_column(const std::vector<Row>& rows, double Row::*field) {
  const std::vector<double> c = column(rows, field);
  return Eigen::Map<const Eigen::VectorXd>(c.data(), static_cast<Eigen::Index>(c.size()));
}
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
  if (s.node_displacement.size() > 0) {
    // /sweep/view/point_<p>_mode_<j+1>: each shape as a [nodes, 3] dataset of its own (the same
    // f32 values), for the Xdmf3 readers, which skip HyperSlab data items (sweep .xmf).
    h5::Group view = h5::Group::create(g, "view");
    const auto nodes = static_cast<hsize_t>(s.node_displacement.cols() / 3);
    for (Eigen::Index p = 0; p < points; ++p)
      for (int j = 0; j < s.modes; ++j) {
        const Eigen::VectorXd row = s.node_displacement.row(p * s.modes + j).transpose();
        h5::Dataset d = h5::write_doubles_as_single(view, sweep_view_name(static_cast<int>(p), j), {nodes, 3}, row.data());
        h5::write_attribute(d, "units", std::string("kg^-1/2 (mass-normalized)"));
        d.close();
      }
    view.close();
  }
  h5::write_string_vector(g, "line_message", s.line_message);

  h5::Group ev = h5::Group::create(g, "events");
  const std::string pu = s.parameter == "spin_rad_s" ? "rad/s" : "Pa";
  using Event = SweepData::Event;
  h5::write_string_vector(ev, "kind", column(s.events, &Event::kind));
  h5::write_index_vector(ev, "mode_a", int_column(s.events, &Event::mode_a));
  h5::write_index_vector(ev, "mode_b", int_column(s.events, &Event::mode_b));
  h5::write_index_vector(ev, "line", int_column(s.events, &Event::line));
  h5::write_vector(ev, "parameter", double_column(s.events, &Event::parameter), pu);
  h5::write_vector(ev, "frequency_hz", double_column(s.events, &Event::frequency_hz), "Hz");
  h5::write_vector(ev, "gap_hz", double_column(s.events, &Event::gap_hz), "Hz");
  ev.close();

  h5::Group cr = h5::Group::create(g, "critical");
  using Critical = SweepData::Critical;
  for (size_t k = 0; k < s.critical.size(); ++k)
    h5::write_attribute(cr, "critical_" + std::to_string(k + 1), s.critical[k].description);
  h5::write_string_vector(cr, "kind", column(s.critical, &Critical::kind));
  h5::write_string_vector(cr, "label", column(s.critical, &Critical::label));
  h5::write_index_vector(cr, "mode", int_column(s.critical, &Critical::mode));
  h5::write_index_vector(cr, "line", int_column(s.critical, &Critical::line));
  h5::write_vector(cr, "parameter", double_column(s.critical, &Critical::parameter), pu);
  h5::write_vector(cr, "spin_rad_s", double_column(s.critical, &Critical::spin_rad_s), "rad/s");
  h5::write_vector(cr, "pressure_pa", double_column(s.critical, &Critical::pressure_pa), "Pa");
  h5::write_vector(cr, "bracket", double_column(s.critical, &Critical::bracket), pu);
  cr.close();
  g.close();
}

}  // namespace spinflate::output
