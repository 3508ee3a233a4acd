// Scenario loading: values and defaults, then one test per class of user error, each checking
// that the one-line message names the file, line, key path, value and allowed range.
#include "core/scenario/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace spinflate::scenario {
namespace {

// Substring check that prints both strings on failure (gtest only, no gmock needed).
::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess() << "'" << text << "' contains '" << part << "'";
  return ::testing::AssertionFailure() << "'" << text << "'\n    does not contain\n'" << part << "'";
}

// Line numbers matter: the error tests below refer to them.
const std::string kBase =
    "# unit test scenario\n"           // 1
    "scenario: unit_tube\n"            // 2
    "tube:\n"                          // 3
    "  length: 3.0\n"                  // 4
    "  radius: 0.05\n"                 // 5
    "  thickness: 1.0e-3\n"            // 6
    "  material:\n"                    // 7
    "    youngs_modulus: 2.0e8\n"      // 8
    "    poisson_ratio: 0.3\n"         // 9
    "    density: 1600.0\n"            // 10
    "  mesh:\n"                        // 11
    "    axial: 60\n"                  // 12
    "    circumferential: 6\n"         // 13
    "analyses:\n"                      // 14
    "  - type: modal\n";               // 15

const std::string kName = "test.yaml";

// kBase with the first occurrence of `from` replaced by `to` (which must exist).
std::string with(const std::string& from, const std::string& to, const std::string& base = kBase) {
  const std::size_t at = base.find(from);
  if (at == std::string::npos) throw std::logic_error("test bug: '" + from + "' not in the base text");
  return base.substr(0, at) + to + base.substr(at + from.size());
}

// The message of the ScenarioError that loading `text` throws; fails the test if none.
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    load_scenario_string(text, kName, overrides);
  } catch (const ScenarioError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "message is not one line: " << message;
    return message;
  }
  ADD_FAILURE() << "no ScenarioError for:\n" << text;
  return "";
}

// ------------------------------------------------------------------------------ valid input
TEST(ScenarioLoad, BaseValuesAreRead) {
  const ScenarioSpec s = load_scenario_string(kBase, kName);
  EXPECT_EQ(s.name, "unit_tube");
  EXPECT_EQ(s.source_path, kName);
  EXPECT_DOUBLE_EQ(s.tube.length, 3.0);
  EXPECT_DOUBLE_EQ(s.tube.radius, 0.05);
  EXPECT_DOUBLE_EQ(s.tube.thickness, 1.0e-3);
  EXPECT_DOUBLE_EQ(s.tube.material.youngs_modulus, 2.0e8);
  EXPECT_DOUBLE_EQ(s.tube.material.poisson_ratio, 0.3);
  EXPECT_DOUBLE_EQ(s.tube.material.density, 1600.0);
  EXPECT_EQ(s.tube.mesh.axial, 60);
  EXPECT_EQ(s.tube.mesh.circumferential, 6);
  ASSERT_EQ(s.analyses.size(), 1u);
  EXPECT_EQ(std::string(analysis_type(s.analyses[0])), "modal");
}

TEST(ScenarioLoad, DefaultsApply) {
  const ScenarioSpec s = load_scenario_string(kBase, kName);
  EXPECT_EQ(s.description, "");
  EXPECT_EQ(s.tube.origin, Eigen::Vector3d::Zero());
  EXPECT_EQ(s.tube.axis, Eigen::Vector3d::UnitX());
  EXPECT_EQ(s.element.quadrature, 3);
  EXPECT_EQ(std::get<ModalAnalysisSpec>(s.analyses[0]).modes, 10);
  EXPECT_EQ(std::get<ModalAnalysisSpec>(s.analyses[0]).solver, ModalAnalysisSpec::Solver::Krylov);
  EXPECT_FALSE(std::get<ModalAnalysisSpec>(s.analyses[0]).shift.has_value());
  EXPECT_EQ(s.output.file, "unit_tube.h5");
  EXPECT_TRUE(s.output.xdmf);
  EXPECT_EQ(s.output.vis_subdivision, 4);
}

TEST(ScenarioLoad, EffectiveYamlKeepsCommentsWithoutOverrides) {
  const ScenarioSpec s = load_scenario_string(kBase, kName);
  EXPECT_EQ(s.effective_yaml, kBase);
}

TEST(ScenarioLoad, OriginRecordsFileAndLine) {
  const ScenarioSpec s = load_scenario_string(kBase, kName);
  EXPECT_EQ(s.origin.at("tube.mesh.axial"), "test.yaml:12");
  EXPECT_EQ(s.origin.at("tube.thickness"), "test.yaml:6");
  EXPECT_EQ(s.origin.at("analyses[0].type"), "test.yaml:15");
  EXPECT_EQ(s.origin.count("element.quadrature"), 0u);  // defaulted, not read
}

TEST(ScenarioLoad, EveryOptionalKeyIsRead) {
  const std::string text = kBase +
                           "    modes: 6\n"
                           "    solver: dense\n"
                           "    shift: 25.5\n"
                           "description: \"all keys\"\n"
                           "element:\n"
                           "  quadrature: 5\n"
                           "output:\n"
                           "  file: out/run.h5\n"
                           "  xdmf: false\n"
                           "  vis_subdivision: 16\n";
  const std::string full = with("  thickness: 1.0e-3\n",
                                "  thickness: 1.0e-3\n  origin: [1.0, -2.0, 0.5]\n  axis: [0, 0, 2]\n", text);
  const ScenarioSpec s = load_scenario_string(full, kName);
  EXPECT_EQ(s.description, "all keys");
  EXPECT_EQ(s.tube.origin, Eigen::Vector3d(1.0, -2.0, 0.5));
  EXPECT_EQ(s.tube.axis, Eigen::Vector3d(0.0, 0.0, 1.0));  // normalized
  EXPECT_EQ(s.element.quadrature, 5);
  EXPECT_EQ(std::get<ModalAnalysisSpec>(s.analyses[0]).modes, 6);
  EXPECT_EQ(std::get<ModalAnalysisSpec>(s.analyses[0]).solver, ModalAnalysisSpec::Solver::Dense);
  ASSERT_TRUE(std::get<ModalAnalysisSpec>(s.analyses[0]).shift.has_value());
  EXPECT_DOUBLE_EQ(*std::get<ModalAnalysisSpec>(s.analyses[0]).shift, 25.5);
  EXPECT_EQ(s.output.file, "out/run.h5");
  EXPECT_FALSE(s.output.xdmf);
  EXPECT_EQ(s.output.vis_subdivision, 16);
}

TEST(ScenarioLoad, ShiftAutoMeansNoShift) {
  const ScenarioSpec s = load_scenario_string(kBase + "    shift: auto\n", kName);
  EXPECT_FALSE(std::get<ModalAnalysisSpec>(s.analyses[0]).shift.has_value());
}

TEST(ScenarioLoad, FromFile) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "spinflate_test_scenario.yaml";
  {
    std::ofstream out(path);
    out << kBase;
  }
  const ScenarioSpec s = load_scenario_file(path.string());
  EXPECT_EQ(s.source_path, path.string());
  EXPECT_EQ(s.origin.at("tube.length"), path.string() + ":4");
  std::filesystem::remove(path);
}

TEST(ScenarioLoad, ShippedFreeTube) {
  const std::string path = std::string(SPINFLATE_SOURCE_DIR) + "/scenarios/free_tube.yaml";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present yet";
  const ScenarioSpec s = load_scenario_file(path);
  EXPECT_EQ(s.name, "free_tube");
  EXPECT_DOUBLE_EQ(s.tube.thickness, 1.0e-3);  // docs/theory/model_facts.md §1
  EXPECT_FALSE(s.analyses.empty());
}

// ------------------------------------------------------------------------------ file and syntax
TEST(ScenarioErrors, FileNotFound) {
  try {
    load_scenario_file("/nonexistent/dir/missing.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_TRUE(Contains(e.what(), "/nonexistent/dir/missing.yaml"));
    EXPECT_TRUE(Contains(e.what(), "cannot open the scenario file"));
    EXPECT_TRUE(Contains(e.what(), "No such file or directory"));
  }
}

TEST(ScenarioErrors, DirectoryIsNotAFile) {
  try {
    load_scenario_file(std::filesystem::temp_directory_path().string());
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_TRUE(Contains(e.what(), "it is a directory"));
  }
}

TEST(ScenarioErrors, YamlSyntaxNamesLine) {
  const std::string m = error_of(with("  radius: 0.05\n", "  radius: 0.05: 7\n"));
  EXPECT_TRUE(Contains(m, "test.yaml:5:"));
  EXPECT_TRUE(Contains(m, "YAML syntax error"));
}

TEST(ScenarioErrors, TopLevelMustBeAMap) {
  EXPECT_TRUE(Contains(error_of("- a\n- b\n"), "must be a map of keys at the top level, found a sequence"));
  EXPECT_TRUE(Contains(error_of("# only a comment\n"), "found an empty document"));
}

// ------------------------------------------------------------------------------ keys
TEST(ScenarioErrors, UnknownKeySuggestsClosest) {
  const std::string m = error_of(with("  thickness: 1.0e-3", "  thicknes: 1.0e-3"));
  EXPECT_TRUE(Contains(m, "test.yaml:6:3: tube.thicknes: unknown key (did you mean 'thickness'?)"));
  EXPECT_TRUE(Contains(m, "got 'thicknes'"));
  EXPECT_TRUE(Contains(m, "allowed: length, radius, thickness, origin, axis, material, mesh"));
}

TEST(ScenarioErrors, UnknownKeyFarFromAnyHasNoSuggestion) {
  const std::string m = error_of(kBase + "colour: red\n");
  EXPECT_TRUE(Contains(m, "test.yaml:16:1: colour: unknown key;"));
  EXPECT_FALSE(Contains(m, "did you mean"));
  EXPECT_TRUE(Contains(m, "at the top level"));
}

TEST(ScenarioErrors, UnknownKeyInAnalysis) {
  const std::string m = error_of(kBase + "    mode: 4\n");
  EXPECT_TRUE(Contains(m, "test.yaml:16:5: analyses[0].mode: unknown key (did you mean 'modes'?)"));
  EXPECT_TRUE(Contains(m, "allowed: type, modes, solver, shift"));
}

TEST(ScenarioErrors, DuplicateKey) {
  const std::string m = error_of(with("  radius: 0.05\n", "  radius: 0.05\n  radius: 0.06\n"));
  EXPECT_TRUE(Contains(m, "test.yaml:6:3: tube.radius: duplicate key"));
}

TEST(ScenarioErrors, MissingRequiredKeyPointsAtParent) {
  const std::string m = error_of(with("    density: 1600.0\n", ""));
  EXPECT_TRUE(Contains(m, "test.yaml:7:3: tube.material.density: required key 'density' is missing"));
}

TEST(ScenarioErrors, MissingTopLevelSection) {
  const std::string m = error_of(with("analyses:\n  - type: modal\n", ""));
  EXPECT_TRUE(Contains(m, "test.yaml:2:1: analyses: required key 'analyses' is missing"));
}

TEST(ScenarioErrors, KeyWithoutValue) {
  const std::string m = error_of(with("  length: 3.0", "  length:"));
  EXPECT_TRUE(Contains(m, "test.yaml:4:3: tube.length: has no value"));
  EXPECT_TRUE(Contains(m, "allowed: a number"));
}

// ------------------------------------------------------------------------------ types
TEST(ScenarioErrors, StringWhereNumberExpected) {
  const std::string m = error_of(with("length: 3.0", "length: three"));
  EXPECT_TRUE(Contains(m, "test.yaml:4:11: tube.length: expected a number; got 'three'"));
}

TEST(ScenarioErrors, QuotedNumberIsAString) {
  const std::string m = error_of(with("length: 3.0", "length: \"3.0\""));
  EXPECT_TRUE(Contains(m, "tube.length: expected a number, found a quoted string; got '3.0'"));
}

TEST(ScenarioErrors, MapWhereScalarExpected) {
  const std::string m = error_of(with("length: 3.0", "length: {value: 3.0}"));
  EXPECT_TRUE(Contains(m, "test.yaml:4:11: tube.length: expected a number, found a map; got '{value: 3.0}'"));
}

TEST(ScenarioErrors, ScalarWhereMapExpected) {
  const std::string m = error_of(with("  material:\n    youngs_modulus: 2.0e8\n    poisson_ratio: 0.3\n    density: 1600.0\n",
                                      "  material: steel\n"));
  EXPECT_TRUE(Contains(m, "test.yaml:7:13: tube.material: expected a map, found a scalar; got 'steel'"));
}

TEST(ScenarioErrors, NonIntegerCount) {
  const std::string m = error_of(with("axial: 60", "axial: 6.5"));
  EXPECT_TRUE(Contains(m, "test.yaml:12:12: tube.mesh.axial: expected an integer; got '6.5'; allowed: an integer"));
  const std::string m2 = error_of(with("circumferential: 6", "circumferential: six"));
  EXPECT_TRUE(Contains(m2, "test.yaml:13:22: tube.mesh.circumferential: expected an integer; got 'six'"));
}

TEST(ScenarioErrors, LeadingZeroIsDecimalNotOctal) {
  const ScenarioSpec s = load_scenario_string(with("axial: 60", "axial: 010"), kName);
  EXPECT_EQ(s.tube.mesh.axial, 10);
}

TEST(ScenarioErrors, BooleanExpected) {
  const std::string m = error_of(kBase + "output:\n  xdmf: maybe\n");
  EXPECT_TRUE(Contains(m, "test.yaml:17:9: output.xdmf: expected a boolean; got 'maybe'; allowed: true or false"));
}

TEST(ScenarioErrors, WrongVectorLength) {
  const std::string m = error_of(with("  length: 3.0\n", "  length: 3.0\n  origin: [0.0, 1.0]\n"));
  EXPECT_TRUE(Contains(m, "test.yaml:5:11: tube.origin: expected 3 numbers, found 2; got '[0.0, 1.0]'"));
}

TEST(ScenarioErrors, VectorComponentNotANumber) {
  const std::string m = error_of(with("  length: 3.0\n", "  length: 3.0\n  origin: [0.0, x, 1.0]\n"));
  EXPECT_TRUE(Contains(m, "tube.origin[1]: expected a number; got 'x'"));
}

// ------------------------------------------------------------------------------ values
TEST(ScenarioErrors, NotFinite) {
  const std::string m = error_of(with("length: 3.0", "length: .nan"));
  EXPECT_TRUE(Contains(m, "test.yaml:4:11: tube.length: must be a finite number; got '.nan'"));
  const std::string m2 = error_of(with("radius: 0.05", "radius: -.inf"));
  EXPECT_TRUE(Contains(m2, "tube.radius: must be a finite number; got '-.inf'"));
}

TEST(ScenarioErrors, ThicknessNotBelowRadius) {
  const std::string m = error_of(with("thickness: 1.0e-3", "thickness: 0.08"));
  EXPECT_TRUE(Contains(m, "test.yaml:6:14: tube.thickness: must be smaller than the radius; got '0.08'"));
  EXPECT_TRUE(Contains(m, "allowed: 0 < thickness < radius (0.05 m)"));
}

TEST(ScenarioErrors, ThicknessNotPositive) {
  const std::string m = error_of(with("thickness: 1.0e-3", "thickness: 0"));
  EXPECT_TRUE(Contains(m, "tube.thickness: must be positive; got '0'; allowed: 0 < thickness < radius"));
}

TEST(ScenarioErrors, LengthNotPositive) {
  const std::string m = error_of(with("length: 3.0", "length: -3.0"));
  EXPECT_TRUE(Contains(m, "test.yaml:4:11: tube.length: must be positive; got '-3.0'; allowed: a number in [0.001, 10000] (m)")) << m;
  // The program's physical scope (issue #13): 1e300 failed later in the solver, 1e-12 m ran at 3e18 Hz.
  EXPECT_TRUE(Contains(error_of(with("length: 3.0", "length: 1.0e300")),
                       "tube.length: outside the range this program is built for; got '1.0e300'"));
  EXPECT_TRUE(Contains(error_of(with("length: 3.0", "length: 1.0e-12")), "outside the range"));
}

TEST(ScenarioErrors, PoissonRatioOutOfRange) {
  const std::string m = error_of(with("poisson_ratio: 0.3", "poisson_ratio: 0.5"));
  EXPECT_TRUE(Contains(m, "test.yaml:9:20: tube.material.poisson_ratio:"));
  EXPECT_TRUE(Contains(m, "got '0.5'; allowed: -1 < poisson_ratio < 0.5"));
  EXPECT_TRUE(Contains(error_of(with("poisson_ratio: 0.3", "poisson_ratio: -1")), "got '-1'"));
}

TEST(ScenarioErrors, DensityAndModulusPositive) {
  EXPECT_TRUE(Contains(error_of(with("density: 1600.0", "density: 0.0")),
              "test.yaml:10:14: tube.material.density: must be positive; got '0.0'; allowed: a number in [0.01, 100000] (kg/m^3)"));
  EXPECT_TRUE(Contains(error_of(with("youngs_modulus: 2.0e8", "youngs_modulus: -2.0e8")),
              "test.yaml:8:21: tube.material.youngs_modulus: must be positive; got '-2.0e8'; allowed: a number in [1000, 1e+13] (Pa)"));
  EXPECT_TRUE(Contains(error_of(with("youngs_modulus: 2.0e8", "youngs_modulus: 1.0e300")), "outside the range"));
  EXPECT_TRUE(Contains(error_of(with("density: 1600.0", "density: 1.0e300")), "outside the range"));
}

TEST(ScenarioErrors, MeshCounts) {
  EXPECT_TRUE(Contains(error_of(with("axial: 60", "axial: 0")),
              "test.yaml:12:12: tube.mesh.axial: must be at least 1; got '0'; allowed: an integer >= 1"));
  EXPECT_TRUE(Contains(error_of(with("circumferential: 6", "circumferential: 2")),
              "test.yaml:13:22: tube.mesh.circumferential: must be at least 3; got '2'; allowed: an integer >= 3"));
}

TEST(ScenarioErrors, QuadratureOutOfRange) {
  const std::string m = error_of(kBase + "element:\n  quadrature: 9\n");
  EXPECT_TRUE(Contains(m, "test.yaml:17:15: element.quadrature: out of range; got '9'; allowed: an integer in [3, 8]"));
}

TEST(ScenarioErrors, VisSubdivisionOutOfRange) {
  EXPECT_TRUE(Contains(error_of(kBase + "output:\n  vis_subdivision: 0\n"), "allowed: an integer in [1, 16]"));
}

TEST(ScenarioErrors, AxisOfZeroLength) {
  const std::string m = error_of(with("  length: 3.0\n", "  length: 3.0\n  axis: [0, 0, 0]\n"));
  EXPECT_TRUE(Contains(m, "test.yaml:5:9: tube.axis: the axis has zero length; got '[0, 0, 0]'"));
}

TEST(ScenarioErrors, BadScenarioName) {
  EXPECT_TRUE(Contains(error_of(with("scenario: unit_tube", "scenario: \"my tube\"")),
              "test.yaml:2:11: scenario: contains a character not allowed"));
}

// ------------------------------------------------------------------------------ analyses
TEST(ScenarioErrors, UnknownAnalysisType) {
  const std::string m = error_of(with("type: modal", "type: buckling"));
  EXPECT_TRUE(Contains(m, "test.yaml:15:11: analyses[0].type: unknown analysis type; got 'buckling'; allowed: modal"));
  EXPECT_TRUE(Contains(m, "stability_map, static")) << m;
}

TEST(ScenarioErrors, EmptyAnalyses) {
  const std::string m = error_of(with("analyses:\n  - type: modal\n", "analyses: []\n"));
  EXPECT_TRUE(Contains(m, "test.yaml:14:11: analyses: the list of analyses is empty"));
}

TEST(ScenarioErrors, AnalysisWithoutType) {
  const std::string m = error_of(with("  - type: modal\n", "  - modes: 3\n"));
  EXPECT_TRUE(Contains(m, "test.yaml:15:5: analyses[0].type: required key 'type' is missing"));
}

TEST(ScenarioErrors, UnknownSolverAndBadShift) {
  EXPECT_TRUE(Contains(error_of(kBase + "    solver: lanczos\n"), "test.yaml:16:13: analyses[0].solver: unknown solver; got 'lanczos'; allowed: krylov, dense"));
  EXPECT_TRUE(Contains(error_of(kBase + "    shift: sometimes\n"), "analyses[0].shift: expected 'auto' or a number; got 'sometimes'; allowed: auto or a positive number"));
  EXPECT_TRUE(Contains(error_of(kBase + "    shift: .inf\n"), "analyses[0].shift: must be a finite positive number"));
  EXPECT_TRUE(Contains(error_of(kBase + "    shift: -2\n"), "analyses[0].shift: must be a finite positive number"));
}

TEST(ScenarioErrors, ModesAtLeastOne) {
  EXPECT_TRUE(Contains(error_of(kBase + "    modes: 0\n"), "analyses[0].modes: must be at least 1; got '0'"));
}

// ------------------------------------------------------------------------------ overrides
TEST(ScenarioOverrides, Number) {
  const ScenarioSpec s = load_scenario_string(kBase, kName, {"tube.mesh.axial=30", "tube.length=2.5"});
  EXPECT_EQ(s.tube.mesh.axial, 30);
  EXPECT_DOUBLE_EQ(s.tube.length, 2.5);
  EXPECT_EQ(s.origin.at("tube.mesh.axial"), "--set tube.mesh.axial=30");
  EXPECT_EQ(s.origin.at("tube.radius"), "test.yaml:5");
}

TEST(ScenarioOverrides, Vector) {
  const ScenarioSpec s = load_scenario_string(kBase, kName, {"tube.origin=[0,0,1]"});
  EXPECT_EQ(s.tube.origin, Eigen::Vector3d(0.0, 0.0, 1.0));
}

TEST(ScenarioOverrides, LaterOverrideWins) {
  const ScenarioSpec s = load_scenario_string(kBase, kName, {"tube.mesh.axial=30", "tube.mesh.axial=40"});
  EXPECT_EQ(s.tube.mesh.axial, 40);
}

TEST(ScenarioOverrides, WholeMapCreatesSection) {
  const ScenarioSpec s = load_scenario_string(kBase, kName, {"element={quadrature: 6}"});
  EXPECT_EQ(s.element.quadrature, 6);
}

TEST(ScenarioOverrides, EffectiveYamlReflectsOverrides) {
  const ScenarioSpec s = load_scenario_string(kBase, kName, {"tube.mesh.axial=30"});
  EXPECT_TRUE(Contains(s.effective_yaml, "axial: 30"));
  const ScenarioSpec again = load_scenario_string(s.effective_yaml, "effective.yaml");
  EXPECT_EQ(again.tube.mesh.axial, 30);
  EXPECT_DOUBLE_EQ(again.tube.thickness, s.tube.thickness);
}

TEST(ScenarioOverrides, TypoKeyIsNamed) {
  const std::string m = error_of(kBase, {"tube.thicknes=0.002"});
  EXPECT_TRUE(Contains(m, "--set tube.thicknes=0.002: tube.thicknes: unknown key (did you mean 'thickness'?)"));
}

TEST(ScenarioOverrides, BadValueIsLocatedAtOverride) {
  const std::string m = error_of(kBase, {"tube.thickness=0.2"});
  EXPECT_TRUE(Contains(m, "--set tube.thickness=0.2: tube.thickness: must be smaller than the radius; got '0.2'"));
  const std::string m2 = error_of(kBase, {"tube.length=abc"});
  EXPECT_TRUE(Contains(m2, "--set tube.length=abc: tube.length: expected a number; got 'abc'"));
}

TEST(ScenarioOverrides, PathThroughScalar) {
  const std::string m = error_of(kBase, {"tube.length.value=3"});
  EXPECT_TRUE(Contains(m, "--set tube.length.value=3: tube.length.value: 'tube.length' is not a map"));
}

TEST(ScenarioOverrides, MissingParent) {
  const std::string m = error_of(kBase, {"output.file=x.h5"});
  EXPECT_TRUE(Contains(m, "--set output.file=x.h5: output.file: 'output' does not exist"));
}

TEST(ScenarioOverrides, EmptyKeyAndMissingEquals) {
  EXPECT_TRUE(Contains(error_of(kBase, {"tube..length=3"}), "--set tube..length=3: tube..length: empty key"));
  EXPECT_TRUE(Contains(error_of(kBase, {"tube.length"}), "an override needs the form key.path=value"));
}

}  // namespace
// tube.mesh.grading: read with its defaults; a ratio below 1 or an unknown end named with
// file, line and what is allowed.
TEST(ScenarioLoad, MeshGradingIsRead) {
  const auto spec = load_scenario_string(with("    circumferential: 6\n", "    circumferential: 6\n    grading: {ratio: 3.5, toward: tip}\n"), kName);
  EXPECT_EQ(spec.tube.mesh.grading.ratio, 3.5);
  EXPECT_EQ(spec.tube.mesh.grading.toward, spinflate::mesh::AxialGrading::Toward::Tip);
  const auto plain = load_scenario_string(kBase, kName);
  EXPECT_EQ(plain.tube.mesh.grading.ratio, 1.0);
  const auto both = load_scenario_string(with("    circumferential: 6\n", "    circumferential: 6\n    grading: {ratio: 2}\n"), kName);
  EXPECT_EQ(both.tube.mesh.grading.toward, spinflate::mesh::AxialGrading::Toward::Both);
}

TEST(ScenarioErrors, MeshGradingOutOfRange) {
  const std::string m = error_of(with("    circumferential: 6\n", "    circumferential: 6\n    grading: {ratio: 0.5}\n"));
  EXPECT_TRUE(Contains(m, "test.yaml:14:")) << m;
  EXPECT_TRUE(Contains(m, "tube.mesh.grading.ratio: out of range")) << m;
  EXPECT_TRUE(Contains(m, "[1, 100]")) << m;
  const std::string e = error_of(with("    circumferential: 6\n", "    circumferential: 6\n    grading: {ratio: 2, toward: middle}\n"));
  EXPECT_TRUE(Contains(e, "unknown grading end")) << e;
  EXPECT_TRUE(Contains(e, "both (shortest at both end rings), root, tip")) << e;
}

// Bounds before work (issue #13): a mesh whose coordinate count overflows int, and mode counts
// that overflowed the eigensolver's Ritz count, are input errors naming the key.
TEST(ScenarioErrors, CountsAreBoundedBeforeAnythingIsBuilt) {
  const std::string big = error_of(kBase, {"tube.mesh.axial=65536", "tube.mesh.circumferential=65536"});
  EXPECT_TRUE(Contains(big, "tube.mesh.circumferential: the mesh is too large: 65536 x 65536 elements make "
                            "38655295488 coordinates")) << big;
  EXPECT_TRUE(Contains(big, "at most 1500000 coordinates")) << big;
  const std::string wide = error_of(kBase, {"tube.mesh.axial=1431655765", "tube.mesh.circumferential=3"});
  EXPECT_TRUE(Contains(wide, "too large")) << wide;
  EXPECT_NO_THROW(load_scenario_string(kBase, kName, {"tube.mesh.axial=5000", "tube.mesh.circumferential=32"}));
  const std::string modes = error_of(with("  - type: modal\n", "  - type: modal\n    modes: 1073741823\n"));
  EXPECT_TRUE(Contains(modes, "modes: out of range")) << modes;
  EXPECT_TRUE(Contains(modes, "[1, 2000]")) << modes;
}

// tube.imperfection: read with its defaults; a harmonic the mesh cannot resolve, a bow beyond a
// tenth of the length and a wall offset beyond half the radius are errors naming the key.
TEST(ScenarioLoad, ImperfectionIsRead) {
  const auto spec = load_scenario_string(
      with("analyses:\n", "  imperfection: {amplitude: 2.0e-3, harmonic: 2, axial_half_waves: 3, angle: 0.5}\nanalyses:\n"),
      kName);
  EXPECT_EQ(spec.tube.imperfection.amplitude, 2.0e-3);
  EXPECT_EQ(spec.tube.imperfection.harmonic, 2);
  EXPECT_EQ(spec.tube.imperfection.axial_half_waves, 3);
  EXPECT_EQ(spec.tube.imperfection.angle, 0.5);
  const auto bow = load_scenario_string(with("analyses:\n", "  imperfection: {amplitude: 1.0e-3}\nanalyses:\n"), kName);
  EXPECT_EQ(bow.tube.imperfection.harmonic, 1);
  EXPECT_EQ(bow.tube.imperfection.axial_half_waves, 1);
  EXPECT_EQ(load_scenario_string(kBase, kName).tube.imperfection.amplitude, 0.0);
}

TEST(ScenarioErrors, ImperfectionOutOfRange) {
  auto imperfection = [](const std::string& map) { return with("analyses:\n", "  imperfection: " + map + "\nanalyses:\n"); };
  const std::string n = error_of(imperfection("{amplitude: 1.0e-3, harmonic: 4}"));
  EXPECT_TRUE(Contains(n, "test.yaml:14:")) << n;
  EXPECT_TRUE(Contains(n, "tube.imperfection.harmonic: out of range")) << n;
  EXPECT_TRUE(Contains(n, "[0, 3]")) << n;  // 6 around resolve n <= 3
  const std::string bow = error_of(imperfection("{amplitude: 0.5}"));
  EXPECT_TRUE(Contains(bow, "tube.imperfection.amplitude: out of range")) << bow;
  EXPECT_TRUE(Contains(bow, "a tenth of the length")) << bow;
  const std::string wall = error_of(imperfection("{amplitude: 0.03, harmonic: 2}"));
  EXPECT_TRUE(Contains(wall, "half the radius")) << wall;
  const std::string waves = error_of(imperfection("{amplitude: 1.0e-3, axial_half_waves: 61}"));
  EXPECT_TRUE(Contains(waves, "axial_half_waves: out of range")) << waves;
  const std::string missing = error_of(imperfection("{harmonic: 1}"));
  EXPECT_TRUE(Contains(missing, "amplitude")) << missing;
  // A local bump: center and width together, inside the tube, not with half-waves.
  const auto bump = load_scenario_string(imperfection("{amplitude: 1.0e-3, center: 1.0, width: 0.4}"), kName);
  EXPECT_EQ(bump.tube.imperfection.width, 0.4);
  EXPECT_EQ(bump.tube.imperfection.center, 1.0);
  const std::string alone = error_of(imperfection("{amplitude: 1.0e-3, width: 0.4}"));
  EXPECT_TRUE(Contains(alone, "a bump's width without its center")) << alone;
  const std::string past = error_of(imperfection("{amplitude: 1.0e-3, center: 0.1, width: 0.4}"));
  EXPECT_TRUE(Contains(past, "center: the bump does not lie inside the tube")) << past;
  const std::string both = error_of(imperfection("{amplitude: 1.0e-3, center: 1.0, width: 0.4, axial_half_waves: 2}"));
  EXPECT_TRUE(Contains(both, "a bump and axial half-waves together")) << both;
}

// type: onset: its own keys and those of its runs; the ramped parameter, a duration, a
// cross-check and a falling ramp are errors naming the key.
const std::string kOnset = with("  - type: modal\n",
                                "  - type: onset\n"
                                "    parameter: pressure\n"
                                "    to: 40000.0\n"
                                "    ramp_durations: [30, 60]\n"
                                "    output_interval: 0.5\n");

TEST(ScenarioLoad, OnsetIsRead) {
  const auto spec = load_scenario_string(kOnset, kName);
  const auto& o = std::get<OnsetAnalysisSpec>(spec.analyses[0]);
  EXPECT_EQ(std::string(analysis_type(spec.analyses[0])), "onset");
  EXPECT_EQ(o.parameter, OnsetAnalysisSpec::Parameter::Pressure);
  EXPECT_EQ(o.from, 0.0);
  EXPECT_EQ(o.to, 40000.0);
  EXPECT_EQ(o.ramp_durations, (std::vector<double>{30.0, 60.0}));
  EXPECT_EQ(o.criterion, OnsetAnalysisSpec::Criterion::Southwell);
  EXPECT_EQ(o.window_low, 0.3);
  EXPECT_EQ(o.window_high, 0.9);
  EXPECT_FALSE(o.reference.has_value());
  EXPECT_EQ(o.transient.output_interval, 0.5);
  const auto spin = load_scenario_string(kOnset, kName, {"analyses.0.parameter=spin", "analyses.0.to=3"});
  EXPECT_EQ(std::get<OnsetAnalysisSpec>(spin.analyses[0]).transient.frame, TransientAnalysisSpec::Frame::Rotating);
}

TEST(ScenarioErrors, OnsetKeys) {
  const std::string ramped = error_of(kOnset + "    pressure: 100.0\n");
  EXPECT_TRUE(Contains(ramped, "analyses[0].pressure: not an onset key")) << ramped;
  const std::string duration = error_of(kOnset + "    duration: 10.0\n");
  EXPECT_TRUE(Contains(duration, "analyses[0].duration: not an onset key")) << duration;
  const std::string check = error_of(kOnset + "    cross_check: {points: 4}\n");
  EXPECT_TRUE(Contains(check, "its own cross-check")) << check;
  const std::string falling = error_of(kOnset, {"analyses.0.from=50000"});
  EXPECT_TRUE(Contains(falling, "analyses[0].to: the ramp does not rise")) << falling;
  const std::string zero = error_of(kOnset, {"analyses.0.ramp_durations=0"});
  EXPECT_TRUE(Contains(zero, "ramp_durations: a ramp of zero duration")) << zero;
  const std::string window = error_of(kOnset + "    window: [0.9, 0.3]\n");
  EXPECT_TRUE(Contains(window, "analyses[0].window: out of range")) << window;
  const std::string needs = error_of(kOnset + "    criterion: deflection\n");
  EXPECT_TRUE(Contains(needs, "deflection")) << needs;
  const std::string kind = error_of(with("  - type: modal\n", "  - type: onsets\n"));
  EXPECT_TRUE(Contains(kind, "modal, sweep, transient, onset")) << kind;
  EXPECT_EQ(std::get<OnsetAnalysisSpec>(load_scenario_string(kOnset + "    reference: 4.0e4\n", kName).analyses[0]).reference, 4.0e4);
  const std::string stop = error_of(kOnset + "    stop_at: 0.5\n");
  EXPECT_TRUE(Contains(stop, "analyses[0].stop_at: out of range")) << stop;
  EXPECT_EQ(std::get<OnsetAnalysisSpec>(load_scenario_string(kOnset + "    stop_at: 1.2\n", kName).analyses[0]).stop_at, 1.2);
}

// An onset over thrust: every thruster's force is the ramp (a thruster's own `force` is an error
// naming the key), at least one thruster, from the equilibrium unless `initial` says otherwise;
// the level criteria by name.
TEST(ScenarioLoad, OnsetOverThrust) {
  const std::string base = with("  - type: modal\n",
                                "  - type: onset\n"
                                "    parameter: thrust\n"
                                "    to: 0.5\n"
                                "    ramp_durations: [30]\n"
                                "    output_interval: 0.5\n");
  const std::string thruster = "    thrusters: [{body: hub, point: [1, 0, 0], direction: [0, 2, 0]}]\n";
  const auto spec = load_scenario_string(base + thruster + "    criterion: slack\n", kName);
  const auto& o = std::get<OnsetAnalysisSpec>(spec.analyses[0]);
  EXPECT_EQ(o.parameter, OnsetAnalysisSpec::Parameter::Thrust);
  EXPECT_EQ(o.criterion, OnsetAnalysisSpec::Criterion::Slack);
  EXPECT_EQ(o.transient.initial, TransientAnalysisSpec::Initial::Equilibrium);
  ASSERT_EQ(o.transient.thrusters.size(), 1u);
  EXPECT_EQ(o.transient.thrusters[0].direction, Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(o.transient.frame, TransientAnalysisSpec::Frame::Inertial);
  const auto rest = load_scenario_string(base + thruster + "    initial: rest\n", kName);
  EXPECT_EQ(std::get<OnsetAnalysisSpec>(rest.analyses[0]).transient.initial, TransientAnalysisSpec::Initial::Rest);
  for (const auto& [word, c] : {std::pair{"buckling", OnsetAnalysisSpec::Criterion::Buckling},
                                std::pair{"wrinkle", OnsetAnalysisSpec::Criterion::Wrinkle}})
    EXPECT_EQ(std::get<OnsetAnalysisSpec>(
                  load_scenario_string(base + thruster + "    criterion: " + word + "\n", kName).analyses[0])
                  .criterion,
              c);
  const std::string own = error_of(base + "    thrusters: [{body: hub, point: [1, 0, 0], direction: [0, 1, 0], force: 2.0}]\n");
  EXPECT_TRUE(Contains(own, "force: not a key of a thruster in an onset over thrust")) << own;
  const std::string none = error_of(base);
  EXPECT_TRUE(Contains(none, "an onset over thrust without thrusters")) << none;
  const std::string unknown = error_of(base + thruster + "    criterion: slak\n");
  EXPECT_TRUE(Contains(unknown, "slack")) << unknown;
  const std::string negative = error_of(base + thruster, {"analyses.0.to=-1"});
  EXPECT_TRUE(Contains(negative, "a thruster force")) << negative;
}

// An onset over load: the factor on the runs' `loads` (a load's own `scale` is an error naming
// the key), at least one load.
TEST(ScenarioLoad, OnsetOverLoad) {
  const std::string base = with("  - type: modal\n",
                                "  - type: onset\n"
                                "    parameter: load\n"
                                "    to: 2.0\n"
                                "    ramp_durations: [30]\n"
                                "    output_interval: 0.5\n");
  const auto spec = load_scenario_string(base + "    loads: [{body: hub, torque: [0, 1, 0]}]\n", kName);
  const auto& o = std::get<OnsetAnalysisSpec>(spec.analyses[0]);
  EXPECT_EQ(o.parameter, OnsetAnalysisSpec::Parameter::Load);
  EXPECT_EQ(o.transient.initial, TransientAnalysisSpec::Initial::Equilibrium);
  ASSERT_EQ(o.transient.loads.size(), 1u);
  const std::string own = error_of(base + "    loads: [{body: hub, torque: [0, 1, 0], scale: 2.0}]\n");
  EXPECT_TRUE(Contains(own, "scale: not a key of a load in an onset over load")) << own;
  const std::string none = error_of(base);
  EXPECT_TRUE(Contains(none, "an onset over load without loads")) << none;
}

// type: stability_map: the onset keys, `held` values of the other parameter, one reference per
// point; every point starts from its equilibrium, a held spin turns the frame.
const std::string kMap = with("  - type: modal\n",
                              "  - type: stability_map\n"
                              "    parameter: spin\n"
                              "    to: 12.0\n"
                              "    held: [0, 10000, 20000]\n"
                              "    ramp_durations: [40, 80]\n"
                              "    output_interval: 0.5\n");

TEST(ScenarioLoad, StabilityMapIsRead) {
  const auto spec = load_scenario_string(kMap + "    references: [11, 9.7, 7.9]\n    threads: 2\n", kName);
  EXPECT_EQ(std::string(analysis_type(spec.analyses[0])), "stability_map");
  const auto& m = std::get<StabilityMapSpec>(spec.analyses[0]);
  EXPECT_EQ(m.held, (std::vector<double>{0.0, 10000.0, 20000.0}));
  EXPECT_EQ(m.references, (std::vector<double>{11.0, 9.7, 7.9}));
  EXPECT_EQ(m.threads, 2);
  EXPECT_EQ(m.onset.parameter, OnsetAnalysisSpec::Parameter::Spin);
  EXPECT_EQ(m.onset.to, 12.0);
  EXPECT_EQ(m.onset.transient.frame, TransientAnalysisSpec::Frame::Rotating);
  EXPECT_EQ(m.onset.transient.initial, TransientAnalysisSpec::Initial::Equilibrium);
  const auto over_spin = load_scenario_string(
      kMap, kName, {"analyses.0.parameter=pressure", "analyses.0.to=40000", "analyses.0.held=[0, 2, 4]"});
  const auto& p = std::get<StabilityMapSpec>(over_spin.analyses[0]);
  EXPECT_EQ(p.onset.transient.frame, TransientAnalysisSpec::Frame::Rotating);  // the held spin turns the frame
  EXPECT_TRUE(p.references.empty());
}

TEST(ScenarioErrors, StabilityMapKeys) {
  const std::string held = error_of(kMap + "    pressure: 100.0\n");
  EXPECT_TRUE(Contains(held, "analyses[0].pressure: not a stability map key: a stability map holds it")) << held;
  const std::string one = error_of(kMap + "    reference: 11.0\n");
  EXPECT_TRUE(Contains(one, "one per point, `references`")) << one;
  const std::string count = error_of(kMap + "    references: [11, 9.7]\n");
  EXPECT_TRUE(Contains(count, "analyses[0].references: 2 references for 3 points")) << count;
  const std::string order = error_of(kMap, {"analyses.0.held=[0, 20000, 10000]"});
  EXPECT_TRUE(Contains(order, "analyses[0].held: the values do not increase")) << order;
  const std::string range = error_of(kMap, {"analyses.0.held=[0, 2e10]"});
  EXPECT_TRUE(Contains(range, "a gauge pressure in [0, 1e10] (Pa)")) << range;
  const std::string missing = error_of(with("  - type: modal\n", "  - type: stability_map\n    parameter: spin\n"
                                            "    to: 12.0\n    ramp_durations: [40]\n    output_interval: 0.5\n"));
  EXPECT_TRUE(Contains(missing, "held")) << missing;
  const std::string rest = error_of(kMap + "    initial: rest\n");
  EXPECT_TRUE(Contains(rest, "analyses[0].initial: a stability map starts each point from its equilibrium")) << rest;
  const std::string typo = error_of(kMap + "    helds: [1]\n");
  EXPECT_TRUE(Contains(typo, "helds")) << typo;
  std::string many = "[";
  for (int k = 0; k <= 100; ++k) many += (k ? ", " : "") + std::to_string(k);
  const std::string big = error_of(kMap, {"analyses.0.held=" + many + "]"});
  EXPECT_TRUE(Contains(big, "analyses[0].held: too many points (101)")) << big;
}

// A map over a structure key (`held_key`): plain numbers, the ramped parameter's keys left as
// written; a malformed key or one outside the structure is refused.
TEST(ScenarioLoad, StabilityMapOverAStructureKey) {
  const auto spec = load_scenario_string(kMap + "    held_key: tube.thickness\n", kName, {"analyses.0.held=[8e-4, 1e-3]"});
  const auto& m = std::get<StabilityMapSpec>(spec.analyses[0]);
  EXPECT_EQ(m.held_key, "tube.thickness");
  EXPECT_EQ(m.held, (std::vector<double>{8e-4, 1e-3}));
  const std::string output = error_of(kMap + "    held_key: output.file\n");
  EXPECT_TRUE(Contains(output, "analyses[0].held_key: 'output' is not part of the structure")) << output;
  const std::string bad = error_of(kMap + "    held_key: \"tube thickness\"\n");
  EXPECT_TRUE(Contains(bad, "analyses[0].held_key: not a key path")) << bad;
}

// Bounds before work (issue #13): the frame count duration / output_interval is bounded and an
// interval longer than the run is an error, for a transient and for every ramp of an onset study.
TEST(ScenarioErrors, FrameCountIsBounded) {
  auto transient = [](const std::string& duration, const std::string& interval) {
    return with("  - type: modal\n", "  - type: transient\n    duration: " + duration + "\n    output_interval: " + interval + "\n");
  };
  const std::string many = error_of(transient("3.0e9", "0.5"));
  EXPECT_TRUE(Contains(many, "analyses[0].output_interval: too many frames: 6e+09")) << many;
  EXPECT_TRUE(Contains(many, "[duration / 1e+07, duration]")) << many;
  const std::string fine = error_of(transient("30.0", "1.0e-10"));
  EXPECT_TRUE(Contains(fine, "too many frames")) << fine;
  const std::string longer = error_of(transient("30.0", "1.0e300"));
  EXPECT_TRUE(Contains(longer, "analyses[0].output_interval: longer than the run")) << longer;
  EXPECT_NO_THROW(load_scenario_string(transient("30.0", "30.0"), kName));
  const std::string ramp = error_of(kOnset, {"analyses.0.ramp_durations=[30, 0.1]"});
  EXPECT_TRUE(Contains(ramp, "longer than the run")) << ramp;
}

// Input edge cases (issue #13): a second document is an error, not ignored; control characters
// in echoed input are escaped and long values cut (yaml-cpp itself refuses keys over 1 kB); the duplicate-key check handles a map of
// 100 000 keys (it was quadratic: 67 s; the message names the first unknown key); a file larger
// than kMaxScenarioBytes — /dev/zero given by mistake — is refused before it is read whole.
TEST(ScenarioErrors, SecondDocumentIsAnError) {
  const std::string m = error_of(kBase + "---\nscenario: other\n");
  EXPECT_TRUE(Contains(m, "a second YAML document (after '---'): a scenario is one document")) << m;
  EXPECT_NO_THROW(load_scenario_string(kBase + "---\n", kName));  // an empty trailing document says nothing
}

TEST(ScenarioErrors, EchoedInputIsEscapedAndCut) {
  const std::string ctl = error_of(with("scenario: unit_tube\n", "scenario: \"a\\x1b[2Jb\"\n"));
  EXPECT_TRUE(Contains(ctl, "got 'a\\x1b[2Jb'")) << ctl;
  EXPECT_EQ(ctl.find('\x1b'), std::string::npos);
  const std::string long_value(100000, 'x');
  const std::string cut = error_of(with("  radius: 0.05\n", "  radius: " + long_value + "\n"));
  EXPECT_TRUE(Contains(cut, "xxx...'")) << cut.substr(0, 400);
  EXPECT_LT(cut.size(), 1000u);
}

TEST(ScenarioErrors, ManyKeysAndHugeFiles) {
  std::string many = "scenario: x\ntube:\n";
  for (int k = 0; k < 100000; ++k) many += "  k" + std::to_string(k) + ": 1\n";
  const std::string m = error_of(many);
  EXPECT_TRUE(Contains(m, "test.yaml:3:3: tube.k0: unknown key")) << m.substr(0, 300);
  const std::string dup = error_of(many + "  k99999: 2\n");
  EXPECT_TRUE(Contains(dup, "tube.k99999: duplicate key")) << dup.substr(0, 300);
  try {
    load_scenario_file("/dev/zero");
    ADD_FAILURE() << "/dev/zero was accepted";
  } catch (const ScenarioError& e) {
    EXPECT_TRUE(Contains(e.what(), "/dev/zero: the scenario file is larger than 16 MiB")) << e.what();
  }
}

// A scenario whose one analysis is a transient of `duration` seconds with the `extra` keys (each
// line indented as an analysis key), and that transient as loaded.
std::string transient_scenario(const std::string& extra, const std::string& duration = "1.0") {
  return with("  - type: modal\n", "  - type: transient\n    duration: " + duration + "\n    output_interval: 0.5\n" + extra);
}
TransientAnalysisSpec loaded_transient(const std::string& yaml) {
  return std::get<TransientAnalysisSpec>(load_scenario_string(yaml, kName).analyses.at(0));
}

// A transient's loads fixed in space: force, torque, point and a dimensionless scale profile
// (default 1); a load with neither force nor torque, or an unknown key, is an error naming it.
TEST(ScenarioLoad, TransientLoadsFixedInSpace) {
  const auto t = loaded_transient(transient_scenario(
      "    loads: [{body: hub, torque: [0, 0, 2.0], force: [1, 0, 0], point: [0.1, 0, 0], scale: {from: 0, to: 1, duration: 2}}]\n"));
  ASSERT_EQ(t.loads.size(), 1u);
  EXPECT_EQ(t.loads[0].body, "hub");
  EXPECT_EQ(t.loads[0].torque, Eigen::Vector3d(0, 0, 2.0));
  EXPECT_EQ(t.loads[0].force, Eigen::Vector3d(1, 0, 0));
  ASSERT_TRUE(t.loads[0].point.has_value());
  EXPECT_DOUBLE_EQ(t.loads[0].scale.at(2.0), 1.0);
  EXPECT_DOUBLE_EQ(t.loads[0].scale.at(0.0), 0.0);
  const auto plain = loaded_transient(transient_scenario("    loads: [{body: hub, force: [0, 1, 0]}]\n"));
  EXPECT_DOUBLE_EQ(plain.loads.at(0).scale.at(5.0), 1.0);
  const std::string empty = error_of(transient_scenario("    loads: [{body: hub}]\n"));
  EXPECT_TRUE(Contains(empty, "a load with neither torque nor force")) << empty;
  const std::string key = error_of(transient_scenario("    loads: [{body: hub, force: [0, 1, 0], follows: body}]\n"));
  EXPECT_TRUE(Contains(key, "follows")) << key;
}

// The transient's linear solver (docs/scenario_reference.md): the four choices are read; the
// reduced solver needs the index-3 form, whose first rows it eliminates.
TEST(ScenarioErrors, LinearSolverChoices) {
  const auto transient = [](const std::string& extra) { return transient_scenario(extra); };
  using L = TransientAnalysisSpec::LinearSolver;
  const std::pair<const char*, L> choices[] = {{"auto", L::Auto}, {"klu", L::Klu}, {"klu_no_btf", L::KluNoBtf}};
  for (const auto& [text, value] : choices) {
    EXPECT_EQ(loaded_transient(transient(std::string("    linear_solver: ") + text + "\n")).linear_solver, value) << text;
  }
  EXPECT_EQ(loaded_transient(transient("    formulation: index3\n    linear_solver: reduced\n")).linear_solver, L::Reduced);
  const std::string ggl = error_of(transient("    formulation: index2\n    linear_solver: reduced\n"));
  EXPECT_TRUE(Contains(ggl, "analyses[0].linear_solver: reduced needs formulation: index3")) << ggl;
  const std::string bad = error_of(transient("    linear_solver: pardiso\n"));
  EXPECT_TRUE(Contains(bad, "analyses[0].linear_solver: unknown linear solver; got 'pardiso'")) << bad;
}

// The Newton policy (docs/scenario_reference.md): defaults are SUNDIALS' own, values are read,
// out-of-range ones are refused with what is allowed.
TEST(ScenarioErrors, NewtonPolicy) {
  const auto transient = [](const std::string& extra) { return transient_scenario(extra); };
  const auto plain = loaded_transient(transient(""));
  EXPECT_EQ(plain.jacobian_refresh, 0.25);
  EXPECT_EQ(plain.max_newton_iterations, 4);
  const auto set = loaded_transient(transient("    jacobian_refresh: 0.5\n    max_newton_iterations: 6\n"));
  EXPECT_EQ(set.jacobian_refresh, 0.5);
  EXPECT_EQ(set.max_newton_iterations, 6);
  const std::string refresh = error_of(transient("    jacobian_refresh: 1.5\n"));
  EXPECT_TRUE(Contains(refresh, "analyses[0].jacobian_refresh: out of range")) << refresh;
  EXPECT_TRUE(Contains(refresh, "a fraction in (0, 1)")) << refresh;
  const std::string iterations = error_of(transient("    max_newton_iterations: 0\n"));
  EXPECT_TRUE(Contains(iterations, "analyses[0].max_newton_iterations")) << iterations;
}

// The growth fit (docs/scenario_reference.md): off by default; from and until read; a start at or
// after the run's end, a negative amplitude and an unknown key are refused.
TEST(ScenarioErrors, GrowthFit) {
  const auto transient = [](const std::string& extra) { return transient_scenario(extra, "2.0"); };
  EXPECT_FALSE(loaded_transient(transient("")).growth_fit);
  const auto g = loaded_transient(transient("    growth_fit: {from: 1.0, until: 0.05}\n"));
  EXPECT_TRUE(g.growth_fit);
  EXPECT_EQ(g.growth_from, 1.0);
  EXPECT_EQ(g.growth_until, 0.05);
  const std::string late = error_of(transient("    growth_fit: {from: 2.0}\n"));
  EXPECT_TRUE(Contains(late, "analyses[0].growth_fit.from: at or after the run's end")) << late;
  const std::string negative = error_of(transient("    growth_fit: {until: -1}\n"));
  EXPECT_TRUE(Contains(negative, "analyses[0].growth_fit.until")) << negative;
  const std::string unknown = error_of(transient("    growth_fit: {form: 1.0}\n"));
  EXPECT_TRUE(Contains(unknown, "form")) << unknown;
}


// `type: static` (docs/scenario_reference.md): loads and path keys read; a load with neither
// torque nor force, an empty list, an out-of-range factor and unknown keys are refused.
TEST(ScenarioErrors, StaticLoadPath) {
  const auto statics = [](const std::string& extra) {
    return with("  - type: modal\n", "  - type: static\n" + extra);
  };
  const std::string loads = "    loads: [{body: tip, torque: [0, 2.5, 0]}]\n";
  const auto st = std::get<StaticAnalysisSpec>(load_scenario_string(statics(loads + "    to: 1.5\n"), kName).analyses.at(0));
  ASSERT_EQ(st.loads.size(), 1u);
  EXPECT_EQ(st.loads[0].body, "tip");
  EXPECT_EQ(st.loads[0].torque.y(), 2.5);
  EXPECT_FALSE(st.loads[0].point.has_value());
  EXPECT_EQ(st.to, 1.5);
  EXPECT_EQ(st.steps_past_limit, 3);
  const std::string none = error_of(statics("    loads: [{body: tip}]\n"));
  EXPECT_TRUE(Contains(none, "analyses[0].loads[0]: a load with neither torque nor force")) << none;
  const std::string empty = error_of(statics("    loads: []\n"));
  EXPECT_TRUE(Contains(empty, "analyses[0].loads: the list of loads is empty")) << empty;
  const std::string missing = error_of(statics("    to: 2.0\n"));
  EXPECT_TRUE(Contains(missing, "loads")) << missing;
  const std::string to = error_of(statics(loads + "    to: -1\n"));
  EXPECT_TRUE(Contains(to, "analyses[0].to: out of range")) << to;
  const std::string step = error_of(statics(loads + "    to: 0.5\n    initial_step: 0.8\n"));
  EXPECT_TRUE(Contains(step, "analyses[0].initial_step: out of range")) << step;
  const std::string key = error_of(statics(loads + "    duration: 3\n"));
  EXPECT_TRUE(Contains(key, "duration")) << key;
}

// stop_rotation (docs/scenario_reference.md): body and angle read; an angle outside (0, π] and
// unknown keys are refused; an onset study does not take it.
TEST(ScenarioErrors, StopRotation) {
  const auto t = loaded_transient(transient_scenario("    stop_rotation: {body: tip, angle: 0.3}\n"));
  EXPECT_EQ(t.stop_body, "tip");
  EXPECT_EQ(t.stop_rotation, 0.3);
  const std::string big = error_of(transient_scenario("    stop_rotation: {body: tip, angle: 4}\n"));
  EXPECT_TRUE(Contains(big, "analyses[0].stop_rotation.angle: out of range")) << big;
  const std::string key = error_of(transient_scenario("    stop_rotation: {body: tip, angel: 0.3}\n"));
  EXPECT_TRUE(Contains(key, "angel")) << key;
}

}  // namespace spinflate::scenario
