// integrators::TransientDriver: the schedule it keeps (outputs, sub-samples, restarts at the load
// kinks inside the run and only there), an observer ending the run, a failure reported as
// IntegrationStopped. Its co-rotating frame is checked end to end through the spin-up scenarios
// (tests/cli/test_cli_transient.cpp: the co-rotating and inertial frames agree).
//
// Structure: the seed's hub + tube + cube on a coarse mesh (scenarios/spin_sweep.yaml, 6×4), at
// rest, inflated by a ramp P(t) that starts and ends inside the run (two kinks).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "core/model/observables.hpp"
#include "core/scenario/scenario_loader.hpp"
#include "integrators/transient_driver.hpp"
#include "study/build_model.hpp"

namespace {

namespace in = spinflate::integrators;
using spinflate::model::SystemModel;

SystemModel coarse_structure(const std::string& hub_support) {
  const auto spec = spinflate::scenario::load_scenario_file(
      SPINFLATE_SOURCE_DIR "/scenarios/spin_sweep.yaml",
      {"tube.mesh.axial=6", "tube.mesh.circumferential=4", "bodies.0.support=" + hub_support});
  return spinflate::study::build_system(spec);
}

// C¹ ramp 0 → 200 Pa over [0.3, 1.2] s.
double ramp(double t) {
  const double x = std::clamp((t - 0.3) / 0.9, 0.0, 1.0);
  return 200.0 * x * x * (3.0 - 2.0 * x);
}

in::IdaOptions tolerances(const in::MultibodyDae& dae) {
  in::IdaOptions io;
  io.rtol = 1e-4;
  io.atol = dae.absolute_tolerances(1e-6, 1.0);
  return io;
}

struct Tally : in::TransientObserver {
  int started_calls = 0, samples = 0, stop_after = 1 << 30;
  std::vector<int> outputs;
  std::vector<double> output_times, restarts;
  void started(const in::IdaIntegrator&) override { ++started_calls; }
  void sample(double, const Eigen::VectorXd&) override { ++samples; }
  bool output(int k, const in::IdaIntegrator& ida) override {
    outputs.push_back(k);
    output_times.push_back(ida.t());
    return static_cast<int>(outputs.size()) < stop_after;
  }
  void restarted(double b) override { restarts.push_back(b); }
};

// The inflating structure at rest over [0, 2] s, outputs every 0.5 s.
struct Inflation {
  SystemModel sys = coarse_structure("{type: revolute, axis: [0, 0, 1]}");
  in::MultibodyDae dae{sys, options()};
  in::TransientSchedule schedule = make_schedule();

  static in::MultibodyDaeOptions options() {
    in::MultibodyDaeOptions o;
    o.pressure = ramp;
    return o;
  }
  static in::TransientSchedule make_schedule() {
    in::TransientSchedule s;
    s.duration = 2.0;
    s.output_interval = 0.5;
    return s;
  }
  // A driver started from rest with the given tolerances (default: tolerances(dae)).
  std::unique_ptr<in::TransientDriver> driver(const in::IdaOptions* io = nullptr) {
    auto d = std::make_unique<in::TransientDriver>(dae, io ? *io : tolerances(dae), schedule);
    d->start(sys.reference_coordinates(), Eigen::VectorXd::Zero(sys.n_coordinates()), 0.0);
    return d;
  }
};

TEST(TransientDriver, KeepsTheScheduleAndRestartsAtTheKinksInsideTheRun) {
  Inflation c;
  c.schedule.subsamples = 4;
  c.schedule.kinks = {1.2, 0.3, 1.2, 5.0, 0.0};  // duplicates and kinks outside (t0, duration) are dropped
  const auto driver = c.driver();
  Tally tally;
  driver->run(tally);
  EXPECT_EQ(tally.started_calls, 1);
  EXPECT_EQ(tally.outputs, (std::vector<int>{1, 2, 3, 4}));
  for (size_t i = 0; i < tally.output_times.size(); ++i) EXPECT_DOUBLE_EQ(tally.output_times[i], 0.5 * (i + 1.0));
  EXPECT_EQ(tally.restarts, (std::vector<double>{0.3, 1.2}));
  EXPECT_EQ(driver->restarts(), 2);
  // (subsamples − 1) inside each of the 4 intervals, plus one just before each kink.
  EXPECT_EQ(tally.samples, 4 * 3 + 2);
  EXPECT_GT(driver->stats().steps, driver->integrator().stats().steps);  // counts of both restarts kept
}

TEST(TransientDriver, AnObserverEndsTheRun) {
  Inflation c;
  const auto driver = c.driver();
  Tally tally;
  tally.stop_after = 2;
  driver->run(tally);
  EXPECT_EQ(tally.outputs, (std::vector<int>{1, 2}));
  EXPECT_DOUBLE_EQ(driver->integrator().t(), 1.0);
}

TEST(TransientDriver, AFailedIntegrationThrowsWithTheTimeReached) {
  Inflation c;
  in::IdaOptions io = tolerances(c.dae);
  io.max_steps = 3;  // per output: IDAS gives up on the first interval
  const auto driver = c.driver(&io);
  Tally tally;
  try {
    driver->run(tally);
    FAIL() << "no IntegrationStopped";
  } catch (const in::IntegrationStopped& e) {
    EXPECT_GE(e.time, 0.0);
    EXPECT_LT(e.time, 0.5);
    EXPECT_TRUE(tally.outputs.empty());
  }
}

}  // namespace
