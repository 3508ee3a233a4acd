// The RunInfo of the writers' unit tests: a scenario text and command line of the test's own,
// version "0.1.0-test", the provenance fields left empty.
#pragma once

#include <string>

#include "core/output/results.hpp"

namespace spinflate::testing {

inline output::RunInfo test_run_info(const std::string& scenario_yaml, const std::string& command) {
  output::RunInfo run;
  run.scenario_yaml = scenario_yaml;
  run.version = "0.1.0-test";
  run.command = command;
  return run;
}

}  // namespace spinflate::testing
