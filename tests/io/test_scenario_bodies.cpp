// Scenario loading of rigid bodies and tube ends: values, defaults and one test per user error.
#include <gtest/gtest.h>

#include <string>

#include "core/scenario/scenario_loader.hpp"

namespace spinflate::scenario {
namespace {

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "'\n    does not contain\n'" << part << "'";
}

// Line numbers matter: the error tests refer to them.
const std::string kTube =
    "scenario: coupled\n"                          // 1
    "tube:\n"                                      // 2
    "  length: 3.0\n"                              // 3
    "  radius: 0.05\n"                             // 4
    "  thickness: 1.0e-3\n"                        // 5
    "  origin: [0.30311, 0, 0]\n"                  // 6
    "  material: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 1600.0}\n"  // 7
    "  mesh: {axial: 60, circumferential: 6}\n"    // 8
    "  ends: {root: hub, tip: sub}\n"              // 9
    "analyses:\n"                                  // 10
    "  - type: modal\n";                           // 11
const std::string kBodies =
    "bodies:\n"                                                   // 12
    "  - name: hub\n"                                             // 13
    "    shape: hexagonal_prism\n"                                // 14
    "    mass: 20.0\n"                                            // 15
    "    side: 0.35\n"                                            // 16
    "    height: 1.8\n"                                           // 17
    "    centroid: [0, 0, 0]\n"                                   // 18
    "    support: {type: revolute, axis: [0, 0, 2], point: [0, 0, 0]}\n"  // 19
    "  - name: sub\n"                                             // 20
    "    shape: box\n"                                            // 21
    "    mass: 5.0\n"                                             // 22
    "    edges: [0.4, 0.4, 0.4]\n"                                // 23
    "    centroid: [3.50311, 0, 0]\n";                            // 24

std::string replaced(const std::string& from, const std::string& to) {
  std::string s = kTube + kBodies;
  const auto at = s.find(from);
  if (at == std::string::npos) throw std::logic_error("test bug: '" + from + "' not found");
  return s.substr(0, at) + to + s.substr(at + from.size());
}

std::string error_of(const std::string& text) {
  try {
    load_scenario_string(text, "b.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ScenarioError for:\n" << text;
  return "";
}

TEST(ScenarioBodies, ValuesAndDefaults) {
  const ScenarioSpec s = load_scenario_string(kTube + kBodies, "b.yaml");
  ASSERT_EQ(s.bodies.size(), 2u);
  EXPECT_EQ(s.bodies[0].name, "hub");
  EXPECT_EQ(s.bodies[0].shape, BodySpec::Shape::HexagonalPrism);
  EXPECT_DOUBLE_EQ(s.bodies[0].side, 0.35);
  EXPECT_DOUBLE_EQ(s.bodies[0].height, 1.8);
  EXPECT_EQ(s.bodies[0].support.type, SupportSpec::Type::Revolute);
  EXPECT_EQ(s.bodies[0].support.axis, Eigen::Vector3d::UnitZ());  // normalized
  EXPECT_EQ(s.bodies[1].shape, BodySpec::Shape::Box);
  EXPECT_EQ(s.bodies[1].edges, Eigen::Vector3d(0.4, 0.4, 0.4));
  EXPECT_EQ(s.bodies[1].support.type, SupportSpec::Type::Free);   // default
  EXPECT_FALSE(s.bodies[1].inertia.has_value());                  // default: uniform solid
  EXPECT_EQ(s.bodies[1].axes, Eigen::Matrix3d::Identity());
  EXPECT_EQ(s.tube.ends.root, "hub");
  EXPECT_EQ(s.tube.ends.tip, "sub");
}

TEST(ScenarioBodies, ExplicitInertiaAndAxes) {
  const ScenarioSpec s = load_scenario_string(
      replaced("    centroid: [3.50311, 0, 0]\n",
               "    centroid: [3.50311, 0, 0]\n    inertia: [6.9, 6.9, 11.8]\n    axes: {x: [0, 1, 0], z: [0, 0, 1]}\n"),
      "b.yaml");
  ASSERT_TRUE(s.bodies[1].inertia.has_value());
  EXPECT_DOUBLE_EQ((*s.bodies[1].inertia)(2, 2), 11.8);
  EXPECT_EQ(s.bodies[1].axes.col(1), Eigen::Vector3d(-1, 0, 0));  // y = z × x
  const ScenarioSpec full = load_scenario_string(
      replaced("    centroid: [3.50311, 0, 0]\n", "    centroid: [3.50311, 0, 0]\n    inertia: [[2, 0.1, 0], [0.1, 2, 0], [0, 0, 3]]\n"),
      "b.yaml");
  EXPECT_DOUBLE_EQ((*full.bodies[1].inertia)(0, 1), 0.1);
}

TEST(ScenarioBodies, FreeEndAndNoBodies) {
  const ScenarioSpec s = load_scenario_string(replaced("  ends: {root: hub, tip: sub}\n", "  ends: {root: hub, tip: free}\n"), "b.yaml");
  EXPECT_EQ(s.tube.ends.tip, "");
}

// `joints:` (issue #15 item 4): values, and one error per mistake, each naming the key and line.
TEST(ScenarioBodies, JointsBetweenBodies) {
  const std::string base = kTube + kBodies;
  const ScenarioSpec sp =
      load_scenario_string(base + "joints:\n  - {type: spherical, bodies: [hub, sub], point: [1.0, 0, 0.5]}\n", "b.yaml");
  ASSERT_EQ(sp.joints.size(), 1u);
  EXPECT_EQ(sp.joints[0].body_a, "hub");
  EXPECT_EQ(sp.joints[0].body_b, "sub");
  EXPECT_EQ(sp.joints[0].point, Eigen::Vector3d(1.0, 0, 0.5));
  EXPECT_TRUE(load_scenario_string(base, "b.yaml").joints.empty());
  const std::string moon = error_of(base + "joints:\n  - {type: spherical, bodies: [hub, moon], point: [0, 0, 0]}\n");
  EXPECT_TRUE(Contains(moon, "b.yaml:26:"));
  EXPECT_TRUE(Contains(moon, "joints[0].bodies[1]: no body of that name; got 'moon'; allowed: {type: spherical, "
                             "bodies: [A, B], point: [x, y, z]} with A, B two of: hub, sub"));
  EXPECT_TRUE(Contains(error_of(base + "joints:\n  - {type: spherical, bodies: [hub, hub], point: [0, 0, 0]}\n"),
                       "joints[0].bodies[1]: a body joined to itself"));
  EXPECT_TRUE(Contains(error_of(base + "joints:\n  - {type: spherical, bodies: [hub], point: [0, 0, 0]}\n"),
                       "joints[0].bodies: a joint joins exactly two bodies"));
  EXPECT_TRUE(Contains(error_of(base + "joints:\n  - {type: hinge, bodies: [hub, sub], point: [0, 0, 0]}\n"),
                       "joints[0].type: unknown joint type; got 'hinge'; allowed: spherical"));
  EXPECT_TRUE(Contains(error_of(base + "joints:\n  - {type: spherical, bodies: [hub, sub]}\n"), "joints[0].point"));
  EXPECT_TRUE(Contains(error_of(base + "joints:\n  - {type: spherical, bodies: [hub, sub], point: [0, 0, 0], axis: [1, 0, 0]}\n"),
                       "joints[0].axis: unknown key"));
}

TEST(ScenarioBodies, Errors) {
  EXPECT_TRUE(Contains(error_of(replaced("tip: sub}", "tip: cube}")),
                       "b.yaml:9:26: tube.ends.tip: no body of that name; got 'cube'; allowed: free, hub, sub"));
  EXPECT_TRUE(Contains(error_of(replaced("    mass: 5.0\n", "    mass: -5.0\n")), "b.yaml:22:11: bodies[1].mass: must be positive"));
  EXPECT_TRUE(Contains(error_of(replaced("shape: box", "shape: sphere")), "bodies[1].shape: unknown shape; got 'sphere'; allowed: hexagonal_prism, box"));
  EXPECT_TRUE(Contains(error_of(replaced("  - name: sub\n", "  - name: hub\n")), "a second body named 'hub'"));
  EXPECT_TRUE(Contains(error_of(replaced("    edges: [0.4, 0.4, 0.4]\n", "    edges: [0.4, 0.0, 0.4]\n")), "bodies[1].edges: every edge must be positive"));
  EXPECT_TRUE(Contains(error_of(replaced("type: revolute, axis: [0, 0, 2]", "type: revolute, axis: [0, 0, 0]")), "bodies[0].support.axis: the axis has zero length"));
  EXPECT_TRUE(Contains(error_of(replaced("{type: revolute, axis: [0, 0, 2], point: [0, 0, 0]}", "hinged")), "bodies[0].support: unknown support; got 'hinged'"));
  EXPECT_TRUE(Contains(error_of(replaced("{type: revolute, axis: [0, 0, 2], point: [0, 0, 0]}", "revolute")), "a revolute support needs its axis"));
  // A spherical joint to ground takes its centre, no axis.
  EXPECT_TRUE(Contains(error_of(replaced("{type: revolute, axis: [0, 0, 2], point: [0, 0, 0]}", "spherical")),
                       "bodies[0].support: a spherical support needs its point"));
  EXPECT_TRUE(Contains(error_of(replaced("{type: revolute, axis: [0, 0, 2], point: [0, 0, 0]}", "{type: spherical}")),
                       "bodies[0].support.point"));
  EXPECT_TRUE(Contains(error_of(replaced("type: revolute, axis: [0, 0, 2]", "type: spherical, axis: [0, 0, 2]")),
                       "bodies[0].support.axis: a spherical support has a point, no axis"));
  {
    const ScenarioSpec sp = load_scenario_string(
        replaced("{type: revolute, axis: [0, 0, 2], point: [0, 0, 0]}", "{type: spherical, point: [0, 0, 0.5]}"), "b.yaml");
    EXPECT_EQ(sp.bodies[0].support.type, SupportSpec::Type::Spherical);
    EXPECT_EQ(sp.bodies[0].support.point, Eigen::Vector3d(0, 0, 0.5));
  }
  EXPECT_TRUE(Contains(error_of(replaced("    centroid: [3.50311, 0, 0]\n", "    centroid: [3.50311, 0, 0]\n    inertia: [1, 1, 3]\n")),
                       "bodies[1].inertia: violates the triangle inequality"));
  EXPECT_TRUE(Contains(error_of(replaced("    centroid: [3.50311, 0, 0]\n", "    centroid: [3.50311, 0, 0]\n    inertia: [1, -1, 1]\n")),
                       "bodies[1].inertia: the inertia tensor is not positive definite"));
  EXPECT_TRUE(Contains(error_of(replaced("    centroid: [3.50311, 0, 0]\n", "    centroid: [3.50311, 0, 0]\n    axes: {x: [1, 0, 0], z: [1, 0, 1]}\n")),
                       "bodies[1].axes.z: not orthogonal to x"));
  EXPECT_TRUE(Contains(error_of(replaced("    side: 0.35\n", "    side: 0.35\n    edges: [1, 1, 1]\n")), "a hexagonal prism has side and height, not edges"));
  EXPECT_TRUE(Contains(error_of(replaced("    centroid: [3.50311, 0, 0]\n", "    centroid: [3.50311, 0, 0]\n    colour: red\n")),
                       "bodies[1].colour: unknown key"));
  EXPECT_TRUE(Contains(error_of(replaced("    centroid: [0, 0, 0]\n", "")), "b.yaml:13:5: bodies[0].centroid: required key 'centroid' is missing"));
}

}  // namespace
}  // namespace spinflate::scenario
