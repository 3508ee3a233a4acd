// Seed Table 3 (§2.2): the first ten frequencies of hub + tube + sub-satellite, hub revolute
// about Z, no load. docs/theory/model_facts.md §1–3: uniform-solid satellites, pinned end rings, wall 1.0 mm.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>
#include <sstream>

#include "core/scenario/scenario_loader.hpp"
#include "study/run_scenario.hpp"

TEST(SeedTable3, FirstTenFrequenciesWithinThreePercent) {
  const auto spec = spinflate::scenario::load_scenario_file(std::string(SPINFLATE_SOURCE_DIR) + "/scenarios/coupled_tube.yaml",
                                                            {"output={file: /tmp/spinflate_table3.h5, xdmf: false, vis_subdivision: 1}"});
  std::ostringstream out, log;
  const auto s = spinflate::study::run_scenario(spec, {}, out, log);
  std::printf("%s", out.str().c_str());
  const double seed[10] = {0.183, 1.136, 1.904, 2.646, 3.276, 7.233, 7.546, 9.805, 14.607, 14.847};  // ANCF-NCF column
  ASSERT_EQ(s.modal.frequency_hz.size(), 10);
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(s.modal.frequency_hz(i) / seed[i], 1.0, 0.03) << "mode " << i + 1;
  // The free rotation about Z is the one rigid mode, reported apart.
  EXPECT_EQ(s.modal.rigid_frequency_hz.size(), 1);
  // Seed §2.2: the first five are bending of the tube and torsion–breathing of tube and sub-satellite.
  const std::set<std::string> first_five{"in_plane_bending", "out_of_plane_bending", "torsion_breathing"};
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(first_five.count(s.modal.label[static_cast<size_t>(i)])) << s.modal.label[static_cast<size_t>(i)];
  EXPECT_EQ(s.modal.label[2], "torsion_breathing");
  EXPECT_EQ(s.modal.label[0], "out_of_plane_bending");
  EXPECT_EQ(s.modal.label[1], "in_plane_bending");
  std::remove("/tmp/spinflate_table3.h5");
}
