// Golden tests: every shipped scenario, rerun through the library (study::run_scenario), computes
// what it computed at the commit its reference was written at (tests/golden/*.golden, made by
// tests/golden/make_references.sh). They show that a change meant to leave results alone does,
// at tolerances that come from the solvers, not from the code's own round-off on one CPU:
//  - modal frequencies 1e-9 of the largest: the eigensolvers converge to ~1e-12, assembly
//    round-off moves an eigenvalue by ~1e-14 relative;
//  - sweep tracks and events 1e-6: each point's equilibrium stops at a Newton residual of 1e-9
//    (relative), which a reordered sum turns into frequency changes of ~1e-8 (measured when the
//    residual was first recomposed, #10);
//  - transients at about 8x what a 10 % change of atol moves them by (make_references.sh gives
//    the measurements): an adaptive integration is reproducible only to its integration error
//    once one step decision flips, so its references are energies, spin and displacement at
//    1e-3 to 2e-3 of their largest value (the inflation's final displacement, where both runs
//    settle on the equilibrium, at 1e-6); a physics defect moves them by percent.
// A result that changes on purpose comes with new references and says why in its commit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/scenario/scenario_loader.hpp"
#include "study/run_scenario.hpp"
#include "support/h5_read.hpp"

namespace {

namespace fs = std::filesystem;

struct Entry {
  bool numeric = true;
  std::string path, selection;
  double rtol = 0.0;
  std::vector<double> numbers;
  std::vector<std::string> strings;
};

struct Golden {
  std::string scenario;
  std::vector<std::string> overrides;
  std::vector<Entry> entries;
};

Golden read_golden(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file);
  Golden g;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string kind;
    words >> kind;
    if (kind == "scenario") {
      words >> g.scenario;
    } else if (kind == "set") {
      std::string s;
      words >> s;
      g.overrides.push_back(s);
    } else if (kind == "numbers" || kind == "strings") {
      Entry e;
      e.numeric = kind == "numbers";
      size_t count = 0;
      words >> e.path >> e.selection;
      if (e.numeric) words >> e.rtol;
      words >> count;
      if (!words) throw std::runtime_error(file + ": bad header line '" + line + "'");
      for (size_t i = 0; i < count; ++i) {
        if (!std::getline(in, line)) throw std::runtime_error(file + ": " + e.path + " is cut short");
        if (e.numeric) e.numbers.push_back(std::stod(line));
        else e.strings.push_back(line);
      }
      g.entries.push_back(std::move(e));
    } else {
      throw std::runtime_error(file + ": unknown line '" + line + "'");
    }
  }
  if (g.scenario.empty() || g.entries.empty()) throw std::runtime_error(file + ": no scenario or no datasets");
  return g;
}

// The rows a selection takes (golden_reference.py): all, the last row, or last less first.
std::vector<double> select(const spinflate::testing::Doubles& d, const std::string& selection) {
  if (selection == "all") return d.values;
  if (d.dims.empty() || d.dims[0] == 0) return {};
  const size_t row = d.values.size() / d.dims[0];
  std::vector<double> last(d.values.end() - static_cast<long>(row), d.values.end());
  if (selection == "change")
    for (size_t i = 0; i < row; ++i) last[i] -= d.values[i];
  return last;
}

std::vector<std::string> select(const spinflate::testing::Strings& d, const std::string& selection) {
  if (selection == "all" || d.dims.empty() || d.dims[0] == 0) return d.values;
  const size_t row = d.values.size() / d.dims[0];
  return {d.values.end() - static_cast<long>(row), d.values.end()};
}

class GoldenTest : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenTest, ScenarioComputesWhatItsReferenceHolds) {
  const Golden g = read_golden(SPINFLATE_SOURCE_DIR "/tests/golden/" + GetParam() + ".golden");
  const fs::path dir = fs::temp_directory_path() / ("spinflate_golden_" + GetParam() + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  spinflate::study::RunOptions options;
  options.output_path = (dir / "result.h5").string();
  std::ostringstream out, log;
  spinflate::study::run_scenario(
      spinflate::scenario::load_scenario_file(SPINFLATE_SOURCE_DIR "/" + g.scenario, g.overrides), options, out, log);
  const hid_t file = H5Fopen(options.output_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  for (const Entry& e : g.entries) {
    if (!e.numeric) {
      EXPECT_EQ(select(spinflate::testing::read_strings(file, e.path), e.selection), e.strings) << e.path;
      continue;
    }
    const std::vector<double> now = select(spinflate::testing::read_doubles(file, e.path), e.selection);
    ASSERT_EQ(now.size(), e.numbers.size()) << e.path;
    double scale = 0.0, worst = 0.0;
    size_t at = 0;
    for (size_t i = 0; i < now.size(); ++i) {
      scale = std::max({scale, std::abs(now[i]), std::abs(e.numbers[i])});
      if (std::abs(now[i] - e.numbers[i]) > worst) {
        worst = std::abs(now[i] - e.numbers[i]);
        at = i;
      }
    }
    EXPECT_LE(worst, e.rtol * scale) << e.path << " (" << e.selection << "): entry " << at << " is " << now[at]
                                     << ", the reference " << e.numbers[at] << "; relative to the dataset's largest "
                                     << worst / scale << " > " << e.rtol;
  }
  H5Fclose(file);
  fs::remove_all(dir);
}

#ifndef SPINFLATE_GOLDEN_VALIDATION
INSTANTIATE_TEST_SUITE_P(Modal, GoldenTest, ::testing::Values("free_tube", "coupled_tube"),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });
#else
INSTANTIATE_TEST_SUITE_P(SweepsAndTransients, GoldenTest,
                         ::testing::Values("spin_sweep", "pressure_sweep", "inflation", "overpressure", "spinup"),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });
#endif

}  // namespace
