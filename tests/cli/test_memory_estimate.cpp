// The memory estimate that refuses, at load time, a scenario the machine cannot hold
// (study/memory_estimate.hpp). Its parts are checked against their closed forms, the shipped
// scenarios against a small machine, and the refusal message against the contract.
#include "study/memory_estimate.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/scenario/scenario_error.hpp"
#include "core/scenario/scenario_loader.hpp"

namespace spinflate::study {
namespace {

namespace fs = std::filesystem;
const std::string kSource = SPINFLATE_SOURCE_DIR;

// Restores SPINFLATE_MEMORY_BYTES as it was.
class BudgetVariable {
 public:
  explicit BudgetVariable(const char* value) {
    if (const char* old = std::getenv("SPINFLATE_MEMORY_BYTES")) saved_ = old, had_ = true;
    if (value) ::setenv("SPINFLATE_MEMORY_BYTES", value, 1);
    else ::unsetenv("SPINFLATE_MEMORY_BYTES");
  }
  ~BudgetVariable() {
    if (had_) ::setenv("SPINFLATE_MEMORY_BYTES", saved_.c_str(), 1);
    else ::unsetenv("SPINFLATE_MEMORY_BYTES");
  }

 private:
  std::string saved_;
  bool had_ = false;
};

// Every shipped scenario fits a small machine: 8 GB, a laptop's.
TEST(MemoryEstimate, ShippedScenariosFitEightGigabytes) {
  int checked = 0;
  for (const char* dir : {"/scenarios", "/scenarios/onset"}) {
    for (const auto& e : fs::directory_iterator(kSource + dir)) {
      if (e.path().extension() != ".yaml") continue;
      const scenario::ScenarioSpec spec = scenario::load_scenario_file(e.path().string());
      const MemoryEstimate m = estimate_memory(spec);
      EXPECT_GT(m.total(), 0.0) << e.path();
      EXPECT_LT(m.total(), 8e9) << e.path() << ": " << m.total() / 1e9 << " GB, dominated by " << m.dominant_key;
      std::printf("%-28s estimate %8.1f MB (model %.1f, factorization %.1f, eigensolver %.1f, results %.1f)\n",
                  e.path().filename().c_str(), m.total() / 1e6, m.model / 1e6, m.factorization / 1e6, m.eigen / 1e6,
                  m.results / 1e6);
      ++checked;
    }
  }
  EXPECT_GE(checked, 10);
  // The cases whose peak resident size docs/performance.md ("Memory") lists beside the estimate.
  const std::vector<std::pair<std::string, std::vector<std::string>>> calibration = {
      {"free_tube.yaml", {"tube.mesh={axial: 60, circumferential: 24}"}},
      {"free_tube.yaml", {"tube.mesh={axial: 240, circumferential: 24}"}},
      {"free_tube.yaml", {"tube.mesh={axial: 20, circumferential: 8}", "analyses.0.solver=dense"}},
      {"coupled_tube.yaml", {"tube.mesh={axial: 20, circumferential: 8}", "analyses.0.solver=dense"}},
      {"inflation.yaml", {"analyses.0.duration=1"}},
  };
  for (const auto& [file, overrides] : calibration) {
    const MemoryEstimate m = estimate_memory(scenario::load_scenario_file(kSource + "/scenarios/" + file, overrides));
    EXPECT_LT(m.total(), 8e9) << file;
    std::string label = file;
    for (const auto& o : overrides) label += " " + o;
    std::printf("%-28s estimate %8.1f MB\n", label.c_str(), m.total() / 1e6);
  }
}

// A structure's dense eigensolver holds about twelve (2n)² arrays of doubles: for the coupled
// tube at 60×24, n = 9 · 61 · 24 + 2 · 12 = 13 200, that is 12 · 26 400² · 8 B = 66.9 GB, the rest
// being small beside it.
TEST(MemoryEstimate, DenseSolverOnAFineMeshIsTheDenseMatrices) {
  const std::vector<std::string> fine{"tube.mesh={axial: 60, circumferential: 24}"};
  std::vector<std::string> dense = fine;
  dense.push_back("analyses.0.solver=dense");
  const scenario::ScenarioSpec spec = scenario::load_scenario_file(kSource + "/scenarios/coupled_tube.yaml", dense);
  ASSERT_EQ(spec.bodies.size(), 2u);
  const MemoryEstimate m = estimate_memory(spec);
  const double n = 9.0 * 61 * 24 + 24;
  EXPECT_DOUBLE_EQ(m.eigen, 12.0 * (2 * n) * (2 * n) * 8.0);
  EXPECT_EQ(m.dominant_key, "analyses[0]");
  EXPECT_LT(m.total() - m.eigen, 0.05 * m.eigen);
  // The Krylov solver on the same mesh needs a small fraction of it.
  const scenario::ScenarioSpec krylov = scenario::load_scenario_file(kSource + "/scenarios/coupled_tube.yaml", fine);
  EXPECT_LT(estimate_memory(krylov).total(), 0.1 * m.total());
}

TEST(MemoryEstimate, BudgetIsTheVariableOrThePhysicalMemory) {
  {
    const BudgetVariable v("2.5e9");
    EXPECT_EQ(memory_budget_bytes(), 2.5e9);
  }
  for (const char* bad : {"", "lots", "-1", "0", "1e9x"}) {
    const BudgetVariable v(bad);
    const double physical = memory_budget_bytes();
    EXPECT_GT(physical, 1e8) << "'" << bad << "' should fall back to the physical memory";
  }
}

TEST(MemoryEstimate, TooLargeIsAnInputErrorWithTheEstimate) {
  const scenario::ScenarioSpec spec = scenario::load_scenario_file(
      kSource + "/scenarios/coupled_tube.yaml",
      {"tube.mesh={axial: 60, circumferential: 24}", "analyses.0.solver=dense"});
  {
    const BudgetVariable v(nullptr);
    if (memory_budget_bytes() > 80e9) GTEST_SKIP() << "this machine holds the case";
    try {
      check_memory(spec);
      FAIL() << "not refused";
    } catch (const scenario::ScenarioError& e) {
      EXPECT_EQ(e.key_path(), "analyses[0]");
      EXPECT_NE(e.problem().find("the scenario needs about 67."), std::string::npos) << e.what();
      EXPECT_NE(e.problem().find("eigensolver 66.9"), std::string::npos) << e.what();
      EXPECT_NE(e.problem().find("and this machine has "), std::string::npos) << e.what();
    }
  }
  const BudgetVariable big("1e11");
  EXPECT_NO_THROW(check_memory(spec));
}

}  // namespace
}  // namespace spinflate::study
