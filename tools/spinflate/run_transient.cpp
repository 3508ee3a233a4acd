#include "tools/spinflate/run_transient.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include <Eigen/LU>

#include "core/model/rotating_frame.hpp"
#include "core/output/transient_writer.hpp"
#include "core/output/transient_xdmf.hpp"
#include "integrators/dae/ida_integrator.hpp"
#include "integrators/dae/multibody_dae.hpp"
#include "integrators/static_equilibrium.hpp"

namespace spinflate::app {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.141592653589793;

// The main satellite: the body turning on a revolute joint (or fixed), else the first body.
int main_body(const scenario::ScenarioSpec& spec) {
  for (size_t b = 0; b < spec.bodies.size(); ++b)
    if (spec.bodies[b].support.type != scenario::SupportSpec::Type::Free) return static_cast<int>(b);
  return 0;
}

// ω_z of a body from its u vector (perpendicular to Z for the seed's hub): d/dt atan2(u_y, u_x).
double body_spin_rate(const model::BodyModel& b, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  const int o = b.offset + 6;  // u = coordinates 6..8 of the body
  const double ux = q(o), uy = q(o + 1), dux = v(o), duy = v(o + 1);
  const double r2 = ux * ux + uy * uy;
  return r2 > 1e-12 ? (ux * duy - uy * dux) / r2 : 0.0;
}

integrators::MultibodyDaeOptions dae_options(const scenario::ScenarioSpec& spec, const scenario::TransientAnalysisSpec& t,
                                             const model::SystemModel& sys) {
  integrators::MultibodyDaeOptions o;
  o.formulation = t.formulation == scenario::TransientAnalysisSpec::Formulation::Index3
                      ? integrators::MultibodyDaeOptions::Formulation::Index3
                      : integrators::MultibodyDaeOptions::Formulation::Index2;
  o.spin = t.spin;
  const scenario::ProfileSpec p = t.pressure;
  o.pressure = [p](double time) { return p.at(time); };
  for (const auto& th : t.thrusters) {
    int k = -1;
    for (size_t b = 0; b < spec.bodies.size(); ++b)
      if (spec.bodies[b].name == th.body) k = static_cast<int>(b);
    if (k < 0) throw std::invalid_argument("thruster on unknown body '" + th.body + "'");
    const auto& f = sys.bodies()[static_cast<size_t>(k)].frame;
    Eigen::Matrix3d X;
    X << f.rj - f.ri, f.u, f.v;
    integrators::Thruster tr;
    tr.body = k;
    tr.point_coefficients = body::body_point_coefficients(f, th.point);
    tr.direction_coefficients = X.fullPivLu().solve(th.direction);
    const scenario::ProfileSpec force = th.force;
    tr.magnitude = [force](double time) { return force.at(time); };
    o.thrusters.push_back(tr);
  }
  o.rayleigh_mass = t.rayleigh_mass;
  o.rayleigh_stiffness = t.rayleigh_stiffness;
  return o;
}

std::string clock_text(double seconds) {
  char b[32];
  if (seconds < 60) std::snprintf(b, sizeof b, "%.0f s", seconds);
  else std::snprintf(b, sizeof b, "%dm%02ds", static_cast<int>(seconds) / 60, static_cast<int>(seconds) % 60);
  return b;
}

}  // namespace

double wrinkle_indicator(const model::SystemModel& sys, const Eigen::VectorXd& q, double threshold) {
  const auto& mesh = sys.tube().mesh();
  const int na = mesh.axial, nc = mesh.circumferential;
  std::vector<Eigen::Vector3d> centre(static_cast<size_t>(na + 1), Eigen::Vector3d::Zero());
  for (int i = 0; i <= na; ++i) {
    for (int j = 0; j < nc; ++j) centre[static_cast<size_t>(i)] += q.segment<3>(9 * mesh.node(i, j));
    centre[static_cast<size_t>(i)] /= nc;
  }
  double worst = 0.0;
  for (int i = 0; i <= na; ++i) {
    const Eigen::Vector3d a = (centre[static_cast<size_t>(std::min(i + 1, na))] - centre[static_cast<size_t>(std::max(i - 1, 0))]).normalized();
    std::vector<double> rho(static_cast<size_t>(nc));
    double mean = 0.0;
    for (int j = 0; j < nc; ++j) {
      Eigen::Vector3d d = q.segment<3>(9 * mesh.node(i, j)) - centre[static_cast<size_t>(i)];
      d -= d.dot(a) * a;
      rho[static_cast<size_t>(j)] = d.norm();
      mean += d.norm() / nc;
    }
    // r(θ_j) = a0 + Σ a_n cos nθ + b_n sin nθ, θ_j = 2πj/nc (equally spaced nodes), n = 2 … nc/2.
    for (int n = 2; 2 * n <= nc; ++n) {
      double an = 0.0, bn = 0.0;
      for (int j = 0; j < nc; ++j) {
        const double th = 2.0 * kPi * j / nc;
        an += rho[static_cast<size_t>(j)] * std::cos(n * th);
        bn += rho[static_cast<size_t>(j)] * std::sin(n * th);
      }
      const double amp = (2 * n == nc ? 1.0 : 2.0) / nc * std::hypot(an, bn);
      worst = std::max(worst, amp / std::max(mean, 1e-300));
    }
  }
  return worst / threshold;
}

TransientSummary run_transient_analysis(const scenario::ScenarioSpec& spec, const scenario::TransientAnalysisSpec& t,
                                        const model::SystemModel& sys, const output::RunInfo& info,
                                        const output::MeshData& mesh, const std::string& h5_path,
                                        const std::string& xmf_path, std::ostream& out, std::ostream& log) {
  const auto t_start = Clock::now();
  integrators::MultibodyDae dae(sys, dae_options(spec, t, sys));
  const int n = dae.n();

  // Initial state: the reference at rest, or the static equilibrium at the t = 0 loads.
  Eigen::VectorXd q0 = sys.reference_coordinates(), v0 = Eigen::VectorXd::Zero(n);
  if (t.initial == scenario::TransientAnalysisSpec::Initial::Equilibrium) {
    integrators::StaticOptions so;
    so.spin = t.spin;
    so.pressure = t.pressure.at(0.0);
    const auto eq = integrators::static_equilibrium(sys, so);
    if (!eq.converged) throw std::runtime_error("initial static equilibrium: " + eq.message);
    q0 = eq.q;
  }
  Eigen::VectorXd y, yp;
  dae.consistent_initial(0.0, q0, v0, y, yp);

  integrators::IdaOptions io;
  io.rtol = t.rtol;
  io.atol = dae.absolute_tolerances(t.atol_position, 1.0);
  io.max_order = t.max_order;
  io.max_step = t.max_step;
  io.max_steps = t.max_steps;
  // The loads' kinks (ramp starts and ends, steps) are where BDF's polynomial history is wrong:
  // the integrator is stopped there and started afresh from the state reached, with consistent
  // accelerations and multipliers for the loads after the kink (THEORY §4.3).
  std::vector<double> breaks;
  auto add_breaks = [&](const scenario::ProfileSpec& p) {
    if (p.from == p.to) return;
    for (double b : {p.start, p.start + p.duration})
      if (b > 0.0 && b < t.duration) breaks.push_back(b);
  };
  add_breaks(t.pressure);
  for (const auto& th : t.thrusters) add_breaks(th.force);
  std::sort(breaks.begin(), breaks.end());
  breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
  auto ida_ptr = std::make_unique<integrators::IdaIntegrator>(dae, 0.0, y, yp, io);
  integrators::IdaStats earlier{};  // statistics of the integrators before the last restart

  output::TransientWriter writer(h5_path, info, mesh, n, 10);
  writer.set_attribute("formulation", t.formulation == scenario::TransientAnalysisSpec::Formulation::Index3 ? "index3" : "index2");
  writer.set_attribute("frame", t.spin > 0.0 ? "rotating" : "inertial");
  const auto M = sys.mass_matrix();
  const auto Pc = model::rotating_frame_matrices(M).Pc;
  const int hub = main_body(spec);
  const bool tty = isatty(STDERR_FILENO);

  TransientSummary sum;
  std::vector<double> times;
  double Wp = 0.0, Wt = 0.0, Wd = 0.0, E0 = 0.0, prev_t = 0.0, prev_P = t.pressure.at(0.0), prev_V = 0.0;
  double prev_power = 0.0, prev_diss = 0.0;
  auto frame_at = [&](double time, const Eigen::VectorXd& yy) {
    output::TransientFrame f;
    f.time = time;
    f.q = yy.head(n);
    f.v = yy.segment(n, n);
    f.pressure = t.pressure.at(time);
    f.kinetic = 0.5 * f.v.dot(M * f.v);
    f.strain = model::elastic_energy(sys.tube(), f.q.head(sys.n_tube_coordinates()));
    const double centrifugal = 0.5 * t.spin * t.spin * f.q.dot(Pc * f.q);  // −potential of the frame's spin
    const double V = sys.caps().empty() ? 0.0 : sys.enclosed_volume(f.q);
    const double power = dae.thrust_load(time, f.q).dot(f.v);
    const double diss = dae.damping_power(f.v);  // vᵀDv ≥ 0
    if (!times.empty()) {
      Wp += 0.5 * (f.pressure + prev_P) * (V - prev_V);
      Wt += 0.5 * (power + prev_power) * (time - prev_t);
      Wd += 0.5 * (diss + prev_diss) * (time - prev_t);
    }
    prev_t = time;
    prev_P = f.pressure;
    prev_V = V;
    prev_power = power;
    prev_diss = diss;
    f.pressure_work = Wp;
    f.external_work = Wt;
    f.dissipated = Wd;
    const double E = f.kinetic + f.strain - centrifugal;
    if (times.empty()) E0 = E;
    f.balance_error = E - E0 - Wp - Wt + Wd;
    f.constraint_norm = sys.constraints().residual(f.q).norm();
    f.velocity_constraint_norm = (sys.constraint_jacobian(f.q) * f.v).norm();
    f.spin_rate = t.spin + body_spin_rate(sys.bodies()[static_cast<size_t>(hub)], f.q, f.v);
    f.wrinkle_indicator = wrinkle_indicator(sys, f.q, t.wrinkle_threshold);
    const auto st = ida_ptr->stats();
    f.step_size = st.last_step;
    f.order = st.last_order;
    return f;
  };

  // Between outputs, a line every 2 s of wall time shows where the integrator is (long steps
  // sequences at an instability are visible as they happen).
  auto last_note = Clock::now();
  std::function<void(double, double, int)> note_step = [&](double time, double h, int order) {
    if (std::chrono::duration<double>(Clock::now() - last_note).count() < 2.0) return;
    last_note = Clock::now();
    std::ostringstream line;
    line << "spinflate:   ... t = " << std::setprecision(6) << time << " s, h = " << std::scientific << std::setprecision(2) << h
         << " s, order " << order << ", " << earlier.steps + ida_ptr->stats().steps << " steps";
    log << (tty ? "\r" : "") << line.str() << (tty ? "\033[K" : "\n") << std::flush;
  };
  ida_ptr->on_step = note_step;
  output::TransientFrame last = frame_at(0.0, y);
  writer.append(last);
  times.push_back(0.0);
  const int outputs = static_cast<int>(std::ceil(t.duration / t.output_interval - 1e-9));
  for (int k = 1; k <= outputs; ++k) {
    const double tout = std::min(k * t.output_interval, t.duration);
    integrators::IdaStep step;
    for (double b : breaks) {
      if (b <= ida_ptr->t() || b > tout) continue;
      // Up to just before the kink (a step in a load takes its new value at b itself).
      const double eps = 1e-9 * std::max(1.0, b);
      ida_ptr->set_stop_time(b - eps);
      step = ida_ptr->advance_to(b - eps);
      if (step.status == integrators::IdaStep::Status::Failed) break;
      const auto st = ida_ptr->stats();
      earlier.steps += st.steps;
      earlier.residual_evals += st.residual_evals;
      earlier.jacobian_evals += st.jacobian_evals;
      earlier.nonlinear_iterations += st.nonlinear_iterations;
      earlier.error_test_failures += st.error_test_failures;
      Eigen::VectorXd yb, ypb;
      // Restart at the kink itself: a profile takes its new value at b (ProfileSpec::at), so the
      // accelerations and multipliers are those of the loads after it.
      dae.consistent_initial(b, ida_ptr->y().head(n), ida_ptr->y().segment(n, n), yb, ypb);
      integrators::IdaOptions restart = io;
      restart.initial_step = std::min(1e-3 * t.output_interval, 1e-4);
      ida_ptr = std::make_unique<integrators::IdaIntegrator>(dae, b, yb, ypb, restart);
      ida_ptr->on_step = note_step;
      writer.add_event("restart_at_load_kink", b, 0.0);
    }
    if (step.status != integrators::IdaStep::Status::Failed) step = ida_ptr->advance_to(tout);
    if (step.status == integrators::IdaStep::Status::Failed) {
      writer.finish("stopped: " + step.message);
      if (!xmf_path.empty()) output::write_transient_xdmf(xmf_path, h5_path.substr(h5_path.find_last_of('/') + 1), mesh, times);
      if (tty) log << "\n";
      throw SolverStopped("the integrator stopped at t = " + std::to_string(ida_ptr->t()) + " s: " + step.message, ida_ptr->t());
    }
    const output::TransientFrame f = frame_at(ida_ptr->t(), ida_ptr->y());
    if (sum.wrinkle_time < 0.0 && f.wrinkle_indicator >= 1.0) {
      // Linear interpolation of the indicator between the two outputs.
      const double a = (1.0 - last.wrinkle_indicator) / std::max(f.wrinkle_indicator - last.wrinkle_indicator, 1e-300);
      sum.wrinkle_time = last.time + a * (f.time - last.time);
      sum.wrinkle_spin = last.spin_rate + a * (f.spin_rate - last.spin_rate);
      sum.wrinkle_pressure = last.pressure + a * (f.pressure - last.pressure);
      writer.add_event("wrinkle_onset", sum.wrinkle_time, sum.wrinkle_spin);
    }
    writer.append(f);
    times.push_back(f.time);
    sum.max_spin = std::max(sum.max_spin, std::abs(f.spin_rate));
    last = f;
    const double wall = std::chrono::duration<double>(Clock::now() - t_start).count();
    const double done = f.time / t.duration;
    const auto st = ida_ptr->stats();
    std::ostringstream line;
    line << "spinflate: t = " << std::fixed << std::setprecision(3) << f.time << " s (" << std::setprecision(1)
         << 100.0 * done << " %), h = " << std::scientific << std::setprecision(2) << st.last_step << " s, order "
         << st.last_order << ", spin " << std::fixed << std::setprecision(3) << f.spin_rate << " rad/s, P "
         << std::setprecision(0) << f.pressure << " Pa, wrinkle " << std::setprecision(3) << f.wrinkle_indicator
         << ", ETA " << clock_text(done > 0 ? wall * (1.0 - done) / done : 0.0);
    log << (tty ? "\r" : "") << line.str() << (tty ? "\033[K" : "\n") << std::flush;
  }
  if (tty) log << "\n";
  auto st = ida_ptr->stats();
  st.steps += earlier.steps;
  st.residual_evals += earlier.residual_evals;
  st.jacobian_evals += earlier.jacobian_evals;
  st.nonlinear_iterations += earlier.nonlinear_iterations;
  st.error_test_failures += earlier.error_test_failures;
  sum.end_time = ida_ptr->t();
  sum.frames = writer.frames();
  sum.steps = st.steps;
  writer.set_attribute("ida_statistics", "steps " + std::to_string(st.steps) + ", residuals " + std::to_string(st.residual_evals) +
                                             ", jacobians " + std::to_string(st.jacobian_evals) + ", nonlinear iterations " +
                                             std::to_string(st.nonlinear_iterations) + ", error test failures " +
                                             std::to_string(st.error_test_failures));
  writer.finish("complete");
  if (!xmf_path.empty()) output::write_transient_xdmf(xmf_path, h5_path.substr(h5_path.find_last_of('/') + 1), mesh, times);
  out << "transient: " << sum.frames << " frames to t = " << sum.end_time << " s, " << st.steps << " steps, "
      << st.jacobian_evals << " Jacobians, " << std::fixed << std::setprecision(1)
      << std::chrono::duration<double>(Clock::now() - t_start).count() << " s\n" << std::defaultfloat;
  out << "  final: spin " << last.spin_rate << " rad/s, P " << last.pressure << " Pa, |Phi| " << last.constraint_norm
      << " m, energy balance error " << last.balance_error << " J\n";
  if (sum.wrinkle_time >= 0.0)
    out << "  wrinkle onset at t = " << sum.wrinkle_time << " s, spin " << sum.wrinkle_spin << " rad/s, P "
        << sum.wrinkle_pressure << " Pa\n";
  else
    out << "  no wrinkling (indicator below 1 throughout; threshold " << t.wrinkle_threshold << " of the radius)\n";
  return sum;
}

}  // namespace spinflate::app
