#include "core/linalg/sparse_lu.hpp"
#include "study/run_transient.hpp"

#include <Eigen/Geometry>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <sstream>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "core/model/membrane_stress.hpp"
#include "core/model/rotating_frame.hpp"
#include "core/output/transient_writer.hpp"
#include "core/output/transient_xdmf.hpp"
#include "core/output/atomic_file.hpp"
#include "integrators/dae/ida_integrator.hpp"
#include "integrators/dae/multibody_dae.hpp"
#include "integrators/static_equilibrium.hpp"
#include "integrators/transient_driver.hpp"
#include "modal/sweep/operating_point.hpp"
#include "integrators/dae/co_rotating_frame.hpp"
#include "study/build_model.hpp"
#include "study/oscillation_growth.hpp"
#include "study/output_paths.hpp"
#include "study/transient_cross_check.hpp"
#include "study/vis_surface.hpp"
#include "core/model/observables.hpp"

namespace spinflate::study {

using integrators::CoRotatingFrame;
using model::body_spin_acceleration;
using model::body_spin_rate;
using model::spin_direction;
using model::wrinkle_indicator;

namespace {

// What a resumed run must share with the file it continues: the model. FNV-1a (64 bit) over the
// reference coordinates (mesh, geometry, imperfection), the mass matrix (densities, thickness,
// bodies' masses and inertias), the wall's modulus and Poisson ratio and the constraint count. A
// file of another scenario with the same coordinate count used to be resumed with a warning and
// then crawled (issue #13).
std::string model_fingerprint(const model::SystemModel& sys) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  const Eigen::VectorXd& q0 = sys.reference_coordinates();
  mix(q0.data(), sizeof(double) * static_cast<size_t>(q0.size()));
  const auto& M = sys.mass_matrix();
  mix(M.valuePtr(), sizeof(double) * static_cast<size_t>(M.nonZeros()));
  const auto& mat = sys.tube().material();
  mix(&mat.youngs_modulus, sizeof(double));
  mix(&mat.poisson_ratio, sizeof(double));
  const int m = sys.constraints().n_equations();
  mix(&m, sizeof m);
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

const char* signal_name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "a signal";
  }
}

using Clock = std::chrono::steady_clock;
using Frame = scenario::TransientAnalysisSpec::Frame;
constexpr int kSubsamples = 32;  // per output interval, for the work and impulse integrals

// The main satellite: the body turning on a revolute joint (or fixed), else the first body.
int main_body(const scenario::ScenarioSpec& spec) {
  for (size_t b = 0; b < spec.bodies.size(); ++b)
    if (spec.bodies[b].support.type != scenario::SupportSpec::Type::Free) return static_cast<int>(b);
  return 0;
}

// The DAE's options; a co-rotating frame's rate is set by the driver, which owns that frame.
integrators::MultibodyDaeOptions dae_options(const scenario::TransientAnalysisSpec& t, const model::SystemModel& sys) {
  integrators::MultibodyDaeOptions o;
  o.formulation = t.formulation;
  if (t.frame == Frame::Rotating) {
    const scenario::ProfileSpec w = t.spin;
    o.spin_rate = [w](double time) { return w.at(time); };
    o.spin_acceleration = [w](double time) { return w.rate(time); };
    o.frame_angle = [w](double time) { return w.integral(time); };
  }
  o.gravity = t.gravity;
  const scenario::ProfileSpec p = t.pressure;
  o.pressure = [p](double time) { return p.at(time); };
  if (t.has_support_motion) {  // the supported rings follow μ(t) × their displacement
    const scenario::ProfileSpec mu = t.support_motion;
    o.support_motion = [mu](double time) { return mu.at(time); };
    o.support_motion_rate = [mu](double time) { return mu.rate(time); };
    o.support_motion_acceleration = [mu](double time) { return mu.acceleration(time); };
  }
  for (const auto& th : t.thrusters) {
    const int k = body_index(sys, th.body);
    if (k < 0) throw std::invalid_argument("thruster on unknown body '" + th.body + "'");
    const auto& f = sys.bodies()[static_cast<size_t>(k)].frame;
    integrators::Thruster tr;
    tr.body = k;
    tr.point_coefficients = body::body_point_coefficients(f, th.point);
    tr.direction_coefficients = model::body_direction_coefficients(f, th.direction);
    const scenario::ProfileSpec force = th.force;
    tr.magnitude = [force](double time) { return force.at(time); };
    o.thrusters.push_back(tr);
  }
  for (const auto& ls : t.loads) {
    const int k = body_index(sys, ls.body);
    if (k < 0) throw std::invalid_argument("load on unknown body '" + ls.body + "'");
    const model::BodyModel& b = sys.bodies()[static_cast<size_t>(k)];
    model::SpaceLoad l;
    l.body = k;
    l.force = ls.force;
    l.torque = ls.torque;
    l.point_coefficients = body::body_point_coefficients(b.frame, ls.point.value_or(b.inertia.centroid));
    const scenario::ProfileSpec scale = ls.scale;
    l.scale = [scale](double time) { return scale.at(time); };
    o.space_loads.push_back(l);
  }
  o.rayleigh_mass = t.rayleigh_mass;
  o.rayleigh_stiffness = t.rayleigh_stiffness;
  if (!sys.has_tube()) return o;  // rigid bodies alone: no wall to wrinkle or buckle
  const double threshold = t.wrinkle_threshold;
  o.events.push_back([&sys, threshold](double, const Eigen::VectorXd& q) { return wrinkle_indicator(sys, q, threshold) - 1.0; });
  // The shell's own criterion (docs/theory/wrinkling_criteria.md §2): the most compressive membrane stress reaching the
  // local buckling stress of the wall.
  const double knockdown = t.buckling_knockdown;
  o.events.push_back([&sys, p, knockdown](double time, const Eigen::VectorXd& q) {
    return model::most_compressive_membrane_stress(sys.tube(), q.head(sys.n_tube_coordinates()), p.at(time), knockdown).ratio - 1.0;
  });
  return o;
}

std::string clock_text(double seconds) {
  char b[32];
  if (seconds < 60) std::snprintf(b, sizeof b, "%.0f s", seconds);
  else std::snprintf(b, sizeof b, "%dm%02ds", static_cast<int>(seconds) / 60, static_cast<int>(seconds) % 60);
  return b;
}

const char* frame_name(Frame f) {
  return f == Frame::Inertial ? "inertial" : f == Frame::Rotating ? "rotating" : "co_rotating";
}

// The growth fit of a run (`growth_fit`): the tip's sideways displacement projected on its
// principal direction over the fitted frames (the plane the oscillation chose), then
// fit_oscillation_growth. A fit that cannot be made is reported, not thrown: the run's frames stand.
std::string growth_fit_text(const std::vector<std::pair<double, Eigen::Vector3d>>& track, double from, double until,
                            bool resumed, std::optional<OscillationGrowth>& result) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int count = 0;
  for (const auto& [time, d] : track)
    if (time >= from) {
      mean += d;
      ++count;
    }
  std::ostringstream s;
  s.precision(6);
  if (count < 3) {
    s << "growth fit: only " << count << " frame(s) at or after t = " << from << " s" << (resumed ? " in this resumed part" : "");
    return s.str();
  }
  mean /= count;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& [time, d] : track)
    if (time >= from) cov += (d - mean) * (d - mean).transpose();
  const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(2);
  std::vector<double> tt, ww;
  for (const auto& [time, d] : track) {
    tt.push_back(time);
    ww.push_back(d.dot(e));
  }
  try {
    const OscillationGrowth g = fit_oscillation_growth(tt, ww, from, until);
    result = g;
    s << "growth fit: the tip's sideways oscillation " << (g.rate >= 0.0 ? "grows" : "decays") << " at sigma = " << g.rate
      << " 1/s, omega = " << g.angular_frequency << " rad/s (" << g.half_cycles << " half-cycles over t = " << g.from
      << " ... " << g.to << " s, amplitude " << g.first_amplitude << " ... " << g.last_amplitude << " m, r^2 = "
      << g.r_squared << ", along (" << e.x() << ", " << e.y() << ", " << e.z() << "))"
      << (resumed ? "; frames of this resumed part only" : "");
  } catch (const std::invalid_argument& ex) {
    s << "growth fit: none (" << (std::string(ex.what()).substr(std::string("fit_oscillation_growth: ").size())) << ")";
  }
  return s.str();
}

}  // namespace

TransientSummary run_transient_analysis(const scenario::ScenarioSpec& spec, const scenario::TransientAnalysisSpec& t,
                                        const model::SystemModel& sys, const output::RunInfo& info,
                                        const output::MeshData& mesh, const std::string& h5_path,
                                        const std::string& xmf_path, std::ostream& out, std::ostream& log,
                                        bool resume, const TransientHooks& hooks) {
  const FrameCallback& on_frame = hooks.on_frame;
  const auto t_start = Clock::now();
  const int hub = main_body(spec);
  // A tube held by ring supports alone has no body: its "spin" is the frame's and its surface
  // moves relative to the ground.
  const model::BodyModel* hub_body = sys.bodies().empty() ? nullptr : &sys.bodies()[static_cast<size_t>(hub)];
  auto hub_spin = [hub_body](const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    return hub_body ? body_spin_rate(*hub_body, q, v) : 0.0;
  };
  const int stop_index = t.stop_rotation > 0.0 ? body_index(sys, t.stop_body) : -1;
  const model::BodyModel* stop_body = stop_index >= 0 ? &sys.bodies()[static_cast<size_t>(stop_index)] : nullptr;
  const bool inertial_energy = t.frame != Frame::Rotating;  // rotating: the Jacobi integral of the frame

  // Initial state: the reference at rest, the static equilibrium at the t = 0 loads, or the last
  // frame of the file when resuming.
  double t0 = 0.0;
  Eigen::VectorXd q0 = sys.reference_coordinates(), v0 = Eigen::VectorXd::Zero(sys.n_coordinates());
  integrators::CoRotation rotation;
  rotation.rate0 = t.spin.at(0.0);
  output::TransientState saved;
  const std::string fingerprint = model_fingerprint(sys);
  // This run's claim on its file, taken before any work when the file exists: a second run on a
  // file that another writes (or resumes) is refused at once, not after its statics, and a
  // --resume never reads and reports a state it may not continue (writer_lock.hpp).
  output::WriterLock claim;
  if (std::filesystem::exists(h5_path)) {  // (a --resume of a missing file: read_last_frame says so)
    output::check_replaceable(h5_path);
    claim = output::WriterLock::acquire(h5_path, false);
  }
  if (resume) {
    saved = output::read_last_frame(h5_path);
    if (saved.q.size() != sys.n_coordinates())
      throw std::runtime_error("resume: '" + h5_path + "' holds " + std::to_string(saved.q.size()) +
                               " coordinates, this scenario has " + std::to_string(sys.n_coordinates()));
    // The same model, or nothing (the file is not touched): another model's state would be
    // integrated as if it were this one's.
    if (!saved.model_fingerprint.empty() && saved.model_fingerprint != fingerprint)
      throw std::runtime_error("resume: '" + h5_path + "' was written by another model (fingerprint " +
                               saved.model_fingerprint + ", this scenario's " + fingerprint +
                               ": the mesh, geometry, material or bodies differ); run without --resume to start afresh");
    if (!saved.scenario_yaml.empty() && saved.scenario_yaml != info.scenario_yaml)
      log << "spinflate: warning: the scenario differs from the one stored in " << h5_path << "; resuming anyway\n";
    if (saved.time >= t.duration) throw std::runtime_error("resume: '" + h5_path + "' already reaches t = " +
                                                           std::to_string(saved.time) + " s (duration " +
                                                           std::to_string(t.duration) + " s)");
    t0 = saved.time;
    q0 = saved.q;
    v0 = saved.v;
    rotation.rate0 = saved.last.frame_rate;
    rotation.angle0 = saved.last.frame_angle;
    log << "spinflate: resuming " << h5_path << " at t = " << t0 << " s (" << saved.frames << " frames, status '"
        << saved.status << "')\n";
    if (saved.unchecked_last_chunk)
      log << "spinflate: the journal's last chunk did not match its checksum (the run was cut short while it "
             "wrote it); its frames up to the last flush were read unchecked and are rewritten now\n";
  } else if (t.initial == scenario::TransientAnalysisSpec::Initial::Equilibrium) {
    integrators::StaticOptions so;
    so.spin = t.spin.at(0.0);
    so.pressure = t.pressure.at(0.0);
    const auto eq = integrators::static_equilibrium(sys, so);
    if (!eq.converged) throw std::runtime_error("initial static equilibrium: " + eq.message);
    q0 = eq.q;
  }
  if (t.frame == Frame::CoRotating) {
    rotation.hub = hub;
    rotation.tolerance = t.frame_tolerance;
    // The blend's Ω̈ = 6 w / T² enters the relative accelerations (its jumps at both ends are
    // kinks the error control must follow): T long against the steps (two output intervals, at
    // least 2 s), and a re-base only once the previous blend is over. Measured (30×6, 8 s of
    // spin-up, index 2, rtol 1e-6): T = 0.5 s, 5 694 steps; 2 s, 594; without re-bases, 568;
    // restarts instead of blends, 14 110.
    rotation.blend_time = std::max(2.0 * t.output_interval, 2.0);
  }

  integrators::MultibodyDae dae(sys, dae_options(t, sys));
  const int n = dae.n(), m = dae.m();
  integrators::IdaOptions io;
  io.rtol = t.rtol;
  io.atol = dae.absolute_tolerances(t.atol_position, 1.0);
  io.max_order = t.max_order;
  io.max_step = t.max_step;
  io.max_steps = t.max_steps;
  io.jacobian_refresh = t.jacobian_refresh;
  io.max_newton_iterations = t.max_newton_iterations;
  {
    using L = scenario::TransientAnalysisSpec::LinearSolver;
    const bool index3 = t.formulation == model::DaeFormulation::Index3;
    // Rigid bodies alone (no tube): the reduced matrix [c_j^2 M, s Phi_q^T; s Phi_q, 0] has no
    // stiffness to balance c_j^2 M against the constraint rows, and KLU finds it numerically
    // singular at the first steps (rcond ~ 1e-28); the whole Newton matrix factors well.
    const bool reduced = t.linear_solver == L::Reduced || (t.linear_solver == L::Auto && index3 && sys.has_tube());
    io.linear_solver = reduced ? integrators::IdaOptions::LinearSolver::Reduced : integrators::IdaOptions::LinearSolver::Klu;
    io.klu_btf = t.linear_solver != L::KluNoBtf;
    io.sparse_lu = sys.solver_choices().sparse_lu;
  }
  // The first step as at every restart (TransientDriver::restart_at) and resume: IDAS's own,
  // scaled by |y'0| in the error weights, is ~5e-9 s where a run starts with large accelerations
  // and a tight atol (a tilted top spinning at 2 rad/s, atol_position 1e-9), and at such steps
  // the Newton iteration fails at t0 (ida_integrator.hpp, "Initial step").
  io.initial_step = std::min(1e-3 * t.output_interval, 1e-4);
  // The loads' kinks (ramp starts and ends, steps): the driver restarts the integrator there.
  integrators::TransientSchedule schedule;
  schedule.t0 = t0;
  schedule.duration = t.duration;
  schedule.output_interval = t.output_interval;
  schedule.subsamples = kSubsamples;
  auto add_kinks = [&](const scenario::ProfileSpec& p) {
    if (p.from == p.to) return;
    schedule.kinks.push_back(p.start);
    schedule.kinks.push_back(p.start + p.duration);
  };
  add_kinks(t.pressure);
  if (t.has_support_motion) add_kinks(t.support_motion);
  if (t.frame == Frame::Rotating) add_kinks(t.spin);
  for (const auto& th : t.thrusters) add_kinks(th.force);
  integrators::TransientDriver driver(dae, io, schedule, rotation);
  driver.atol_position = t.atol_position;
  const CoRotatingFrame& follower = driver.frame();

  // Between outputs, a line every 2 s of wall time shows where the integrator is (long steps
  // sequences at an instability are visible as they happen).
  const bool tty = isatty(STDERR_FILENO);
  auto last_note = Clock::now();
  // A requested stop (a signal) is honoured between steps: the driver's loop, not IDAS, sees the
  // exception, and the frames written so far stay in the file.
  struct StopRequest {
    int signal;
    double time;
  };
  struct NoRoom {
    double time, left, needed;  // s, bytes, bytes
  };
  driver.on_step = [&](double time, double h, int order) {
    if (hooks.interrupt) {
      const int sig = hooks.interrupt->load();
      if (sig != 0) throw StopRequest{sig, time};
    }
    if (std::chrono::duration<double>(Clock::now() - last_note).count() < 2.0) return;
    last_note = Clock::now();
    std::ostringstream line;
    line << "spinflate:   ... t = " << std::setprecision(6) << time << " s, h = " << std::scientific << std::setprecision(2) << h
         << " s, order " << order << ", " << driver.stats().steps << " steps";
    log << (tty ? "\r" : "") << line.str() << (tty ? "\033[K" : "\n") << std::flush;
  };
  // A state the integrator computed (a resumed file) keeps a constraint drift within its
  // tolerance: projecting it away would kick the stiff membrane modes (consistent_initial).
  driver.start(q0, v0, resume ? driver.drift_tolerance(q0) : 0.0);

  std::unique_ptr<output::TransientWriter> writer =
      resume ? output::reopen_transient(h5_path, t0, 10, std::move(claim))
             : std::make_unique<output::TransientWriter>(h5_path, info, mesh, n, 10, std::move(claim));
  writer->set_attribute("formulation", t.formulation == model::DaeFormulation::Index3 ? "index3" : "index2");
  writer->set_attribute("model_fingerprint", fingerprint);
  {
    std::ostringstream tol;
    tol.precision(15);  // round-trips what a scenario writes (at most 15 digits)
    tol << "rtol " << t.rtol << ", atol_position " << t.atol_position << " m, max_order " << t.max_order;
    writer->set_attribute("tolerances", tol.str());
    std::ostringstream newton;
    newton << "jacobian_refresh " << t.jacobian_refresh << ", max_newton_iterations " << t.max_newton_iterations;
    writer->set_attribute("newton_policy", newton.str());
    if (io.linear_solver == integrators::IdaOptions::LinearSolver::Reduced) {
      // The reduced system has n + m unknowns; Auto resolves on that size (core/linalg/sparse_lu.hpp).
      const linalg::LuBackend lu = io.sparse_lu == linalg::LuBackend::Auto ? linalg::auto_lu_backend(n + m) : io.sparse_lu;
      writer->set_attribute("linear_solver", std::string("reduced (v eliminated; ") +
                                                 (lu == linalg::LuBackend::Umfpack ? "UMFPACK" : "KLU, AMD") +
                                                 " on the n + m unknowns; sparse_lu " +
                                                 linalg::lu_backend_name(io.sparse_lu) + ")");
    } else {
      writer->set_attribute("linear_solver", io.klu_btf ? "klu (KLU on the whole Newton matrix: BTF, AMD)"
                                                        : "klu_no_btf (KLU on the whole Newton matrix: AMD)");
    }
  }
  writer->set_attribute("frame", frame_name(t.frame));
  writer->set_attribute("energy", inertial_energy ? "inertial: kinetic of the inertial velocities"
                                                  : "rotating frame: kinetic of the relative velocities, strain minus "
                                                    "centrifugal potential (the Jacobi integral)");
  if (!xmf_path.empty()) writer->write_xdmf_on_flush(xmf_path);  // written now, refreshed by flushes and finish()
  const auto& M = sys.mass_matrix();
  const auto& Pc = sys.frame_matrices().Pc;
  // What a viewer shows of a frame: the viewing surface (tube and bodies) in the inertial frame,
  // and its displacement relative to the hub (TransientFrame::surface_position).
  const int vis_k = spec.output.vis_subdivision;
  auto add_surface = [&](output::TransientFrame& f) {
    if (xmf_path.empty() || mesh.vis_points.rows() == 0) return;
    const Eigen::VectorXd x = study::vis_field(sys, vis_k, f.q);
    Eigen::Matrix3d Rh = Eigen::Matrix3d::Identity();
    Eigen::Vector3d rh = Eigen::Vector3d::Zero(), rh0 = Eigen::Vector3d::Zero();
    if (hub_body) {
      const body::NcfVector e = f.q.segment<body::kNcfCoords>(hub_body->offset);
      Rh = body::rotation_from_ncf(hub_body->frame, e);
      rh = e.head<3>();
      rh0 = hub_body->frame.ri;
    }
    const Eigen::Matrix3d Rf = Eigen::AngleAxisd(f.frame_angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    f.surface_position.resize(x.size());
    f.surface_displacement.resize(x.size());
    for (Eigen::Index p = 0; p < mesh.vis_points.rows(); ++p) {
      const Eigen::Vector3d xp = x.segment<3>(3 * p);
      f.surface_position.segment<3>(3 * p) = Rf * xp;
      f.surface_displacement.segment<3>(3 * p) = Rh.transpose() * (xp - rh) - (mesh.vis_points.row(p).transpose() - rh0);
    }
  };

  TransientSummary sum;
  double Wp = 0.0, Wt = 0.0, Wd = 0.0, E0 = 0.0, prev_t = 0.0, prev_P = 0.0, prev_V = 0.0;
  double prev_power = 0.0, prev_p_power = 0.0, prev_diss = 0.0, angle = follower.angle(t0), prev_torque = 0.0, Ht = 0.0, H0 = 0.0;
  bool first_frame = true;
  // The works, the thrusters' angular impulse and the frame angle, integrated by the trapezoidal
  // rule over sub-samples of the output interval (kSubsamples of them: the rule's error is then
  // ~1e-2 of what it would be over outputs alone); Simpson for the angle (exact for a linear or
  // a cubic frame rate).
  auto accumulate = [&](double time, const Eigen::VectorXd& yy) {
    const Eigen::VectorXd q = yy.head(n), v = yy.segment(n, n);
    const double rate = dae.spin_at(time), P = t.pressure.at(time);
    const Eigen::VectorXd Eq = spin_direction(q);
    const Eigen::VectorXd w = inertial_energy ? Eigen::VectorXd(v + rate * Eq) : v;
    // Pressure work: P dV where caps close the gas volume (Q_p = P ∇V); an open tube encloses no
    // volume and its wall load is a non-conservative follower force, so there the work is the
    // integral of its power Q_p · w.
    const bool closed = !sys.caps().empty();
    const double V = closed ? sys.enclosed_volume(q) : 0.0;
    const double p_power = closed || P == 0.0 ? 0.0 : sys.pressure_load(q, P).dot(w);
    const Eigen::VectorXd Qt = dae.thrust_load(time, q);
    double power = Qt.dot(w) + dae.gravity_load(time).dot(w);
    if (!inertial_energy) power += dae.frame_power(time, q, v);
    power += dae.support_power(time, yy);  // the moving supports' work
    const double diss = dae.damping_power(v, w);  // D acts on the relative velocities
    // The thrusters' torque about Z is (Eq)ᵀ Q_t (a virtual rotation about Z); elastic,
    // pressure and joint forces exert none on the free-spinning structure.
    const double torque = Eq.dot(Qt);
    if (!first_frame) {
      const double dt = time - prev_t;
      angle += dt / 6.0 * (dae.spin_at(prev_t) + 4.0 * dae.spin_at(0.5 * (prev_t + time)) + rate);
      Ht += 0.5 * (torque + prev_torque) * dt;
      Wp += closed ? 0.5 * (P + prev_P) * (V - prev_V) : 0.5 * (p_power + prev_p_power) * dt;
      Wt += 0.5 * (power + prev_power) * dt;
      Wd += 0.5 * (diss + prev_diss) * dt;
    }
    prev_t = time;
    prev_P = P;
    prev_V = V;
    prev_p_power = p_power;
    prev_power = power;
    prev_diss = diss;
    prev_torque = torque;
  };
  auto frame_at = [&](double time, const Eigen::VectorXd& yy) {
    const bool start = first_frame;
    accumulate(time, yy);
    output::TransientFrame f;
    f.time = time;
    f.q = yy.head(n);
    f.v = yy.segment(n, n);
    f.pressure = t.pressure.at(time);
    f.frame_rate = dae.spin_at(time);
    f.frame_angle = t.frame == Frame::CoRotating ? follower.angle(time) : angle;
    const Eigen::VectorXd Eq = spin_direction(f.q);
    const Eigen::VectorXd w = inertial_energy ? Eigen::VectorXd(f.v + f.frame_rate * Eq) : f.v;
    f.kinetic = 0.5 * w.dot(M * w);
    f.strain = model::elastic_energy(sys.tube(), f.q.head(sys.n_tube_coordinates()));
    const double centrifugal = inertial_energy ? 0.0 : 0.5 * f.frame_rate * f.frame_rate * f.q.dot(Pc * f.q);
    // H_z = Σ m_ab (x_a × ẋ_b)_z = (Eq)ᵀ M w, w the inertial velocities.
    f.angular_momentum = Eq.dot(M * (f.v + f.frame_rate * Eq));
    const double E = f.kinetic + f.strain - centrifugal;
    if (start) {
      if (resume) {  // continue the accumulated works of the file
        Wp = saved.last.pressure_work;
        Wt = saved.last.external_work;
        Wd = saved.last.dissipated;
        E0 = E - saved.last.balance_error - Wp - Wt + Wd;
        H0 = f.angular_momentum - saved.last.angular_momentum_error;
      } else {
        E0 = E;
        H0 = f.angular_momentum;
      }
    }
    first_frame = false;
    f.pressure_work = Wp;
    f.external_work = Wt;
    f.dissipated = Wd;
    f.balance_error = E - E0 - Wp - Wt + Wd;
    f.angular_momentum_error = f.angular_momentum - H0 - Ht;
    f.constraint_norm = dae.position_residual(time, f.q).norm();  // the prescribed support motion taken off
    f.velocity_constraint_norm = dae.velocity_residual(time, f.q, f.v).norm();
    f.spin_rate = f.frame_rate + hub_spin(f.q, f.v);
    f.wrinkle_indicator = wrinkle_indicator(sys, f.q, t.wrinkle_threshold);
    f.axis_deflection = model::axis_deflection(sys, f.q);
    if (sys.has_tube()) {  // rigid bodies alone: no membrane stress (0 in the file)
      const auto ms = model::most_compressive_membrane_stress(sys.tube(), f.q.head(sys.n_tube_coordinates()),
                                                              f.pressure, t.buckling_knockdown);
      f.min_membrane_stress = ms.sigma_min;
      f.buckling_ratio = ms.ratio;
    }
    const auto st = driver.integrator().stats();
    f.step_size = st.last_step;
    f.order = st.last_order;
    return f;
  };

  auto modal_snapshot = [&](double time, const Eigen::VectorXd& yy, double spin) {
    // About the computed state, in the frame spinning at the hub's rate: M, G, Pc do not change
    // under a rotation about Z, so q serves in whichever frame it is written; λ = s λ̂.
    const model::LoadState load{spin, t.pressure.at(time)};
    const Eigen::VectorXd lambda = dae.constraint_scale() * yy.segment(2 * n, m);
    const auto problem = modal::linearize(sys, yy.head(n), lambda, load, model::Linearization::Correct);
    modal::ConstrainedEigenOptions eo;
    eo.sparse_lu = sys.solver_choices().sparse_lu;
    eo.modes = t.modal_modes;
    eo.max_zero_modes = 2;
    try {
      const auto r = modal::constrained_eigen(problem, eo);
      writer->add_modal_snapshot(time, spin, r.frequency_hz(), r.r.real());
    } catch (const std::runtime_error& e) {
      log << "spinflate: modal snapshot at t = " << time << " s failed: " << e.what() << "\n";
    }
  };

  output::TransientFrame last;
  // A full disk (or file-size limit) would fail a flush and leave the journal unreadable: before
  // each frame, the run ends while there is room for the chunks that frame may start, the file
  // complete and resumable.
  auto check_room = [&](double time) {
    const double left = writer->room_left(), needed = writer->room_needed();
    if (left < needed) throw NoRoom{time, left, needed};
  };
  // The tip's sideways motion at every frame of this process, for the growth fit (`growth_fit`).
  std::vector<std::pair<double, Eigen::Vector3d>> tip_track;
  integrators::CallbackObserver observer;
  observer.on_started = [&](const integrators::IdaIntegrator& ida) {
    last = frame_at(t0, ida.y());
    if (t.growth_fit) tip_track.emplace_back(t0, model::tip_lateral_displacement(sys, last.q));
    if (on_frame) on_frame(last);
    if (resume) return;  // the file has this frame already
    check_room(t0);
    add_surface(last);
    writer->append(last);
    if (t.modal_every > 0) modal_snapshot(t0, ida.y(), last.spin_rate);
  };
  observer.on_sample = [&](double time, const Eigen::VectorXd& yy) { accumulate(time, yy); };
  observer.on_restarted = [&](double b) { writer->add_event("restart_at_load_kink", b, 0.0); };
  observer.on_rebased = [&](double tb, double rate) { writer->add_event("frame_rebase", tb, rate); };
  // The first root of each event is recorded (event 0: wrinkle indicator, 1: local buckling); the
  // integration passes them.
  observer.on_roots = [&](double time, const Eigen::VectorXd& yr, const std::vector<int>& found) {
    if (sum.buckling_time < 0.0 && found.size() > 1 && found[1] > 0) {
      sum.buckling_time = time;
      sum.buckling_spin = dae.spin_at(time) + hub_spin(yr.head(n), yr.segment(n, n));
      writer->add_event("local_buckling", time, sum.buckling_spin);
      log << (tty ? "\r" : "") << "spinflate: membrane stress reaches the local buckling stress at t = " << time
          << " s, spin " << sum.buckling_spin << " rad/s" << (tty ? "\033[K\n" : "\n");
    }
    if (sum.wrinkle_time < 0.0 && !found.empty() && found[0] > 0) {
      sum.wrinkle_time = time;
      sum.wrinkle_spin = dae.spin_at(time) + hub_spin(yr.head(n), yr.segment(n, n));
      sum.wrinkle_pressure = t.pressure.at(time);
      writer->add_event("wrinkle_onset", sum.wrinkle_time, sum.wrinkle_spin);
      log << (tty ? "\r" : "") << "spinflate: wrinkle onset (IDAS root) at t = " << std::setprecision(6) << time
          << " s, spin " << sum.wrinkle_spin << " rad/s, P " << sum.wrinkle_pressure << " Pa" << (tty ? "\033[K\n" : "\n");
    }
  };
  observer.on_output = [&](int k, const integrators::IdaIntegrator& ida) {
    output::TransientFrame f = frame_at(ida.t(), ida.y());
    check_room(f.time);
    add_surface(f);
    writer->append(f);
    if (on_frame) on_frame(f);
    if (t.growth_fit) tip_track.emplace_back(f.time, model::tip_lateral_displacement(sys, f.q));
    sum.max_spin = std::max(sum.max_spin, std::abs(f.spin_rate));
    last = f;
    if (t.modal_every > 0 && k % t.modal_every == 0) modal_snapshot(f.time, ida.y(), f.spin_rate);
    if (t.stop_spin > 0.0 && std::abs(f.spin_rate) >= t.stop_spin) {
      writer->add_event("stop_spin_reached", f.time, f.spin_rate);
      log << (tty ? "\r" : "") << "spinflate: spin " << f.spin_rate << " rad/s passed stop_spin = " << t.stop_spin
          << " rad/s at t = " << f.time << " s: the run ends here" << (tty ? "\033[K\n" : "\n");
      return false;
    }
    if (stop_body) {
      const Eigen::AngleAxisd turned(
          body::rotation_from_ncf(stop_body->frame, f.q.segment<body::kNcfCoords>(stop_body->offset)));
      if (turned.angle() > t.stop_rotation) {
        writer->add_event("stop_rotation_reached", f.time, turned.angle());
        log << (tty ? "\r" : "") << "spinflate: " << stop_body->name << " has turned by " << turned.angle()
            << " rad, past stop_rotation = " << t.stop_rotation << " rad, at t = " << f.time << " s: the run ends here"
            << (tty ? "\033[K\n" : "\n");
        return false;
      }
    }
    const double wall = std::chrono::duration<double>(Clock::now() - t_start).count();
    const double done = (f.time - t0) / (t.duration - t0);
    const auto st = ida.stats();
    std::ostringstream line;
    line << "spinflate: t = " << std::fixed << std::setprecision(3) << f.time << " s (" << std::setprecision(1)
         << 100.0 * f.time / t.duration << " %), h = " << std::scientific << std::setprecision(2) << st.last_step
         << " s, order " << st.last_order << ", spin " << std::fixed << std::setprecision(3) << f.spin_rate << " rad/s, P "
         << std::setprecision(0) << f.pressure << " Pa";
    if (sys.has_tube()) line << ", wrinkle " << std::setprecision(3) << f.wrinkle_indicator;
    line << ", ETA " << clock_text(done > 0 ? wall * (1.0 - done) / done : 0.0);
    log << (tty ? "\r" : "") << line.str() << (tty ? "\033[K" : "\n") << std::flush;
    return true;
  };
  try {
    driver.run(observer);
  } catch (const StopRequest& r) {
    const std::string why = std::string("interrupted: ") + signal_name(r.signal) + " at t = " + std::to_string(r.time) +
                            " s (frames to t = " + std::to_string(last.time) + " s kept)";
    writer->finish(why);
    if (tty) log << "\n";
    throw Interrupted(why, r.signal, last.time);
  } catch (const NoRoom& r) {
    char text[160];
    std::snprintf(text, sizeof text, "%.1f MiB left where the journal keeps %.1f MiB in hand", r.left / 1048576.0,
                  r.needed / 1048576.0);
    const std::string why = std::string("stopped: no room to grow (") + text + ") at t = " + std::to_string(r.time) + " s";
    const bool kept = writer->frames() > 0;
    writer->finish(why);
    if (tty) log << "\n";
    throw std::runtime_error("the disk holding '" + h5_path + "' is nearly full or its file-size limit near (" + text +
                             "): " + (kept ? "stopped at t = " + std::to_string(r.time) +
                                                 " s with every frame kept; make room and go on with --resume"
                                           : std::string("stopped before the first frame; make room and run again")));
  } catch (const integrators::IntegrationStopped& e) {
    writer->finish(std::string("stopped: ") + e.what());
    if (tty) log << "\n";
    throw SolverStopped("the integrator stopped at t = " + std::to_string(e.time) + " s: " + e.what(), e.time);
  }
  if (tty) log << "\n";
  const auto st = driver.stats();
  const int restarts = driver.restarts(), rebases = driver.rebases();
  sum.end_time = driver.integrator().t();
  sum.frames = writer->frames();
  sum.steps = st.steps;
  sum.seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
  writer->set_attribute("ida_statistics", "steps " + std::to_string(st.steps) + ", residuals " + std::to_string(st.residual_evals) +
                                              ", jacobians " + std::to_string(st.jacobian_evals) + ", nonlinear iterations " +
                                              std::to_string(st.nonlinear_iterations) + ", nonlinear convergence failures " +
                                              std::to_string(st.nonlinear_failures) + ", error test failures " +
                                              std::to_string(st.error_test_failures) + ", restarts at load kinks " +
                                              std::to_string(restarts) + ", frame re-bases (no restart) " +
                                              std::to_string(rebases));
  {
    std::ostringstream timing;
    timing << std::setprecision(4) << "total " << sum.seconds << " s, residual " << st.residual_seconds << " s, jacobian "
           << st.jacobian_seconds << " s, factorization " << st.factorization_seconds << " s, solve " << st.solve_seconds
           << " s";
    writer->set_attribute("timing", timing.str());
    sum.timing = timing.str();
  }
  out << "transient: " << sum.frames << " frames to t = " << sum.end_time << " s, " << st.steps << " steps, "
      << st.jacobian_evals << " Jacobians, " << rebases << " frame re-bases, " << std::fixed << std::setprecision(1)
      << sum.seconds << " s\n" << std::defaultfloat << std::setprecision(6);
  out << "  time: " << sum.timing << "\n";
  out << "  final: spin " << last.spin_rate << " rad/s, P " << last.pressure << " Pa, |Phi| " << last.constraint_norm
      << " m, energy balance error " << last.balance_error << " J (kinetic " << last.kinetic << " J)\n";
  if (sys.has_tube()) {  // rigid bodies alone have no wall to wrinkle or buckle
    if (sum.wrinkle_time >= 0.0)
      out << "  wrinkle onset at t = " << sum.wrinkle_time << " s, spin " << sum.wrinkle_spin << " rad/s, P "
          << sum.wrinkle_pressure << " Pa\n";
    else
      out << "  no wrinkling (indicator below 1 throughout; threshold " << t.wrinkle_threshold << " of the radius)\n";
    if (sum.buckling_time >= 0.0)
      out << "  local buckling stress reached at t = " << sum.buckling_time << " s, spin " << sum.buckling_spin << " rad/s\n";
    else
      out << "  membrane stress below the local buckling stress throughout (last: min principal "
          << last.min_membrane_stress << " Pa, ratio " << last.buckling_ratio << ")\n";
  }
  if (t.growth_fit) {
    const std::string text = growth_fit_text(tip_track, t.growth_from, t.growth_until, resume, sum.growth);
    out << "  " << text << "\n";
    writer->set_attribute("growth_fit", text);
  }

  if (t.cross_check_points > 0) {
    const bool over_spin = !t.thrusters.empty() || t.spin.from != t.spin.to;
    const double reached = over_spin ? sum.max_spin : last.pressure;
    const double to = t.cross_check_to > 0.0 ? t.cross_check_to : reached;
    const CrossCheck c = modal_cross_check(sys, t, to, t.cross_check_points, log);
    const double onset = sum.wrinkle_time < 0.0 ? -1.0 : over_spin ? sum.wrinkle_spin : sum.wrinkle_pressure;
    std::string text;
    for (const auto& l : cross_check_lines(c, onset, reached)) {
      out << l << "\n";
      text += l + "\n";
    }
    writer->set_attribute("cross_check", text);
    for (const auto& mth : c.methods)
      writer->set_attribute("cross_check_" + mth.linearization,
                            mth.found ? mth.kind + " at " + std::to_string(mth.value) : "none up to " + std::to_string(c.to));
    out << "  (modal sweeps " << std::fixed << std::setprecision(1) << c.seconds << " s)\n" << std::defaultfloat;
  }
  writer->finish("complete");
  return sum;
}

}  // namespace spinflate::study
