// The Scordelis–Lo roof (scenarios/benchmarks/scordelis_lo_roof.yaml; MacNeal & Harder, Finite
// Elem. Anal. Des. 1, 1985, test 4): a cylindrical panel R = 25, L = 50 over 80°, t = 0.25,
// E = 4.32e8, ν = 0, on rigid end diaphragms, free along its straight edges, under its own weight
// 90 per unit area. Reference: the vertical displacement of the middle of a free edge, 0.3024
// (MacNeal & Harder's normalizing value; Scordelis & Lo's deep-shell series gives 0.3086).
//
// Measured (docs/validation.md "Shell benchmarks"), whole panel, N×N elements (the linear answer):
//   4×4 0.8915, 8×8 0.9960, 12×12 0.9969, 16×16 0.9959, 24×24 0.9949, 32×32 0.9945, 48×48 0.9942
// × 0.3024: near the answer from 8×8 on (no membrane locking, which would leave the coarse meshes
// far below), converging to 0.3006, 0.6 % below the normalizing value. Tolerances: 1.5 % of the
// reference on 16×16 and 32×32 (the converged value's 0.6 % plus the approach), 0.1 % between
// 32×32 and 48×48 (converged), and 4×4 below 8×8.
//
// Also here, each against an independent number: the open section's mesh (nodes on the circle,
// the edges at ±arc/2, the panel's area L R arc), the own weight's generalized force (its resultant
// is the mass ρ t L R arc times g, computed here), the linear answer against the nonlinear path at
// a small load, a path that lands on `to`, and the loader's refusals for an open section.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <string>

#include "core/mesh/tube_mesh.hpp"
#include "core/scenario/scenario_loader.hpp"
#include "integrators/load_path.hpp"
#include "study/build_model.hpp"
#include "support/run_static_scenario.hpp"

namespace {

constexpr double kReference = 0.3024;
constexpr double kPi = 3.141592653589793;
constexpr double kArc = 80.0 * kPi / 180.0;
const std::string kScenario = std::string(SPINFLATE_SOURCE_DIR) + "/scenarios/benchmarks/scordelis_lo_roof.yaml";

// The roof's overrides for an n × n mesh (supports and probe at the mid-length ring).
std::vector<std::string> mesh_overrides(int n) {
  const std::string a = std::to_string(n), half = std::to_string(n / 2);
  return {"tube.mesh.axial=" + a, "tube.mesh.circumferential=" + a,
          "tube.supports=[{ring: 0, hold: diaphragm}, {ring: " + a + ", hold: diaphragm}, {ring: " + half + ", hold: axial}]",
          "analyses.0.probes=[{ring: " + half + ", angle: 0.6981317007977318}]"};
}

spinflate::output::StaticData run(const std::vector<std::string>& overrides) {
  return spinflate::testing::run_static_spec(spinflate::scenario::load_scenario_file(kScenario, overrides));
}

// The free edge's mid-point, downward, at the path's last point.
double sag(const spinflate::output::StaticData& d) {
  EXPECT_EQ(d.probe_node.size(), 1u);
  const size_t last = d.load_factor.size() - 1;
  return -d.probe_displacement[3 * last + 2];
}

double roof(int n) {
  const spinflate::output::StaticData d = run(mesh_overrides(n));
  EXPECT_EQ(d.status, "linear");
  EXPECT_DOUBLE_EQ(d.load_factor.back(), 1.0);
  std::printf("[scordelis-lo] %dx%d: %.6g (%.4f of the reference)\n", n, n, sag(d), sag(d) / kReference);
  return sag(d);
}

TEST(ShellBenchmarks, ScordelisLoRoofConvergesToTheReference) {
  const double coarse = roof(4), w8 = roof(8), w16 = roof(16), w32 = roof(32), w48 = roof(48);
  EXPECT_NEAR(w16, kReference, 0.015 * kReference);
  EXPECT_NEAR(w32, kReference, 0.015 * kReference);
  EXPECT_NEAR(w48, w32, 1e-3 * w32) << "converged";
  EXPECT_LT(coarse, w8);
}

TEST(OpenSection, TheMeshSpansTheArcWithFreeEdges) {
  spinflate::mesh::TubeGeometry g;
  g.length = 50.0;
  g.radius = 25.0;
  g.axial = 4;
  g.circumferential = 6;
  g.arc = kArc;
  const spinflate::mesh::ShellMesh m = spinflate::mesh::mesh_tube(g);
  EXPECT_FALSE(m.closed);
  EXPECT_EQ(m.columns(), 7);
  EXPECT_EQ(m.n_nodes, 5 * 7);
  EXPECT_EQ(m.elements.size(), 24u);
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 6; ++j) {
      const int node = m.node(i, j);
      const Eigen::Vector3d p = m.node_coords[static_cast<size_t>(node)].head<3>();
      EXPECT_NEAR(std::hypot(p.y(), p.z()), 25.0, 1e-12);
      EXPECT_NEAR(p.x(), 12.5 * i, 1e-12);
      EXPECT_NEAR(spinflate::mesh::node_angle(m, node), 0.5 * kArc - kArc * j / 6.0, 1e-12);
    }
  // Element (i, j) joins columns j and j + 1, never across a seam.
  for (const auto& e : m.elements) EXPECT_EQ(e[3] - e[0], 1);
  EXPECT_NEAR(m.element_b[0], kArc * 25.0 / 6.0, 1e-12);
  EXPECT_THROW(spinflate::mesh::end_ring_area(m, 0), std::invalid_argument);
  g.arc = 2.0 * kPi;
  EXPECT_THROW(spinflate::mesh::mesh_tube(g), std::invalid_argument);
}

TEST(OpenSection, TheOwnWeightIsTheMassTimesG) {
  const auto spec = spinflate::scenario::load_scenario_file(kScenario, mesh_overrides(8));
  const spinflate::model::SystemModel sys = spinflate::study::build_system(spec);
  const Eigen::Vector3d g(0.3, -0.2, -1.0);
  const Eigen::VectorXd Q = spinflate::integrators::gravity_load(sys, g);
  // The resultant: Σ over the node positions (a rigid translation's virtual work per unit).
  Eigen::Vector3d resultant = Eigen::Vector3d::Zero();
  for (int k = 0; k < sys.n_tube_coordinates(); k += 9) resultant += Q.segment<3>(k);
  // ρ t × the panel's area L R arc; the cubic edges follow the circle to 2.4e-5 R at 10° a side.
  const double mass = 360.0 * 0.25 * 50.0 * 25.0 * kArc;
  EXPECT_NEAR((resultant - mass * g).norm(), 0.0, 1e-4 * mass * g.norm());
  // The panel is symmetric about its crown (radial1 = +Z): a vertical weight has no moment about
  // the axis.
  const Eigen::VectorXd Qz = spinflate::integrators::gravity_load(sys, Eigen::Vector3d(0.0, 0.0, -1.0));
  double moment = 0.0;
  for (int k = 0; k < sys.n_tube_coordinates(); k += 9)
    moment += sys.reference_coordinates().segment<3>(k).cross(Eigen::Vector3d(Qz.segment<3>(k))).x();
  EXPECT_NEAR(moment, 0.0, 1e-9 * mass * 25.0);
}

TEST(OpenSection, TheLinearAnswerIsThePathsTangent) {
  // At μ = 0.01 the nonlinear path's sag per unit load is the linear one to O(μ): the path is
  // 16 % stiffer at μ = 1 (measured), about 0.2 % at 0.01 if that grows linearly; 0.3 % bounds it.
  std::vector<std::string> o = mesh_overrides(8);
  const double linear = sag(run(o));
  o.insert(o.end(), {"analyses.0.linear=false", "analyses.0.to=0.01", "analyses.0.initial_step=0.01"});
  const spinflate::output::StaticData d = run(o);
  EXPECT_EQ(d.status, "complete");
  EXPECT_DOUBLE_EQ(d.load_factor.back(), 0.01);
  EXPECT_NEAR(sag(d) / 0.01, linear, 3e-3 * linear);
}

TEST(OpenSection, APathThatPassesItsLastLoadFactorLandsOnIt) {
  std::vector<std::string> o = mesh_overrides(8);
  o.insert(o.end(), {"analyses.0.linear=false", "analyses.0.to=1.0", "analyses.0.initial_step=0.3"});
  const spinflate::output::StaticData d = run(o);
  EXPECT_EQ(d.status, "complete");
  EXPECT_DOUBLE_EQ(d.load_factor.back(), 1.0);
  ASSERT_GE(d.load_factor.size(), 3u);
  for (size_t k = 1; k < d.load_factor.size(); ++k) EXPECT_GT(d.load_factor[k], d.load_factor[k - 1]);
}

std::string open_yaml(const std::string& tube_extra, const std::string& analysis) {
  return "scenario: open\n"
         "tube:\n"
         "  length: 50.0\n  radius: 25.0\n  thickness: 0.25\n"
         "  material: {youngs_modulus: 4.32e8, poisson_ratio: 0.0, density: 360.0}\n"
         "  mesh: {axial: 4, circumferential: 4, arc: 1.3962634015954636}\n" +
         tube_extra + "analyses:\n" + analysis + "\n";
}

std::string refusal(const std::string& yaml) { return spinflate::testing::refusal_of(yaml, "open.yaml"); }

TEST(OpenSection, WhatNeedsAClosedTubeIsRefused) {
  const std::string modal = "  - {type: modal}";
  EXPECT_EQ(refusal(open_yaml("", modal)), "");
  EXPECT_NE(refusal(open_yaml("  caps: true\n", modal)).find("caps on an open section"), std::string::npos);
  EXPECT_NE(refusal(open_yaml("  imperfection: {amplitude: 0.01, mode: 1}\n", modal)).find("mode imperfection on an open section"),
            std::string::npos);
  const std::string transient = refusal(open_yaml("", "  - {type: transient, duration: 1.0, output_interval: 0.1}"));
  EXPECT_NE(transient.find("open section"), std::string::npos) << transient;
  EXPECT_NE(transient.find("modal or static"), std::string::npos) << transient;
  std::string yaml = open_yaml("", modal);
  yaml.replace(yaml.find("1.3962634015954636"), 18, "6.3");
  EXPECT_NE(refusal(yaml).find("(0, 2 pi)"), std::string::npos) << refusal(yaml);
}

}  // namespace
