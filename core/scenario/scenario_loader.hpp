// Reads a scenario YAML file into a validated ScenarioSpec.
//
// Every problem throws ScenarioError with a one-line message that names the file, line and
// column, the key path, the offending value and what is allowed, e.g.
//   free_tube.yaml:7:14: tube.thickness: must be smaller than the radius; got '0.08'; allowed: 0 < thickness < radius (0.05 m)
// docs/scenario_reference.md lists every key.
#pragma once

#include "core/scenario/scenario_error.hpp"
#include "core/scenario/scenario_spec.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace spinflate::scenario {

/// The largest scenario file read (bytes); a larger one is refused before it is parsed.
constexpr std::size_t kMaxScenarioBytes = std::size_t{16} << 20;

/// Loads the file at `path`, applying `overrides` ("key.path=value", in order) first.
ScenarioSpec load_scenario_file(const std::string& path, const std::vector<std::string>& overrides = {});

/// Same, from text; `display_name` stands for the file name in error messages.
ScenarioSpec load_scenario_string(const std::string& yaml_text, const std::string& display_name,
                                  const std::vector<std::string>& overrides = {});

}  // namespace spinflate::scenario
