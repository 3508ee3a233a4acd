// The threaded runner of a stability map's points (study/run_stability_map.hpp): every point once,
// results in order whatever the thread count, an interrupted point ends the points not yet begun;
// and the per-point onset spec holds the other parameter at the point's value.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <set>
#include <thread>

#include "core/scenario/scenario_loader.hpp"
#include "study/run_stability_map.hpp"

namespace {

using spinflate::study::MapPoint;

TEST(MapPoints, EveryPointOnceInOrder) {
  for (int threads : {0, 1, 2, 3, 8}) {
    std::atomic<int> calls{0};
    const auto points = spinflate::study::run_points_on_threads(7, threads, [&](size_t j) {
      ++calls;
      MapPoint p;
      p.dynamic_onset = static_cast<double>(j);
      p.status = "complete";
      return p;
    });
    ASSERT_EQ(points.size(), 7u);
    EXPECT_EQ(calls.load(), 7);
    for (size_t j = 0; j < points.size(); ++j) EXPECT_EQ(points[j].dynamic_onset, static_cast<double>(j));
  }
}

TEST(MapPoints, InterruptEndsThePointsNotBegun) {
  std::atomic<int> calls{0};
  const auto points = spinflate::study::run_points_on_threads(6, 1, [&](size_t j) {
    ++calls;
    MapPoint p;
    p.status = j == 2 ? "interrupted" : "complete";
    return p;
  });
  EXPECT_EQ(calls.load(), 3);  // one thread: 0, 1, then 2 is interrupted and 3 … 5 are not begun
  EXPECT_EQ(points[1].status, "complete");
  for (size_t j = 2; j < 6; ++j) EXPECT_EQ(points[j].status, "interrupted");
  EXPECT_TRUE(std::isnan(points[5].dynamic_onset));
}

TEST(MapPoints, PointSpecHoldsTheOtherParameter) {
  spinflate::scenario::StabilityMapSpec map;
  map.onset.parameter = spinflate::scenario::OnsetAnalysisSpec::Parameter::Spin;
  map.onset.to = 12.0;
  map.held = {0.0, 2.0e4};
  map.references = {11.0, 7.9};
  const auto o = spinflate::study::map_point_spec(map, 1);
  EXPECT_EQ(o.transient.pressure.at(0.0), 2.0e4);
  EXPECT_EQ(o.transient.pressure.at(100.0), 2.0e4);
  EXPECT_EQ(o.transient.initial, spinflate::scenario::TransientAnalysisSpec::Initial::Equilibrium);
  ASSERT_TRUE(o.reference.has_value());
  EXPECT_EQ(*o.reference, 7.9);
  map.onset.parameter = spinflate::scenario::OnsetAnalysisSpec::Parameter::Pressure;
  const auto s = spinflate::study::map_point_spec(map, 1);
  EXPECT_EQ(s.transient.spin.at(5.0), 2.0e4);
  EXPECT_EQ(s.transient.frame, spinflate::scenario::TransientAnalysisSpec::Frame::Rotating);
  EXPECT_EQ(spinflate::study::map_point_path("out/map.h5", 0), "out/map.point1.h5");
}

// A map over a structure key: each point's scenario is the map's with the key set, the
// transient's own pressure kept; a key the scenario has no place for is the loader's error.
TEST(MapPoints, PointScenarioSetsTheStructureKey) {
  const std::string yaml =
      "scenario: map_key\n"
      "bodies:\n"
      "  - {name: root, shape: box, mass: 10.0, edges: [0.2, 0.2, 0.2], centroid: [-0.1, 0.0, 0.0], support: fixed}\n"
      "tube:\n  length: 3.0\n  radius: 0.05\n  thickness: 1.0e-3\n"
      "  material: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 1600.0}\n"
      "  mesh: {axial: 4, circumferential: 4}\n  ends: {root: root}\n"
      "analyses:\n"
      "  - type: stability_map\n    parameter: spin\n    to: 5.0\n    held_key: tube.thickness\n"
      "    held: [8.0e-4, 1.2e-3]\n    ramp_durations: [10]\n    output_interval: 0.5\n    pressure: 500\n";
  const auto spec = spinflate::scenario::load_scenario_string(yaml, "map_key.yaml");
  const auto& map = std::get<spinflate::scenario::StabilityMapSpec>(spec.analyses.at(0));
  const auto p1 = spinflate::study::map_point_scenario(spec, map, 1);
  EXPECT_EQ(p1.tube.thickness, 1.2e-3);
  EXPECT_EQ(p1.tube.length, 3.0);
  EXPECT_EQ(spinflate::study::map_point_spec(map, 1).transient.pressure.at(1.0), 500.0);
  auto wrong = map;
  wrong.held_key = "tube.thicknes";
  try {
    spinflate::study::map_point_scenario(spec, wrong, 0);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("thicknes"), std::string::npos) << e.what();
  }
}

}  // namespace
