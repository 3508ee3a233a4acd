// Prescribed support motion (`tube.supports: [{ring, hold, displacement}]` in `type: static`):
// the held components of a ring move by μ × displacement along the path (Φ(q) = μ c on their
// rows, ConstraintSet::rates; integrators/load_path.hpp). Checked against closed forms:
//  - a tube held at both rings (`position`: the ring's nodes, so its cross-section cannot turn)
//    whose tip ring is moved sideways by δ is a clamped–guided beam: the force is Timoshenko's
//    F = 12 E I δ / (L³ (1 + Φ)), Φ = 12 E I / (κ G A L²), κ = 2(1 + ν)/(4 + 3ν) (Cowper's thin
//    tube). Measured (R = 0.05, t = 0.001, L = 2, ν = 0.3, linear): 40.4879 N against 40.4894 N
//    on 40 × 16 (−0.004 %); 20 × 16 +0.09 %, 80 × 16 −0.03 %, 40 × 8 +0.05 %, 40 × 24 −0.01 %.
//    Tolerance 0.3 %: the shear factor's uncertainty (Φ = 1.8 % here, κ good to a few per cent of it)
//    and the end rings' local restraint.
//  - the nonlinear path of the same motion stretches the tube, whose ends cannot approach: the
//    axial reaction is E A (1/2L) ∫ w'² dx = E A (3/5)(δ/L)² for the guided beam's cubic,
//    3.30 N; measured 3.28 N (−0.6 %, the axial force's own share of the bending and the shear).
//    Tolerance 2 %.
//  - the loader's refusals: a displacement along what a hold leaves free, and in an analysis
//    without a load factor.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/run_static_scenario.hpp"

namespace {

constexpr double kPi = 3.141592653589793;
constexpr double E = 7.0e10, nu = 0.3, R = 0.05, t = 0.001, L = 2.0, delta = 1.0e-3;

std::string guided_yaml(const std::string& supports, const std::string& analysis) {
  return "scenario: guided\n"
         "tube:\n"
         "  length: 2.0\n  radius: 0.05\n  thickness: 0.001\n  axis: [1.0, 0.0, 0.0]\n"
         "  material: {youngs_modulus: 7.0e10, poisson_ratio: 0.3, density: 2700.0}\n"
         "  mesh: {axial: 40, circumferential: 16}\n"
         "  supports: " + supports + "\n"
         "analyses:\n" + analysis + "\n";
}

const std::string kGuided = "[{ring: 0, hold: position}, {ring: 40, hold: position, displacement: [0.0, 0.0, 1.0e-3]}]";

spinflate::output::StaticData run(const std::string& yaml) { return spinflate::testing::run_static_yaml(yaml, "guided.yaml"); }

Eigen::Vector3d last_reaction(const spinflate::output::StaticData& d) {
  EXPECT_EQ(d.support_ring, std::vector<int>{40});
  const size_t k = d.load_factor.size() - 1;
  return Eigen::Vector3d(d.support_reaction[3 * k], d.support_reaction[3 * k + 1], d.support_reaction[3 * k + 2]);
}

TEST(PrescribedSupport, ATipRingMovedSidewaysBendsTheTubeAsAClampedGuidedBeam) {
  const double I = kPi * R * R * R * t, A = 2.0 * kPi * R * t, G = E / (2.0 * (1.0 + nu));
  const double kappa = 2.0 * (1.0 + nu) / (4.0 + 3.0 * nu);
  const double Phi = 12.0 * E * I / (kappa * G * A * L * L);
  const double F = 12.0 * E * I * delta / (L * L * L * (1.0 + Phi));
  const auto d = run(guided_yaml(kGuided, "  - {type: static, linear: true}"));
  EXPECT_EQ(d.status, "linear");
  const Eigen::Vector3d r = last_reaction(d);
  EXPECT_NEAR(r.z(), F, 3e-3 * F);  // the support pushes the tube toward +Z, where it moved it
  EXPECT_NEAR(r.x(), 0.0, 1e-6 * F);
  EXPECT_NEAR(r.y(), 0.0, 1e-6 * F);
  // Every node of the tip ring moved by δ along Z (the coordinates of the last point).
  const size_t n = static_cast<size_t>(d.coordinates);
  for (int j = 0; j < 16; ++j) {
    const size_t o = n + 9 * static_cast<size_t>(40 * 16 + j);  // the second point's tip ring
    EXPECT_NEAR(d.q[o + 2] - d.q[9 * static_cast<size_t>(40 * 16 + j) + 2], delta, 1e-12);
  }
}

TEST(PrescribedSupport, TheNonlinearPathStretchesATubeWhoseEndsCannotApproach) {
  const auto d = run(guided_yaml(kGuided, "  - {type: static}"));
  EXPECT_EQ(d.status, "complete");
  EXPECT_DOUBLE_EQ(d.load_factor.back(), 1.0);
  const double A = 2.0 * kPi * R * t;
  const double stretch = E * A * 0.6 * (delta / L) * (delta / L);
  // The stretched tube pulls its tip ring toward the root (−X); the support holds it there, so
  // its force on the structure is along +X.
  EXPECT_NEAR(last_reaction(d).x(), stretch, 0.02 * stretch);
}

std::string refusal(const std::string& yaml) { return spinflate::testing::refusal_of(yaml, "guided.yaml"); }

TEST(PrescribedSupport, AMotionAlongAFreeDirectionOrWithoutALoadFactorIsRefused) {
  const std::string st = "  - {type: static}";
  EXPECT_EQ(refusal(guided_yaml(kGuided, st)), "");
  EXPECT_NE(refusal(guided_yaml("[{ring: 0, hold: position}, {ring: 40, hold: diaphragm, displacement: [1.0e-3, 0, 0]}]", st))
                .find("axial displacement of a diaphragm"),
            std::string::npos);
  EXPECT_NE(refusal(guided_yaml("[{ring: 0, hold: position}, {ring: 40, hold: axial, displacement: [0, 1.0e-3, 0]}]", st))
                .find("across the axis of an axial hold"),
            std::string::npos);
  const std::string modal = refusal(guided_yaml(kGuided, "  - {type: modal}"));
  EXPECT_NE(modal.find("prescribed support displacement"), std::string::npos) << modal;
}

}  // namespace
