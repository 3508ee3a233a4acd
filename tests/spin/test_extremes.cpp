// Extremes of the spinning, inflated structure (validation). The issue asks:
//   "Equilibrium: residual below tolerance; continuation reaches 2.5e5 Pa and 21 rad/s or reports
//    where and why it stopped." and "Extremes: just below and just past the critical speed,
//    pressure up to 2.5e5 Pa, walls of 0.2 mm and 5 mm, a 120×12 mesh: the run either converges or
//    stops with a stated reason — never NaN in the output, never a silent wrong answer."
//
// Every case goes through modal::analyse_operating_point (or the sweep driver) and is judged by an
// outcome check written here, independent of the solver's own bookkeeping:
//  * converged: the equilibrium residual is recomputed from SystemModel's functions,
//      R = F(q) − Q(q; P) − Ω² Pc q + Φ_qᵀ λ,   relative to ‖Q(q; P)‖ + ‖Ω² Pc q‖,
//    and the constraint residual ‖Φ(q)‖ (m) is checked; q, λ, roots and shapes are all finite,
//    frequencies are finite and non-negative;
//  * not converged: ok = false with a non-empty message that names the point reached (the
//    message carries "stopped at Omega = …, P = …"), and reached_spin / reached_pressure are finite
//    and not past the target.
// Structure: the seed's Fig. 2 (scenarios/spin_sweep.yaml: hub free about Z on a revolute joint,
// 3 m tube R = 0.05 m, sub-satellite at the tip, caps closed), mesh / wall / loads varied.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "core/model/rotating_frame.hpp"
#include "core/model/system_model.hpp"
#include "core/scenario/scenario_loader.hpp"
#include "integrators/static_equilibrium.hpp"
#include "modal/sweep/operating_point.hpp"
#include "modal/sweep/sweep.hpp"
#include "spin/closed_form_spin.hpp"
#include "spin/spin_models.hpp"
#include "study/build_model.hpp"

namespace {

namespace cf = spinflate::testing::spin;
namespace md = spinflate::modal;
using spinflate::model::LoadState;
using spinflate::model::SystemModel;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// scenarios/spin_sweep.yaml (seed Fig. 2 / §3.1) with the mesh and the wall varied.
std::string seed_yaml(int axial, int circumferential, double thickness) {
  std::ostringstream s;
  s.precision(12);
  s << R"(scenario: spin_extremes
bodies:
  - name: hub
    shape: hexagonal_prism
    mass: 20.0
    side: 0.35
    height: 1.8
    inertia: [0.27, 0.27, 0.27]
    centroid: [0.0, 0.0, 0.0]
    support: {type: revolute, axis: [0.0, 0.0, 1.0], point: [0.0, 0.0, 0.0]}
  - name: sub_satellite
    shape: box
    mass: 5.0
    edges: [0.4, 0.4, 0.4]
    inertia: [6.9, 6.9, 11.8]
    centroid: [3.503109, 0.0, 0.0]
tube:
  length: 3.0
  radius: 0.05
)";
  s << "  thickness: " << thickness << "\n";
  s << R"(  origin: [0.303109, 0.0, 0.0]
  axis: [1.0, 0.0, 0.0]
  material: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 1600.0}
)";
  s << "  mesh: {axial: " << axial << ", circumferential: " << circumferential << "}\n";
  s << R"(  ends: {root: hub, tip: sub_satellite}
  caps: true
element:
  quadrature: 3
analyses:
  - type: modal
)";
  return s.str();
}

SystemModel seed_system(int axial, int circumferential, double thickness) {
  return spinflate::study::build_system(
      spinflate::scenario::load_scenario_string(seed_yaml(axial, circumferential, thickness), "spin_extremes.yaml"));
}

struct Residuals {
  double force = 0.0;       // ‖R‖ / (‖Q‖ + ‖Ω²Pc q‖)
  double constraint = 0.0;  // ‖Φ‖ (m)
  double load = 0.0;        // ‖Q‖ + ‖Ω²Pc q‖ (N)
};

// The equilibrium residual recomputed from the model (docs/theory/rotating_frame_and_linearization.md §2), not taken from the solver.
Residuals recompute(const SystemModel& sys, const Eigen::VectorXd& q, const Eigen::VectorXd& lambda,
                    const LoadState& load) {
  const auto rf = spinflate::model::rotating_frame_matrices(sys.mass_matrix());
  const Eigen::VectorXd F = sys.elastic_force(q);
  const Eigen::VectorXd Q = sys.pressure_load(q, load.pressure);
  const Eigen::VectorXd C = (load.spin * load.spin) * (rf.Pc * q);
  const Eigen::VectorXd R = F - Q - C + sys.constraint_jacobian(q).transpose() * lambda;
  Residuals r;
  r.load = Q.norm() + C.norm();
  r.force = R.norm() / r.load;
  r.constraint = sys.constraints().residual(q).norm();
  return r;
}

// What the "converged" branch has to satisfy; prints the measured values.
constexpr double kForceTolerance = 1e-6;       // the solver's round-off acceptance bound (static_equilibrium.hpp)
constexpr double kConstraintTolerance = 1e-9;  // m, against a 3.5 m structure

// The outcome check. Returns true when the point converged (and all checks ran).
bool check_outcome(const char* name, const SystemModel& sys, const md::OperatingPoint& p, double seconds) {
  const auto& eq = p.equilibrium;
  if (!p.ok) {
    std::printf("[extremes] %-34s STOPPED after %.2f s: %s (reached Omega %.4g rad/s, P %.6g Pa)\n", name, seconds,
                p.message.c_str(), eq.reached_spin, eq.reached_pressure);
    EXPECT_FALSE(p.message.empty()) << name << ": a failure must state its reason";
    EXPECT_TRUE(std::isfinite(eq.reached_spin) && std::isfinite(eq.reached_pressure)) << name;
    EXPECT_LE(eq.reached_spin, p.load.spin * (1 + 1e-12)) << name;
    EXPECT_LE(eq.reached_pressure, p.load.pressure * (1 + 1e-12)) << name;
    if (!eq.converged) {
      EXPECT_NE(p.message.find("stopped at Omega"), std::string::npos) << name << ": the message must say where: "
                                                                        << p.message;
    }
    return false;
  }
  EXPECT_TRUE(eq.converged) << name;
  EXPECT_TRUE(eq.q.allFinite()) << name << ": NaN/Inf in q";
  EXPECT_TRUE(eq.lambda.allFinite()) << name << ": NaN/Inf in lambda";
  EXPECT_TRUE(std::isfinite(eq.residual)) << name;
  const Residuals r = recompute(sys, eq.q, eq.lambda, p.load);
  EXPECT_TRUE(std::isfinite(r.force) && std::isfinite(r.constraint)) << name;
  EXPECT_LT(r.force, kForceTolerance) << name << ": recomputed relative force residual";
  EXPECT_LT(r.constraint, kConstraintTolerance) << name << ": constraint residual (m)";
  EXPECT_EQ(p.eigen.r.size(), p.eigen.shapes.cols()) << name;
  EXPECT_GT(p.eigen.r.size(), 0) << name;
  EXPECT_TRUE(p.eigen.r.allFinite()) << name << ": NaN/Inf in the roots";
  EXPECT_TRUE(p.eigen.shapes.allFinite()) << name << ": NaN/Inf in the shapes";
  EXPECT_TRUE(p.eigen.zero_r.allFinite()) << name;
  const Eigen::VectorXd f = p.eigen.frequency_hz();
  EXPECT_TRUE(f.allFinite()) << name;
  double max_re = 0.0;
  for (Eigen::Index i = 0; i < p.eigen.r.size(); ++i) max_re = std::max(max_re, std::abs(p.eigen.r(i).real()));
  std::printf(
      "[extremes] %-34s converged in %.2f s (statics %.2f s, %d steps, %d Newton; eigen %.2f s): "
      "residual %.2e (solver %.2e), |Phi| %.2e m, load %.3e N; f1..3 = %.4f %.4f %.4f Hz, max|Re r| %.2e, %d zero root(s)\n",
      name, seconds, p.statics_seconds, eq.steps, eq.newton_iterations, p.eigen_seconds, r.force, eq.residual,
      r.constraint, r.load, f.size() > 0 ? f(0) : NAN, f.size() > 1 ? f(1) : NAN, f.size() > 2 ? f(2) : NAN, max_re,
      static_cast<int>(p.eigen.zero_r.size()));
  return true;
}


// Reference for the sub-satellite's radial (X) displacement: the tube as a straight, uniformly
// stretched membrane cylinder of the model's own material law (Green–Lagrange membrane strains,
// linear plane-stress Saint-Venant–Kirchhoff, reference thickness t0; docs/theory/shell_element.md §2–3), solved here
// section by section. At reference axial coordinate X ∈ [0, L] with stretches λx, λθ:
//   E_x = (λx² − 1)/2, E_θ = (λθ² − 1)/2,  S_x = Ē(E_x + νE_θ), S_θ = Ē(E_θ + νE_x),  Ē = E/(1 − ν²);
//   hoop (half-cylinder slice):      t0 λθ S_θ = P (Rλθ) λx            ⇒  t0 S_θ = P R λx;
//   axial (the part beyond the cut): 2πR t0 λx S_x = P π (Rλθ)² + N_c(X),
//     N_c(X) = Ω² [m_s x_s + ∫_X^L ρ 2πR t0 x(ξ) dξ],  x_s = x(L) + 0.2 m (the box's centroid),
// the gas force on a closed part being P times the current cut area, and the hub (on the spin
// axis, revolute) holding the root at x_r. x(X) = x_r + ∫_0^X λx is iterated to a fixed point.
// Left out: the end zones (~√(Rt)) where the pinned rings hold the radius (they raise ε_x there;
// test_spin_tube: ≲ +15 % of the pressure part over two end elements of 24), the faceting of the
// 6-element section, and the centrifugal force's small in-plane (Y) components on the wall.
struct MembraneBar {
  double tip = 0.0;     // displacement of the sub-satellite along X (m)
  double linear = 0.0;  // the same from small-strain theory (for comparison)
  double max_axial_strain = 0.0, hoop_strain_mid = 0.0;
};

MembraneBar membrane_bar(double spin, double pressure, double t0) {
  const double L = 3.0, R = 0.05, E = 2e8, nu = 0.3, rho = 1600.0, ms = 5.0, xr = 0.303109, box = 0.2;
  const double Eb = E / (1 - nu * nu), w2 = spin * spin, mu = rho * 2 * cf::kPi * R * t0;
  const int n = 1200;
  const double h = L / n;
  std::vector<double> x(n + 1), lx(n + 1, 1.0), lt(n + 1, 1.0), Nc(n + 1);
  for (int i = 0; i <= n; ++i) x[i] = xr + i * h;
  MembraneBar out;
  for (int sweep = 0; sweep < 2000; ++sweep) {
    Nc[n] = w2 * ms * (x[n] + box);
    for (int i = n - 1; i >= 0; --i) Nc[i] = Nc[i + 1] + w2 * mu * 0.5 * (x[i] + x[i + 1]) * h;
    for (int i = 0; i <= n; ++i) {
      double a = lx[i], b = lt[i];
      for (int it = 0; it < 50; ++it) {
        const double Ex = 0.5 * (a * a - 1), Et = 0.5 * (b * b - 1);
        const double f1 = t0 * Eb * (Et + nu * Ex) - pressure * R * a;
        const double f2 = 2 * cf::kPi * R * t0 * a * Eb * (Ex + nu * Et) - pressure * cf::kPi * R * R * b * b - Nc[i];
        Eigen::Matrix2d J;
        J << t0 * Eb * nu * a - pressure * R, t0 * Eb * b,
            2 * cf::kPi * R * t0 * Eb * (Ex + nu * Et + a * a), 2 * cf::kPi * R * t0 * Eb * a * nu * b -
                                                                 2 * pressure * cf::kPi * R * R * b;
        const Eigen::Vector2d d = J.fullPivLu().solve(Eigen::Vector2d(-f1, -f2));
        a += d(0);
        b += d(1);
        if (d.norm() < 1e-15) break;
      }
      lx[i] = a;
      lt[i] = b;
    }
    const double old_tip = x[n];
    for (int i = 1; i <= n; ++i) x[i] = x[i - 1] + 0.5 * (lx[i - 1] + lx[i]) * h;
    if (std::abs(x[n] - old_tip) < 1e-14) break;
  }
  out.tip = x[n] - (xr + L);
  for (int i = 0; i <= n; ++i) out.max_axial_strain = std::max(out.max_axial_strain, lx[i] - 1);
  out.hoop_strain_mid = lt[n / 2] - 1;
  // Small strain: the same with linear σ(ε), loads on the reference geometry, tip mass self-consistent.
  const double A = 2 * cf::kPi * R * t0, EA = E * A, xe = xr + L, xs0 = xe + box;
  const double eps_p = pressure * R * (1 - 2 * nu) / (2 * E * t0);
  const double tube = rho * A * (L * xe * xe - (xe * xe * xe - xr * xr * xr) / 3.0) / 2.0;
  out.linear = (w2 * (ms * xs0 * L + tube) / EA + eps_p * L) / (1.0 - w2 * ms * L / EA);
  return out;
}

// The sub-satellite's displacement along X in the model against membrane_bar within `tol`.
void check_tip_against_membrane(const char* name, const SystemModel& sys, const md::OperatingPoint& p,
                                double thickness, double tol) {
  if (!p.equilibrium.converged) return;
  const auto& tip = sys.bodies()[1];
  const double u = p.equilibrium.q(tip.offset) - sys.reference_coordinates()(tip.offset);
  const MembraneBar ref = membrane_bar(p.load.spin, p.load.pressure, thickness);
  std::printf(
      "[extremes] %-34s tip displacement %.6e m; membrane reference %.6e m (ratio %.4f; max axial strain %.3f, "
      "hoop %.3f); small-strain %.6e m (ratio %.4f)\n",
      name, u, ref.tip, u / ref.tip, ref.max_axial_strain, ref.hoop_strain_mid, ref.linear, u / ref.linear);
  EXPECT_NEAR(u, ref.tip, tol * std::abs(ref.tip)) << name;
  // Mean radius of the middle ring (distance of its nodes from the X axis: the tube stays straight).
  const auto& mesh = sys.tube().mesh();
  double r = 0.0;
  for (int j = 0; j < mesh.circumferential; ++j) {
    const Eigen::Vector3d x = p.equilibrium.q.segment<3>(9 * mesh.node(mesh.axial / 2, j));
    r += std::hypot(x.y(), x.z()) / mesh.circumferential;
  }
  const double hoop = r / 0.05 - 1.0;
  std::printf("[extremes] %-34s mid-span hoop strain %.5f, membrane reference %.5f\n", name, hoop, ref.hoop_strain_mid);
  EXPECT_NEAR(hoop, ref.hoop_strain_mid, 0.02 * std::abs(ref.hoop_strain_mid) + 1e-5) << name;
}

md::OperatingPointOptions options(int modes = 6) {
  md::OperatingPointOptions o;
  o.eigen.modes = modes;
  return o;
}

md::OperatingPoint run_point(const char* name, const SystemModel& sys, const LoadState& load,
                             const md::OperatingPointOptions& o, bool* converged = nullptr) {
  const auto t0 = Clock::now();
  md::OperatingPoint p = md::analyse_operating_point(sys, load, o);
  const bool c = check_outcome(name, sys, p, seconds_since(t0));
  if (converged) *converged = c;
  return p;
}

// The hub turns freely about Z (docs/theory/rotating_frame_and_linearization.md §1.4): exactly one zero root, that free rotation.
void expect_free_rotation(const md::OperatingPoint& p) {
  if (p.ok) {
    EXPECT_EQ(p.eigen.zero_r.size(), 1) << "the seed structure has one zero mode (the hub's rotation about Z)";
  }
}

// ---------------------------------------------------------------------------------------------
// (i) The pressure sweep's end: 2.5e5 Pa at 0.5 rad/s. Hoop strain PR/(Et) = 6 % for the 1 mm wall.
TEST(SpinExtremes, HighPressureEndOfThePressureSweep) {
  const SystemModel sys = seed_system(60, 6, 1e-3);
  const char* name = "2.5e5 Pa, 0.5 rad/s, 60x6, 1 mm";
  const md::OperatingPoint p = run_point(name, sys, LoadState{0.5, 2.5e5}, options());
  check_tip_against_membrane(name, sys, p, 1e-3, 0.02);
  expect_free_rotation(p);
}

// (ii) The spin sweep's far end: 21 rad/s at 2000 Pa (past the seed's 20.2 rad/s).
TEST(SpinExtremes, HighSpinEndOfTheSpinSweep) {
  const SystemModel sys = seed_system(60, 6, 1e-3);
  const char* name = "21 rad/s, 2000 Pa, 60x6, 1 mm";
  const md::OperatingPoint p = run_point(name, sys, LoadState{21.0, 2000.0}, options());
  check_tip_against_membrane(name, sys, p, 1e-3, 0.02);
  expect_free_rotation(p);
}

// (iii) Thin and thick walls at 10 rad/s, 2000 Pa.
TEST(SpinExtremes, ThinAndThickWalls) {
  for (double t : {0.2e-3, 5e-3}) {
    const SystemModel sys = seed_system(60, 6, t);
    const std::string name = "wall " + std::to_string(t * 1e3).substr(0, 3) + " mm, 10 rad/s, 2000 Pa";
    const md::OperatingPoint p = run_point(name.c_str(), sys, LoadState{10.0, 2000.0}, options());
    check_tip_against_membrane(name.c_str(), sys, p, t, 0.02);
    expect_free_rotation(p);
  }
}

// (iv) A fine mesh: 120 × 12 at 10 rad/s, 2000 Pa, against the seed's 60 × 6 at the same point.
TEST(SpinExtremes, FineMesh120x12) {
  const auto t0 = Clock::now();
  const SystemModel fine = seed_system(120, 12, 1e-3);
  std::printf("[extremes] 120x12 model: %d coordinates, %d constraints, built in %.2f s\n", fine.n_coordinates(),
              fine.constraints().n_equations(), seconds_since(t0));
  const md::OperatingPoint pf = run_point("120x12, 10 rad/s, 2000 Pa", fine, LoadState{10.0, 2000.0}, options());
  check_tip_against_membrane("120x12, 10 rad/s, 2000 Pa", fine, pf, 1e-3, 0.02);
  expect_free_rotation(pf);
  const SystemModel coarse = seed_system(60, 6, 1e-3);
  const md::OperatingPoint pc = run_point("60x6, 10 rad/s, 2000 Pa", coarse, LoadState{10.0, 2000.0}, options());
  if (pf.ok && pc.ok) {
    const Eigen::VectorXd ff = pf.eigen.frequency_hz(), fc = pc.eigen.frequency_hz();
    for (int i = 0; i < 3; ++i) {
      std::printf("[extremes] mesh 60x6 -> 120x12: f%d %.5f -> %.5f Hz (%.2f %%)\n", i + 1, fc(i), ff(i),
                  100 * (ff(i) / fc(i) - 1));
      EXPECT_NEAR(ff(i), fc(i), 0.05 * fc(i)) << "mode " << i + 1 << ": the fine mesh must not change the answer";
    }
  }
}

// A continuation that cannot finish must say where it stopped, and the state it returns must be
// the equilibrium at that point. Newton is starved (3 iterations per step, 4 halvings, 16 initial
// steps in Ω²) on the way to 21 rad/s, 2000 Pa: measured, it stops part-way (4.28 rad/s, 83 Pa).
// The reached point must lie on the straight continuation path in (Ω², P) of
// static_equilibrium.hpp and its state must satisfy the equilibrium equations there (recomputed).
TEST(SpinExtremes, AStoppedContinuationReportsWhereAndWhy) {
  const SystemModel sys = seed_system(20, 6, 1e-3);
  md::OperatingPointOptions o = options();
  o.statics.max_iterations = 3;
  o.statics.max_halvings = 4;
  o.statics.initial_steps = 16;
  const LoadState target{21.0, 2000.0};
  const md::OperatingPoint p = md::analyse_operating_point(sys, target, o);
  const auto& eq = p.equilibrium;
  std::printf("[extremes] starved continuation: ok %d, %d steps, message \"%s\"\n", p.ok ? 1 : 0, eq.steps,
              p.message.c_str());
  if (p.ok) {  // a better Newton may get there even so: then it must be a true equilibrium
    check_outcome("starved continuation (converged)", sys, p, p.statics_seconds + p.eigen_seconds);
    return;
  }
  check_outcome("starved continuation", sys, p, p.statics_seconds);
  EXPECT_LT(eq.reached_spin, target.spin);
  EXPECT_TRUE(eq.q.allFinite() && eq.lambda.allFinite());
  const LoadState reached{eq.reached_spin, eq.reached_pressure};
  EXPECT_NEAR(reached.pressure / target.pressure, std::pow(reached.spin / target.spin, 2), 1e-12)
      << "the reached point is on the path";
  if (reached.spin > 0.0) {
    const Residuals r = recompute(sys, eq.q, eq.lambda, reached);
    std::printf("[extremes] starved continuation: at the reached point (%.4f rad/s, %.3f Pa) residual %.2e, |Phi| %.2e m\n",
                reached.spin, reached.pressure, r.force, r.constraint);
    EXPECT_LT(r.force, kForceTolerance) << "the returned state is the equilibrium at the reached point";
    EXPECT_LT(r.constraint, kConstraintTolerance);
    // ...and not the equilibrium at the target.
    EXPECT_GT(recompute(sys, eq.q, eq.lambda, target).force, 1e-3);
  }
}

// ---------------------------------------------------------------------------------------------
// (v) Just below and just past the critical speed. Cantilevered tube along Z with a tip mass
// (α = 1, J_t = 1e-4 kg·m²), spinning about its own axis (test_spin_critical (c)): in inertial
// axes the isotropic rotor whirls at ±ω_b whatever Ω, so in the rotating frame the two branches
// are |ω_b − Ω| and ω_b + Ω. Below the critical speed ω_b their difference is 2Ω; past it their
// sum is 2Ω (the low branch went through zero and came back). Both are checked — independently
// of ω_b — and the roots must stay on the imaginary axis (gyroscopically stable, Thomson–Tait–
// Chetaev: two negative stiffness directions past ω_b). Ω = 0.99 and 1.01 × ω_b from the closed
// form (C1) of closed_form_spin.hpp.
TEST(SpinExtremes, JustBelowAndJustPastTheCriticalSpeed) {
  cf::TubeCase tc;
  tc.axis = Eigen::Vector3d::UnitZ();
  tc.axial = 24;
  tc.tip_body = true;
  tc.tip_mass = tc.rhoA() * tc.length;  // α = 1
  tc.tip_edge = 0.1;
  tc.tip_inertia = 1e-4;
  const SystemModel sys = tc.build();
  const double alpha = tc.tip_mass / (tc.rhoA() * tc.length);
  const double j = tc.tip_inertia / (tc.rhoA() * std::pow(tc.length, 3));
  const double lam = cf::tip_mass_lambda1(alpha, j);
  const double wb = lam * lam * tc.bending_scale();
  md::OperatingPointOptions o = options(4);
  // As test_spin_critical: the only load is the tiny centrifugal force of the wall about its own
  // axis, and the relative residual stalls near 1e-8 (reported there); the equilibrium is the
  // straight reference by symmetry.
  o.statics.tolerance = 1e-6;
  std::printf("[extremes] critical speed (C1): omega_b = %.6f rad/s\n", wb);
  for (double factor : {0.99, 1.01}) {
    const double spin = factor * wb;
    const std::string name = "critical speed x " + std::to_string(factor).substr(0, 4);
    bool converged = false;
    const md::OperatingPoint p = run_point(name.c_str(), sys, LoadState{spin, 0.0}, o, &converged);
    ASSERT_TRUE(converged) << name << ": the straight equilibrium exists on both sides: " << p.message;
    ASSERT_GE(p.eigen.r.size(), 2);
    const double low = p.eigen.r(0).imag(), high = p.eigen.r(1).imag();
    const double pair = factor < 1 ? high - low : high + low;
    std::printf("[extremes] %s: Omega %.6f, lowest %.6f rad/s (%.4f omega_b), next %.6f; %s = %.6f (2 Omega = %.6f)\n",
                name.c_str(), spin, low, low / wb, high, factor < 1 ? "difference" : "sum", pair, 2 * spin);
    EXPECT_GT(low, 1e-4 * wb) << name << ": not a zero root";
    EXPECT_LT(low, 0.05 * wb) << name << ": near the critical speed the low branch is near zero";
    EXPECT_NEAR(pair, 2 * spin, 0.01 * spin) << name;
    for (Eigen::Index i = 0; i < p.eigen.r.size(); ++i)
      EXPECT_LT(std::abs(p.eigen.r(i).real()), 1e-6 * wb) << name << ": root " << i << " left the imaginary axis";
    EXPECT_EQ(p.eigen.zero_r.size(), 0) << name << ": no zero (rigid) root: the tube is cantilevered";
  }
}

// ---------------------------------------------------------------------------------------------
// (vi) Through the sweep API: spin 0 → 21 rad/s at 2000 Pa on a 20 × 6 mesh, 8 points.
TEST(SpinExtremes, SpinSweepTo21RadPerSecond) {
  const SystemModel sys = seed_system(20, 6, 1e-3);
  md::SweepOptions so;
  so.parameter = md::SweepParameter::Spin;
  for (int i = 0; i < 8; ++i) so.values.push_back(21.0 * i / 7);
  so.lines = {2000.0};
  so.modes = 6;
  so.point = options();
  so.keep_shapes = true;
  const auto t0 = Clock::now();
  const md::SweepResult r = md::run_sweep(sys, so);
  std::printf("[extremes] sweep 0-21 rad/s at 2000 Pa, 20x6: %.2f s (driver %.2f s), %zu critical points\n",
              seconds_since(t0), r.seconds, r.critical.size());
  ASSERT_EQ(r.lines.size(), 1u);
  const md::SweepLine& l = r.lines[0];
  if (!l.complete) {
    std::printf("[extremes] sweep stopped: %s\n", l.message.c_str());
    EXPECT_FALSE(l.message.empty()) << "an incomplete line must say why";
  }
  EXPECT_TRUE(l.complete) << l.message;
  ASSERT_FALSE(l.parameter.empty());
  EXPECT_NEAR(l.parameter.back(), 21.0, 1e-12) << "the line reaches 21 rad/s";
  const Eigen::Index pts = static_cast<Eigen::Index>(l.parameter.size());
  EXPECT_EQ(l.frequency_hz.rows(), pts);
  EXPECT_EQ(l.real_part.rows(), pts);
  EXPECT_EQ(l.mac.rows(), pts);
  EXPECT_EQ(static_cast<Eigen::Index>(l.residual.size()), pts);
  EXPECT_TRUE(l.frequency_hz.allFinite()) << "NaN/Inf in the frequencies";
  EXPECT_TRUE(l.real_part.allFinite()) << "NaN/Inf in Re r";
  EXPECT_TRUE(l.mac.allFinite()) << "NaN/Inf in the MAC";
  for (size_t k = 0; k < l.parameter.size(); ++k) {
    EXPECT_TRUE(std::isfinite(l.parameter[k]));
    EXPECT_TRUE(std::isfinite(l.residual[k]));
    EXPECT_LT(l.residual[k], kForceTolerance) << "point " << k;
  }
  for (const auto& shapes : l.node_displacement) EXPECT_TRUE(shapes.allFinite()) << "NaN/Inf in a mode shape";
  for (const auto& c : r.critical) {
    std::printf("[extremes] critical: %s at %.4f rad/s (%s): %s\n", md::to_string(c.kind), c.parameter,
                c.label.c_str(), c.description.c_str());
    EXPECT_TRUE(std::isfinite(c.parameter) && std::isfinite(c.bracket));
    EXPECT_FALSE(c.description.empty());
  }
  for (Eigen::Index i = 0; i < pts; ++i) {
    std::printf("[extremes]   Omega %6.2f:", l.parameter[i]);
    for (Eigen::Index k = 0; k < l.frequency_hz.cols(); ++k) std::printf(" %.4f", l.frequency_hz(i, k));
    std::printf(" Hz\n");
  }
}

}  // namespace
