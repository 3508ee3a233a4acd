#include "core/output/onset_writer.hpp"

#include <stdexcept>
#include <utility>

#include "core/output/atomic_file.hpp"
#include "core/output/h5_arrays.hpp"
#include "core/output/h5_writer.hpp"

namespace spinflate::output {

void write_onset_h5(const std::string& path, const RunInfo& run, const MeshData& mesh, const OnsetData& o) {
  const size_t r = o.ramp_duration.size();
  for (const auto* v : {&o.ramp_rate, &o.run_onset, &o.southwell_imperfection, &o.peak_parameter, &o.peak_deflection})
    if (v->size() != r) throw std::invalid_argument("write_onset_h5: per-run arrays of different lengths");
  if (o.run_file.size() != r || o.run_status.size() != r)
    throw std::invalid_argument("write_onset_h5: per-run names of a different length");
  write_atomically(path, [&](const std::string& partial) {
    h5::File file = h5::File::create(partial);
    write_run_header(file, run, mesh, true);
    h5::Group g = h5::Group::create(file, "onset");
    h5::write_attribute(g, "parameter", o.parameter);
    h5::write_attribute(g, "unit", o.unit);
    h5::write_attribute(g, "criterion", o.criterion);
    h5::write_attribute(g, "critical_from", o.critical_from);
    if (!o.static_file.empty()) h5::write_attribute(g, "static_file", o.static_file);
    const std::string& u = o.unit;  // of the ramped parameter: rad/s, Pa or N
    const std::string rate = u == "rad/s" ? "rad/s^2" : u + "/s";
    h5::write_doubles(g, "dynamic_onset", {}, &o.dynamic_onset, u);
    h5::write_doubles(g, "modal_critical", {}, &o.modal_critical, u);
    h5::write_doubles(g, "modal_critical_seed", {}, &o.modal_critical_seed, u);
    if (o.reference) h5::write_doubles(g, "reference", {}, &*o.reference, u);
    const std::pair<const char*, const std::optional<double>*> on_path[] = {
        {"static_limit", &o.static_limit}, {"static_slack", &o.static_slack},
        {"static_buckling", &o.static_buckling}, {"static_wrinkle", &o.static_wrinkle}};
    for (const auto& [name, value] : on_path)
      if (*value) h5::write_doubles(g, name, {}, &**value, u);
    h5::write_doubles(g, "ramp_from", {}, &o.ramp_from, u);
    h5::write_doubles(g, "ramp_to", {}, &o.ramp_to, u);
    const std::vector<hsize_t> dims{static_cast<hsize_t>(r)};
    h5::write_doubles(g, "ramp_duration", dims, o.ramp_duration.data(), "s");
    h5::write_doubles(g, "ramp_rate", dims, o.ramp_rate.data(), rate);
    h5::write_doubles(g, "run_onset", dims, o.run_onset.data(), u);
    h5::write_doubles(g, "southwell_imperfection", dims, o.southwell_imperfection.data(), "m");
    h5::write_doubles(g, "peak_parameter", dims, o.peak_parameter.data(), u);
    h5::write_doubles(g, "peak_deflection", dims, o.peak_deflection.data(), "m");
    h5::write_doubles(g, "peak_quasi_static", {}, &o.peak_quasi_static, u);
    h5::write_strings(g, "run_file", o.run_file);
    h5::write_strings(g, "run_status", o.run_status);
    g.close();
    file.close();
  });
}

}  // namespace spinflate::output
