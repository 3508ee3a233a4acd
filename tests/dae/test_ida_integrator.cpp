// IdaIntegrator (IDAS + KLU, docs/theory/dae_formulations.md) on problems with closed-form answers:
//  - the linear oscillator x' = v, v' = −ω²x (exact: cos), for convergence in rtol;
//  - the planar pendulum in Cartesian coordinates, index 3 (docs/theory/dae_formulations.md §1) and stabilized index 2
//    (GGL, §2), against the exact period 4√(L/g) K(sin(θ0/2)) (K by the arithmetic-geometric
//    mean) and the linear period 2π√(L/g), with energy and constraint drift;
//  - root finding (x = 0 at a quarter period), failure reporting, and the Jacobian check.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <vector>

#include "integrators/dae/ida_integrator.hpp"

namespace {

using spinflate::integrators::DaeSystem;
using spinflate::integrators::IdaIntegrator;
using spinflate::integrators::IdaOptions;
using spinflate::integrators::IdaStep;
using spinflate::integrators::IdaStats;
using spinflate::integrators::jacobian_check;
using spinflate::integrators::JacobianCheckWorst;
using spinflate::integrators::SparseMatrix;
using Eigen::VectorXd;
using Status = IdaStep::Status;

constexpr double kPi = 3.14159265358979323846;

SparseMatrix pattern_from(int n, const std::vector<std::pair<int, int>>& entries) {
  std::vector<Eigen::Triplet<double>> t;
  for (auto [i, j] : entries) t.emplace_back(i, j, 1.0);
  SparseMatrix P(n, n);
  P.setFromTriplets(t.begin(), t.end());
  P.makeCompressed();
  return P;
}

// ---------------------------------------------------------------------------------------------
// x' − v = 0, v' + ω² x = 0 (all differential). Exact: x = cos ωt, v = −ω sin ωt.
class Oscillator : public DaeSystem {
 public:
  explicit Oscillator(double omega) : w_(omega), pattern_(pattern_from(2, {{0, 0}, {0, 1}, {1, 0}, {1, 1}})) {}
  int size() const override { return 2; }
  void residual(double, const VectorXd& y, const VectorXd& yp, VectorXd& r) override {
    r[0] = yp[0] - y[1];
    r[1] = yp[1] + w_ * w_ * y[0];
  }
  const SparseMatrix& jacobian_pattern() const override { return pattern_; }
  void jacobian(double, double cj, const VectorXd&, const VectorXd&, SparseMatrix& J) override {
    J.coeffRef(0, 0) = cj;
    J.coeffRef(0, 1) = -1.0;
    J.coeffRef(1, 0) = w_ * w_;
    J.coeffRef(1, 1) = cj;
  }
  VectorXd differential_mask() const override { return VectorXd::Ones(2); }
  double omega() const { return w_; }

 private:
  double w_;
  SparseMatrix pattern_;
};

// The oscillator, failing once t > t_fail: throwing, or returning NaN.
class FailingOscillator : public Oscillator {
 public:
  enum class Mode { Throw, NaN };
  FailingOscillator(double omega, double t_fail, Mode mode) : Oscillator(omega), t_fail_(t_fail), mode_(mode) {}
  void residual(double t, const VectorXd& y, const VectorXd& yp, VectorXd& r) override {
    if (t > t_fail_) {
      if (mode_ == Mode::Throw) throw std::runtime_error("model blew up on purpose");
      r.setConstant(std::numeric_limits<double>::quiet_NaN());
      return;
    }
    Oscillator::residual(t, y, yp, r);
  }

 private:
  double t_fail_;
  Mode mode_;
};

// ---------------------------------------------------------------------------------------------
// Planar pendulum: point mass m on a massless rod of length L, gravity g along −z, q = (x, z),
// v = (u, w), Φ = x² + z² − L², Φ_q = 2 (x, z).
//  index 3 (docs/theory/dae_formulations.md §1), y = [x, z, u, w, λ]:
//    x' − u, z' − w, m u' + 2xλ, m w' + m g + 2zλ, Φ
//  GGL index 2 (docs/theory/dae_formulations.md §2), y = [x, z, u, w, λ, μ]:
//    x' − u + 2xμ, z' − w + 2zμ, m u' + 2xλ, m w' + m g + 2zλ, Φ_q v = 2(xu + zw), Φ
// Root function: x (the bob passes below the pivot).
struct PendulumParameters {
  double m = 1.5, L = 0.8, g = 9.81;
};

class Pendulum : public DaeSystem {
 public:
  Pendulum(bool ggl, PendulumParameters p) : ggl_(ggl), p_(p) {
    if (ggl_) {
      pattern_ = pattern_from(6, {{0, 0}, {0, 2}, {0, 5}, {1, 1}, {1, 3}, {1, 5}, {2, 0}, {2, 2}, {2, 4}, {3, 1},
                                  {3, 3}, {3, 4}, {4, 0}, {4, 1}, {4, 2}, {4, 3}, {5, 0}, {5, 1}});
    } else {
      pattern_ = pattern_from(5, {{0, 0}, {0, 2}, {1, 1}, {1, 3}, {2, 0}, {2, 2}, {2, 4}, {3, 1}, {3, 3}, {3, 4},
                                  {4, 0}, {4, 1}});
    }
  }
  int size() const override { return ggl_ ? 6 : 5; }
  void residual(double, const VectorXd& y, const VectorXd& yp, VectorXd& r) override {
    const double x = y[0], z = y[1], u = y[2], w = y[3], lam = y[4];
    const double mu = ggl_ ? y[5] : 0.0;
    r[0] = yp[0] - u + 2.0 * x * mu;
    r[1] = yp[1] - w + 2.0 * z * mu;
    r[2] = p_.m * yp[2] + 2.0 * x * lam;
    r[3] = p_.m * yp[3] + p_.m * p_.g + 2.0 * z * lam;
    if (ggl_) {
      r[4] = 2.0 * (x * u + z * w);
      r[5] = x * x + z * z - p_.L * p_.L;
    } else {
      r[4] = x * x + z * z - p_.L * p_.L;
    }
  }
  const SparseMatrix& jacobian_pattern() const override { return pattern_; }
  void jacobian(double, double cj, const VectorXd& y, const VectorXd&, SparseMatrix& J) override {
    const double x = y[0], z = y[1], u = y[2], w = y[3], lam = y[4];
    const double mu = ggl_ ? y[5] : 0.0;
    J.coeffRef(0, 0) = cj + 2.0 * mu;
    J.coeffRef(0, 2) = -1.0;
    J.coeffRef(1, 1) = cj + 2.0 * mu;
    J.coeffRef(1, 3) = -1.0;
    J.coeffRef(2, 0) = 2.0 * lam;
    J.coeffRef(2, 2) = p_.m * cj;
    J.coeffRef(2, 4) = 2.0 * x;
    J.coeffRef(3, 1) = 2.0 * lam;
    J.coeffRef(3, 3) = p_.m * cj;
    J.coeffRef(3, 4) = 2.0 * z;
    if (ggl_) {
      J.coeffRef(0, 5) = 2.0 * x;
      J.coeffRef(1, 5) = 2.0 * z;
      J.coeffRef(4, 0) = 2.0 * u;
      J.coeffRef(4, 1) = 2.0 * w;
      J.coeffRef(4, 2) = 2.0 * x;
      J.coeffRef(4, 3) = 2.0 * z;
      J.coeffRef(5, 0) = 2.0 * x;
      J.coeffRef(5, 1) = 2.0 * z;
    } else {
      J.coeffRef(4, 0) = 2.0 * x;
      J.coeffRef(4, 1) = 2.0 * z;
    }
    J.coeffRef(2, 4) *= wrong_factor_;
  }
  VectorXd differential_mask() const override {
    VectorXd id = VectorXd::Zero(size());
    id.head(4).setOnes();
    return id;
  }
  int n_roots() const override { return 1; }
  void roots(double, const VectorXd& y, const VectorXd&, Eigen::Ref<VectorXd> g) override { g[0] = y[0]; }

  /// Consistent state at rest at angle θ0 from the downward vertical (docs/theory/dae_formulations.md §3 by hand):
  /// x = L sin θ0, z = −L cos θ0, v = 0; Φ_q a = 0 with m a = −Φ_qᵀλ − m g e_z gives
  /// λ = m g cos θ0 / (2L), a = −g sin θ0 (cos θ0, sin θ0); μ = 0.
  void initial_state(double theta0, VectorXd& y, VectorXd& yp) const {
    y = VectorXd::Zero(size());
    yp = VectorXd::Zero(size());
    y[0] = p_.L * std::sin(theta0);
    y[1] = -p_.L * std::cos(theta0);
    y[4] = p_.m * p_.g * std::cos(theta0) / (2.0 * p_.L);
    yp[2] = -p_.g * std::sin(theta0) * std::cos(theta0);
    yp[3] = -p_.g * std::sin(theta0) * std::sin(theta0);
  }
  double energy(const VectorXd& y) const {
    return 0.5 * p_.m * (y[2] * y[2] + y[3] * y[3]) + p_.m * p_.g * y[1];
  }
  double phi(const VectorXd& y) const { return y[0] * y[0] + y[1] * y[1] - p_.L * p_.L; }
  double phi_dot(const VectorXd& y) const { return 2.0 * (y[0] * y[2] + y[1] * y[3]); }
  /// Options per docs/theory/dae_formulations.md §1 / §2, in physical units (length L, velocity √(gL), force m g).
  /// All runs pass initial_step: IDAS's own first step, scaled by ‖y'0‖ in the error weights, is
  /// ~1e-9 here at rtol 1e-8 (accelerations ~g, velocity atol ~1e-8), and at such h the Newton
  /// corrections of the multipliers are round-off noise amplified by cj (μ: ε cj, λ at index 3:
  /// ε cj²) — IDA_CONV_FAIL at t = 0 with h → 1e-14 (GGL, θ0 = 2, rtol 1e-8).
  IdaOptions options(double rtol) const {
    IdaOptions o;
    o.rtol = rtol;
    o.atol = VectorXd(size());
    o.atol.head(2).setConstant(rtol * p_.L);
    if (ggl_) {
      o.atol.segment(2, 2).setConstant(rtol * std::sqrt(p_.g * p_.L));
      o.atol[4] = rtol * p_.m * p_.g;
      o.atol[5] = rtol * p_.L;
    } else {
      // v is an index-2 variable: a loose atol keeps it out of the error test (docs/theory/dae_formulations.md §1.2).
      // With atol = rtol √(gL) on v both runs fail with IDA_CONV_FAIL, h → 1e-13 (rtol 1e-10:
      // at t = 0.015 for θ0 = 2, at t = 1.14 for θ0 = 0.01).
      o.atol.segment(2, 2).setConstant(1e3 * std::sqrt(p_.g * p_.L));
      // λ is suppressed from the error test but weighs the Newton test, where its correction
      // carries round-off × cj² (the h⁻³ conditioning): rtol m g fails at t = 0 (rtol 1e-10).
      o.atol[4] = 1e-6 * p_.m * p_.g;
    }
    o.max_order = 5;  // smooth motion, no stiff high-frequency modes
    o.initial_step = 1e-5;
    return o;
  }
  void corrupt_jacobian(double factor) { wrong_factor_ = factor; }
  const PendulumParameters& parameters() const { return p_; }

 private:
  bool ggl_;
  PendulumParameters p_;
  SparseMatrix pattern_;
  double wrong_factor_ = 1.0;
};

/// K(k) = π / (2 AGM(1, √(1 − k²))).
double elliptic_k(double k) {
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 40 && std::abs(a - b) > 1e-16 * a; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return kPi / (2.0 * a);
}

double exact_period(const PendulumParameters& p, double theta0) {
  return 4.0 * std::sqrt(p.L / p.g) * elliptic_k(std::sin(0.5 * theta0));
}

struct PendulumRun {
  std::vector<double> crossings;  // times of x = 0
  double max_energy_error = 0.0;  // |E − E0| / (m g L)
  double max_phi = 0.0;           // |Φ| / L²
  double max_phi_dot = 0.0;       // |Φ_q v| / (L √(gL))
  long steps = 0;
  bool ok = true;
  std::string message;
};

PendulumRun run_pendulum(bool ggl, double theta0, double rtol, int periods) {
  Pendulum pend(ggl, {});
  const PendulumParameters& p = pend.parameters();
  VectorXd y0, yp0;
  pend.initial_state(theta0, y0, yp0);
  IdaIntegrator ida(pend, 0.0, y0, yp0, pend.options(rtol));
  const double T = exact_period(p, theta0);
  const double E0 = pend.energy(y0);
  PendulumRun run;
  const double t_end = periods * T;
  const int outputs = 40 * periods;
  for (int k = 1; k <= outputs;) {
    const double tout = t_end * k / outputs;
    IdaStep s = ida.advance_to(tout);
    if (s.status == Status::Failed) {
      run.ok = false;
      run.message = s.message;
      break;
    }
    const VectorXd& y = ida.y();
    run.max_energy_error = std::max(run.max_energy_error, std::abs(pend.energy(y) - E0) / (p.m * p.g * p.L));
    run.max_phi = std::max(run.max_phi, std::abs(pend.phi(y)) / (p.L * p.L));
    run.max_phi_dot = std::max(run.max_phi_dot, std::abs(pend.phi_dot(y)) / (p.L * std::sqrt(p.g * p.L)));
    if (s.status == Status::Root) {
      run.crossings.push_back(s.t);
    } else {
      ++k;
    }
  }
  run.steps = ida.stats().steps;
  return run;
}

/// Period from the x = 0 crossings c_k = (2k − 1) T / 4: T = 2 (c_last − c_first) / (count − 1).
double measured_period(const std::vector<double>& c) {
  return 2.0 * (c.back() - c.front()) / static_cast<double>(c.size() - 1);
}

// ---------------------------------------------------------------------------------------------

TEST(IdaIntegrator, OscillatorErrorDecreasesWithTolerance) {
  Oscillator osc(2.0 * kPi);  // period 1
  const double t_end = 10.0;
  std::vector<double> rtols = {1e-4, 1e-5, 1e-6, 1e-7, 1e-8}, errors;
  for (double rtol : rtols) {
    IdaOptions o;
    o.rtol = rtol;
    o.atol = VectorXd::Constant(2, rtol);
    IdaIntegrator ida(osc, 0.0, (VectorXd(2) << 1.0, 0.0).finished(), (VectorXd(2) << 0.0, -osc.omega() * osc.omega()).finished(), o);
    IdaStep s = ida.advance_to(t_end);
    ASSERT_EQ(s.status, Status::Reached) << s.message;
    EXPECT_EQ(s.t, t_end);
    const double ex = std::cos(osc.omega() * t_end), ev = -osc.omega() * std::sin(osc.omega() * t_end);
    const double err = std::max(std::abs(ida.y()[0] - ex), std::abs(ida.y()[1] - ev) / osc.omega());
    errors.push_back(err);
    std::cout << "[ info ] oscillator rtol " << rtol << ": error " << err << ", steps " << ida.stats().steps << "\n";
  }
  for (size_t i = 1; i < errors.size(); ++i) EXPECT_LT(errors[i], errors[i - 1]) << "rtol " << rtols[i];
  for (size_t i = 2; i < errors.size(); ++i) EXPECT_GT(errors[i - 2] / errors[i], 10.0) << "rtol " << rtols[i];
}

TEST(IdaIntegrator, OutputTimesDoNotChangeTheSolution) {
  // IDA_NORMAL semantics: the internal steps are independent of the requested output times.
  Oscillator osc(3.0);
  const VectorXd y0 = (VectorXd(2) << 1.0, 0.0).finished(), yp0 = (VectorXd(2) << 0.0, -9.0).finished();
  IdaOptions o;
  o.atol = VectorXd::Constant(2, 1e-8);
  IdaIntegrator one(osc, 0.0, y0, yp0, o), many(osc, 0.0, y0, yp0, o);
  long hook_calls = 0;
  double hook_t = 0.0;
  many.on_step = [&](double t, double h, int order) {
    EXPECT_GT(t, hook_t);
    EXPECT_GT(h, 0.0);
    EXPECT_GE(order, 1);
    EXPECT_LE(order, 2);
    hook_t = t;
    ++hook_calls;
  };
  ASSERT_EQ(one.advance_to(5.0).status, Status::Reached);
  for (int k = 1; k <= 137; ++k) ASSERT_EQ(many.advance_to(5.0 * k / 137).status, Status::Reached);
  EXPECT_EQ(many.t(), 5.0);
  EXPECT_EQ(one.y()[0], many.y()[0]);
  EXPECT_EQ(one.y()[1], many.y()[1]);
  EXPECT_EQ(one.stats().steps, many.stats().steps);
  EXPECT_EQ(hook_calls, many.stats().steps);
  EXPECT_GE(hook_t, 5.0);
  // Asking again for the time already reached is a no-op; asking for an earlier one is an error.
  EXPECT_EQ(many.advance_to(5.0).status, Status::Reached);
  EXPECT_THROW(many.advance_to(4.0), std::invalid_argument);
}

TEST(IdaIntegrator, TimeSplitIsAccountedForAndBoundedByTheRun) {
  // The KLU timing wrapper must forward setup/solve (the solution is the one KLU gives: the
  // oscillator's error test above runs through it) and book their time; the four parts are
  // disjoint, so they cannot add up to more than the run's own wall time. Not a speed test.
  Oscillator osc(2.0 * kPi);
  IdaOptions o;
  o.atol = VectorXd::Constant(2, 1e-8);
  const auto t0 = std::chrono::steady_clock::now();
  IdaIntegrator ida(osc, 0.0, (VectorXd(2) << 1.0, 0.0).finished(),
                    (VectorXd(2) << 0.0, -osc.omega() * osc.omega()).finished(), o);
  ASSERT_EQ(ida.advance_to(20.0).status, Status::Reached);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const IdaStats s = ida.stats();
  ASSERT_GT(s.jacobian_evals, 0);
  EXPECT_GT(s.residual_seconds, 0.0);
  EXPECT_GT(s.jacobian_seconds, 0.0);
  EXPECT_GT(s.factorization_seconds, 0.0);
  EXPECT_GT(s.solve_seconds, 0.0);
  EXPECT_LE(s.residual_seconds + s.jacobian_seconds + s.factorization_seconds + s.solve_seconds, wall);
}

TEST(IdaIntegrator, JacobianRefreshPolicyIsApplied) {
  // IdaOptions::jacobian_refresh reaches IDAS (IDASetDeltaCjLSetup): refreshing the Newton matrix
  // at every 5 % change of c_j must form it more often than at every 90 % change, and the answer
  // must not depend on the policy beyond the tolerance (modified Newton converges to the same
  // corrector either way; rtol 1e-6 over 10 periods gives errors of order 1e-5, see above).
  Oscillator osc(2.0 * kPi);
  long jacobians[2] = {0, 0};
  const double refresh[2] = {0.05, 0.9};
  for (int k = 0; k < 2; ++k) {
    IdaOptions o;
    o.atol = VectorXd::Constant(2, 1e-8);
    o.jacobian_refresh = refresh[k];
    IdaIntegrator ida(osc, 0.0, (VectorXd(2) << 1.0, 0.0).finished(),
                      (VectorXd(2) << 0.0, -osc.omega() * osc.omega()).finished(), o);
    ASSERT_EQ(ida.advance_to(10.0).status, Status::Reached);
    EXPECT_NEAR(ida.y()[0], std::cos(osc.omega() * 10.0), 1e-3) << "refresh " << refresh[k];
    jacobians[k] = ida.stats().jacobian_evals;
  }
  EXPECT_GT(jacobians[0], jacobians[1]);
}

TEST(IdaIntegrator, RejectsBadInput) {
  Oscillator osc(1.0);
  const VectorXd y0 = VectorXd::Zero(2);
  IdaOptions o;
  EXPECT_THROW(IdaIntegrator(osc, 0.0, VectorXd::Zero(3), y0, o), std::invalid_argument);
  o.max_order = 6;
  EXPECT_THROW(IdaIntegrator(osc, 0.0, y0, y0, o), std::invalid_argument);
  o.max_order = 2;
  o.atol = VectorXd::Constant(2, -1.0);
  EXPECT_THROW(IdaIntegrator(osc, 0.0, y0, y0, o), std::invalid_argument);
}

struct PeriodCase {
  bool ggl;
  double theta0;
  double rtol;
};

class PendulumPeriod : public ::testing::TestWithParam<PeriodCase> {};

TEST_P(PendulumPeriod, MatchesTheExactPeriod) {
  const auto [ggl, theta0, rtol] = GetParam();
  const PendulumParameters p;
  const int periods = 10;
  PendulumRun run = run_pendulum(ggl, theta0, rtol, periods);
  ASSERT_TRUE(run.ok) << run.message;
  ASSERT_EQ(run.crossings.size(), 2u * periods);
  const double T = measured_period(run.crossings);
  const double T_exact = exact_period(p, theta0);
  const double T_linear = 2.0 * kPi * std::sqrt(p.L / p.g);
  std::cout << "[ info ] " << (ggl ? "GGL index 2" : "index 3") << ", θ0 = " << theta0 << ": period " << T
            << " (exact " << T_exact << ", rel. error " << std::abs(T - T_exact) / T_exact << "), steps " << run.steps
            << ", energy drift " << run.max_energy_error << ", |Φ| " << run.max_phi << ", |Φ_q v| "
            << run.max_phi_dot << "\n";
  EXPECT_LT(std::abs(T - T_exact) / T_exact, 1e-4);
  if (theta0 < 0.1) {
    EXPECT_LT(std::abs(T - T_linear) / T_linear, 1e-4);
  }
  // Energy is conserved by the exact flow; BDF dissipates it. GGL: ~100 rtol over 10 periods.
  // Index 3: v is not error-controlled, so the energy (through v) drifts far above rtol.
  if (ggl) {
    EXPECT_LT(run.max_energy_error, 1e3 * rtol);
    EXPECT_LT(run.max_phi, 10 * rtol);
    EXPECT_LT(run.max_phi_dot, 10 * rtol);
  } else {
    EXPECT_LT(run.max_energy_error, 1e6 * rtol);
    EXPECT_LT(run.max_phi, 10 * rtol);
    EXPECT_LT(run.max_phi_dot, 1e4 * rtol);  // Φ_q v is not enforced at index 3: it drifts
  }
}

INSTANTIATE_TEST_SUITE_P(IdaIntegrator, PendulumPeriod,
                         ::testing::Values(PeriodCase{true, 0.01, 1e-8}, PeriodCase{true, 2.0, 1e-8},
                                           PeriodCase{false, 0.01, 1e-10}, PeriodCase{false, 2.0, 1e-10}),
                         [](const auto& param_info) {
                           return std::string(param_info.param.ggl ? "Ggl" : "Index3") +
                                  (param_info.param.theta0 < 0.1 ? "Small" : "Large");
                         });

TEST(IdaIntegrator, RootAtTheQuarterPeriod) {
  for (bool ggl : {true, false}) {
    Pendulum pend(ggl, {});
    const double theta0 = 0.01;
    VectorXd y0, yp0;
    pend.initial_state(theta0, y0, yp0);
    IdaIntegrator ida(pend, 0.0, y0, yp0, pend.options(1e-10));
    const double T = exact_period(pend.parameters(), theta0);
    IdaStep s = ida.advance_to(T);
    ASSERT_EQ(s.status, Status::Root) << s.message;
    ASSERT_EQ(s.roots_found.size(), 1u);
    EXPECT_EQ(s.roots_found[0], -1);  // x decreases through 0
    EXPECT_EQ(ida.t(), s.t);
    std::cout << "[ info ] " << (ggl ? "GGL" : "index 3") << " root at " << s.t << ", exact " << T / 4
              << ", error " << s.t - T / 4 << "\n";
    EXPECT_NEAR(s.t, T / 4, 1e-6);
    EXPECT_NEAR(ida.y()[0], 0.0, 1e-9);
    // The next call goes on to the second crossing, then to tout.
    s = ida.advance_to(T);
    ASSERT_EQ(s.status, Status::Root) << s.message;
    EXPECT_EQ(s.roots_found[0], 1);
    EXPECT_NEAR(s.t, 3 * T / 4, 1e-6);
    s = ida.advance_to(T);
    EXPECT_EQ(s.status, Status::Reached);
    EXPECT_EQ(ida.t(), T);
  }
}

TEST(IdaIntegrator, RootPastAnOutputTimeIsReportedLater) {
  // A step that passes tout and contains a root: tout is returned first, the root next call.
  Pendulum pend(true, {});
  VectorXd y0, yp0;
  pend.initial_state(0.01, y0, yp0);
  IdaIntegrator ida(pend, 0.0, y0, yp0, pend.options(1e-6));
  const double quarter = exact_period(pend.parameters(), 0.01) / 4;
  double t = 0.0, tn_before = 0.0;
  std::vector<double> roots;
  int found_in_an_earlier_step = 0;  // the step containing the root was taken by an earlier call
  while (t < 3.5 * quarter) {
    IdaStep s = ida.advance_to(std::min(t + 1e-3 * quarter, 3.5 * quarter));  // many outputs per step
    ASSERT_NE(s.status, Status::Failed) << s.message;
    ASSERT_GE(s.t, t);
    t = s.t;
    if (s.status == Status::Root) {
      roots.push_back(s.t);
      if (tn_before >= s.t) ++found_in_an_earlier_step;
    }
    tn_before = ida.stats().current_time;
  }
  ASSERT_EQ(roots.size(), 2u);
  EXPECT_EQ(found_in_an_earlier_step, 2);
  // The same roots as a run with a single output time (rtol 1e-6: ~4e-4 relative phase error).
  IdaIntegrator single(pend, 0.0, y0, yp0, pend.options(1e-6));
  std::vector<double> single_roots;
  for (IdaStep s = single.advance_to(3.5 * quarter); s.status == Status::Root; s = single.advance_to(3.5 * quarter))
    single_roots.push_back(s.t);
  ASSERT_EQ(single_roots.size(), 2u);
  EXPECT_NEAR(roots[0], single_roots[0], 1e-12);
  EXPECT_NEAR(roots[1], single_roots[1], 1e-12);
  EXPECT_NEAR(roots[0], quarter, 1e-3);
  EXPECT_NEAR(roots[1], 3 * quarter, 1e-3);
}

class FailurePath : public ::testing::TestWithParam<FailingOscillator::Mode> {};

TEST_P(FailurePath, ReportsAndKeepsTheLastGoodState) {
  const double t_fail = 1.3, omega = 2.0;
  FailingOscillator osc(omega, t_fail, GetParam());
  IdaOptions o;
  o.rtol = 1e-8;
  o.atol = VectorXd::Constant(2, 1e-10);
  const VectorXd y0 = (VectorXd(2) << 1.0, 0.0).finished(), yp0 = (VectorXd(2) << 0.0, -omega * omega).finished();
  IdaIntegrator ida(osc, 0.0, y0, yp0, o);
  IdaStep s = ida.advance_to(1.0);
  ASSERT_EQ(s.status, Status::Reached);
  s = ida.advance_to(5.0);
  ASSERT_EQ(s.status, Status::Failed);
  std::cout << "[ info ] failure message: " << s.message << "\n";
  EXPECT_NE(s.message.find("t_n = "), std::string::npos);
  const bool throws = GetParam() == FailingOscillator::Mode::Throw;
  if (throws) {
    // Unrecoverable at the first failed residual.
    EXPECT_NE(s.message.find("IDA_RES_FAIL"), std::string::npos);
    EXPECT_NE(s.message.find("model blew up on purpose"), std::string::npos);
  } else {
    // Recoverable: IDAS shrinks h until t + h = t, which ends the run.
    EXPECT_NE(s.message.find("non-finite"), std::string::npos);
  }
  EXPECT_EQ(s.t, ida.t());
  EXPECT_GE(ida.t(), 1.0);
  EXPECT_LE(ida.t(), t_fail);
  ASSERT_TRUE(ida.y().allFinite());
  EXPECT_NEAR(ida.y()[0], std::cos(omega * ida.t()), 1e-5);
  EXPECT_NEAR(ida.y()[1], -omega * std::sin(omega * ida.t()), 1e-5);
  // Sticky: the integrator does not try again.
  IdaStep again = ida.advance_to(6.0);
  EXPECT_EQ(again.status, Status::Failed);
  EXPECT_EQ(again.t, ida.t());
  // Unrecoverable failure: the same trajectory as a run without the failure, at the same time,
  // i.e. the last good step. (After recoverable failures the step sequence differs.)
  if (!throws) return;
  Oscillator healthy(omega);
  IdaIntegrator ref(healthy, 0.0, y0, yp0, o);
  ASSERT_EQ(ref.advance_to(ida.t()).status, Status::Reached);
  EXPECT_NEAR(ida.y()[0], ref.y()[0], 1e-12);
  EXPECT_NEAR(ida.y()[1], ref.y()[1], 1e-12);
  EXPECT_NEAR(ida.yp()[1], ref.yp()[1], 1e-10);
}

INSTANTIATE_TEST_SUITE_P(IdaIntegrator, FailurePath,
                         ::testing::Values(FailingOscillator::Mode::Throw, FailingOscillator::Mode::NaN),
                         [](const auto& param_info) {
                           return param_info.param == FailingOscillator::Mode::Throw ? "Throws" : "NaN";
                         });

TEST(IdaIntegrator, JacobianCheckPassesOnThePendulums) {
  for (bool ggl : {true, false}) {
    Pendulum pend(ggl, {});
    VectorXd y, yp;
    pend.initial_state(0.7, y, yp);
    // A generic point (off the constraint, moving, μ ≠ 0) so that every entry is exercised.
    for (int i = 0; i < y.size(); ++i) {
      y[i] += 0.1 * std::sin(1.0 + i);
      yp[i] += 0.2 * std::cos(2.0 + i);
    }
    for (double cj : {1.0, 1e3}) {
      JacobianCheckWorst worst;
      const double rel = jacobian_check(pend, 0.0, cj, y, yp, &worst);
      std::cout << "[ info ] jacobian_check " << (ggl ? "GGL" : "index 3") << " cj " << cj << ": " << rel << "\n";
      EXPECT_LT(rel, 1e-6) << "row " << worst.row << " col " << worst.col;
    }
  }
}

TEST(IdaIntegrator, JacobianCheckCatchesAWrongEntry) {
  Pendulum pend(true, {});
  VectorXd y, yp;
  pend.initial_state(0.7, y, yp);
  pend.corrupt_jacobian(1.05);  // ∂F3/∂λ = 2x off by 5 %
  JacobianCheckWorst worst;
  const double rel = jacobian_check(pend, 0.0, 10.0, y, yp, &worst);
  std::cout << "[ info ] jacobian_check with a 5 % wrong entry: " << rel << "\n";
  EXPECT_GT(rel, 1e-2);
  EXPECT_EQ(worst.row, 2);
  EXPECT_EQ(worst.col, 4);
}

// A pattern that misses an entry the residual depends on is caught too.
class MissingEntry : public Oscillator {
 public:
  MissingEntry() : Oscillator(2.0), p_(pattern_from(2, {{0, 0}, {0, 1}, {1, 1}})) {}
  const SparseMatrix& jacobian_pattern() const override { return p_; }
  void jacobian(double, double cj, const VectorXd&, const VectorXd&, SparseMatrix& J) override {
    J.coeffRef(0, 0) = cj;
    J.coeffRef(0, 1) = -1.0;
    J.coeffRef(1, 1) = cj;
  }

 private:
  SparseMatrix p_;
};

TEST(IdaIntegrator, JacobianCheckCatchesAMissingPatternEntry) {
  MissingEntry sys;
  const double rel = jacobian_check(sys, 0.0, 5.0, VectorXd::Ones(2), VectorXd::Zero(2));
  EXPECT_GT(rel, 0.5);
}

}  // namespace
