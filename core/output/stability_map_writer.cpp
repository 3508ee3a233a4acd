#include "core/output/stability_map_writer.hpp"

#include <stdexcept>

#include "core/output/atomic_file.hpp"
#include "core/output/h5_arrays.hpp"
#include "core/output/h5_writer.hpp"

namespace spinflate::output {

void write_stability_map_h5(const std::string& path, const RunInfo& run, const MeshData& mesh,
                            const StabilityMapData& m) {
  const size_t n = m.held_value.size();
  for (const auto* v : {&m.dynamic_onset, &m.modal_critical, &m.modal_critical_seed, &m.peak_quasi_static, &m.seconds})
    if (v->size() != n) throw std::invalid_argument("write_stability_map_h5: per-point arrays of different lengths");
  if (!m.reference.empty() && m.reference.size() != n)
    throw std::invalid_argument("write_stability_map_h5: references of a different length");
  if (m.point_file.size() != n || m.point_status.size() != n)
    throw std::invalid_argument("write_stability_map_h5: per-point names of a different length");
  write_atomically(path, [&](const std::string& partial) {
    h5::File file = h5::File::create(partial);
    write_run_header(file, run, mesh, true);
    h5::Group g = h5::Group::create(file, "stability_map");
    h5::write_attribute(g, "parameter", m.parameter);
    h5::write_attribute(g, "unit", m.unit);
    h5::write_attribute(g, "held", m.held);
    h5::write_attribute(g, "held_unit", m.held_unit);
    h5::write_attribute(g, "criterion", m.criterion);
    h5::write_attribute(g, "critical_from", m.critical_from);
    const std::vector<hsize_t> dims{static_cast<hsize_t>(n)};
    h5::write_doubles(g, "held_value", dims, m.held_value.data(), m.held_unit);
    h5::write_doubles(g, "dynamic_onset", dims, m.dynamic_onset.data(), m.unit);
    h5::write_doubles(g, "modal_critical", dims, m.modal_critical.data(), m.unit);
    h5::write_doubles(g, "modal_critical_seed", dims, m.modal_critical_seed.data(), m.unit);
    h5::write_doubles(g, "peak_quasi_static", dims, m.peak_quasi_static.data(), m.unit);
    if (!m.reference.empty()) h5::write_doubles(g, "reference", dims, m.reference.data(), m.unit);
    h5::write_doubles(g, "seconds", dims, m.seconds.data(), "s");
    h5::write_strings(g, "point_file", m.point_file);
    h5::write_strings(g, "point_status", m.point_status);
    g.close();
    file.close();
  });
}

}  // namespace spinflate::output
