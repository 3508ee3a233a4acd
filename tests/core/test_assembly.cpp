#include <gtest/gtest.h>

#include "core/model/shell_model.hpp"
#include "shell_fixtures.hpp"

namespace sh = spinflate::shell;
namespace ms = spinflate::mesh;
namespace st = spinflate::testing;

// The slot-map assembly into the fixed pattern equals a brute-force dense assembly, and a second
// fill of the same matrix overwrites rather than accumulates.
TEST(Assembly, SlotMapMatchesDenseAssembly) {
  ms::TubeGeometry g;
  g.length = 0.5;
  g.radius = 0.05;
  g.axial = 3;
  g.circumferential = 5;  // odd: the greedy colouring must handle the seam
  const spinflate::model::ShellModel model(ms::mesh_tube(g), st::seed_material(), 3);
  Eigen::VectorXd q = model.reference_coordinates();
  for (int i = 0; i < q.size(); ++i) q(i) += 1e-3 * std::sin(1.7 * i);

  auto K = spinflate::model::make_matrix(model);
  Eigen::VectorXd F;
  spinflate::model::assemble_elastic_force_stiffness(model, q, F, K);
  spinflate::model::assemble_elastic_force_stiffness(model, q, F, K);

  const int n = model.n_coordinates();
  Eigen::MatrixXd Kd = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd Fd = Eigen::VectorXd::Zero(n);
  for (int e = 0; e < model.n_elements(); ++e) {
    sh::ElementVector fe;
    sh::ElementMatrix ke;
    sh::shell_force_stiffness(model.element_reference(e), model.gather(e, q), fe, ke);
    const int* vec = model.pattern().element_vectors(e);
    for (int j = 0; j < 12; ++j) {
      Fd.segment<3>(3 * vec[j]) += fe.segment<3>(3 * j);
      for (int k = 0; k < 12; ++k) Kd.block<3, 3>(3 * vec[j], 3 * vec[k]) += ke.block<3, 3>(3 * j, 3 * k);
    }
  }
  EXPECT_LT((Eigen::MatrixXd(K) - Kd).norm(), 1e-12 * Kd.norm());
  EXPECT_LT((F - Fd).norm(), 1e-12 * Fd.norm());

  Eigen::VectorXd F2;
  spinflate::model::assemble_elastic_force(model, q, F2);
  EXPECT_LT((F2 - Fd).norm(), 1e-12 * Fd.norm());
}

// No two elements of one colour share a 3-vector.
TEST(Assembly, ColoursAreConflictFree) {
  ms::TubeGeometry g;
  g.length = 1.0;
  g.radius = 0.05;
  g.axial = 4;
  g.circumferential = 7;
  const spinflate::model::ShellModel model(ms::mesh_tube(g), st::seed_material(), 2);
  int total = 0;
  for (const auto& colour : model.pattern().colours()) {
    std::vector<int> seen(static_cast<size_t>(3 * model.mesh().n_nodes), 0);
    for (int e : colour) {
      const int* vec = model.pattern().element_vectors(e);
      for (int j = 0; j < 12; ++j) EXPECT_EQ(seen[static_cast<size_t>(vec[j])]++, 0);
    }
    total += static_cast<int>(colour.size());
  }
  EXPECT_EQ(total, model.n_elements());
  EXPECT_LE(model.pattern().colours().size(), 8u);
}
