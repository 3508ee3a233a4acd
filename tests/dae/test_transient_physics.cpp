// Physics of the time integration (integrators/dae/multibody_dae.hpp on IdaIntegrator) against
// references computed independently of the integrator: the structure of scenarios/spinup.yaml on a
// coarse mesh, hub held fixed, unloaded (P = 0, Ω = 0), started with a velocity along its lowest
// mode from the modal module (modal::analyse_operating_point, the constrained eigensolver):
//  (a) without damping, kinetic + strain energy stays constant over ≥ 10 periods;
//  (b) the trajectory oscillates at the modal module's lowest frequency;
//  (c) index 3 and GGL index 2 give the same motion, and index 3 keeps |Φ| at the tolerance;
//  (d) a pressure step (a discontinuous load) integrates or stops cleanly, never with NaN.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/model/shell_model.hpp"
#include "core/scenario/scenario_loader.hpp"
#include "integrators/dae/ida_integrator.hpp"
#include "integrators/dae/multibody_dae.hpp"
#include "modal/sweep/operating_point.hpp"
#include "study/build_model.hpp"

namespace in = spinflate::integrators;
namespace md = spinflate::modal;
using Formulation = in::MultibodyDaeOptions::Formulation;
using spinflate::model::SystemModel;

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.141592653589793;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// scenarios/spinup.yaml (rigid end rings, caps) on an axial × circ mesh with the hub held fixed.
SystemModel fixed_hub_structure(int axial, int circ) {
  const auto spec = spinflate::scenario::load_scenario_file(
      SPINFLATE_SOURCE_DIR "/scenarios/spinup.yaml",
      {"tube.mesh.axial=" + std::to_string(axial), "tube.mesh.circumferential=" + std::to_string(circ),
       "bodies.0.support={type: fixed}"});
  return spinflate::study::build_system(spec);
}

// The lowest mode of the unloaded structure from the modal module.
struct LowestMode {
  double omega = 0.0;   // rad/s
  Eigen::VectorXd phi;  // [n], φᵀMφ = 1
};

LowestMode lowest_mode(const SystemModel& sys) {
  md::OperatingPointOptions po;
  po.eigen.modes = 4;
  const md::OperatingPoint op = md::analyse_operating_point(sys, spinflate::model::LoadState{0.0, 0.0}, po);
  EXPECT_TRUE(op.ok) << op.message;
  LowestMode m;
  if (!op.ok) return m;
  EXPECT_EQ(op.eigen.zero_r.size(), 0) << "the hub is fixed: no rigid-body modes";
  for (int k = 0; k < op.eigen.r.size(); ++k)
    std::printf("[modal] mode %d: r = %.6e %+.6ei (%.6f Hz)\n", k, op.eigen.r(k).real(), op.eigen.r(k).imag(),
                op.eigen.r(k).imag() / (2 * kPi));
  m.omega = op.eigen.r(0).imag();
  m.phi = op.eigen.shapes.col(0).real();
  const Eigen::VectorXd phi_im = op.eigen.shapes.col(0).imag();
  EXPECT_LT(phi_im.norm(), 1e-8 * m.phi.norm()) << "undamped, non-gyroscopic: a real mode shape";
  return m;
}

// The DAE started at the reference with v0 = η0 ω φ (the mode at its largest speed): η(t) =
// η0 sin ωt to first order. η0 is chosen so that the largest displacement is `amplitude` (m).
struct ModeRun {
  std::unique_ptr<in::MultibodyDae> dae;
  std::unique_ptr<in::IdaIntegrator> ida;
  double eta0 = 0.0;
};

ModeRun start_in_mode(const SystemModel& sys, const LowestMode& mode, Formulation f, double rtol, double atol_position,
                  int max_order, double amplitude) {
  ModeRun r;
  in::MultibodyDaeOptions o;
  o.formulation = f;
  r.dae = std::make_unique<in::MultibodyDae>(sys, o);
  // the largest translation entry of φ (tube node r parts and body coordinates alike)
  double phimax = 0.0;
  for (int i = 0; i < mode.phi.size(); ++i) phimax = std::max(phimax, std::abs(mode.phi(i)));
  r.eta0 = amplitude / phimax;
  Eigen::VectorXd y0, yp0;
  r.dae->consistent_initial(0.0, sys.reference_coordinates(), r.eta0 * mode.omega * mode.phi, y0, yp0);
  in::IdaOptions io;
  io.rtol = rtol;
  io.atol = r.dae->absolute_tolerances(atol_position, 2 * kPi / mode.omega);
  io.max_order = max_order;
  io.initial_step = 1e-4 * 2 * kPi / mode.omega;
  r.ida = std::make_unique<in::IdaIntegrator>(*r.dae, 0.0, y0, yp0, io);
  return r;
}

double mechanical_energy(const SystemModel& sys, const Eigen::SparseMatrix<double>& M, const Eigen::VectorXd& y) {
  const int n = sys.n_coordinates();
  const Eigen::VectorXd q = y.head(n), v = y.segment(n, n);
  return 0.5 * v.dot(M * v) + spinflate::model::elastic_energy(sys.tube(), q.head(sys.n_tube_coordinates()));
}

// Samples of one coordinate at uniform times over a run started in the lowest mode, with the
// energy drift along the way.
struct Trajectory {
  std::vector<double> t, x, energy_drift;  // energy_drift: (E − E0) / E0 at each sample
  double worst_energy_drift = 0.0;  // max |E − E0| / E0 over the samples (signed at the worst)
  double final_energy_drift = 0.0;
  long steps = 0;
  double seconds = 0.0;
};

// The tip body's coordinate that moves most in the mode.
int tip_coordinate(const SystemModel& sys, const LowestMode& mode) {
  const auto& tip = sys.bodies()[1];
  int best = tip.offset;
  for (int i = tip.offset; i < tip.offset + 12; ++i)
    if (std::abs(mode.phi(i)) > std::abs(mode.phi(best))) best = i;
  return best;
}

Trajectory free_vibration(const SystemModel& sys, const LowestMode& mode, double rtol, double atol, double amplitude,
                          int periods, int samples_per_period) {
  const auto t0 = Clock::now();
  ModeRun r = start_in_mode(sys, mode, Formulation::Index2, rtol, atol, 2, amplitude);
  const auto M = sys.mass_matrix();
  const int c = tip_coordinate(sys, mode);
  const double T = 2 * kPi / mode.omega, E0 = mechanical_energy(sys, M, r.ida->y());
  Trajectory tr;
  tr.t.push_back(0.0);
  tr.x.push_back(r.ida->y()(c) - sys.reference_coordinates()(c));
  for (int k = 1; k <= periods * samples_per_period; ++k) {
    const auto s = r.ida->advance_to(k * T / samples_per_period);
    EXPECT_EQ(s.status, in::IdaStep::Status::Reached) << s.message;
    if (s.status != in::IdaStep::Status::Reached) break;
    tr.t.push_back(r.ida->t());
    tr.x.push_back(r.ida->y()(c) - sys.reference_coordinates()(c));
    const double d = (mechanical_energy(sys, M, r.ida->y()) - E0) / E0;
    if (std::abs(d) > std::abs(tr.worst_energy_drift)) tr.worst_energy_drift = d;
    tr.final_energy_drift = d;
    tr.energy_drift.push_back(d);
  }
  tr.steps = r.ida->stats().steps;
  tr.seconds = seconds_since(t0);
  return tr;
}

// Dominant frequency (Hz) from the zero crossings, both directions (linear interpolation between
// samples): (crossings − 1) half periods between the first and the last crossing.
double zero_crossing_frequency(const std::vector<double>& t, const std::vector<double>& x, int* crossings) {
  std::vector<double> at;
  for (size_t k = 1; k < x.size(); ++k)
    if ((x[k - 1] < 0.0) != (x[k] < 0.0)) at.push_back(t[k - 1] + (t[k] - t[k - 1]) * (-x[k - 1]) / (x[k] - x[k - 1]));
  *crossings = static_cast<int>(at.size());
  if (at.size() < 2) return 0.0;
  return 0.5 * static_cast<double>(at.size() - 1) / (at.back() - at.front());
}

}  // namespace

#ifndef SPINFLATE_TRANSIENT_VALIDATION

// (b) 10 periods of the lowest mode (T = 6.65 s on 10×6) at rtol 1e-6 (~3 s): the zero-crossing
// frequency (measured 0.150365 Hz vs modal 0.150376 Hz, −6.9e-5; energy drift −6.4e-5) of the tip body's coordinate equals the modal module's lowest frequency. The energy
// is checked loosely here (BDF2 loses energy in proportion to the tolerance; the tight check is
// the validation test below).
TEST(TransientPhysics, FreeVibrationOscillatesAtTheLowestModalFrequency) {
  const auto sys = fixed_hub_structure(10, 6);
  const LowestMode mode = lowest_mode(sys);
  ASSERT_GT(mode.omega, 0.0);
  const double f_modal = mode.omega / (2 * kPi);
  const Trajectory tr = free_vibration(sys, mode, 1e-6, 1e-8, 1e-2, 10, 32);
  int crossings = 0;
  const double f = zero_crossing_frequency(tr.t, tr.x, &crossings);
  std::printf("[frequency] modal %.6f Hz, trajectory %.6f Hz (%d crossings), relative %.2e; energy drift %.2e "
              "(final %.2e); %ld steps, %.1f s\n",
              f_modal, f, crossings, f / f_modal - 1.0, tr.worst_energy_drift, tr.final_energy_drift, tr.steps, tr.seconds);
  EXPECT_GE(crossings, 19);  // the start (x = 0) is no crossing
  EXPECT_NEAR(f, f_modal, 5e-3 * f_modal);
  EXPECT_LT(std::abs(tr.worst_energy_drift), 1e-3);
}

// (c) The same half period of the lowest mode in both formulations. Positions agree to 1e-3 of
// the 1 cm motion: both are error-controlled at rtol 1e-7 (weights rtol·|q| + atol ≈ 3e-7 m on
// the tip coordinates); index 3, whose v is out of the error test, takes 11× fewer steps and
// carries the larger error: measured 2.4e-4 of the motion (262 vs 2993 steps); a formulation defect (a constraint force of the wrong size or sign, a missing
// Φ_qᵀμ) would show at O(1). Index 3 holds Φ = 0 as an equation solved by Newton at every step:
// |Φ| at the level of the Newton tolerance (below atol_position).
TEST(TransientPhysics, IndexThreeAndIndexTwoAgreeAndIndexThreeKeepsThePositionConstraints) {
  const auto sys = fixed_hub_structure(10, 6);
  const LowestMode mode = lowest_mode(sys);
  ASSERT_GT(mode.omega, 0.0);
  const double T = 2 * kPi / mode.omega, amplitude = 1e-2, atol = 1e-9;
  const auto t0 = Clock::now();
  ModeRun r2 = start_in_mode(sys, mode, Formulation::Index2, 1e-7, atol, 2, amplitude);
  ModeRun r3 = start_in_mode(sys, mode, Formulation::Index3, 1e-7, atol, 2, amplitude);
  const int n = sys.n_coordinates();
  double worst_dq = 0.0, worst_phi3 = 0.0, worst_phi2 = 0.0, motion = 0.0;
  for (int k = 1; k <= 8; ++k) {
    const double tk = k * T / 16;
    const auto s2 = r2.ida->advance_to(tk), s3 = r3.ida->advance_to(tk);
    ASSERT_EQ(s2.status, in::IdaStep::Status::Reached) << s2.message;
    ASSERT_EQ(s3.status, in::IdaStep::Status::Reached) << s3.message;
    const Eigen::VectorXd q2 = r2.ida->y().head(n), q3 = r3.ida->y().head(n);
    for (const Eigen::VectorXd& y3 : {r3.ida->y()}) ASSERT_TRUE(y3.allFinite());
    worst_dq = std::max(worst_dq, (q3 - q2).cwiseAbs().maxCoeff());
    motion = std::max(motion, (q2 - sys.reference_coordinates()).cwiseAbs().maxCoeff());
    worst_phi3 = std::max(worst_phi3, sys.constraints().residual(q3).cwiseAbs().maxCoeff());
    worst_phi2 = std::max(worst_phi2, sys.constraints().residual(q2).cwiseAbs().maxCoeff());
  }
  std::printf("[index 3 vs 2] half period: max|q3 - q2| %.3e m (%.2e of the motion %.3e m); max|Phi| index 3 %.2e, "
              "index 2 %.2e; steps %ld (index 3) vs %ld (index 2); %.1f s\n",
              worst_dq, worst_dq / motion, motion, worst_phi3, worst_phi2, r3.ida->stats().steps, r2.ida->stats().steps,
              seconds_since(t0));
  EXPECT_GT(motion, 0.5 * amplitude);
  EXPECT_LT(worst_dq, 1e-3 * motion);
  EXPECT_LT(worst_phi3, atol);
  EXPECT_LT(worst_phi2, atol);
}

// (d) A pressure step (0 → 2000 Pa at t = 0.01 s, from rest; the caps and the wall see the full
// load at once) excites the breathing and axial modes: the integrator either gets through
// 0.05 s or stops with a message, and y stays finite either way.
TEST(TransientPhysics, PressureStepIntegratesOrStopsCleanly) {
  const auto sys = fixed_hub_structure(10, 6);
  for (Formulation f : {Formulation::Index2, Formulation::Index3}) {
    const auto t0 = Clock::now();
    in::MultibodyDaeOptions o;
    o.formulation = f;
    o.pressure = [](double t) { return t < 0.01 ? 0.0 : 2000.0; };
    in::MultibodyDae dae(sys, o);
    Eigen::VectorXd y0, yp0;
    dae.consistent_initial(0.0, sys.reference_coordinates(), Eigen::VectorXd::Zero(dae.n()), y0, yp0);
    in::IdaOptions io;
    io.rtol = 1e-5;
    io.atol = dae.absolute_tolerances(1e-7, 1.0);
    io.initial_step = 1e-5;
    io.max_steps = 20000;
    in::IdaIntegrator ida(dae, 0.0, y0, yp0, io);
    const auto step = ida.advance_to(0.05);
    const char* name = f == Formulation::Index2 ? "index 2" : "index 3";
    std::printf("[pressure step] %s: %s at t = %.4f s, %ld steps, %.1f s%s%s\n", name,
                step.status == in::IdaStep::Status::Reached ? "reached" : "stopped", ida.t(), ida.stats().steps,
                seconds_since(t0), step.message.empty() ? "" : ": ", step.message.c_str());
    EXPECT_NE(step.status, in::IdaStep::Status::Root) << name;
    if (step.status == in::IdaStep::Status::Failed) EXPECT_FALSE(step.message.empty()) << name;
    else EXPECT_DOUBLE_EQ(ida.t(), 0.05) << name;
    EXPECT_TRUE(ida.y().allFinite()) << name;
    EXPECT_TRUE(ida.yp().allFinite()) << name;
    if (step.status == in::IdaStep::Status::Reached) {
      // inflated: the enclosed volume grew
      EXPECT_GT(sys.enclosed_volume(ida.y().head(dae.n())), sys.enclosed_volume(sys.reference_coordinates())) << name;
    }
  }
}

#else

// (a) Energy over 10 periods at a tight tolerance (about 100 s on 10×6, 86 400 steps): rtol 1e-7,
// atol 1e-9 m on a 3 cm motion; measured drift −3.8e-8 (0.4 rtol). BDF2 loses energy in
// proportion to the tolerance on the motion: atol 1e-8 gave −7.2e-6 (72 rtol) in 16 000 steps.
TEST(TransientPhysicsValidation, UndampedFreeVibrationConservesEnergyOverTenPeriods) {
  const auto sys = fixed_hub_structure(10, 6);
  const LowestMode mode = lowest_mode(sys);
  ASSERT_GT(mode.omega, 0.0);
  const double rtol = 1e-7;
  const Trajectory tr = free_vibration(sys, mode, rtol, 1e-9, 3e-2, 10, 16);
  for (int p = 1; p <= 10; ++p)
    if (16 * p - 1 < static_cast<int>(tr.energy_drift.size()))
      std::printf("  after %2d periods: (E - E0)/E0 = %.3e\n", p, tr.energy_drift[static_cast<size_t>(16 * p - 1)]);
  int crossings = 0;
  const double f = zero_crossing_frequency(tr.t, tr.x, &crossings), f_modal = mode.omega / (2 * kPi);
  std::printf("[energy] 10 periods, rtol %.0e: worst drift %.3e (%.1f rtol), final %.3e; frequency %.6f Hz vs modal "
              "%.6f Hz (%.2e); %ld steps, %.1f s\n",
              rtol, tr.worst_energy_drift, tr.worst_energy_drift / rtol, tr.final_energy_drift, f, f_modal,
              f / f_modal - 1.0, tr.steps, tr.seconds);
  EXPECT_LT(std::abs(tr.worst_energy_drift), 10 * rtol);
  EXPECT_NEAR(f, f_modal, 5e-3 * f_modal);
}

#endif
