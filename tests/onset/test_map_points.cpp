// The threaded runner of a stability map's points (study/run_stability_map.hpp): every point once,
// results in order whatever the thread count, an interrupted point ends the points not yet begun;
// and the per-point onset spec holds the other parameter at the point's value.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <set>
#include <thread>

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

}  // namespace
