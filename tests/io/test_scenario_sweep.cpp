// Scenario loading of `type: sweep`, the modal keys pressure / linearization, tube.caps and
// --set with list indices: values and defaults, then one test per class of user error, each
// checking that the one-line message names the file, line, column, key path, value and what is
// allowed.
#include "core/scenario/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace spinflate::scenario {
namespace {

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess() << "'" << text << "' contains '" << part << "'";
  return ::testing::AssertionFailure() << "'" << text << "'\n    does not contain\n'" << part << "'";
}

// Line numbers matter: the error tests below refer to them.
const std::string kSweep =
    "scenario: sweep_unit\n"                                                      // 1
    "bodies:\n"                                                                   // 2
    "  - name: hub\n"                                                             // 3
    "    shape: box\n"                                                            // 4
    "    mass: 20.0\n"                                                            // 5
    "    edges: [0.4, 0.4, 0.4]\n"                                                // 6
    "    centroid: [0, 0, 0]\n"                                                   // 7
    "    support: {type: revolute, axis: [0, 0, 1]}\n"                            // 8
    "  - name: sub\n"                                                             // 9
    "    shape: box\n"                                                            // 10
    "    mass: 5.0\n"                                                             // 11
    "    edges: [0.4, 0.4, 0.4]\n"                                                // 12
    "    centroid: [3.4, 0, 0]\n"                                                 // 13
    "tube:\n"                                                                     // 14
    "  length: 3.0\n"                                                             // 15
    "  radius: 0.05\n"                                                            // 16
    "  thickness: 1.0e-3\n"                                                       // 17
    "  origin: [0.2, 0, 0]\n"                                                     // 18
    "  material: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 1600.0}\n"  // 19
    "  mesh: {axial: 10, circumferential: 6}\n"                                   // 20
    "  ends: {root: hub, tip: sub}\n"                                             // 21
    "analyses:\n"                                                                 // 22
    "  - type: sweep\n"                                                           // 23
    "    parameter: spin\n"                                                       // 24
    "    from: 0.0\n"                                                             // 25
    "    to: 4.0\n"                                                               // 26
    "    points: 5\n";                                                            // 27
// Appended keys start at line 28.

const std::string kName = "s.yaml";

// `base` with the first occurrence of `from` replaced by `to` (which must exist).
std::string with(const std::string& from, const std::string& to, const std::string& base = kSweep) {
  const std::size_t at = base.find(from);
  if (at == std::string::npos) throw std::logic_error("test bug: '" + from + "' not in the base text");
  return base.substr(0, at) + to + base.substr(at + from.size());
}

// kSweep with the from/to/points lines replaced by `lines` (which start at line 25).
std::string swept(const std::string& lines) { return with("    from: 0.0\n    to: 4.0\n    points: 5\n", lines); }

// The message of the ScenarioError that loading `text` throws; fails the test if none.
std::string error_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    load_scenario_string(text, kName, overrides);
  } catch (const ScenarioError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "message is not one line: " << message;
    return message;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a ScenarioError (" << typeid(e).name() << "): " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no ScenarioError for:\n" << text;
  return "";
}

const SweepAnalysisSpec& sweep_of(const ScenarioSpec& s) { return std::get<SweepAnalysisSpec>(s.analyses.at(0)); }

// ------------------------------------------------------------------------------ valid sweeps
TEST(ScenarioSweep, FromToPointsGivesEvenlySpacedValues) {
  const ScenarioSpec s = load_scenario_string(kSweep, kName);
  ASSERT_EQ(s.analyses.size(), 1u);
  EXPECT_EQ(std::string(analysis_type(s.analyses[0])), "sweep");
  const SweepAnalysisSpec& w = sweep_of(s);
  EXPECT_EQ(w.parameter, SweepAnalysisSpec::Parameter::Spin);
  ASSERT_EQ(w.values.size(), 5u);
  for (int k = 0; k < 5; ++k) EXPECT_DOUBLE_EQ(w.values[static_cast<size_t>(k)], 1.0 * k) << k;
  EXPECT_EQ(w.lines, std::vector<double>{0.0});  // default: one line at zero pressure
}

TEST(ScenarioSweep, EndpointsAreExact) {
  const ScenarioSpec s = load_scenario_string(swept("    from: 0.3\n    to: 2.5e3\n    points: 7\n"), kName);
  const SweepAnalysisSpec& w = sweep_of(s);
  ASSERT_EQ(w.values.size(), 7u);
  EXPECT_EQ(w.values.front(), 0.3);
  EXPECT_DOUBLE_EQ(w.values.back(), 2.5e3);  // from + (to - from)·k/(points - 1): within round-off of `to`
  EXPECT_DOUBLE_EQ(w.values[3], 0.3 + (2.5e3 - 0.3) / 2);
  for (size_t k = 1; k < w.values.size(); ++k) EXPECT_GT(w.values[k], w.values[k - 1]);
}

TEST(ScenarioSweep, Defaults) {
  const ScenarioSpec s = load_scenario_string(kSweep, kName);
  const SweepAnalysisSpec& w = sweep_of(s);
  EXPECT_EQ(w.modes, 10);
  EXPECT_EQ(w.track, 0);
  EXPECT_EQ(w.linearization, LinearizationSpec::Correct);
  EXPECT_EQ(w.solver, ModalAnalysisSpec::Solver::Krylov);
  EXPECT_FALSE(w.shift.has_value());
  EXPECT_DOUBLE_EQ(w.critical_tolerance, 1e-3);
  EXPECT_EQ(w.threads, 0);
}

TEST(ScenarioSweep, ValuesList) {
  const ScenarioSpec s = load_scenario_string(swept("    values: [0.0, 0.5, 2.0, 10]\n"), kName);
  EXPECT_EQ(sweep_of(s).values, (std::vector<double>{0.0, 0.5, 2.0, 10.0}));
  EXPECT_EQ(s.origin.at("analyses[0].values[2]"), "s.yaml:25");
}

TEST(ScenarioSweep, FixedScalarIsOneLine) {
  const ScenarioSpec s = load_scenario_string(kSweep + "    pressure: 2000.0\n", kName);
  EXPECT_EQ(sweep_of(s).lines, std::vector<double>{2000.0});
  EXPECT_EQ(s.origin.at("analyses[0].pressure"), "s.yaml:28");
}

TEST(ScenarioSweep, FixedListIsOneLineEach) {
  const ScenarioSpec s = load_scenario_string(kSweep + "    pressure: [0.0, 2000.0, 5.0e4]\n", kName);
  EXPECT_EQ(sweep_of(s).lines, (std::vector<double>{0.0, 2000.0, 5.0e4}));
}

TEST(ScenarioSweep, PressureSweepWithSpinLines) {
  const std::string text = with("parameter: spin", "parameter: pressure",
                                swept("    from: 0.0\n    to: 2.5e5\n    points: 3\n    spin: [0.0, 0.5]\n"));
  const ScenarioSpec s = load_scenario_string(text, kName);
  const SweepAnalysisSpec& w = sweep_of(s);
  EXPECT_EQ(w.parameter, SweepAnalysisSpec::Parameter::Pressure);
  EXPECT_EQ(w.values, (std::vector<double>{0.0, 1.25e5, 2.5e5}));
  EXPECT_EQ(w.lines, (std::vector<double>{0.0, 0.5}));
}

TEST(ScenarioSweep, EveryOptionalKeyIsRead) {
  const std::string text = kSweep +
                           "    pressure: 2000.0\n"
                           "    modes: 4\n"
                           "    track: 8\n"
                           "    linearization: seed\n"
                           "    solver: dense\n"
                           "    shift: 12.5\n"
                           "    critical_tolerance: 0.01\n"
                           "    threads: 2\n";
  const ScenarioSpec s = load_scenario_string(text, kName);
  const SweepAnalysisSpec& w = sweep_of(s);
  EXPECT_EQ(w.modes, 4);
  EXPECT_EQ(w.track, 8);
  EXPECT_EQ(w.linearization, LinearizationSpec::Seed);
  EXPECT_EQ(w.solver, ModalAnalysisSpec::Solver::Dense);
  ASSERT_TRUE(w.shift.has_value());
  EXPECT_DOUBLE_EQ(*w.shift, 12.5);
  EXPECT_DOUBLE_EQ(w.critical_tolerance, 0.01);
  EXPECT_EQ(w.threads, 2);
}

TEST(ScenarioSweep, TrackEqualToModesAndToleranceBoundsAccepted) {
  const ScenarioSpec s = load_scenario_string(kSweep + "    modes: 6\n    track: 6\n    critical_tolerance: 0.1\n", kName);
  const SweepAnalysisSpec& w = sweep_of(s);
  EXPECT_EQ(w.track, 6);
  EXPECT_DOUBLE_EQ(w.critical_tolerance, 0.1);
  EXPECT_FALSE(sweep_of(load_scenario_string(kSweep + "    shift: auto\n", kName)).shift.has_value());
  EXPECT_EQ(sweep_of(load_scenario_string(kSweep + "    solver: null_space\n", kName)).solver,
            ModalAnalysisSpec::Solver::NullSpace);
}

TEST(ScenarioSweep, OriginRecordsSweepKeys) {
  const ScenarioSpec s = load_scenario_string(kSweep + "    linearization: seed\n", kName);
  EXPECT_EQ(s.origin.at("analyses[0].parameter"), "s.yaml:24");
  EXPECT_EQ(s.origin.at("analyses[0].to"), "s.yaml:26");
  EXPECT_EQ(s.origin.at("analyses[0].points"), "s.yaml:27");
  EXPECT_EQ(s.origin.at("analyses[0].linearization"), "s.yaml:28");
  EXPECT_EQ(s.origin.count("analyses[0].critical_tolerance"), 0u);  // defaulted
}

TEST(ScenarioSweep, ModalAndSweepInOneScenario) {
  const ScenarioSpec s = load_scenario_string(kSweep + "  - type: modal\n    modes: 4\n", kName);
  ASSERT_EQ(s.analyses.size(), 2u);
  EXPECT_EQ(std::string(analysis_type(s.analyses[0])), "sweep");
  EXPECT_EQ(std::string(analysis_type(s.analyses[1])), "modal");
  EXPECT_EQ(std::get<ModalAnalysisSpec>(s.analyses[1]).modes, 4);
}

TEST(ScenarioSweep, ShippedSpinSweep) {
  const std::string path = std::string(SPINFLATE_SOURCE_DIR) + "/scenarios/spin_sweep.yaml";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  const ScenarioSpec s = load_scenario_file(path);
  ASSERT_EQ(s.analyses.size(), 1u);
  const SweepAnalysisSpec& w = sweep_of(s);
  EXPECT_EQ(w.parameter, SweepAnalysisSpec::Parameter::Spin);
  ASSERT_EQ(w.values.size(), 26u);
  EXPECT_DOUBLE_EQ(w.values.front(), 0.0);
  EXPECT_DOUBLE_EQ(w.values[1], 1.0);
  EXPECT_DOUBLE_EQ(w.values.back(), 25.0);
  EXPECT_EQ(w.lines, std::vector<double>{2000.0});
  EXPECT_EQ(w.modes, 10);
  EXPECT_EQ(w.linearization, LinearizationSpec::Correct);
  EXPECT_TRUE(s.tube.caps);
}

TEST(ScenarioSweep, ShippedPressureSweep) {
  const std::string path = std::string(SPINFLATE_SOURCE_DIR) + "/scenarios/pressure_sweep.yaml";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not present";
  const ScenarioSpec s = load_scenario_file(path, {"analyses.0.linearization=seed"});
  const SweepAnalysisSpec& w = sweep_of(s);
  EXPECT_EQ(w.parameter, SweepAnalysisSpec::Parameter::Pressure);
  ASSERT_EQ(w.values.size(), 26u);
  EXPECT_DOUBLE_EQ(w.values.back(), 2.5e5);
  EXPECT_EQ(w.lines, std::vector<double>{0.5});
  EXPECT_EQ(w.linearization, LinearizationSpec::Seed);
}

// ------------------------------------------------------------------------------ tube.caps, modal keys
TEST(ScenarioCaps, DefaultTrueAndFalseRead) {
  EXPECT_TRUE(load_scenario_string(kSweep, kName).tube.caps);
  const ScenarioSpec s = load_scenario_string(with("  ends: {root: hub, tip: sub}\n",
                                                   "  ends: {root: hub, tip: sub}\n  caps: false\n"), kName);
  EXPECT_FALSE(s.tube.caps);
  EXPECT_EQ(s.origin.at("tube.caps"), "s.yaml:22");
}

TEST(ScenarioCaps, NotABoolean) {
  const std::string m = error_of(with("  ends: {root: hub, tip: sub}\n", "  ends: {root: hub, tip: sub}\n  caps: maybe\n"));
  EXPECT_TRUE(Contains(m, "s.yaml:22:9: tube.caps: expected a boolean; got 'maybe'; allowed: true or false"));
  EXPECT_TRUE(Contains(error_of(with("  ends: {root: hub, tip: sub}\n", "  ends: {root: hub, tip: sub}\n  caps: 1\n")),
                       "tube.caps: expected a boolean; got '1'"));
}

const std::string kModal = with("  - type: sweep\n    parameter: spin\n    from: 0.0\n    to: 4.0\n    points: 5\n",
                                "  - type: modal\n");  // line 23; appended keys from line 24

TEST(ScenarioModal, PressureAndLinearizationRead) {
  const ScenarioSpec s =
      load_scenario_string(kModal + "    spin: 1.5\n    pressure: 2000.0\n    linearization: seed\n", kName);
  const ModalAnalysisSpec& m = std::get<ModalAnalysisSpec>(s.analyses.at(0));
  EXPECT_DOUBLE_EQ(m.spin, 1.5);
  EXPECT_DOUBLE_EQ(m.pressure, 2000.0);
  EXPECT_EQ(m.linearization, LinearizationSpec::Seed);
  EXPECT_EQ(s.origin.at("analyses[0].pressure"), "s.yaml:25");
}

TEST(ScenarioModal, PressureAndLinearizationDefaults) {
  const ScenarioSpec s = load_scenario_string(kModal, kName);
  const ModalAnalysisSpec& m = std::get<ModalAnalysisSpec>(s.analyses.at(0));
  EXPECT_DOUBLE_EQ(m.spin, 0.0);
  EXPECT_DOUBLE_EQ(m.pressure, 0.0);
  EXPECT_EQ(m.linearization, LinearizationSpec::Correct);
}

TEST(ScenarioModal, Errors) {
  EXPECT_TRUE(Contains(error_of(kModal + "    pressure: -1.0\n"),
                       "s.yaml:24:15: analyses[0].pressure: must be finite and not negative; got '-1.0'; allowed: a gauge pressure in [0, 1e10] (Pa)"));
  EXPECT_TRUE(Contains(error_of(kModal + "    spin: -2\n"),
                       "s.yaml:24:11: analyses[0].spin: must be finite and not negative; got '-2'; allowed: a spin speed in [0, 1e4] (rad/s) about Z"));
  // The program's physical scope (issue #13): 1e300 rad/s was accepted and failed in the solver.
  EXPECT_TRUE(Contains(error_of(kModal + "    spin: 1.0e300\n"),
                       "analyses[0].spin: outside the range this program is built for; got '1.0e300'"));
  EXPECT_TRUE(Contains(error_of(kModal + "    shift: 1.0e154\n"), "a shift in (0, 1e8] (1/s)"));
  EXPECT_TRUE(Contains(error_of(kModal + "    linearization: exact\n"),
                       "s.yaml:24:20: analyses[0].linearization: unknown linearization; got 'exact'; allowed: correct"));
  EXPECT_TRUE(Contains(error_of(kModal + "    linearization: exact\n"), "seed"));
  EXPECT_TRUE(Contains(error_of(kModal + "    pressure: .inf\n"), "analyses[0].pressure: must be a finite number"));
  // Sweep-only keys are not modal keys.
  EXPECT_TRUE(Contains(error_of(kModal + "    critical_tolerance: 0.01\n"), "analyses[0].critical_tolerance: unknown key"));
}

// ------------------------------------------------------------------------------ sweep errors
TEST(ScenarioSweepErrors, UnknownParameter) {
  const std::string m = error_of(with("parameter: spin", "parameter: temperature"));
  EXPECT_TRUE(Contains(m, "s.yaml:24:16: analyses[0].parameter: unknown sweep parameter; got 'temperature'; "
                          "allowed: spin (rad/s), pressure (Pa)"));
}

TEST(ScenarioSweepErrors, MissingParameter) {
  const std::string m = error_of(with("    parameter: spin\n", ""));
  EXPECT_TRUE(Contains(m, "s.yaml:23:5: analyses[0].parameter: required key 'parameter' is missing"));
}

TEST(ScenarioSweepErrors, UnknownKeySuggestsClosest) {
  const std::string m = error_of(kSweep + "    mode: 4\n");
  EXPECT_TRUE(Contains(m, "s.yaml:28:5: analyses[0].mode: unknown key (did you mean 'modes'?)"));
  EXPECT_TRUE(Contains(m, "critical_tolerance"));  // the sweep's keys are listed
}

TEST(ScenarioSweepErrors, ToNotAboveFrom) {
  const std::string m = error_of(with("    to: 4.0\n", "    to: 0.0\n"));
  EXPECT_TRUE(Contains(m, "s.yaml:26:9: analyses[0].to: must be larger than from (0); got '0.0'; allowed: to > from"));
  const std::string m2 = error_of(swept("    from: 3.0\n    to: 2.0\n    points: 5\n"));
  EXPECT_TRUE(Contains(m2, "s.yaml:26:9: analyses[0].to: must be larger than from (3); got '2.0'; allowed: to > from"));
}

TEST(ScenarioSweepErrors, FromToPointsIncomplete) {
  EXPECT_TRUE(Contains(error_of(with("    to: 4.0\n", "")), "analyses[0].to: required key 'to' is missing"));
  EXPECT_TRUE(Contains(error_of(with("    points: 5\n", "")), "analyses[0].points: required key 'points' is missing"));
  EXPECT_TRUE(Contains(error_of(swept("")), "analyses[0].from: required key 'from' is missing"));
}

TEST(ScenarioSweepErrors, TooFewPoints) {
  const std::string m = error_of(with("points: 5", "points: 1"));
  EXPECT_TRUE(Contains(m, "s.yaml:27:13: analyses[0].points: must be at least 2; got '1'; allowed: an integer >= 2"));
  EXPECT_TRUE(Contains(error_of(with("points: 5", "points: 2.5")), "analyses[0].points: expected an integer; got '2.5'"));
}

TEST(ScenarioSweepErrors, ValuesNotIncreasing) {
  const std::string m = error_of(swept("    values: [0.0, 2.0, 1.0]\n"));
  EXPECT_TRUE(Contains(m, "s.yaml:25:13: analyses[0].values: not strictly increasing; got '[0.0, 2.0, 1.0]'; "
                          "allowed: swept values in increasing order"));
  EXPECT_TRUE(Contains(error_of(swept("    values: [1.0, 1.0]\n")), "analyses[0].values: not strictly increasing"));
}

TEST(ScenarioSweepErrors, ValuesEmptyOrNegative) {
  EXPECT_TRUE(Contains(error_of(swept("    values: []\n")), "s.yaml:25:13: analyses[0].values: the list is empty"));
  EXPECT_TRUE(Contains(error_of(swept("    values: [0.0, -1.0]\n")),
                       "analyses[0].values[1]: must be finite and not negative; got '-1.0'; allowed: a spin speed in [0, 1e4] (rad/s)"));
}

TEST(ScenarioSweepErrors, ValuesTogetherWithFromTo) {
  const std::string m = error_of(kSweep + "    values: [0.0, 1.0]\n");
  EXPECT_TRUE(Contains(m, "s.yaml:28:13: analyses[0].values: given together with from/to/points; "));
  EXPECT_TRUE(Contains(m, "allowed: either values: [...] or from, to and points"));
  EXPECT_TRUE(Contains(error_of(swept("    values: [0.0, 1.0]\n    points: 3\n")), "given together with from/to/points"));
}

TEST(ScenarioSweepErrors, SweptParameterGivenAsFixed) {
  const std::string m = error_of(kSweep + "    spin: 1.0\n");
  EXPECT_TRUE(Contains(m, "s.yaml:28:11: analyses[0].spin: is the swept parameter; got '1.0'; "
                          "allowed: from/to/points or values; give the fixed pressure"));
  const std::string m2 = error_of(with("parameter: spin", "parameter: pressure") + "    pressure: 2000.0\n");
  EXPECT_TRUE(Contains(m2, "analyses[0].pressure: is the swept parameter; got '2000.0'"));
  EXPECT_TRUE(Contains(m2, "give the fixed spin"));
}

TEST(ScenarioSweepErrors, TrackSmallerThanModes) {
  const std::string m = error_of(kSweep + "    modes: 6\n    track: 4\n");
  EXPECT_TRUE(Contains(m, "s.yaml:29:12: analyses[0].track: smaller than modes (6); got '4'; "
                          "allowed: 0 (= modes + max(4, modes/2)) or >= modes"));
  // The default modes (10) counts too.
  EXPECT_TRUE(Contains(error_of(kSweep + "    track: 9\n"), "analyses[0].track: smaller than modes (10); got '9'"));
  EXPECT_TRUE(Contains(error_of(kSweep + "    track: -1\n"), "analyses[0].track: must be at least 0; got '-1'"));
}

TEST(ScenarioSweepErrors, ModesAndThreads) {
  EXPECT_TRUE(Contains(error_of(kSweep + "    modes: 0\n"), "analyses[0].modes: must be at least 1; got '0'"));
  EXPECT_TRUE(Contains(error_of(kSweep + "    threads: -2\n"), "analyses[0].threads: must be at least 0; got '-2'"));
}

TEST(ScenarioSweepErrors, UnknownLinearizationSolverShift) {
  const std::string m = error_of(kSweep + "    linearization: exact\n");
  EXPECT_TRUE(Contains(m, "s.yaml:28:20: analyses[0].linearization: unknown linearization; got 'exact'; allowed: correct"));
  EXPECT_TRUE(Contains(m, "seed"));
  EXPECT_TRUE(Contains(error_of(kSweep + "    solver: lanczos\n"), "analyses[0].solver: unknown solver; got 'lanczos'"));
  EXPECT_TRUE(Contains(error_of(kSweep + "    shift: -3\n"), "analyses[0].shift: must be a finite positive number"));
}

TEST(ScenarioSweepErrors, CriticalToleranceOutOfRange) {
  for (const std::string bad : {"0", "0.0", "0.2", "-1e-3", "1"}) {
    const std::string m = error_of(kSweep + "    critical_tolerance: " + bad + "\n");
    EXPECT_TRUE(Contains(m, "s.yaml:28:25: analyses[0].critical_tolerance: out of range; got '" + bad +
                            "'; allowed: a relative tolerance in (0, 0.1]"));
  }
  EXPECT_TRUE(Contains(error_of(kSweep + "    critical_tolerance: .nan\n"),
                       "analyses[0].critical_tolerance: must be a finite number"));
}

TEST(ScenarioSweepErrors, NegativeFixedOrSweptValues) {
  EXPECT_TRUE(Contains(error_of(kSweep + "    pressure: -5\n"),
                       "s.yaml:28:15: analyses[0].pressure: must be finite and not negative; got '-5'; "
                       "allowed: a gauge pressure in [0, 1e10] (Pa)"));
  EXPECT_TRUE(Contains(error_of(kSweep + "    pressure: [0.0, -5.0]\n"),
                       "analyses[0].pressure[1]: must be finite and not negative; got '-5.0'"));
  EXPECT_TRUE(Contains(error_of(kSweep + "    pressure: []\n"), "analyses[0].pressure: the list is empty"));
  EXPECT_TRUE(Contains(error_of(with("from: 0.0", "from: -1.0")),
                       "s.yaml:25:11: analyses[0].from: must be finite and not negative; got '-1.0'; "
                       "allowed: a spin speed in [0, 1e4] (rad/s) about Z"));
  const std::string pressure_sweep = with("parameter: spin", "parameter: pressure");
  EXPECT_TRUE(Contains(error_of(pressure_sweep + "    spin: -0.5\n"),
                       "analyses[0].spin: must be finite and not negative; got '-0.5'; allowed: a spin speed in [0, 1e4] (rad/s) about Z"));
  EXPECT_TRUE(Contains(error_of(with("from: 0.0", "from: -1.0", pressure_sweep)),
                       "analyses[0].from: must be finite and not negative; got '-1.0'; allowed: a gauge pressure in [0, 1e10] (Pa)"));
}

// ------------------------------------------------------------------------------ --set with list indices
TEST(ScenarioIndexOverrides, LinearizationBySetAndItsOrigin) {
  const ScenarioSpec s = load_scenario_string(kSweep, kName, {"analyses.0.linearization=seed"});
  EXPECT_EQ(sweep_of(s).linearization, LinearizationSpec::Seed);
  EXPECT_EQ(s.origin.at("analyses[0].linearization"), "--set analyses.0.linearization=seed");
  EXPECT_EQ(s.origin.at("analyses[0].parameter"), "s.yaml:24");  // the rest still from the file
  EXPECT_EQ(s.origin.count("analyses.0.linearization"), 0u);
}

TEST(ScenarioIndexOverrides, ReplacesAnExistingKeyAndReloads) {
  const ScenarioSpec s = load_scenario_string(kSweep + "    linearization: correct\n", kName,
                                              {"analyses.0.linearization=seed", "analyses.0.points=3"});
  EXPECT_EQ(sweep_of(s).linearization, LinearizationSpec::Seed);
  EXPECT_EQ(sweep_of(s).values, (std::vector<double>{0.0, 2.0, 4.0}));
  EXPECT_EQ(s.origin.at("analyses[0].points"), "--set analyses.0.points=3");
  const ScenarioSpec again = load_scenario_string(s.effective_yaml, "effective.yaml");
  EXPECT_EQ(sweep_of(again).linearization, LinearizationSpec::Seed);
  EXPECT_EQ(sweep_of(again).values.size(), 3u);
}

TEST(ScenarioIndexOverrides, SecondAnalysisAndListValues) {
  const ScenarioSpec s = load_scenario_string(kSweep + "  - type: modal\n", kName,
                                              {"analyses.1.pressure=2000", "analyses.0.pressure=[0, 1000]"});
  EXPECT_DOUBLE_EQ(std::get<ModalAnalysisSpec>(s.analyses.at(1)).pressure, 2000.0);
  EXPECT_EQ(s.origin.at("analyses[1].pressure"), "--set analyses.1.pressure=2000");
  EXPECT_EQ(sweep_of(s).lines, (std::vector<double>{0.0, 1000.0}));
}

TEST(ScenarioIndexOverrides, NestedMapInsideAListItem) {
  const ScenarioSpec s =
      load_scenario_string(kSweep, kName, {"bodies.0.support.axis=[0, 0, 2]", "bodies.1.mass=7.5", "bodies.1.support=fixed"});
  EXPECT_EQ(s.bodies.at(0).support.axis, Eigen::Vector3d::UnitZ());  // normalized
  EXPECT_DOUBLE_EQ(s.bodies.at(1).mass, 7.5);
  EXPECT_EQ(s.bodies.at(1).support.type, SupportSpec::Type::Fixed);
  EXPECT_EQ(s.origin.at("bodies[1].mass"), "--set bodies.1.mass=7.5");
  // A fixed support takes no axis: the key left from the file is reported.
  const std::string m = error_of(kSweep, {"bodies.0.support.type=fixed"});
  EXPECT_TRUE(Contains(m, "bodies[0].support.axis: only a revolute support has an axis"));
}

TEST(ScenarioIndexOverrides, BadValueThroughIndexIsLocatedAtOverride) {
  const std::string m = error_of(kSweep, {"analyses.0.linearization=exact"});
  EXPECT_TRUE(Contains(m, "--set analyses.0.linearization=exact: analyses[0].linearization: unknown linearization; got 'exact'"));
}

TEST(ScenarioIndexOverrides, IndexOutOfRange) {
  const std::string m = error_of(kSweep, {"analyses.5.x=1"});
  EXPECT_TRUE(Contains(m, "--set analyses.5.x=1: analyses.5.x: 'analyses' is a list of 1 items; '5' is not an index into it"));
  EXPECT_TRUE(Contains(m, "allowed: 0 to 0"));
  EXPECT_TRUE(Contains(error_of(kSweep + "  - type: modal\n", {"analyses.2.modes=3"}), "allowed: 0 to 1"));
}

TEST(ScenarioIndexOverrides, IndexNotANumber) {
  const std::string m = error_of(kSweep, {"analyses.a.x=1"});
  EXPECT_TRUE(Contains(m, "--set analyses.a.x=1: analyses.a.x: 'analyses' is a list of 1 items; 'a' is not an index into it"));
  EXPECT_TRUE(Contains(error_of(kSweep, {"analyses.-1.x=1"}), "'-1' is not an index into it"));
  EXPECT_TRUE(Contains(error_of(kSweep, {"analyses.+0.x=1"}), "'+0' is not an index into it"));
}

TEST(ScenarioIndexOverrides, HugeIndexIsAScenarioError) {
  // 20 digits do not fit an unsigned long: still a one-line input error, not std::out_of_range.
  const std::string m = error_of(kSweep, {"analyses.99999999999999999999.x=1"});
  EXPECT_TRUE(Contains(m, "is not an index into it"));
}

TEST(ScenarioIndexOverrides, ItemThatIsNotAMap) {
  const std::string m = error_of(kSweep, {"tube.origin.0.x=1"});
  EXPECT_TRUE(Contains(m, "--set tube.origin.0.x=1: tube.origin.0.x: 'tube.origin[0]' is not a map"));
}

TEST(ScenarioIndexOverrides, UnknownKeyInItemIsNamedWithIndex) {
  const std::string m = error_of(kSweep, {"analyses.0.linearisation=seed"});
  EXPECT_TRUE(Contains(m, "--set analyses.0.linearisation=seed: analyses[0].linearisation: unknown key (did you mean 'linearization'?)"));
}

TEST(ScenarioIndexOverrides, MapKeyOverridesStillWork) {
  const ScenarioSpec s = load_scenario_string(kSweep, kName, {"tube.caps=false", "tube.mesh.axial=12", "tube.length=2.5"});
  EXPECT_FALSE(s.tube.caps);
  EXPECT_EQ(s.tube.mesh.axial, 12);
  EXPECT_DOUBLE_EQ(s.tube.length, 2.5);
  EXPECT_EQ(s.origin.at("tube.caps"), "--set tube.caps=false");
  EXPECT_EQ(s.origin.at("tube.mesh.axial"), "--set tube.mesh.axial=12");
  EXPECT_EQ(s.origin.at("tube.radius"), "s.yaml:16");
  EXPECT_TRUE(Contains(error_of(kSweep, {"tube.caps=maybe"}), "--set tube.caps=maybe: tube.caps: expected a boolean"));
}

TEST(ScenarioIndexOverrides, WholeListStillReplaceable) {
  const ScenarioSpec s =
      load_scenario_string(kSweep, kName, {"analyses.0.linearization=seed", "analyses=[{type: modal, modes: 4}]"});
  ASSERT_EQ(s.analyses.size(), 1u);
  EXPECT_EQ(std::string(analysis_type(s.analyses[0])), "modal");
  EXPECT_EQ(std::get<ModalAnalysisSpec>(s.analyses[0]).modes, 4);
  // The earlier override below the replaced list no longer counts as an origin.
  EXPECT_EQ(s.origin.count("analyses[0].linearization"), 0u);
  EXPECT_EQ(s.origin.at("analyses[0].modes"), "--set analyses=[{type: modal, modes: 4}]");
}

}  // namespace
}  // namespace spinflate::scenario
