// The time-domain driver: marches a MultibodyDae with IDAS over a schedule of output times, with
// the loads' kinks, the restarts they need and, in a co-rotating run, the frame that follows the
// main satellite as explicit state of the driver. What is done with the states (energies, files,
// progress lines, modal snapshots) is the business of observers (TransientObserver).
//
// Schedule: outputs at k·Δ (k = first … last, the last clipped to the duration), each interval
// split into `subsamples` equal parts at which observers sample the state (for the work and
// impulse integrals). Kinks (ramp starts and ends, steps; docs/theory/dae_formulations.md §3) are
// where BDF's polynomial history is wrong: IDAS is stopped just before each (IDASetStopTime) and
// started afresh at the kink from the state reached, with consistent multipliers for the loads after
// it; its v̇ is the integrator's own plus only the jump the load change makes in the KKT
// accelerations (a start from the KKT accelerations of an integrated state makes IDAS resolve
// the stiff membrane modes: at index 2, steps of ~3 μs for thousands of steps).
//
// Co-rotating frame (co_rotating_frame.hpp): after an output, when the hub has drifted from the
// frame by more than the tolerance and the previous blend is over, the frame's law is re-based
// from IDAS's last step on, blending the hub's relative spin in over `blend_time` with Ω and Ω̇
// continuous, so the integrator goes on without a restart.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/model/system_model.hpp"
#include "integrators/dae/co_rotating_frame.hpp"
#include "integrators/dae/ida_integrator.hpp"
#include "integrators/dae/multibody_dae.hpp"

namespace spinflate::integrators {

/// IDAS gave up (typically at an instability): the states up to `time` were handed to the observers.
struct IntegrationStopped : std::runtime_error {
  IntegrationStopped(const std::string& what, double t) : std::runtime_error(what), time(t) {}
  double time;
};

/// What the driver reports; every callback defaults to doing nothing.
class TransientObserver {
 public:
  virtual ~TransientObserver() = default;
  /// The integrator exists at the initial state (t0, its y and ẏ).
  virtual void started(const IdaIntegrator&) {}
  /// A state between outputs: at each sub-sample and just before each kink (for integrals).
  virtual void sample(double /*t*/, const Eigen::VectorXd& /*y*/) {}
  /// The state at output k. Return false to end the run there.
  virtual bool output(int /*k*/, const IdaIntegrator&) { return true; }
  /// IDAS found roots at t: `found[i]` > 0 where event i crossed upward (MultibodyDaeOptions::events).
  virtual void roots(double /*t*/, const Eigen::VectorXd& /*y*/, const std::vector<int>& /*found*/) {}
  /// The integrator was restarted at the load kink b.
  virtual void restarted(double /*b*/) {}
  /// The co-rotating frame was re-based at tb; `rate` is its rate when the blend ends.
  virtual void rebased(double /*tb*/, double /*rate*/) {}
};

/// An observer made of callbacks (any left empty does nothing), for drivers written as closures.
struct CallbackObserver : TransientObserver {
  std::function<void(const IdaIntegrator&)> on_started;
  std::function<void(double, const Eigen::VectorXd&)> on_sample;
  std::function<bool(int, const IdaIntegrator&)> on_output;
  std::function<void(double, const Eigen::VectorXd&, const std::vector<int>&)> on_roots;
  std::function<void(double)> on_restarted;
  std::function<void(double, double)> on_rebased;

  void started(const IdaIntegrator& ida) override {
    if (on_started) on_started(ida);
  }
  void sample(double t, const Eigen::VectorXd& y) override {
    if (on_sample) on_sample(t, y);
  }
  bool output(int k, const IdaIntegrator& ida) override { return on_output ? on_output(k, ida) : true; }
  void roots(double t, const Eigen::VectorXd& y, const std::vector<int>& found) override {
    if (on_roots) on_roots(t, y, found);
  }
  void restarted(double b) override {
    if (on_restarted) on_restarted(b);
  }
  void rebased(double tb, double rate) override {
    if (on_rebased) on_rebased(tb, rate);
  }
};

struct TransientSchedule {
  double t0 = 0.0, duration = 0.0, output_interval = 0.0;
  int subsamples = 32;
  std::vector<double> kinks;  ///< load kinks; those outside (t0, duration) are dropped
};

/// Re-basing of a co-rotating frame; hub < 0: the frame is not co-rotating.
struct CoRotation {
  int hub = -1;             ///< index into SystemModel::bodies(): the body the frame follows
  double rate0 = 0.0;       ///< Ω at t0 (rad/s)
  double angle0 = 0.0;      ///< frame angle at t0 (rad)
  double tolerance = 0.02;  ///< re-base when |ω_hub,rel| exceeds this (rad/s)
  double blend_time = 2.0;  ///< s
};

class TransientDriver {
 public:
  /// `dae` must outlive the driver. A co-rotating `rotation` hands the DAE's frame rate, its
  /// derivative and angle over to the driver's frame.
  TransientDriver(MultibodyDae& dae, IdaOptions options, TransientSchedule schedule, CoRotation rotation = {});
  TransientDriver(const TransientDriver&) = delete;  // the DAE's frame closures point at frame_
  TransientDriver& operator=(const TransientDriver&) = delete;

  /// Consistent initial values from q0, v0 at t0 (MultibodyDae::consistent_initial with the drift
  /// `tolerance`); a co-rotating frame starts with the hub's acceleration. Creates the integrator.
  void start(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0, double tolerance);
  /// Marches to the last output (or until an observer ends the run). Throws IntegrationStopped.
  void run(TransientObserver& observer);

  /// The position tolerance a restart grants an integrated state: atol_position + rtol |q|∞.
  double drift_tolerance(const Eigen::VectorXd& q) const { return atol_position + options_.rtol * q.lpNorm<Eigen::Infinity>(); }
  double atol_position = 0.0;  ///< m

  const IdaIntegrator& integrator() const { return *ida_; }
  const CoRotatingFrame& frame() const { return frame_; }
  bool co_rotating() const { return rotation_.hub >= 0; }
  /// IDAS's statistics over all integrators of the run (restarts included).
  IdaStats stats() const;
  int restarts() const { return restarts_; }
  int rebases() const { return rebases_; }
  int first_output() const;
  int last_output() const;
  /// Called after each IDAS step (time, step size, order), e.g. for progress lines.
  std::function<void(double, double, int)> on_step;

 private:
  void arm_stop();
  void advance(double tend, TransientObserver& observer);
  void restart_at(double b);
  void maybe_rebase(TransientObserver& observer);

  MultibodyDae& dae_;
  IdaOptions options_;
  TransientSchedule schedule_;
  CoRotation rotation_;
  CoRotatingFrame frame_;
  std::unique_ptr<IdaIntegrator> ida_;
  IdaStats earlier_{};  // statistics of the integrators before the last restart
  int restarts_ = 0, rebases_ = 0;
  double blend_end_ = -1.0;
};

}  // namespace spinflate::integrators
