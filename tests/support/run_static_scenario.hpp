// Runs a scenario whose analysis is `type: static` and returns its path (output::StaticData),
// writing the result file to a temporary path that is removed; and the loader's refusal text of
// a scenario (empty when it loads). For the tests of static scenes (shell benchmarks, supports).
#pragma once

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "core/scenario/scenario_loader.hpp"
#include "study/run_scenario.hpp"

namespace spinflate::testing {

inline output::StaticData run_static_spec(const scenario::ScenarioSpec& spec) {
  study::RunOptions ro;
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("spinflate_static_" + spec.name + "_" + std::to_string(::getpid()) + ".h5");
  ro.output_path = file.string();
  std::ostringstream out, log;
  const auto summary = study::run_scenario(spec, ro, out, log);
  std::filesystem::remove(file);
  if (!summary.statics) throw std::runtime_error("the scenario ran no static analysis");
  return *summary.statics;
}

inline output::StaticData run_static_yaml(const std::string& yaml, const std::string& name = "static.yaml") {
  return run_static_spec(scenario::load_scenario_string(yaml, name));
}

/// The loader's message for `yaml`, or "" when it loads.
inline std::string refusal_of(const std::string& yaml, const std::string& name = "scenario.yaml") {
  try {
    scenario::load_scenario_string(yaml, name);
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace spinflate::testing
