// libFuzzer target for the scenario loader and the --set overrides (issue #13): whatever the bytes,
// load_scenario_string either returns a validated scenario or throws ScenarioError — never another
// exception, a crash, a hang or a sanitizer report. Input: YAML text, optionally followed by a NUL
// byte and override lines ("key.path=value", one per line).
//   cmake --preset fuzz && cmake --build --preset fuzz
//   build/fuzz/tests/fuzz/fuzz_scenario -max_total_time=60 CORPUS_DIR scenarios/   (seeded with the shipped scenarios)
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "core/scenario/scenario_error.hpp"
#include "core/scenario/scenario_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t nul = input.find('\0');
  const std::string yaml = input.substr(0, nul);
  std::vector<std::string> overrides;
  if (nul != std::string::npos) {
    std::istringstream lines(input.substr(nul + 1));
    for (std::string line; std::getline(lines, line);)
      if (!line.empty()) overrides.push_back(line);
  }
  try {
    (void)spinflate::scenario::load_scenario_string(yaml, "fuzz.yaml", overrides);
  } catch (const spinflate::scenario::ScenarioError&) {
    // the contract: bad input is a ScenarioError naming what is wrong
  }
  return 0;
}
