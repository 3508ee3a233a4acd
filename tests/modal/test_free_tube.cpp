// The free-free tube of seed §2.1 against closed-form theory and against itself (solvers).
#include <gtest/gtest.h>

#include <optional>

#include <cmath>
#include <cstdio>

#include "closed_form.hpp"
#include "core/model/shell_model.hpp"
#include "modal/free_vibration.hpp"
#include "modal/tube_mode_labels.hpp"

namespace ms = spinflate::mesh;
namespace md = spinflate::modal;
using spinflate::model::ShellModel;

namespace {
constexpr double kL = 3.0, kR = 0.05, kC = 1e-3, kE = 2e8, kNu = 0.3, kRho = 1600;  // seed §1.1, docs/theory/model_facts.md §1
const double kTwoPi = 2 * std::acos(-1.0);

struct Solved {
  md::FreeVibrationResult result;
  ms::ShellMesh mesh;
};

Solved solve(int axial, int circ, int order, int modes, md::FreeVibrationOptions::Solver solver = md::FreeVibrationOptions::Solver::Krylov,
             ms::TangentScaling scaling = ms::TangentScaling::Tangent4, ms::AxialGrading grading = {},
             int coordinates_per_node = 1,
             spinflate::linalg::CholeskyBackend factorization = spinflate::linalg::CholeskyBackend::Auto,
             std::optional<double> shift = std::nullopt) {
  ms::TubeGeometry g;
  g.length = kL;
  g.radius = kR;
  g.axial = axial;
  g.circumferential = circ;
  g.tangent_scaling = scaling;
  g.grading = grading;
  const ShellModel model(ms::mesh_tube(g), {kE, kNu, kRho, kC}, order);
  auto K = spinflate::model::make_matrix(model), M = spinflate::model::make_matrix(model);
  Eigen::VectorXd F;
  spinflate::model::assemble_mass(model, M);
  spinflate::model::assemble_elastic_force_stiffness(model, model.reference_coordinates(), F, K);
  md::FreeVibrationOptions opt;
  opt.modes = modes;
  opt.solver = solver;
  opt.coordinates_per_node = coordinates_per_node;
  opt.factorization = factorization;
  opt.shift = shift;
  Solved s{md::free_vibration(K, M, opt), model.mesh()};
  // Residual and M-orthonormality of what came back.
  for (int i = 0; i < s.result.shapes.cols(); ++i) {
    const Eigen::VectorXd phi = s.result.shapes.col(i);
    const Eigen::VectorXd res = K * phi - s.result.omega2(i) * (M * phi);
    EXPECT_LT(res.norm(), 1e-6 * (K * phi).norm() + 1e-9) << "mode " << i + 1;
    EXPECT_NEAR(phi.dot(M * phi), 1.0, 1e-8);
  }
  return s;
}
}  // namespace

TEST(FreeTube, SixRigidModesReportedApart) {
  const auto s = solve(12, 6, 4, 6);
  ASSERT_EQ(s.result.rigid_omega2.size(), 6);
  EXPECT_EQ(s.result.omega2.size(), 6);
  const double f1 = s.result.frequency_hz()(0);
  for (int i = 0; i < 6; ++i) EXPECT_LT(std::abs(s.result.rigid_frequency_hz()(i)), 1e-3 * f1);
}

TEST(FreeTube, KrylovAndDenseAgree) {
  const auto k = solve(6, 4, 4, 8, md::FreeVibrationOptions::Solver::Krylov);
  const auto d = solve(6, 4, 4, 8, md::FreeVibrationOptions::Solver::Dense);
  ASSERT_EQ(k.result.omega2.size(), d.result.omega2.size());
  for (int i = 0; i < k.result.omega2.size(); ++i)
    EXPECT_NEAR(k.result.omega2(i), d.result.omega2(i), 1e-8 * d.result.omega2(i)) << "mode " << i + 1;
}

// The factorization ordered on the node graph (core/linalg/node_amd_ordering.hpp) solves the same
// pencil: any symmetric permutation gives the same eigenpairs, to the Lanczos tolerance (1e-10)
// and the round-off of a different elimination order.
TEST(FreeTube, NodeGraphOrderingGivesTheSameModes) {
  const auto scalar = solve(20, 8, 3, 10);
  const auto node = solve(20, 8, 3, 10, md::FreeVibrationOptions::Solver::Krylov, ms::TangentScaling::Tangent4, {}, 9);
  ASSERT_EQ(scalar.result.omega2.size(), node.result.omega2.size());
  for (int i = 0; i < node.result.omega2.size(); ++i)
    EXPECT_NEAR(node.result.omega2(i), scalar.result.omega2(i), 1e-9 * scalar.result.omega2(i)) << "mode " << i + 1;
  EXPECT_EQ(node.result.rigid_omega2.size(), 6);
}

// CHOLMOD's supernodal LLᵀ (core/linalg/supernodal_cholesky.hpp) and Eigen's simplicial LDLᵀ on
// the same ordering factor the same K − σM: the same eigenpairs to the Lanczos tolerance. Four
// modes (two bending pairs): with ten, the restarted Lanczos of the generic (sanitizer) build
// missed one member of the close pair at modes 6–7 (15 303.8 / 15 309.7 rad²/s²) with one
// factorization and not with the other: which member of a cluster the iteration misses depends
// on round-off, so the comparison stays below the clusters.
TEST(FreeTube, SupernodalAndSimplicialFactorizationsGiveTheSameModes) {
  using C = spinflate::linalg::CholeskyBackend;
  const auto simplicial = solve(20, 8, 3, 4, md::FreeVibrationOptions::Solver::Krylov, ms::TangentScaling::Tangent4, {}, 9,
                                C::Simplicial);
  const auto supernodal = solve(20, 8, 3, 4, md::FreeVibrationOptions::Solver::Krylov, ms::TangentScaling::Tangent4, {}, 9,
                                C::Supernodal);
  EXPECT_EQ(simplicial.result.factorization, "simplicial LDLT");
  EXPECT_EQ(supernodal.result.factorization.rfind("supernodal LLT", 0), 0u) << supernodal.result.factorization;
  ASSERT_EQ(simplicial.result.omega2.size(), supernodal.result.omega2.size());
  for (int i = 0; i < simplicial.result.omega2.size(); ++i)
    EXPECT_NEAR(supernodal.result.omega2(i), simplicial.result.omega2(i), 1e-9 * simplicial.result.omega2(i))
        << "mode " << i + 1;
}

// A shift above the lowest elastic eigenvalue makes K − σM indefinite: no Cholesky exists, and the
// supernodal request falls back to LDLᵀ, which still returns the modes nearest the shift.
TEST(FreeTube, IndefiniteShiftFallsBackToLdlt) {
  using C = spinflate::linalg::CholeskyBackend;
  const auto low = solve(20, 8, 3, 4, md::FreeVibrationOptions::Solver::Krylov, ms::TangentScaling::Tangent4, {}, 9);
  const double sigma = 1.5 * low.result.omega2(0);
  const auto shifted = solve(20, 8, 3, 4, md::FreeVibrationOptions::Solver::Krylov, ms::TangentScaling::Tangent4, {}, 9,
                             C::Supernodal, sigma);
  EXPECT_EQ(shifted.result.factorization, "simplicial LDLT");
}

// Bending pairs against a free-free Timoshenko beam of the thin-walled tube: A = 2πRc, I = πR³c,
// shear coefficient k = 2(1+ν)/(4+3ν) (Cowper, J. Appl. Mech. 33:335, 1966, thin circular tube).
TEST(FreeTube, BendingPairsMatchTimoshenko) {
  const double pi = std::acos(-1.0);
  const double A = 2 * pi * kR * kC, I = pi * kR * kR * kR * kC;
  const double G = kE / (2 * (1 + kNu)), k = 2 * (1 + kNu) / (4 + 3 * kNu);
  const auto w = spinflate::testing::timoshenko_free_free(kE * I, k * G * A, kRho * A, kRho * I, kL, 2);
  ASSERT_EQ(w.size(), 2u);
  const auto s = solve(60, 12, 4, 4);
  const Eigen::VectorXd f = s.result.frequency_hz();
  for (int pair = 0; pair < 2; ++pair) {
    const double f_beam = w[static_cast<size_t>(pair)] / kTwoPi;
    std::printf("[timoshenko] pair %d: beam %.4f Hz, shell 60x12 %.4f Hz\n", pair + 1, f_beam, f(2 * pair));
    EXPECT_NEAR(f(2 * pair) / f_beam, 1.0, 2e-3) << "beam " << f_beam << " Hz";
    EXPECT_NEAR(f(2 * pair + 1) / f_beam, 1.0, 2e-3);
    EXPECT_EQ(md::label_tube_mode(s.mesh, s.result.shapes.col(2 * pair)).label, "bending");
  }
}

// The axially uniform n = 2 ovalization against the thin-ring formula (18.28 Hz at c = 1 mm).
TEST(FreeTube, OvalizationMatchesRingFormula) {
  const double f_ring = spinflate::testing::ring_mode_omega(kE, kNu, kRho, kC, kR, 2) / kTwoPi;
  EXPECT_NEAR(f_ring, 18.28, 0.01);  // docs/theory/corrections_to_seed.md §2.12
  const auto s = solve(20, 32, 4, 5);
  std::printf("[ring] n = 2: ring formula %.4f Hz, shell 20x32 %.4f Hz\n", f_ring, s.result.frequency_hz()(4));
  EXPECT_NEAR(s.result.frequency_hz()(4) / f_ring, 1.0, 5e-3);
  const auto label = md::label_tube_mode(s.mesh, s.result.shapes.col(4));
  EXPECT_EQ(label.label, "shell_n2");
  EXPECT_GT(label.fraction, 0.9);
}

// Elongated elements (issue #15 item 1). The element's interpolation is the non-conforming
// Adini-Clough-Melosh rectangle (docs/theory/shell_element.md §12.1: the normal slope is continuous
// only at the nodes), so its bending energy is no upper bound and a ring mode with axial waves can
// come out *below* the axially uniform ring value, which the exact shell cannot: axial variation
// only stiffens. Measured on the free-free tube with 32 elements around (docs/validation.md,
// "Elongated elements"): the lowest n = 3 mode is 0.65 % below the ring formula at 24 rows
// (elements 12.7 times longer than wide), 0.14 % below at 9.5, and above it from 7.6 on,
// converging from below toward +0.13 % (the 32-around discretization's own stiffening, which
// halves with each doubling around); quadrature 4 and 5 give the same numbers. The check: with
// elements at most 7.6 times longer than wide the lowest n = 3 mode lies within [-0.1 %, +0.5 %]
// of the ring formula; at 12.7 it is below it, by more than the 40-row mesh misses the 64-row one.
TEST(FreeTube, ElongatedElementsLowerRingModesShortOnesBoundThem) {
  const double f_ring = spinflate::testing::ring_mode_omega(kE, kNu, kRho, kC, kR, 3) / kTwoPi;
  EXPECT_NEAR(f_ring, 51.69, 0.01);
  auto lowest_n3 = [&](int axial) {
    const auto s = solve(axial, 32, 3, 70);
    double f = 0.0;
    for (int i = 0; i < s.result.shapes.cols() && f == 0.0; ++i)
      if (md::label_tube_mode(s.mesh, s.result.shapes.col(i)).label == "shell_n3") f = s.result.frequency_hz()(i);
    EXPECT_GT(f, 0.0) << "no n = 3 mode among the lowest 70 at " << axial << "x32";
    std::printf("[elongated] %dx32 (aspect %.1f): lowest n = 3 at %.4f Hz, ring formula %.4f Hz (%+.3f %%)\n", axial,
                (kL / axial) / (kTwoPi * kR / 32), f, f_ring, 100.0 * (f / f_ring - 1.0));
    return f;
  };
  const double f24 = lowest_n3(24), f40 = lowest_n3(40), f64 = lowest_n3(64);
  for (const double f : {f40, f64}) {
    EXPECT_GT(f, f_ring * (1.0 - 1e-3));
    EXPECT_LT(f, f_ring * (1.0 + 5e-3));
  }
  EXPECT_LT(f24, f_ring);
  EXPECT_GT(f64 - f24, f64 - f40);
}

// A mesh graded toward both end rings (longest / shortest element 4) converges to the uniform
// mesh's limit: the lowest eight elastic frequencies of the free–free tube (beam bending pairs,
// torsion, the first ring modes) on 12, 24 and 48 graded rows against a uniform 96-row mesh.
// The element is cubic along the axis, so the error falls by ~2^2 or more per halving of the
// longest element; the check asks for monotone decrease and 2e-3 at 48 rows.
TEST(FreeTube, GradedMeshConvergesToTheUniformOne) {
  constexpr int kModes = 8, kCirc = 8;
  const auto reference = solve(96, kCirc, 3, kModes);
  const Eigen::VectorXd f_ref = reference.result.frequency_hz();
  double previous = 1.0;
  for (const int axial : {12, 24, 48}) {
    const auto graded = solve(axial, kCirc, 3, kModes, md::FreeVibrationOptions::Solver::Krylov,
                              ms::TangentScaling::Tangent4, {4.0, ms::AxialGrading::Toward::Both});
    const double error = ((graded.result.frequency_hz() - f_ref).cwiseQuotient(f_ref)).cwiseAbs().maxCoeff();
    std::printf("[graded] %d rows (ratio 4, both ends): max relative frequency error %.3e against 96 uniform\n", axial,
                error);
    EXPECT_LT(error, previous) << axial << " rows";
    previous = error;
  }
  EXPECT_LT(previous, 2e-3);
}
