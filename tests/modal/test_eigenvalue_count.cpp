// Sylvester's count of the free tube's eigenvalues (modal/free_vibration.hpp, "Nothing missed"):
// the negative pivots of LDLᵀ(K − τM) are the eigenvalues below τ, checked here against the dense
// generalized eigensolver's on a small tube at τ between each pair of distinct eigenvalues, and the
// Krylov solve's own check (counted = returned below τ, nothing missed) with its frequencies equal
// to the dense ones, degenerate pairs included.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/model/shell_model.hpp"
#include "modal/free_vibration.hpp"

namespace {

namespace ms = spinflate::mesh;
namespace md = spinflate::modal;

struct Pencil {
  md::SparseMatrix K, M;
};

Pencil tube_pencil(int axial, int circumferential) {
  ms::TubeGeometry g;
  g.length = 3.0;
  g.radius = 0.05;
  g.axial = axial;
  g.circumferential = circumferential;
  const spinflate::model::ShellModel model(ms::mesh_tube(g), {2e8, 0.3, 1600.0, 1e-3}, 3);
  Pencil p{spinflate::model::make_matrix(model), spinflate::model::make_matrix(model)};
  Eigen::VectorXd F;
  spinflate::model::assemble_mass(model, p.M);
  spinflate::model::assemble_elastic_force_stiffness(model, model.reference_coordinates(), F, p.K);
  return p;
}

TEST(EigenvalueCount, NegativePivotsCountTheEigenvaluesBelowTheShift) {
  const Pencil p = tube_pencil(4, 4);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(p.K), Eigen::MatrixXd(p.M));
  ASSERT_EQ(es.info(), Eigen::Success);
  const Eigen::VectorXd lambda = es.eigenvalues();
  int checked = 0;
  for (Eigen::Index i = 6; i + 1 < std::min<Eigen::Index>(lambda.size(), 60); ++i) {
    // Midway between two eigenvalues that differ by more than round-off (skip degenerate pairs).
    if (lambda(i + 1) - lambda(i) < 1e-6 * lambda(i + 1)) continue;
    const double tau = 0.5 * (lambda(i) + lambda(i + 1));
    EXPECT_EQ(md::eigenvalues_below(p.K, p.M, tau), i + 1) << "tau = " << tau;
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(EigenvalueCount, TheKrylovSolveChecksItsOwnCountAndMissesNothing) {
  const Pencil p = tube_pencil(12, 6);
  md::FreeVibrationOptions o;
  o.modes = 24;  // bending, torsion and ring pairs, most of them degenerate
  const md::FreeVibrationResult k = md::free_vibration(p.K, p.M, o);
  EXPECT_GE(k.counted_below, 20);
  EXPECT_EQ(k.counted_below, k.returned_below);
  EXPECT_EQ(k.missed, 0);
  o.solver = md::FreeVibrationOptions::Solver::Dense;
  const md::FreeVibrationResult d = md::free_vibration(p.K, p.M, o);
  ASSERT_EQ(k.omega2.size(), d.omega2.size());
  for (Eigen::Index i = 0; i < d.omega2.size(); ++i) EXPECT_NEAR(k.omega2(i), d.omega2(i), 1e-8 * d.omega2(i)) << i;
  // Off: no count; On: counted whatever the size.
  md::FreeVibrationOptions off;
  off.modes = 4;
  off.count_check = md::FreeVibrationOptions::CountCheck::Off;
  EXPECT_EQ(md::free_vibration(p.K, p.M, off).counted_below, -1);
}

}  // namespace
