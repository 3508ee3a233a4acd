// Seed Table 2 (free-free tube, ANCF): 4.909 / 13.337 Hz for the two bending pairs from 80
// elements on. The seed's element counts fit 4 or 8 elements around, not 6; we check those
// meshes and 6-around ones. Mode 5 (n = 2 ovalization) is reported, not asserted against the
// seed: it converges slowly and from above with the circumferential mesh (docs/validation.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/model/shell_model.hpp"
#include "modal/free_vibration.hpp"

namespace ms = spinflate::mesh;
namespace md = spinflate::modal;

namespace {
struct Mesh {
  int axial, circ, order;
};
class SeedTable2 : public ::testing::TestWithParam<Mesh> {};

TEST_P(SeedTable2, BendingPairsWithinHalfPercent) {
  const auto [na, nc, order] = GetParam();
  ms::TubeGeometry g;
  g.length = 3.0;
  g.radius = 0.05;
  g.axial = na;
  g.circumferential = nc;
  const spinflate::model::ShellModel model(ms::mesh_tube(g), {2e8, 0.3, 1600, 1e-3}, order);
  auto K = spinflate::model::make_matrix(model), M = spinflate::model::make_matrix(model);
  Eigen::VectorXd F;
  spinflate::model::assemble_mass(model, M);
  spinflate::model::assemble_elastic_force_stiffness(model, model.reference_coordinates(), F, K);
  md::FreeVibrationOptions opt;
  opt.modes = 5;
  const Eigen::VectorXd f = md::free_vibration(K, M, opt).frequency_hz();
  const double seed[4] = {4.909, 4.909, 13.337, 13.337};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(f(i) / seed[i], 1.0, 5e-3) << "mode " << i + 1 << ": " << f(i) << " Hz";
  std::printf("[table2] %3dx%-2d (%3d elements, %dx%d Gauss): %.4f %.4f %.4f %.4f %.3f Hz\n", na, nc, na * nc, order, order, f(0), f(1),
              f(2), f(3), f(4));
  RecordProperty("mode5_hz", std::to_string(f(4)));
}

INSTANTIATE_TEST_SUITE_P(Meshes, SeedTable2,
                         ::testing::Values(Mesh{20, 4, 3}, Mesh{30, 4, 3}, Mesh{60, 4, 3}, Mesh{80, 4, 3}, Mesh{120, 4, 3},
                                           Mesh{10, 8, 3}, Mesh{15, 8, 3}, Mesh{30, 8, 3}, Mesh{40, 8, 3}, Mesh{60, 8, 3},
                                           Mesh{20, 6, 3}, Mesh{40, 6, 3}, Mesh{60, 6, 3}, Mesh{80, 6, 3},
                                           Mesh{20, 4, 4}, Mesh{120, 4, 4}, Mesh{10, 8, 4}, Mesh{60, 8, 4},
                                           Mesh{20, 6, 4}, Mesh{60, 6, 4}),
                         [](const ::testing::TestParamInfo<Mesh>& i) {
                           return std::to_string(i.param.axial) + "x" + std::to_string(i.param.circ) + "_q" + std::to_string(i.param.order);
                         });
}  // namespace
