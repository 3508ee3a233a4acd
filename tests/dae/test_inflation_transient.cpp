// Time integration of the structure (validation: about a minute): a slow inflation ends at the
// static equilibrium of the statics module.
#include <gtest/gtest.h>


#include "core/scenario/scenario_loader.hpp"
#include "integrators/dae/ida_integrator.hpp"
#include "integrators/dae/multibody_dae.hpp"
#include "integrators/static_equilibrium.hpp"
#include "study/build_model.hpp"

namespace in = spinflate::integrators;
using Formulation = in::MultibodyDaeOptions::Formulation;

namespace {

spinflate::model::SystemModel structure(int axial, int circ) {
  const auto spec = spinflate::scenario::load_scenario_file(
      SPINFLATE_SOURCE_DIR "/scenarios/spin_sweep.yaml",
      {"tube.mesh.axial=" + std::to_string(axial), "tube.mesh.circumferential=" + std::to_string(circ)});
  return spinflate::study::build_system(spec);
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
