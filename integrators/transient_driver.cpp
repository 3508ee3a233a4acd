#include "integrators/transient_driver.hpp"

#include <algorithm>
#include <cmath>

#include "core/model/observables.hpp"

namespace spinflate::integrators {

namespace {
// IDAS stops this far before a kink, so that a step in a load (its new value from b on) is not seen.
double kink_margin(double b) { return 1e-9 * std::max(1.0, b); }
}  // namespace

TransientDriver::TransientDriver(MultibodyDae& dae, IdaOptions options, TransientSchedule schedule, CoRotation rotation)
    : dae_(dae), options_(std::move(options)), schedule_(std::move(schedule)), rotation_(rotation) {
  if (!(schedule_.output_interval > 0.0) || !(schedule_.duration > schedule_.t0) || schedule_.subsamples < 1)
    throw std::invalid_argument("TransientDriver: needs output_interval > 0, duration > t0 and subsamples >= 1");
  if (rotation_.hub >= static_cast<int>(dae_.system().bodies().size()))
    throw std::invalid_argument("TransientDriver: the co-rotating frame follows a body that does not exist");
  auto& k = schedule_.kinks;
  k.erase(std::remove_if(k.begin(), k.end(), [&](double b) { return !(b > schedule_.t0 && b < schedule_.duration); }),
          k.end());
  std::sort(k.begin(), k.end());
  k.erase(std::unique(k.begin(), k.end()), k.end());
  frame_.start(schedule_.t0, rotation_.rate0, rotation_.angle0);
  if (co_rotating()) {
    const CoRotatingFrame* f = &frame_;
    dae_.set_frame_rate([f](double t) { return f->rate(t); }, [f](double t) { return f->acceleration(t); });
    dae_.set_frame_angle([f](double t) { return f->angle(t); });
  }
}

int TransientDriver::first_output() const {
  return static_cast<int>(std::floor(schedule_.t0 / schedule_.output_interval + 1e-9)) + 1;
}

int TransientDriver::last_output() const {
  return static_cast<int>(std::ceil(schedule_.duration / schedule_.output_interval - 1e-9));
}

void TransientDriver::start(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0, double tolerance) {
  const int n = dae_.n();
  Eigen::VectorXd y, yp;
  dae_.consistent_initial(schedule_.t0, q0, v0, y, yp, tolerance);
  if (co_rotating()) {
    // The frame starts with the hub's acceleration, so that it keeps up from the first step.
    const auto& hub = dae_.system().bodies()[static_cast<size_t>(rotation_.hub)];
    frame_.add_acceleration(model::body_spin_acceleration(hub, y.head(n), y.segment(n, n), yp.segment(n, n)));
    dae_.consistent_initial(schedule_.t0, q0, v0, y, yp, tolerance);
  }
  ida_ = std::make_unique<IdaIntegrator>(dae_, schedule_.t0, y, yp, options_);
  ida_->on_step = on_step;
  arm_stop();
}

// IDAS must not step over the next kink (IDASetStopTime, set while its time is still before it).
void TransientDriver::arm_stop() {
  for (double b : schedule_.kinks)
    if (b - kink_margin(b) > ida_->t()) {
      ida_->set_stop_time(b - kink_margin(b));
      return;
    }
}

IdaStats TransientDriver::stats() const {
  IdaStats st = ida_->stats();
  st.add_counts(earlier_);
  return st;
}

// Integrates to tend; roots on the way go to the observer and the integration goes on.
void TransientDriver::advance(double tend, TransientObserver& observer) {
  for (;;) {
    const IdaStep step = ida_->advance_to(tend);
    if (step.status == IdaStep::Status::Failed) throw IntegrationStopped(step.message, ida_->t());
    if (step.status == IdaStep::Status::Reached) return;
    observer.roots(step.t, ida_->y(), step.roots_found);
  }
}

void TransientDriver::restart_at(double b) {
  const int n = dae_.n();
  const Eigen::VectorXd q = ida_->y().head(n), v = ida_->y().segment(n, n);
  const double tol = drift_tolerance(q);
  Eigen::VectorXd yb, ypb;
  dae_.consistent_initial(ida_->t(), q, v, yb, ypb, tol);  // the loads before b
  const Eigen::VectorXd smooth = ida_->yp().segment(n, n) - ypb.segment(n, n);
  earlier_.add_counts(ida_->stats());
  dae_.consistent_initial(b, q, v, yb, ypb, tol);
  ypb.segment(n, n) += smooth;
  IdaOptions restart = options_;
  restart.initial_step = std::min(1e-3 * schedule_.output_interval, 1e-4);
  ida_ = std::make_unique<IdaIntegrator>(dae_, b, yb, ypb, restart);
  ida_->on_step = on_step;
  arm_stop();
  ++restarts_;
}

// Positions and the inertial motion are those of the same solution; only the split into frame
// and relative motion changes, smoothly. From IDAS's last step t_n on (its history stays in the
// old law).
void TransientDriver::maybe_rebase(TransientObserver& observer) {
  const int n = dae_.n();
  const auto& hub = dae_.system().bodies()[static_cast<size_t>(rotation_.hub)];
  const Eigen::VectorXd q = ida_->y().head(n), v = ida_->y().segment(n, n);
  const double w_rel = model::body_spin_rate(hub, q, v);
  if (ida_->t() < blend_end_ || std::abs(w_rel) <= rotation_.tolerance) return;
  const double a_rel = model::body_spin_acceleration(hub, q, v, ida_->yp().segment(n, n));
  const double tb = std::max(ida_->stats().current_time, ida_->t());
  frame_.rebase(tb, w_rel + a_rel * (tb - ida_->t()), a_rel, rotation_.blend_time);
  blend_end_ = tb + rotation_.blend_time;
  observer.rebased(tb, frame_.rate(blend_end_));
  ++rebases_;
}

void TransientDriver::run(TransientObserver& observer) {
  if (!ida_) throw std::logic_error("TransientDriver::run before start");
  observer.started(*ida_);
  const int S = schedule_.subsamples, last = last_output();
  for (int k = first_output(); k <= last; ++k) {
    const double tout = std::min(k * schedule_.output_interval, schedule_.duration), tprev = ida_->t();
    for (int sub = 1; sub <= S; ++sub) {
      const double ts = sub == S ? tout : tprev + (tout - tprev) * sub / S;
      for (double b : schedule_.kinks) {
        if (b <= ida_->t() || b > ts) continue;
        // Up to just before the kink (its stop time is armed), then a restart at the kink.
        advance(b - kink_margin(b), observer);
        observer.sample(ida_->t(), ida_->y());
        restart_at(b);
        observer.restarted(b);
      }
      advance(ts, observer);
      if (sub < S) observer.sample(ida_->t(), ida_->y());
    }
    if (!observer.output(k, *ida_)) break;
    if (co_rotating() && k < last) maybe_rebase(observer);
  }
}

}  // namespace spinflate::integrators
