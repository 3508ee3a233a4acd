#include "core/output/static_writer.hpp"

#include <stdexcept>

#include "core/output/atomic_file.hpp"
#include "core/output/h5_arrays.hpp"
#include "core/output/h5_writer.hpp"

namespace spinflate::output {

void write_static_h5(const std::string& path, const RunInfo& run, const MeshData& mesh, const StaticData& d) {
  const size_t p = d.load_factor.size(), b = static_cast<size_t>(d.bodies), n = static_cast<size_t>(d.coordinates),
               k = static_cast<size_t>(d.modes);
  if (d.arc_length.size() != p || d.iterations.size() != p || d.body_rotation.size() != p * b ||
      d.body_displacement.size() != p * b * 3 || d.q.size() != p * n || d.lowest_frequency_hz.size() != p * k ||
      d.min_membrane_stress.size() != p || d.span_min_membrane_stress.size() != p || d.buckling_ratio.size() != p || d.load_torque.size() != b * 3 || d.load_force.size() != b * 3 || d.load_body.size() != b ||
      d.node_displacement.size() != p * static_cast<size_t>(d.nodes) * 3 ||
      d.node_load_force.size() != static_cast<size_t>(d.nodes) * 3 || d.node_load_node.size() != static_cast<size_t>(d.nodes) ||
      d.probe_displacement.size() != p * d.probe_node.size() * 3 || d.support_reaction.size() != p * d.support_ring.size() * 3)
    throw std::invalid_argument("write_static_h5: arrays of inconsistent sizes");
  write_atomically(path, [&](const std::string& partial) {
    h5::File file = h5::File::create(partial);
    write_run_header(file, run, mesh, true);
    h5::Group g = h5::Group::create(file, "static");
    h5::write_doubles(g, "spin", {}, &d.spin, "rad/s");
    h5::write_doubles(g, "pressure", {}, &d.pressure, "Pa");
    h5::write_attribute(g, "status", d.status);
    const hsize_t P = p, B = b, N = n, K = k;
    h5::write_doubles(g, "load_factor", {P}, d.load_factor.data(), "1");
    h5::write_doubles(g, "arc_length", {P}, d.arc_length.data(), "1");
    h5::write_ints(g, "iterations", {P}, d.iterations.data(), "1");
    if (b > 0) {
      h5::write_doubles(g, "body_rotation", {P, B}, d.body_rotation.data(), "rad");
      h5::write_doubles(g, "body_displacement", {P, B, 3}, d.body_displacement.data(), "m");
    }
    if (d.nodes > 0) {
      const hsize_t L = static_cast<hsize_t>(d.nodes);
      h5::write_doubles(g, "node_displacement", {P, L, 3}, d.node_displacement.data(), "m");
      h5::write_doubles(g, "node_load_force", {L, 3}, d.node_load_force.data(), "N");
      h5::write_ints(g, "node_load_node", {L}, d.node_load_node.data(), "1");
    }
    if (!d.probe_node.empty()) {
      const hsize_t W = d.probe_node.size();
      h5::write_doubles(g, "probe_displacement", {P, W, 3}, d.probe_displacement.data(), "m");
      h5::write_ints(g, "probe_node", {W}, d.probe_node.data(), "1");
    }
    if (!d.support_ring.empty()) {
      const hsize_t S = d.support_ring.size();
      h5::write_doubles(g, "support_reaction", {P, S, 3}, d.support_reaction.data(), "N");
      h5::write_ints(g, "support_ring", {S}, d.support_ring.data(), "1");
    }
    if (!d.gravity.isZero(0.0)) h5::write_doubles(g, "gravity", {3}, d.gravity.data(), "m/s^2");
    h5::write_doubles(g, "coordinates", {P, N}, d.q.data(), "m, 1 (r: m; r_x, r_y: 1)");
    h5::write_doubles(g, "lowest_frequency_hz", {P, K}, d.lowest_frequency_hz.data(), "Hz");
    h5::write_doubles(g, "min_membrane_stress", {P}, d.min_membrane_stress.data(), "Pa");
    h5::write_doubles(g, "buckling_ratio", {P}, d.buckling_ratio.data(), "1");
    h5::write_doubles(g, "wrinkle_factor", {}, &d.wrinkle_factor, "1");
    h5::write_doubles(g, "buckling_factor", {}, &d.buckling_factor, "1");
    h5::write_doubles(g, "span_min_membrane_stress", {P}, d.span_min_membrane_stress.data(), "Pa");
    h5::write_doubles(g, "span_wrinkle_factor", {}, &d.span_wrinkle_factor, "1");
    h5::write_doubles(g, "limit_factor", {}, &d.limit_factor, "1");
    h5::write_doubles(g, "modal_limit_factor", {}, &d.modal_limit_factor, "1");
    h5::write_doubles(g, "limit_arc_length", {}, &d.limit_arc_length, "1");
    h5::write_doubles(g, "modal_limit_arc_length", {}, &d.modal_limit_arc_length, "1");
    if (d.reference) h5::write_doubles(g, "reference", {}, &*d.reference, "1");
    if (b > 0) {
      h5::write_doubles(g, "load_torque", {B, 3}, d.load_torque.data(), "N m");
      h5::write_doubles(g, "load_force", {B, 3}, d.load_force.data(), "N");
      h5::write_strings(g, "load_body", d.load_body);
    }
    g.close();
    file.close();
  });
}

}  // namespace spinflate::output
