// The constrained eigenproblem on rigid bodies and on the rigid–flexible structure, against
// closed-form references and across the three solvers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "closed_form.hpp"
#include "support/structure_scenario.hpp"
#include "core/body/ncf_body.hpp"
#include "core/constraints/constraint_set.hpp"
#include "core/model/rotating_frame.hpp"
#include "core/scenario/scenario_loader.hpp"
#include "modal/constrained/constrained_eigen.hpp"
#include "modal/structure_mode_labels.hpp"
#include "study/build_model.hpp"

namespace bd = spinflate::body;
namespace cs = spinflate::constraints;
namespace md = spinflate::modal;

namespace {
const double kPi = std::acos(-1.0);

Eigen::SparseMatrix<double> sparse(const Eigen::MatrixXd& A) { return A.sparseView(0.0, 0.0); }

// λ with Φ_qᵀλ = Q (least squares; exact at an equilibrium).
Eigen::VectorXd multipliers(const Eigen::MatrixXd& Jq, const Eigen::VectorXd& Q) {
  return Jq.transpose().colPivHouseholderQr().solve(Q);
}

Eigen::MatrixXd weighted_hessian(const cs::ConstraintSet& set, const Eigen::VectorXd& lambda, int n) {
  std::vector<Eigen::Triplet<double>> t;
  set.hessian_weighted(lambda, t);
  Eigen::SparseMatrix<double> H(n, n);
  H.setFromTriplets(t.begin(), t.end());
  return Eigen::MatrixXd(H);
}
}  // namespace

// A box hanging from a horizontal revolute axis a distance d above its centroid, under gravity:
// ω² = m g d / (I_G + m d²). The restoring stiffness comes only from the constraint-Hessian term
// (the rigidity conditions carry the internal forces), so dropping it must lose the pendulum.
TEST(ConstrainedModes, CompoundPendulumOnARevoluteJoint) {
  const double m = 2.0, g = 9.81, d = 0.3;
  const Eigen::Vector3d edges(0.2, 0.4, 0.1);
  bd::NcfBodyFrame f;  // r_i at the centroid (origin), axes global
  f.rj = Eigen::Vector3d(0.1, 0, 0);
  bd::RigidInertia in{m, Eigen::Vector3d::Zero(),
                      (m / 12.0 * Eigen::Vector3d(edges.y() * edges.y() + edges.z() * edges.z(),
                                                 edges.x() * edges.x() + edges.z() * edges.z(),
                                                 edges.x() * edges.x() + edges.y() * edges.y()))
                          .asDiagonal()};
  const Eigen::Vector3d pivot(0, 0, d), axis = Eigen::Vector3d::UnitY();
  cs::ConstraintSet set(12);
  set.add(cs::BodyRigidity(0, f), "rigidity");
  set.add(cs::BodyRevolute(0, bd::body_point_coefficients(f, pivot), pivot,
                           bd::body_point_coefficients(f, pivot + axis), pivot + axis, axis),
          "revolute");
  const bd::NcfVector e0 = bd::reference_coordinates(f);
  cs::SparseMatrix J;
  set.jacobian(e0, J);
  const bd::NcfVector Q = bd::point_force_generalized(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -m * g));
  const Eigen::VectorXd lambda = multipliers(Eigen::MatrixXd(J), Q);
  ASSERT_LT((Eigen::MatrixXd(J).transpose() * lambda - Q).norm(), 1e-12);  // an equilibrium

  md::ConstrainedProblem p;
  p.M = sparse(bd::ncf_mass_matrix(bd::ncf_mass_scalar(f, in)));
  p.K = sparse(weighted_hessian(set, lambda, 12));
  p.Phi_q = J;
  md::ConstrainedEigenOptions opt;
  opt.modes = 1;
  opt.solver = md::ConstrainedEigenOptions::Solver::NullSpaceDense;
  const auto r = md::constrained_eigen(p, opt);
  const double omega = std::sqrt(m * g * d / (in.inertia_about_centroid(1, 1) + m * d * d));
  ASSERT_EQ(r.r.size(), 1);
  EXPECT_NEAR(r.r(0).imag(), omega, 1e-9 * omega);
  EXPECT_NEAR(r.r(0).real(), 0.0, 1e-9 * omega);

  // The stiffness of the swing itself: t = d/dθ of the placement turned about the axis through
  // the pivot; tᵀ K_T t = m g d with the Hessian term, and nothing without it.
  const Eigen::Matrix3d W = (Eigen::Matrix3d() << 0, 0, 1, 0, 0, 0, -1, 0, 0).finished();  // [e_y]×
  bd::NcfVector t;
  t << W * (f.ri - pivot), W * (f.rj - pivot), W * f.u, W * f.v;
  ASSERT_LT((Eigen::MatrixXd(J) * t).norm(), 1e-14);
  EXPECT_NEAR(t.dot(Eigen::MatrixXd(p.K) * t), m * g * d, 1e-12 * m * g * d);
}

// docs/theory/rotating_frame_and_linearization.md §3.3: the seed's sub-satellite (5 kg, I = diag(6.9, 6.9, 11.8)) pinned at its centre of
// mass and spinning about its axis 3 at Ω = 2 rad/s, in the rotating frame:
// M q̈ + 2Ω(m̂⊗E) q̇ + (−Ω²(m̂⊗P) + Σλ∇²Φ) q + Φ_qᵀλ = 0. Nutation Ω(I3 − I1)/I1 = 1.42029 rad/s and
// the tilt of the axis at Ω; without the Hessian term a spurious divergence appears.
TEST(ConstrainedModes, SpinningBodyNeedsTheConstraintHessian) {
  const double Omega = 2.0;
  bd::NcfBodyFrame f;
  f.rj = Eigen::Vector3d(0.2, 0, 0);
  const bd::RigidInertia in{5.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(6.9, 6.9, 11.8).asDiagonal()};
  const bd::NcfScalarMatrix mhat = bd::ncf_mass_scalar(f, in);
  cs::ConstraintSet set(12);
  set.add(cs::BodyRigidity(0, f), "rigidity");
  set.add(cs::NodeToGround(0, Eigen::Vector3d::Zero()), "pin r_i");  // r_i is the centroid
  const bd::NcfVector q0 = bd::reference_coordinates(f);
  const auto rf = spinflate::model::rotating_frame_matrices(sparse(bd::ncf_mass_matrix(mhat)));
  const Eigen::MatrixXd G(rf.G), Pm(rf.Pc);
  cs::SparseMatrix J;
  set.jacobian(q0, J);
  const Eigen::VectorXd lambda = multipliers(Eigen::MatrixXd(J), Omega * Omega * Pm * q0);
  ASSERT_LT((Eigen::MatrixXd(J).transpose() * lambda - Omega * Omega * Pm * q0).norm(), 1e-10);
  EXPECT_NEAR(lambda(0), 295.0, 0.5);  // docs/theory/rotating_frame_and_linearization.md §3.3: λ = [295, 11.8, 0, ...]
  EXPECT_NEAR(lambda(1), 11.8, 1e-9);

  md::ConstrainedProblem p;
  p.M = sparse(bd::ncf_mass_matrix(mhat));
  p.C = sparse(2 * Omega * G);
  p.K = sparse(-Omega * Omega * Pm + weighted_hessian(set, lambda, 12));
  p.Phi_q = J;
  md::ConstrainedEigenOptions opt;
  opt.modes = 2;
  opt.solver = md::ConstrainedEigenOptions::Solver::DenseQZ;
  const auto r = md::constrained_eigen(p, opt);
  ASSERT_EQ(r.r.size(), 2);
  const double nutation = Omega * (11.8 - 6.9) / 6.9;
  EXPECT_NEAR(r.r(0).imag(), nutation, 1e-8);
  EXPECT_NEAR(r.r(1).imag(), Omega, 1e-8);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(r.r(i).real(), 0.0, 1e-8);

  p.K = sparse(-Omega * Omega * Pm);  // seed Eq. (28) as written
  opt.modes = 4;
  const auto seed = md::constrained_eigen(p, opt);
  bool divergence = false;
  for (Eigen::Index i = 0; i < seed.r.size(); ++i) divergence = divergence || (seed.r(i).real() > 1.0 && std::abs(seed.r(i).imag()) < 1e-8);
  EXPECT_TRUE(divergence) << "the literal Eq. (28) should show the spurious real pair ±2";
}

namespace {
md::ConstrainedProblem problem_of(const spinflate::model::SystemModel& sys) {
  md::ConstrainedProblem p;
  p.M = sys.mass_matrix();
  p.K = sys.tangent_stiffness(sys.reference_coordinates(), Eigen::VectorXd());
  p.Phi_q = sys.constraint_jacobian(sys.reference_coordinates());
  return p;
}
}  // namespace

// Tube cantilevered from a fixed hub, the cube at its tip, against a Timoshenko cantilever with
// a rigid tip body (mass 5 kg, J_G = m a²/6, centroid 0.2 m beyond the tip).
// The cantilever with its tip body (hub fixed, 30×8), and its four lowest modes.
struct TipBodyCantilever {
  spinflate::model::SystemModel sys = spinflate::study::build_system(
      spinflate::scenario::load_scenario_string(spinflate::testing::structure_yaml("fixed", 30, 8), "t.yaml"));
  md::ConstrainedEigenResult r = modes(sys);
  static md::ConstrainedEigenResult modes(const spinflate::model::SystemModel& sys) {
    md::ConstrainedEigenOptions opt;
    opt.modes = 4;
    return md::constrained_eigen(problem_of(sys), opt);
  }
};

TEST(ConstrainedModes, CantileverWithTipBodyMatchesTimoshenko) {
  const TipBodyCantilever c;
  const auto& r = c.r;
  EXPECT_EQ(r.zero_r.size(), 0);
  const double A = 2 * kPi * 0.05 * 1e-3, I = kPi * std::pow(0.05, 3) * 1e-3, E = 2e8, nu = 0.3, rho = 1600;
  const double k = 2 * (1 + nu) / (4 + 3 * nu), G = E / (2 * (1 + nu));
  const auto w = spinflate::testing::timoshenko_cantilever_tip_body(E * I, k * G * A, rho * A, rho * I, 3.0, 5.0,
                                                                    5.0 * 0.16 / 6.0, 0.2, 2);
  ASSERT_EQ(w.size(), 2u);
  const Eigen::VectorXd f = r.frequency_hz();
  std::printf("[cantilever] beam %.4f / %.4f Hz, shell %.4f %.4f / %.4f %.4f Hz\n", w[0] / (2 * kPi), w[1] / (2 * kPi),
              f(0), f(1), f(2), f(3));
  // Modes 1–2: the first bending pair (both planes, the hub being fixed).
  EXPECT_NEAR(f(0) / (w[0] / (2 * kPi)), 1.0, 5e-3);
  EXPECT_NEAR(f(1) / (w[0] / (2 * kPi)), 1.0, 5e-3);
  // Mode 3 is the torsion of tube and cube (no beam counterpart); mode 4 the second bending.
  EXPECT_NEAR(f(3) / (w[1] / (2 * kPi)), 1.0, 5e-3);
}

// Augmented (Krylov), null-space and dense QZ solvers agree; the modes satisfy Φ_q V = 0.
TEST(ConstrainedModes, SolversAgreeOnTheStructure) {
  const auto spec = spinflate::scenario::load_scenario_string(
      spinflate::testing::structure_yaml("{type: revolute, axis: [0, 0, 1]}", 4, 4), "t.yaml");
  const auto sys = spinflate::study::build_system(spec);
  const auto p = problem_of(sys);
  md::ConstrainedEigenOptions opt;
  opt.modes = 8;
  opt.solver = md::ConstrainedEigenOptions::Solver::Krylov;
  const auto kr = md::constrained_eigen(p, opt);
  opt.solver = md::ConstrainedEigenOptions::Solver::NullSpaceDense;
  const auto ns = md::constrained_eigen(p, opt);
  opt.solver = md::ConstrainedEigenOptions::Solver::DenseQZ;
  const auto qz = md::constrained_eigen(p, opt);
  ASSERT_EQ(kr.r.size(), 8);
  ASSERT_EQ(ns.r.size(), 8);
  ASSERT_EQ(qz.r.size(), 8);
  for (int i = 0; i < 8; ++i) {
    EXPECT_NEAR(kr.r(i).imag(), ns.r(i).imag(), 1e-8 * ns.r(i).imag()) << "mode " << i + 1;
    EXPECT_NEAR(qz.r(i).imag(), ns.r(i).imag(), 1e-8 * ns.r(i).imag()) << "mode " << i + 1;
    EXPECT_LT((p.Phi_q * kr.shapes.col(i)).norm(), 1e-8 * kr.shapes.col(i).norm());
  }
  EXPECT_EQ(kr.zero_r.size(), 1);  // the free rotation about Z
  EXPECT_EQ(ns.zero_r.size(), 1);
}

// Shell modes of the structure are named by their ring harmonic as the lone tube's are (issue
// #15: they were all "shell"): a radial cos(nθ) on every ring, the bodies still, is shell_n<n>.
TEST(StructureLabels, SectionDeformationIsNamedByItsRingHarmonic) {
  const auto spec = spinflate::scenario::load_scenario_string(spinflate::testing::structure_yaml("fixed", 10, 12), "t.yaml");
  const auto sys = spinflate::study::build_system(spec);
  const auto& mesh = sys.tube().mesh();
  for (int n : {2, 3, 4}) {
    Eigen::VectorXd phi = Eigen::VectorXd::Zero(sys.n_coordinates());
    for (int i = 0; i <= mesh.axial; ++i)
      for (int j = 0; j < mesh.circumferential; ++j) {
        const int node = mesh.node(i, j);
        Eigen::Vector3d er = mesh.node_coords[static_cast<size_t>(node)].head<3>() - mesh.origin;
        er -= er.dot(mesh.axis) * mesh.axis;
        er.normalize();
        phi.segment<3>(9 * node) = std::cos(2.0 * M_PI * n * j / mesh.circumferential) * er;
      }
    const auto label = spinflate::modal::label_structure_mode(sys, phi);
    EXPECT_EQ(label.label, "shell_n" + std::to_string(n));
    EXPECT_GT(label.fraction, 0.99);
  }
}

// The first bending pair of the cantilever with its tip body (fixed hub, at rest) is degenerate:
// the solver's basis of that eigenspace is arbitrary. Rotated by split_degenerate_pair, one
// member is in-plane and the other out-of-plane bending, each nearly pure, and the pair stays
// M-orthonormal (issue #15: both could be labelled alike, with shares 0.52–0.65).
TEST(StructureLabels, DegenerateBendingPairIsSplitIntoItsTwoPlanes) {
  const TipBodyCantilever c;
  const auto& sys = c.sys;
  const auto& r = c.r;
  const Eigen::VectorXd f = r.frequency_hz();
  ASSERT_NEAR(f(1), f(0), 1e-6 * f(0));  // the pair
  const auto& M = sys.mass_matrix();
  // Whatever basis the solver gave, mix it further: the split must not depend on it.
  for (double mix : {0.0, 0.4, 1.1}) {
    Eigen::VectorXd a = std::cos(mix) * r.shapes.col(0).real() + std::sin(mix) * r.shapes.col(1).real();
    Eigen::VectorXd b = -std::sin(mix) * r.shapes.col(0).real() + std::cos(mix) * r.shapes.col(1).real();
    md::split_degenerate_pair(sys, a, b);
    const auto la = md::label_structure_mode(sys, a), lb = md::label_structure_mode(sys, b);
    EXPECT_EQ(la.label, "in_plane_bending") << mix;
    EXPECT_EQ(lb.label, "out_of_plane_bending") << mix;
    EXPECT_GT(la.fraction, 0.9) << mix;
    EXPECT_GT(lb.fraction, 0.9) << mix;
    EXPECT_NEAR(a.dot(M * a), 1.0, 1e-9);
    EXPECT_NEAR(b.dot(M * b), 1.0, 1e-9);
    EXPECT_NEAR(a.dot(M * b), 0.0, 1e-9);
  }
}
