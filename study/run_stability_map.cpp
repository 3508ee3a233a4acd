#include "study/run_stability_map.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "core/scenario/scenario_loader.hpp"
#include "study/build_model.hpp"
#include "study/output_paths.hpp"
#include "study/run_onset.hpp"
#include "study/run_transient.hpp"
#include "study/vis_surface.hpp"

namespace spinflate::study {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Parameter = scenario::OnsetAnalysisSpec::Parameter;

std::string value_text(double x, const char* unit) {
  if (!std::isfinite(x)) return "-";
  std::ostringstream s;
  s << std::setprecision(5) << x << " " << unit;
  return s.str();
}

// The SI unit of a structure key, from its last name (what docs/scenario_reference.md gives
// it); "SI" where the name does not say.
std::string key_unit(const std::string& key) {
  const std::string last = key.substr(key.rfind('.') + 1);
  if (last == "thickness" || last == "length" || last == "radius" || last == "amplitude") return "m";
  if (last == "youngs_modulus") return "Pa";
  if (last == "density") return "kg/m^3";
  if (last == "mass") return "kg";
  if (last == "poisson_ratio") return "1";
  return "SI";
}

MapPoint not_reached() {
  MapPoint p;
  p.dynamic_onset = p.modal_critical = p.modal_critical_seed = p.peak_quasi_static = kNaN;
  p.status = "interrupted";
  return p;
}

}  // namespace

std::vector<MapPoint> run_points_on_threads(size_t n, int threads, const MapPointFunction& point) {
  std::vector<MapPoint> points(n, not_reached());
  const size_t hw = std::max(1u, std::thread::hardware_concurrency());
  const size_t workers = std::max<size_t>(1, std::min(n, threads > 0 ? static_cast<size_t>(threads) : hw));
  std::atomic<size_t> next{0};
  std::atomic<bool> stopped{false};
  auto worker = [&]() {
#if defined(_OPENMP)
    const int saved = omp_get_max_threads();
    if (workers > 1) omp_set_num_threads(1);
#endif
    for (size_t j = next++; j < n && !stopped; j = next++) {
      points[j] = point(j);
      if (points[j].status == "interrupted") stopped = true;  // the rest are not begun
    }
#if defined(_OPENMP)
    omp_set_num_threads(saved);  // the calling thread is a worker too
#endif
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < workers; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return points;
}

scenario::OnsetAnalysisSpec map_point_spec(const scenario::StabilityMapSpec& map, size_t j) {
  scenario::OnsetAnalysisSpec o = map.onset;
  const double held = map.held.at(j);
  scenario::ProfileSpec constant;
  constant.from = constant.to = held;
  if (!map.held_key.empty()) {
    // A structure key: the point's model carries the value (map_point_scenario); spin and
    // pressure stay as the transient's keys say.
  } else if (o.parameter != Parameter::Pressure) {  // a spin, thrust or load ramp at each held pressure
    o.transient.pressure = constant;
  } else {
    o.transient.spin = constant;
    o.transient.frame = scenario::TransientAnalysisSpec::Frame::Rotating;
  }
  o.transient.initial = scenario::TransientAnalysisSpec::Initial::Equilibrium;
  if (!map.references.empty()) o.reference = map.references.at(j);
  return o;
}

scenario::ScenarioSpec map_point_scenario(const scenario::ScenarioSpec& spec, const scenario::StabilityMapSpec& map,
                                          size_t j) {
  std::ostringstream set;
  set.precision(17);
  set << map.held_key << "=" << map.held.at(j);
  return scenario::load_scenario_string(spec.effective_yaml, spec.source_path, {set.str()});
}

std::string map_point_path(const std::string& h5_path, size_t j) {
  return replace_extension(h5_path, ".point" + std::to_string(j + 1) + ".h5");
}

output::StabilityMapData run_stability_map(const scenario::ScenarioSpec& spec, const scenario::StabilityMapSpec& map,
                                           const model::SystemModel& sys, const output::RunInfo& info,
                                           const output::MeshData& mesh, const std::string& h5_path, bool xdmf,
                                           std::ostream& out, const std::atomic<int>* interrupt,
                                           const MapPointRunner& runner, bool writer) {
  const bool held_pressure = map.onset.parameter != Parameter::Pressure;
  // Thrust and load: critical points from static paths.
  const bool from_static = map.onset.parameter == Parameter::Thrust || map.onset.parameter == Parameter::Load;
  output::StabilityMapData d;
  d.parameter = onset_parameter_name(map.onset.parameter);
  d.unit = onset_parameter_unit(map.onset.parameter);
  d.held = !map.held_key.empty() ? map.held_key : held_pressure ? "pressure" : "spin";
  d.held_unit = !map.held_key.empty() ? key_unit(map.held_key) : held_pressure ? "Pa" : "rad/s";
  // A structure key: each point is its own model, rebuilt from the scenario with the key set.
  // The first and last are built here, before any point runs, so that a key the scenario does
  // not have (or a value it refuses) stops the map at once with the loader's message.
  std::vector<std::optional<scenario::ScenarioSpec>> point_specs(map.held.size());
  if (!map.held_key.empty()) {
    point_specs.front() = map_point_scenario(spec, map, 0);
    point_specs.back() = map_point_scenario(spec, map, map.held.size() - 1);
  }
  d.criterion = onset_criterion_name(map.onset.criterion);
  if (from_static) d.critical_from = "static load path";
  d.held_value = map.held;
  d.reference = map.references;
  const size_t n = map.held.size();
  std::mutex out_mutex;
  if (writer)
    out << "stability map: " << n << " onset studies of " << d.parameter << " at " << d.held << " = "
        << value_text(map.held.front(), d.held_unit.c_str()) << " ... " << value_text(map.held.back(), d.held_unit.c_str())
        << "; each point's output in its .log beside " << map_point_path(h5_path, 0) << "\n" << std::flush;

  const MapPointFunction point = [&](size_t j) {
    const auto t0 = std::chrono::steady_clock::now();
    MapPoint p = not_reached();
    p.file = map_point_path(h5_path, j);
    if (interrupt && interrupt->load() != 0) return p;
    {
      std::lock_guard<std::mutex> lock(out_mutex);
      out << "stability map: point " << j + 1 << " of " << n << " (" << d.held << " "
          << value_text(map.held[j], d.held_unit.c_str()) << ") started\n" << std::flush;
    }
    std::ofstream log(replace_extension(p.file, ".log"));
    try {
      output::OnsetData o;
      if (map.held_key.empty()) {
        o = run_onset_analysis(spec, map_point_spec(map, j), sys, info, mesh, p.file, xdmf, log, log, interrupt);
      } else {
        const scenario::ScenarioSpec ps = point_specs[j] ? *point_specs[j] : map_point_scenario(spec, map, j);
        const model::SystemModel psys = build_system(ps);
        const output::MeshData pmesh = mesh_data(psys, ps.output.vis_subdivision);
        log << "stability map point " << j + 1 << ": " << map.held_key << " = " << map.held[j] << " (model rebuilt)\n";
        o = run_onset_analysis(ps, map_point_spec(map, j), psys, info, pmesh, p.file, xdmf, log, log, interrupt);
      }
      p.dynamic_onset = o.dynamic_onset;
      p.modal_critical = o.modal_critical;
      p.modal_critical_seed = o.modal_critical_seed;
      p.peak_quasi_static = o.peak_quasi_static;
      p.status = "complete";
    } catch (const Interrupted& e) {
      log << "interrupted: " << e.what() << "\n";
      p.status = "interrupted";
    } catch (const std::exception& e) {
      log << "failed: " << e.what() << "\n";
      p.status = std::string("failed: ") + e.what();  // the other points go on
    }
    p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::lock_guard<std::mutex> lock(out_mutex);
    out << "stability map: point " << j + 1 << " of " << n << " (" << d.held << " "
        << value_text(map.held[j], d.held_unit.c_str()) << ") " << p.status << " in " << std::fixed
        << std::setprecision(1) << p.seconds << " s" << std::defaultfloat << ": onset "
        << value_text(p.dynamic_onset, d.unit.c_str()) << (from_static ? ", static " : ", modal ")
        << value_text(p.modal_critical, d.unit.c_str())
        << "\n" << std::flush;
    return p;
  };
  const std::vector<MapPoint> points = runner ? runner(n, map.threads, point) : run_points_on_threads(n, map.threads, point);

  bool interrupted = false;
  for (const MapPoint& p : points) {
    d.dynamic_onset.push_back(p.dynamic_onset);
    d.modal_critical.push_back(p.modal_critical);
    d.modal_critical_seed.push_back(p.modal_critical_seed);
    d.peak_quasi_static.push_back(p.peak_quasi_static);
    d.seconds.push_back(p.seconds);
    d.point_file.push_back(p.file);
    d.point_status.push_back(p.status);
    interrupted = interrupted || p.status == "interrupted";
  }
  if (!writer) return d;
  out << "stability map (" << d.parameter << " onset over " << d.held << ", criterion " << d.criterion << "):\n";
  out << "  " << std::setw(14) << d.held + " (" + d.held_unit + ")" << std::setw(16) << "dynamic" << std::setw(16)
      << (from_static ? "static" : "modal") << std::setw(16) << (from_static ? "" : "modal (seed)") << std::setw(9) << "ratio";
  if (!d.reference.empty()) out << std::setw(16) << "reference" << std::setw(9) << "ratio";
  out << "\n";
  for (size_t j = 0; j < n; ++j) {
    auto ratio = [](double a, double b) {
      std::ostringstream s;
      if (std::isfinite(a) && std::isfinite(b) && b != 0.0) s << std::fixed << std::setprecision(4) << a / b;
      else s << "-";
      return s.str();
    };
    out << "  " << std::setw(14) << std::setprecision(6) << d.held_value[j] << std::setw(16)
        << value_text(d.dynamic_onset[j], d.unit.c_str()) << std::setw(16)
        << value_text(d.modal_critical[j], d.unit.c_str()) << std::setw(16)
        << value_text(d.modal_critical_seed[j], d.unit.c_str()) << std::setw(9)
        << ratio(d.dynamic_onset[j], d.modal_critical[j]);
    if (!d.reference.empty())
      out << std::setw(16) << value_text(d.reference[j], d.unit.c_str()) << std::setw(9)
          << ratio(d.dynamic_onset[j], d.reference[j]);
    if (d.point_status[j] != "complete") out << "  (" << d.point_status[j] << ")";
    out << "\n";
  }
  output::write_stability_map_h5(h5_path, info, mesh, d);
  if (interrupted && interrupt && interrupt->load() != 0)
    throw Interrupted("the stability map was interrupted; the finished points are in " + h5_path, interrupt->load(),
                      0.0);
  return d;
}

}  // namespace spinflate::study
