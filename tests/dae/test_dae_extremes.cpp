// The structure's DAE (integrators/dae/multibody_dae.hpp on IdaIntegrator) at the edges of its
// operating range, on scenarios/inflation.yaml (hub on a revolute joint about Z, tip body, rigid
// end rings, caps) with a 10×6 mesh:
//  (a) tolerances rtol 1e-3, 1e-6, 1e-10 on a short free vibration (started with a velocity
//      along the lowest elastic mode of the modal module, 0.163 Hz; 0.05 s here, 0.5 s in the
//      validation build): each run either reaches the end or stops with IdaStep::Status::Failed
//      and a message, never a throw or NaN; where they reach it, the tighter tolerance is closer
//      to the rtol 1e-10 run;
//  (b) index 3 with a forced max_step of 1e-6 s (300 steps): c_j = α/h ~ 1e6 in the Newton
//      matrix, whose constraint rows and multipliers MultibodyDae scales by s = mean|diag K|;
//      it integrates once λ̂'s atol is above the Newton round-off floor, |Φ| stays at round-off
//      and the motion over 3e-4 s is v0 t;
//  (c) a pressure step 0 → 2000 Pa at t = 0+ from rest, both formulations: integrates or stops
//      cleanly; where it integrates, the energy balance of a conservative load holds (and, in
//      the validation build, with the load in the initial values both formulations integrate).
// Energy references (closed-form identities, not outputs of the code under test):
//  - unloaded and undamped: T + U is constant;
//  - constant pressure P on a closed gas volume V(q) (rigid end rings and caps: the follower
//    pressure is conservative, Q = P ∂V/∂q; the constraints are scleronomic and do no work):
//    T + U − P (V − V0) is constant, = 0 when starting from rest at V0.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "core/model/shell_model.hpp"
#include "core/scenario/scenario_loader.hpp"
#include "integrators/dae/ida_integrator.hpp"
#include "integrators/dae/multibody_dae.hpp"
#include "modal/sweep/operating_point.hpp"
#include "study/build_model.hpp"

namespace {

namespace in = spinflate::integrators;
namespace md = spinflate::modal;
using Eigen::VectorXd;
using Formulation = in::MultibodyDaeOptions::Formulation;
using Status = in::IdaStep::Status;
using spinflate::model::SystemModel;
using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.14159265358979323846;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

SystemModel structure(int axial, int circ) {
  const auto spec = spinflate::scenario::load_scenario_file(
      SPINFLATE_SOURCE_DIR "/scenarios/inflation.yaml",
      {"tube.mesh.axial=" + std::to_string(axial), "tube.mesh.circumferential=" + std::to_string(circ)});
  return spinflate::study::build_system(spec);
}

// The lowest elastic (non-zero) mode of the unloaded structure; the hub's free turn about Z is
// set apart as a zero mode by the eigensolver.
struct Mode {
  double omega = 0.0;
  VectorXd phi;
};

Mode lowest_elastic_mode(const SystemModel& sys) {
  md::OperatingPointOptions po;
  po.eigen.modes = 2;
  const md::OperatingPoint op = md::analyse_operating_point(sys, spinflate::model::LoadState{0.0, 0.0}, po);
  Mode m;
  EXPECT_TRUE(op.ok) << op.message;
  if (!op.ok) return m;
  m.omega = op.eigen.r(0).imag();
  m.phi = op.eigen.shapes.col(0).real();
  return m;
}

double mechanical_energy(const SystemModel& sys, const in::SparseMatrix& M, const VectorXd& y) {
  const int n = sys.n_coordinates();
  const VectorXd q = y.head(n), v = y.segment(n, n);
  return 0.5 * v.dot(M * v) + spinflate::model::elastic_energy(sys.tube(), q.head(sys.n_tube_coordinates()));
}

struct RunRecord {
  Status status = Status::Reached;
  bool threw = false;
  std::string message;
  double t = 0.0;
  VectorXd y;
  bool finite = true;
  double max_phi = 0.0;         // max |Φ| over the outputs
  double energy_residual = 0.0; // max |E(t) − E_ref(t)| (J), E as in the file comment
  long steps = 0;
  double seconds = 0.0;
};

// Integrates `dae` from (y0, yp0) to t_end with `outputs` output times; never throws (a throw is
// recorded in RunRecord::threw). `energy(y)` is the quantity that the exact flow keeps at 0.
template <class Energy>
RunRecord integrate(in::MultibodyDae& dae, const VectorXd& y0, const VectorXd& yp0, const in::IdaOptions& io, double t_end,
              int outputs, Energy&& energy) {
  const auto t0 = Clock::now();
  RunRecord r;
  try {
    in::IdaIntegrator ida(dae, 0.0, y0, yp0, io);
    const int n = dae.n();
    for (int k = 1; k <= outputs; ++k) {
      const in::IdaStep s = ida.advance_to(t_end * k / outputs);
      r.status = s.status;
      r.message = s.message;
      r.t = ida.t();
      r.finite = r.finite && ida.y().allFinite() && ida.yp().allFinite();
      if (s.status != Status::Reached || !r.finite) break;
      r.max_phi = std::max(r.max_phi, dae.system().constraints().residual(ida.y().head(n)).cwiseAbs().maxCoeff());
      r.energy_residual = std::max(r.energy_residual, std::abs(energy(ida.y())));
    }
    r.y = ida.y();
    r.steps = ida.stats().steps;
  } catch (const std::exception& e) {
    r.threw = true;
    r.message = e.what();
  }
  r.seconds = seconds_since(t0);
  return r;
}

const char* status_name(Status s) { return s == Status::Reached ? "reached" : s == Status::Root ? "root" : "failed"; }

// Every run: no throw, finite state, and either the end or a clean stop with a message.
void expect_clean(const RunRecord& r, double t_end, const std::string& what) {
  EXPECT_FALSE(r.threw) << what << ": threw " << r.message;
  EXPECT_TRUE(r.finite) << what;
  EXPECT_NE(r.status, Status::Root) << what;
  if (r.status == Status::Failed) {
    EXPECT_FALSE(r.message.empty()) << what;
  } else if (!r.threw) {
    EXPECT_DOUBLE_EQ(r.t, t_end) << what;
  }
}

struct FreeVibration {
  SystemModel sys = structure(10, 6);
  Mode mode = lowest_elastic_mode(sys);
  in::SparseMatrix M = sys.mass_matrix();
  double amplitude = 1e-2;  // m, largest entry of the displacement amplitude
  VectorXd v0() const { return amplitude / mode.phi.cwiseAbs().maxCoeff() * mode.omega * mode.phi; }
};

FreeVibration& free_vibration() {
  static FreeVibration fv;  // the modal solve once for the file
  return fv;
}

// A free-vibration run (no load, undamped) from the reference with v0 along the lowest mode.
struct FreeRunSpec {
  Formulation formulation = Formulation::Index2;
  double rtol = 1e-6;
  double atol_position = 1e-8;    // m, into MultibodyDae::absolute_tolerances
  double multiplier_floor = 0.0;  // atol of λ̂ (and μ) raised to at least this (0: as given)
  double max_step = 0.0, initial_step = 0.0;  // 0: none / 1e-4 of the mode's period
  double t_end = 0.5;
  int outputs = 10;
  long max_steps = 200000;  // per output interval
};

RunRecord free_run(const FreeRunSpec& spec) {
  FreeVibration& fv = free_vibration();
  in::MultibodyDaeOptions o;
  o.formulation = spec.formulation;
  in::MultibodyDae dae(fv.sys, o);
  VectorXd y0, yp0;
  dae.consistent_initial(0.0, fv.sys.reference_coordinates(), fv.v0(), y0, yp0);
  const double T = 2 * kPi / fv.mode.omega;
  in::IdaOptions io;
  io.rtol = spec.rtol;
  io.atol = dae.absolute_tolerances(spec.atol_position, T);
  const int n = dae.n(), m = dae.m(), n_mult = spec.formulation == Formulation::Index2 ? 2 * m : m;
  io.atol.segment(2 * n, n_mult) = io.atol.segment(2 * n, n_mult).cwiseMax(spec.multiplier_floor);
  io.max_order = 2;
  io.max_step = spec.max_step;
  io.initial_step = spec.initial_step > 0.0 ? spec.initial_step : 1e-4 * T;
  io.max_steps = spec.max_steps;
  const double E0 = mechanical_energy(fv.sys, fv.M, y0);
  return integrate(dae, y0, yp0, io, spec.t_end, spec.outputs,
                   [&](const VectorXd& y) { return mechanical_energy(fv.sys, fv.M, y) - E0; });
}

void print_run(const char* tag, const std::string& what, const RunRecord& r) {
  std::printf("[%s] %s: %s at t = %.4g s, %ld steps, %.2f s, max|Phi| %.2e, energy residual %.2e J%s%s\n", tag,
              what.c_str(), r.threw ? "threw" : status_name(r.status), r.t, r.steps, r.seconds, r.max_phi,
              r.energy_residual, r.message.empty() ? "" : ": ", r.message.c_str());
}

std::string rtol_name(double rtol) {
  char b[32];
  std::snprintf(b, sizeof b, "rtol %.0e", rtol);
  return b;
}

// (a) for one t_end: rtol 1e-3, 1e-6, 1e-10, GGL index 2, max_order 2.
//  1. The tolerances of MultibodyDae::absolute_tolerances with atol_position = rtol × the 1 cm
//     amplitude: each run reaches t_end or stops cleanly. rtol 1e-10 asks μ for 1.5e-13, below
//     the Newton round-off floor ~ε c_j of ida_integrator.hpp: it crawls at h ~ 1e-7 s and either
//     stops with IDA_CONV_FAIL or crawls on, as the round-off falls (measured on one host, 0.05 s:
//     failed at t = 0.017 s after 92 860 steps with one build, reached after 176 510 steps and
//     120 s with another whose residual sums its terms in another order). A budget of 20 000
//     steps per output interval (what a user sets with max_steps) bounds the crawl; the
//     other runs need at most ~3 600 steps per interval.
//  2. atol_position = rtol × 1 m (the scale of the coordinates: rtol |q| dominates anyway) and
//     the multipliers' atol raised to ≥ 1e-8, above that floor: all three reach t_end. (The
//     floor, measured: at rtol 1e-10, steps h ≈ 1.5e-5 s, an atol of 1e-9 sits on it — the
//     AVX2 host this test was written on integrated 0.05 s, an AVX-512 AMD EPYC failed at t = 0.041 s
//     with IDA_CONV_FAIL as h fell to 6e-11 — while 3e-9 and 1e-8 integrate there in ~3 500 steps: 1e-8 keeps a margin of
//     at least 3 over the round-off, whatever the summation order of the build); the
//     tighter tolerance is closer to the rtol 1e-10 run, and that run follows the linear modal
//     motion q̄ + η0 sin(ωt) φ to 1e-2 of that motion (a ≤ 1 cm motion of a 3 m tube is
//     nonlinear at the ~1e-3 level).
void tolerance_range(double t_end, int outputs) {
  FreeVibration& fv = free_vibration();
  ASSERT_GT(fv.mode.omega, 0.0);
  const std::vector<double> rtols = {1e-3, 1e-6, 1e-10};
  for (double rtol : rtols) {
    FreeRunSpec spec;
    spec.rtol = rtol;
    spec.atol_position = rtol * fv.amplitude;
    spec.max_steps = 20000;
    spec.t_end = t_end;
    spec.outputs = outputs;
    const RunRecord r = free_run(spec);
    print_run("tolerance", rtol_name(rtol) + ", atol_position rtol x amplitude", r);
    expect_clean(r, t_end, rtol_name(rtol));
  }
  std::vector<RunRecord> runs;
  for (double rtol : rtols) {
    FreeRunSpec spec;
    spec.rtol = rtol;
    spec.atol_position = rtol * 1.0;
    spec.multiplier_floor = 1e-8;
    spec.t_end = t_end;
    spec.outputs = outputs;
    runs.push_back(free_run(spec));
    print_run("tolerance", rtol_name(rtol) + ", atol_position rtol x 1 m, multiplier atol >= 1e-8", runs.back());
    expect_clean(runs.back(), t_end, rtol_name(rtol));
    ASSERT_EQ(runs.back().status, Status::Reached) << rtol_name(rtol) << ": " << runs.back().message;
  }
  const int n = fv.sys.n_coordinates();
  const VectorXd& q_ref = runs[2].y;
  const double d3 = (runs[0].y.head(n) - q_ref.head(n)).cwiseAbs().maxCoeff();
  const double d6 = (runs[1].y.head(n) - q_ref.head(n)).cwiseAbs().maxCoeff();
  const double eta0 = fv.amplitude / fv.mode.phi.cwiseAbs().maxCoeff();
  std::printf("[tolerance] lowest elastic mode %.4f Hz\n", fv.mode.omega / (2 * kPi));
  const VectorXd motion = eta0 * std::sin(fv.mode.omega * t_end) * fv.mode.phi;
  const double dev = (q_ref.head(n) - fv.sys.reference_coordinates() - motion).cwiseAbs().maxCoeff();
  const double motion_size = motion.cwiseAbs().maxCoeff();
  std::printf("[tolerance] at t = %.3g s: |q(1e-3) - q(1e-10)| %.3e m, |q(1e-6) - q(1e-10)| %.3e m; q(1e-10) vs linear "
              "modal motion %.3e m (%.2e of the motion %.3e m)\n",
              t_end, d3, d6, dev, dev / motion_size, motion_size);
  EXPECT_LT(d6, d3);
  EXPECT_LT(dev, 1e-2 * motion_size);
}

}  // namespace

#ifndef SPINFLATE_DAE_EXTREMES_VALIDATION

// (a) over 0.05 s (1/120 of the lowest period; the rtol 1e-10 run takes ~3 200 steps).
TEST(DaeExtremes, ToleranceRangeIntegratesOrStopsCleanly) { tolerance_range(0.05, 5); }

// (b) Index 3, h ≤ 1e-6 s for 3e-4 s (≥ 300 steps; c_j ~ 1e6, the Newton matrix's constraint
// rows and λ̂ scaled by s = mean|diag K|), rtol 1e-6, atol_position 1e-8 m:
//  1. with absolute_tolerances as given (λ̂ atol 1e-8): reaches 3e-4 s or stops cleanly.
//     (Measured: stops at t = 2.0e-6 s with IDA_CONV_FAIL, h → 1.2e-13. The threshold lies
//     between λ̂ atol 3e-8 (fails) and 1e-7 (integrates): λ̂'s Newton corrections carry round-off
//     ~ε c_j², ida_integrator.hpp.)
//  2. with λ̂ atol 1e-6: integrates. The Newton matrix is usable: |Φ| at the round-off level,
//     and over 3e-4 s the motion from the start at the mode's largest speed is v0 t to O(t³):
//     q(t) − q0 = η0 sin(ωt) φ = v0 t (1 − (ωt)²/6 + …), ωt = 3.1e-4, plus the nonlinear
//     accelerations O(|v0|²/R) t² ~ 1e-10 m; we allow 1e-3 of |v0 t| (3e-9 m). Likewise
//     v(t) = v0 cos ωt: |v − v0| ≤ 1e-3 |v0|.
TEST(DaeExtremes, IndexThreeWithATinyForcedStepStillIntegrates) {
  FreeVibration& fv = free_vibration();
  ASSERT_GT(fv.mode.omega, 0.0);
  FreeRunSpec spec;
  spec.formulation = Formulation::Index3;
  spec.rtol = 1e-6;
  spec.atol_position = 1e-8;
  spec.max_step = 1e-6;
  spec.initial_step = 1e-6;
  spec.t_end = 3e-4;
  spec.outputs = 3;
  const RunRecord as_given = free_run(spec);
  print_run("tiny step", "index 3, max_step 1e-6, absolute_tolerances as given", as_given);
  expect_clean(as_given, spec.t_end, "as given");

  spec.multiplier_floor = 1e-6;
  const RunRecord r = free_run(spec);
  print_run("tiny step", "index 3, max_step 1e-6, lambda atol 1e-6", r);
  ASSERT_FALSE(r.threw) << r.message;
  ASSERT_EQ(r.status, Status::Reached) << r.message;
  ASSERT_TRUE(r.finite);
  EXPECT_GE(r.steps, 300);
  EXPECT_LT(r.max_phi, 1e-2 * spec.atol_position);
  const int n = fv.sys.n_coordinates();
  const VectorXd v0 = fv.v0(), vt = v0 * spec.t_end;
  const double dq = (r.y.head(n) - fv.sys.reference_coordinates() - vt).cwiseAbs().maxCoeff();
  const double dv = (r.y.segment(n, n) - v0).cwiseAbs().maxCoeff();
  std::printf("[tiny step] |q - q0 - v0 t| = %.3e m of |v0 t| = %.3e m; |v - v0| = %.3e m/s of |v0| = %.3e m/s\n", dq,
              vt.cwiseAbs().maxCoeff(), dv, v0.cwiseAbs().maxCoeff());
  EXPECT_LT(dq, 1e-3 * vt.cwiseAbs().maxCoeff());
  EXPECT_LT(dv, 1e-3 * v0.cwiseAbs().maxCoeff());
}

#endif

namespace {

// (c) A pressure step from rest, 0.. t_end, rtol 1e-5, atol_position 1e-7 m. `at_zero`: P = 2000 Pa
// already at t = 0, so the consistent initial values (docs/theory/dae_formulations.md §3) carry the load; otherwise
// P(0) = 0 and P = 2000 Pa for t > 0: y'0 (v̇0 = 0) is not consistent with the residual the first
// step sees, and a formulation whose v is in the error test (GGL) cannot take that step at any h
// above the round-off floor. Each run reaches t_end or stops cleanly; where it reaches t_end, the
// gas volume grew and the energy balance T + U − P (V − V0) = 0 holds to `balance` of P max|ΔV|
// (BDF2 damps the ~1 kHz breathing oscillation the step excites; index 3's T comes from its v,
// which is not error-controlled).
void pressure_step(bool at_zero, double t_end, int outputs, bool require_reached) {
  FreeVibration& fv = free_vibration();
  const SystemModel& sys = fv.sys;
  const double P = 2000.0;
  const double V0 = sys.enclosed_volume(sys.reference_coordinates());
  for (Formulation f : {Formulation::Index2, Formulation::Index3}) {
    const std::string name = std::string(f == Formulation::Index2 ? "index 2" : "index 3") +
                             (at_zero ? ", P(0) = 2000 Pa" : ", P(0) = 0, 2000 Pa for t > 0");
    in::MultibodyDaeOptions o;
    o.formulation = f;
    o.pressure = [P, at_zero](double t) { return (t > 0.0 || at_zero) ? P : 0.0; };
    in::MultibodyDae dae(sys, o);
    VectorXd y0, yp0;
    dae.consistent_initial(0.0, sys.reference_coordinates(), VectorXd::Zero(dae.n()), y0, yp0);
    in::IdaOptions io;
    io.rtol = 1e-5;
    io.atol = dae.absolute_tolerances(1e-7, 1.0);
    io.initial_step = 1e-5;
    io.max_steps = 100000;
    const int n = dae.n();
    double max_dV = 0.0;
    const RunRecord r = integrate(dae, y0, yp0, io, t_end, outputs, [&](const VectorXd& y) {
      const double dV = sys.enclosed_volume(y.head(n)) - V0;
      max_dV = std::max(max_dV, std::abs(dV));
      return mechanical_energy(sys, fv.M, y) - P * dV;
    });
    print_run("pressure step", name, r);
    std::printf("[pressure step] %s: max P|dV| %.3e J, energy balance residual %.2e J (%.2e of P|dV|)\n", name.c_str(),
                P * max_dV, r.energy_residual, max_dV > 0 ? r.energy_residual / (P * max_dV) : 0.0);
    expect_clean(r, t_end, name);
    if (require_reached) {
      EXPECT_EQ(r.status, Status::Reached) << name << ": " << r.message;
    }
    if (r.status == Status::Reached && !r.threw) {
      const double balance = f == Formulation::Index2 ? 1e-2 : 5e-2;
      EXPECT_GT(sys.enclosed_volume(r.y.head(n)), V0) << name;
      EXPECT_LT(r.energy_residual, balance * P * max_dV) << name;
    }
  }
}

}  // namespace

#ifndef SPINFLATE_DAE_EXTREMES_VALIDATION

// (c) The step at t = 0+ over 0.02 s (20 breathing periods). Measured: GGL stops at t = 0
// (IDA_CONV_FAIL, h → 1.5e-16; with μ's atol raised, IDA_ERR_FAIL at h ~ 4e-11); index 3 gets
// through.
TEST(DaeExtremes, PressureStepAtTimeZeroIntegratesOrStopsCleanly) { pressure_step(false, 0.02, 20, false); }

#else

// (a) over 0.5 s (the rtol 1e-10 run: ~33 500 steps, ~50 s).
TEST(DaeExtremesValidation, ToleranceRangeOverHalfASecond) { tolerance_range(0.5, 10); }

// (c) with the load in the consistent initial values: both formulations must get through 0.05 s
// (GGL: ~26 000 steps, ~45 s; its error control follows the breathing oscillation).
TEST(DaeExtremesValidation, PressureStepInTheInitialValuesIntegratesInBothFormulations) {
  pressure_step(true, 0.05, 50, true);
}

#endif
