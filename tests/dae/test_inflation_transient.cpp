// Time integration of the structure (validation: about a minute): a slow inflation ends at the
// static equilibrium of the statics module.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/scenario/scenario_loader.hpp"
#include "integrators/dae/ida_integrator.hpp"
#include "integrators/dae/multibody_dae.hpp"
#include "integrators/static_equilibrium.hpp"
#include "tools/spinflate/build_model.hpp"

namespace in = spinflate::integrators;
using Formulation = in::MultibodyDaeOptions::Formulation;

namespace {

spinflate::model::SystemModel structure(int axial, int circ) {
  std::ifstream f(SPINFLATE_SOURCE_DIR "/scenarios/spin_sweep.yaml");
  std::stringstream text;
  text << f.rdbuf();
  const auto spec = spinflate::scenario::load_scenario_string(
      text.str(), "spin_sweep.yaml",
      {"tube.mesh.axial=" + std::to_string(axial), "tube.mesh.circumferential=" + std::to_string(circ)});
  return spinflate::app::build_system(spec);
}

in::MultibodyDaeOptions loaded(Formulation f, const spinflate::model::SystemModel& sys) {
  in::MultibodyDaeOptions o;
  o.formulation = f;
  o.spin = 1.3;
  o.pressure = [](double t) { return 1500.0 + 100.0 * t; };
  in::Thruster th;
  th.body = 1;
  th.point_coefficients = spinflate::body::body_point_coefficients(sys.bodies()[1].frame, Eigen::Vector3d(3.5, 0.1, 0.05));
  th.direction_coefficients = Eigen::Vector3d(0.1, 0.9, 0.2);
  th.magnitude = [](double t) { return 2.0 + t; };
  o.thrusters.push_back(th);
  o.rayleigh_mass = 0.05;
  o.rayleigh_stiffness = 1e-4;
  return o;
}

// A generic state: deformed positions, velocities, multipliers (and μ).
void generic_state(const in::MultibodyDae& dae, Eigen::VectorXd& y, Eigen::VectorXd& yp) {
  const int n = dae.n();
  y.resize(dae.size());
  yp.resize(dae.size());
  for (int i = 0; i < dae.size(); ++i) {
    y(i) = 1e-3 * std::sin(0.37 * i + 1.0);
    yp(i) = 1e-2 * std::cos(0.23 * i);
  }
  y.head(n) += dae.system().reference_coordinates();
}

}  // namespace

// Slow inflation to 2000 Pa (smooth ramp over 20 s, 10×6) ends at the statics module's
// equilibrium: the two are computed by different code (time integration of the DAE vs Newton on
// the KKT system).
TEST(MultibodyDae, SlowInflationEndsAtTheStaticEquilibrium) {
  const auto sys = structure(10, 6);
  in::MultibodyDaeOptions o;
  o.formulation = Formulation::Index2;
  o.pressure = [](double t) {
    const double s = std::min(t / 20.0, 1.0);
    return 2000.0 * s * s * (3.0 - 2.0 * s);
  };
  o.rayleigh_mass = 0.5;  // settles the residual axial/breathing oscillation within the test time
  in::MultibodyDae dae(sys, o);
  Eigen::VectorXd y0, yp0;
  dae.consistent_initial(0.0, sys.reference_coordinates(), Eigen::VectorXd::Zero(dae.n()), y0, yp0);
  in::IdaOptions io;
  io.rtol = 1e-7;
  io.atol = dae.absolute_tolerances(1e-9, 1.0);
  in::IdaIntegrator ida(dae, 0.0, y0, yp0, io);
  const auto step = ida.advance_to(40.0);
  ASSERT_EQ(step.status, in::IdaStep::Status::Reached) << step.message;
  in::StaticOptions so;
  so.pressure = 2000.0;
  const auto eq = in::static_equilibrium(sys, so);
  ASSERT_TRUE(eq.converged) << eq.message;
  const Eigen::VectorXd dq_dyn = ida.y().head(dae.n()) - sys.reference_coordinates();
  const Eigen::VectorXd dq_sta = eq.q - sys.reference_coordinates();
  // Compare the deformation (the hub may turn freely about Z: remove nothing, it stays at rest).
  std::printf("[inflation] |dq_static| %.4e, |dq_dyn - dq_static| %.4e, %ld steps\n", dq_sta.norm(),
              (dq_dyn - dq_sta).norm(), ida.stats().steps);
  EXPECT_LT((dq_dyn - dq_sta).norm(), 1e-4 * dq_sta.norm() + 1e-12);
}
