// Load paths by arc-length continuation (integrators/load_path.hpp, study/run_static.hpp) on a
// coarse version of scenarios/onset/brazier_bending.yaml: a clamped tube bent by a torque on its
// tip body. Closed forms: the tip rotation of a cantilever under an end moment, θ = M L / (E I),
// I = π R³ t (thin wall), while the flattening is negligible; at a fold the lowest frequency goes
// through zero where μ peaks.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <unistd.h>
#include <string>
#include <vector>

#include "core/scenario/scenario_loader.hpp"
#include "core/model/external_loads.hpp"
#include "integrators/load_path.hpp"
#include "modal/sweep/operating_point.hpp"
#include "study/build_model.hpp"
#include "study/run_scenario.hpp"
#include "study/run_static.hpp"
#include "core/scenario/scenario_error.hpp"

namespace {

namespace integ = spinflate::integrators;
const double kPi = std::acos(-1.0);
const double kE = 2e8, kR = 0.05, kT = 1e-3, kL = 1.5;

spinflate::scenario::ScenarioSpec coarse_spec(int around, int along) {
  return spinflate::scenario::load_scenario_file(
      std::string(SPINFLATE_SOURCE_DIR) + "/scenarios/onset/brazier_bending.yaml",
      {"tube.mesh.circumferential=" + std::to_string(around), "tube.mesh.axial=" + std::to_string(along)});
}

const spinflate::scenario::StaticAnalysisSpec& static_of(const spinflate::scenario::ScenarioSpec& s) {
  return std::get<spinflate::scenario::StaticAnalysisSpec>(s.analyses.at(0));
}

// The tip body's rotation about Y (the torque's axis).
double tip_rotation(const spinflate::model::SystemModel& sys, const Eigen::VectorXd& q) {
  const auto& tip = sys.bodies().at(1);
  const Eigen::AngleAxisd aa(spinflate::body::rotation_from_ncf(tip.frame, q.segment<12>(tip.offset)));
  return aa.angle() * aa.axis().y();
}

}  // namespace

// ∂(μQ_b)/∂q against central differences of μQ_b: the torque's generalized force depends on the
// body's basis through its dual (Eq. N9). Steps 1e-6 on coordinates of order 1: truncation
// ~1e-12 relative, round-off ~1e-10 relative.
TEST(LoadPath, BodyLoadJacobianMatchesFiniteDifferences) {
  const auto spec = coarse_spec(8, 4);
  const auto sys = spinflate::study::build_system(spec);
  integ::BodyLoad l;
  l.body = 1;
  l.torque = Eigen::Vector3d(0.3, 10.0, -2.0);
  l.force = Eigen::Vector3d(1.0, -2.0, 0.5);
  const std::vector<integ::BodyLoad> loads{l};
  Eigen::VectorXd q = sys.reference_coordinates();
  const int o = sys.bodies()[1].offset;
  for (int i = 0; i < 12; ++i) q(o + i) += 0.01 * std::sin(1.0 + i);  // off the reference, a generic basis
  const double mu = 1.7, h = 1e-6;
  const Eigen::MatrixXd J = Eigen::MatrixXd(integ::body_load_jacobian(sys, loads, q, mu));
  double worst = 0.0, scale = J.cwiseAbs().maxCoeff();
  for (int j = 0; j < 12; ++j) {
    Eigen::VectorXd qp = q, qm = q;
    qp(o + j) += h;
    qm(o + j) -= h;
    const Eigen::VectorXd fd = (integ::body_loads(sys, loads, qp, mu) - integ::body_loads(sys, loads, qm, mu)) / (2 * h);
    worst = std::max(worst, (fd - J.col(o + j)).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(worst, 1e-7 * scale);
  // Outside the loaded body's block nothing.
  EXPECT_EQ(J.leftCols(o).cwiseAbs().maxCoeff(), 0.0);
}

// A force that follows its body (`follows: body`, a thruster's): on the body turned rigidly by R
// (each 3-block of e = [r_i, r_j, u, v] times R) its generalized force is that of the force R f
// fixed in space at the same body point; its Jacobian (constant, unsymmetric) matches central
// differences of μQ_b (exact for a load linear in e: round-off only, ~1e-10 relative).
TEST(LoadPath, FollowerForceTurnsWithItsBody) {
  const auto spec = coarse_spec(8, 4);
  const auto sys = spinflate::study::build_system(spec);
  const auto& tip = sys.bodies()[1];
  integ::BodyLoad follower;
  follower.body = 1;
  follower.force = Eigen::Vector3d(1.0, -2.0, 0.5);
  follower.point_coefficients = spinflate::body::body_point_coefficients(tip.frame, Eigen::Vector3d(1.55, 0.03, -0.02));
  follower.follower = true;
  follower.direction_coefficients = spinflate::model::body_direction_coefficients(tip.frame, follower.force.normalized());
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 1.0, -0.4).normalized()).toRotationMatrix();
  Eigen::VectorXd q = sys.reference_coordinates();
  const int o = tip.offset;
  for (int b = 0; b < 4; ++b) q.segment<3>(o + 3 * b) = R * q.segment<3>(o + 3 * b).eval();
  integ::BodyLoad fixed = follower;
  fixed.follower = false;
  fixed.force = R * follower.force;
  const double mu = 1.3;
  const Eigen::VectorXd Qf = integ::body_loads(sys, {follower}, q, mu), Qs = integ::body_loads(sys, {fixed}, q, mu);
  EXPECT_LT((Qf - Qs).norm(), 1e-13 * Qs.norm());
  // At the reference the two coincide.
  fixed.force = follower.force;
  const Eigen::VectorXd q0 = sys.reference_coordinates();
  EXPECT_LT((integ::body_loads(sys, {follower}, q0, mu) - integ::body_loads(sys, {fixed}, q0, mu)).norm(), 1e-13 * Qs.norm());
  // The Jacobian.
  const Eigen::MatrixXd J = Eigen::MatrixXd(integ::body_load_jacobian(sys, {follower}, q, mu));
  const double h = 1e-6, scale = J.cwiseAbs().maxCoeff();
  double worst = 0.0;
  for (int j = 0; j < 12; ++j) {
    Eigen::VectorXd qp = q, qm = q;
    qp(o + j) += h;
    qm(o + j) -= h;
    const Eigen::VectorXd fd = (integ::body_loads(sys, {follower}, qp, mu) - integ::body_loads(sys, {follower}, qm, mu)) / (2 * h);
    worst = std::max(worst, (fd - J.col(o + j)).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(scale, 0.5);
  EXPECT_LT(worst, 1e-8 * scale);
  EXPECT_GT((J - J.transpose()).cwiseAbs().maxCoeff(), 0.1 * scale);  // a follower load is not conservative
  // A force fixed in space has none.
  fixed.follower = false;
  EXPECT_EQ(integ::body_load_jacobian(sys, {fixed}, q, mu).nonZeros(), 0);
}

// A small end moment (2 % of Brazier's) rotates the tip as beam theory says: θ = M L/(E I). The
// ovalization softens the response by ~(M/M_B)², 4e-4 here; the 12-element ring represents the
// circle to ~1e-4 in I. Tolerance 0.3 %.
TEST(LoadPath, SmallEndMomentRotatesTheTipAsABeam) {
  const auto spec = coarse_spec(12, 8);
  const auto sys = spinflate::study::build_system(spec);
  integ::LoadPathOptions opt = spinflate::study::load_path_options(static_of(spec), sys);
  opt.max_factor = 0.02;
  opt.initial_step = 0.01;
  const integ::LoadPathResult r = integ::trace_load_path(sys, opt);
  ASSERT_TRUE(r.reached) << r.message;
  ASSERT_GE(r.points.size(), 2u);
  const auto& p = r.points[1];
  const double M = p.factor * opt.loads[0].torque.y();
  const double EI = kE * kPi * kR * kR * kR * kT;
  const double theta = tip_rotation(sys, p.q), beam = M * kL / EI;
  std::printf("[end moment] M = %.5f N m: tip rotation %.6e rad, beam theory %.6e rad\n", M, theta, beam);
  EXPECT_NEAR(theta / beam, 1.0, 3e-3);
  EXPECT_FALSE(r.limit_found);
}

// Through the limit point on a coarse mesh: μ rises, peaks and falls along the path; the vertex
// of the parabola lies within the bracket the path points give; every point satisfies the
// lowest frequency stays positive up to the limit's bracket and is a real root (negative
// stiffness) on the descending branch; where it passes zero lands on the path's limit. Both are
// interpolations across the same bracket, a Δμ of 2e-2 at this mesh's steps: second order in the
// step, they agree to a few 1e-3.
TEST(LoadPath, PassesTheLimitPointOfACoarseTube) {
  const auto spec = coarse_spec(12, 8);
  const auto sys = spinflate::study::build_system(spec);
  integ::LoadPathOptions opt = spinflate::study::load_path_options(static_of(spec), sys);
  const integ::LoadPathResult r = integ::trace_load_path(sys, opt);
  ASSERT_TRUE(r.limit_found) << r.message;
  const int k = r.limit_index;
  ASSERT_GT(k, 1);
  ASSERT_LT(k + 1, static_cast<int>(r.points.size()));
  double top = 0.0;
  for (const auto& p : r.points) top = std::max(top, p.factor);
  EXPECT_GE(r.limit_factor, top - 1e-12);
  EXPECT_LE(r.limit_factor, top * (1.0 + 1e-3));
  EXPECT_LT(r.points.back().factor, top);  // on the descending branch at the end
  for (size_t i = 1; i < r.points.size(); ++i)
    EXPECT_GT(r.points[i].arc_length, r.points[i - 1].arc_length);

  std::vector<double> mu, arc, f;
  auto lowest = [&](const integ::LoadPathPoint& p) {
    auto problem = spinflate::modal::linearize(sys, p.q, p.lambda, {}, spinflate::model::Linearization::Correct);
    problem.K -= integ::body_load_jacobian(sys, opt.loads, p.q, p.factor);
    spinflate::modal::ConstrainedEigenOptions eo;
    eo.modes = 4;  // as run_static: fewer can miss the real root past the limit
    eo.zero_tolerance = 1e-14;
    return spinflate::modal::constrained_eigen(problem, eo).frequency_hz()(0);
  };
  for (const auto& p : r.points) {
    mu.push_back(p.factor);
    arc.push_back(p.arc_length);
    f.push_back(lowest(p));
  }
  double s_zero = NAN;
  const double modal = spinflate::study::modal_limit_factor(mu, arc, f, &s_zero);
  std::printf("[coarse limit] path %.5f, lowest frequency through zero at %.5f; %.4f Hz unloaded\n", r.limit_factor,
              modal, f.front());
  for (size_t i = 0; i < f.size(); ++i) std::printf("  mu %.5f  f %.4f Hz\n", mu[i], f[i]);
  // Positive up to the bracket of the limit, a real root (negative) on the descending branch.
  for (int i = 0; i < k; ++i) EXPECT_GT(f[static_cast<size_t>(i)], 0.0) << i;
  EXPECT_LT(f.back(), 0.0);
  EXPECT_NEAR(modal / r.limit_factor, 1.0, 5e-3);
  // The stiffness vanishes where the load peaks: within half the local step (g is interpolated
  // linearly across a bracket this coarse path takes large, 0.33 step off measured).
  const double step = arc[static_cast<size_t>(k)] - arc[static_cast<size_t>(k) - 1];
  EXPECT_LT(std::abs(s_zero - r.limit_arc_length), 0.5 * step);
}

// Inflated and capped, the bent wall goes slack on its compressive side where the axial membrane
// force of Comer & Levy's stress state, N_x(φ) = pR/2 − M cos φ/(πR), reaches zero: at the
// membrane wrinkling moment M_w = π p R³/2 (R. L. Comer & S. Levy, AIAA J. 1 (1963) 1652–1655).
// Tolerance 3 %: the caps' load acts on the inflated radius (+2ε_θ = +0.85 % at 20 kPa), the
// stress is sampled at Gauss points (cos 3.4° at 12 around: +0.2 %), the section has begun to
// flatten; measured +1.5 %. The whole-tube minimum comes first, at the clamped root ring, at a
// moment that falls as the rows there are refined (a stress concentration, docs/validation.md §7):
// only the span's value is checked against the closed form.
TEST(LoadPath, InflatedTubeWrinklesAtTheComerLevyMoment) {
  const double p = 20000.0;
  const auto spec = spinflate::scenario::load_scenario_file(
      std::string(SPINFLATE_SOURCE_DIR) + "/scenarios/onset/brazier_bending.yaml",
      {"tube.mesh.circumferential=12", "tube.mesh.axial=22", "tube.caps=true", "analyses.0.pressure=20000",
       "analyses.0.initial_step=0.02", "analyses.0.to=0.6", "output.xdmf=false"});
  const auto sys = spinflate::study::build_system(spec);
  const auto dir = std::filesystem::temp_directory_path() / ("spinflate_comer_levy_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ostringstream out, log;
  const auto d = spinflate::study::run_static_analysis(static_of(spec), sys, {}, {}, (dir / "cl.h5").string(), out, log);
  std::filesystem::remove_all(dir);
  const double Mw = kPi * p * kR * kR * kR / 2.0, M = d.span_wrinkle_factor * 10.350;
  std::printf("[comer-levy] span wrinkle at %.4f N m, pi p R^3/2 = %.4f N m; whole tube %.4f N m\n", M, Mw,
              d.wrinkle_factor * 10.350);
  EXPECT_NEAR(M / Mw, 1.0, 0.03);
  EXPECT_LT(d.wrinkle_factor, d.span_wrinkle_factor);
  EXPECT_GT(d.min_membrane_stress.front(), 0.0);  // taut before the moment
}

// A fold μ = 1 − (s − 1)² with the stiffness linear in s, g = f|f| = 3 (1 − s): the zero of g is
// at s = 1, where the parabola through the nearest points is exact: μ = 1.
TEST(LoadPath, ModalLimitOfAnExactFold) {
  std::vector<double> mu, s, f;
  for (double x : {0.0, 0.4, 0.7, 0.9, 1.05, 1.2}) {
    s.push_back(x);
    mu.push_back(1.0 - (x - 1.0) * (x - 1.0));
    const double g = 3.0 * (1.0 - x);
    f.push_back(g >= 0 ? std::sqrt(g) : -std::sqrt(-g));
  }
  EXPECT_NEAR(spinflate::study::modal_limit_factor(mu, s, f), 1.0, 1e-12);
  f.pop_back();
  f.pop_back();
  f.push_back(NAN);
  f.push_back(NAN);
  EXPECT_TRUE(std::isnan(spinflate::study::modal_limit_factor(mu, s, f)));  // never through zero
}

TEST(LoadPath, RefusesWhatItCannotTrace) {
  const auto spec = coarse_spec(8, 4);
  const auto sys = spinflate::study::build_system(spec);
  integ::LoadPathOptions opt;
  EXPECT_THROW(integ::trace_load_path(sys, opt), std::invalid_argument);  // no loads
  integ::BodyLoad l;
  l.body = 7;
  l.torque = Eigen::Vector3d::UnitY();
  opt.loads = {l};
  EXPECT_THROW(integ::trace_load_path(sys, opt), std::invalid_argument);  // no such body
  opt.loads[0].body = 1;
  opt.pressure = 1000.0;
  EXPECT_THROW(integ::trace_load_path(sys, opt), std::invalid_argument);  // pressure without its equilibrium
}

// A load or a stop_rotation on a body the scenario does not have is refused before anything is
// built, naming the key and the bodies there are.
TEST(LoadPath, UnknownBodyIsAScenarioError) {
  for (const std::string& o : {std::string("analyses.0.loads.0.body=tipp")}) {
    const auto spec = spinflate::scenario::load_scenario_file(
        std::string(SPINFLATE_SOURCE_DIR) + "/scenarios/onset/brazier_bending.yaml", {o});
    std::ostringstream out, log;
    try {
      spinflate::study::run_scenario(spec, {}, out, log);
      ADD_FAILURE() << "no error for " << o;
    } catch (const spinflate::scenario::ScenarioError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("analyses[0].loads[0].body: no body of that name"), std::string::npos) << m;
      EXPECT_NE(m.find("root, tip"), std::string::npos) << m;
    }
  }
  const auto spec = spinflate::scenario::load_scenario_file(
      std::string(SPINFLATE_SOURCE_DIR) + "/scenarios/onset/brazier_runaway.yaml", {"analyses.0.stop_rotation.body=tipp"});
  std::ostringstream out, log;
  try {
    spinflate::study::run_scenario(spec, {}, out, log);
    ADD_FAILURE() << "no error for stop_rotation.body";
  } catch (const spinflate::scenario::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("analyses[0].stop_rotation.body: no body of that name"), std::string::npos)
        << e.what();
  }
}
