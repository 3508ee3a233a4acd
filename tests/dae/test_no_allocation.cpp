// "No allocation per evaluation" (docs/architecture.md): once warm, the model's residual and
// tangent and the DAE's residual and Newton matrix — both formulations, with every load active
// (pressure on wall and caps, spin and spin acceleration, a thruster, gravity, damping) — run
// without touching the heap. Allocations are counted at malloc (support/allocation_counter.hpp),
// the level Eigen allocates at, in every thread of the process.
#include <gtest/gtest.h>

#include "core/scenario/scenario_loader.hpp"
#include "integrators/dae/multibody_dae.hpp"
#include "study/build_model.hpp"
#include "support/allocation_counter.hpp"
#include "support/loaded_dae.hpp"
#include "support/structure_scenario.hpp"

namespace in = spinflate::integrators;
namespace md = spinflate::model;
using spinflate::testing::AllocationProbe;

namespace {

md::SystemModel capped_structure() {
  std::string yaml = spinflate::testing::structure_yaml("{type: revolute, axis: [0, 0, 1]}", 6, 6);
  yaml.insert(yaml.find("  ends:"), "  caps: true\n");
  return spinflate::study::build_system(spinflate::scenario::load_scenario_string(yaml, "t.yaml"));
}

// The loaded options with a spin that varies (Euler term) and gravity in the turning frame.
in::MultibodyDaeOptions every_load(in::MultibodyDaeOptions::Formulation f, const md::SystemModel& sys) {
  in::MultibodyDaeOptions o = spinflate::testing::loaded_dae_options(f, sys);
  o.spin_rate = [](double t) { return 1.3 + 0.1 * t; };
  o.spin_acceleration = [](double) { return 0.1; };
  o.gravity = Eigen::Vector3d(0.0, -9.81, 0.0);
  o.frame_angle = [](double t) { return 0.2 * t; };
  return o;
}

void generic_state(const in::MultibodyDae& dae, Eigen::VectorXd& y, Eigen::VectorXd& yp) {
  y.resize(dae.size());
  yp.resize(dae.size());
  for (int i = 0; i < dae.size(); ++i) {
    y(i) = 1e-3 * std::sin(0.37 * i + 1.0);
    yp(i) = 1e-2 * std::cos(0.23 * i);
  }
  y.head(dae.n()) += dae.system().reference_coordinates();
}

}  // namespace

// The probe itself sees an allocation, so that a count of zero below means something.
TEST(NoAllocation, TheProbeCountsAllocations) {
  AllocationProbe probe;
  Eigen::VectorXd v(1000);
  v.setOnes();
  EXPECT_GE(probe.count(), 1);
}

TEST(NoAllocation, ModelResidualAndTangent) {
  const md::SystemModel sys = capped_structure();
  const int n = sys.n_coordinates(), m = sys.constraints().n_equations();
  Eigen::VectorXd q = sys.reference_coordinates(), lambda(m), r, phi;
  for (int i = 0; i < n; ++i) q(i) += 1e-3 * std::sin(0.37 * i + 1.0);
  for (int i = 0; i < m; ++i) lambda(i) = 50.0 * std::cos(0.91 * i);
  const md::LoadState load{3.0, 2.0e4, -0.7};
  spinflate::assembly::FixedPatternAssembler a(n, n);
  md::TangentWorkspace w;
  md::SparseMatrix K, J;
  // Pass 0 records the pattern, pass 1 caches each block's slots (fixed_pattern.hpp); from then on
  // nothing allocates.
  for (int pass = 0; pass < 4; ++pass) {
    AllocationProbe probe;
    sys.residual_force(q, load, r);
    a.begin(K);
    sys.add_tangent(q, lambda, load, true, a, 0, 0, w);
    a.end(K);
    sys.constraints().jacobian(q, J);
    sys.constraints().residual(q, phi);
    if (pass > 1) {
      EXPECT_EQ(probe.count(), 0) << "pass " << pass;
    }
  }
}

TEST(NoAllocation, DaeResidualAndNewtonMatrixBothFormulations) {
  const md::SystemModel sys = capped_structure();
  for (auto f : {in::MultibodyDaeOptions::Formulation::Index3, in::MultibodyDaeOptions::Formulation::Index2}) {
    in::MultibodyDae dae(sys, every_load(f, sys));
    Eigen::VectorXd y, yp, r;
    generic_state(dae, y, yp);
    in::SparseMatrix J = dae.jacobian_pattern();
    // The constructor recorded the pattern; pass 0 caches the slots.
    for (int pass = 0; pass < 3; ++pass) {
      AllocationProbe probe;
      dae.residual(0.3 * pass, y, yp, r);
      dae.jacobian(0.3 * pass, 1e3, y, yp, J);
      if (pass > 0) {
        EXPECT_EQ(probe.count(), 0) << "formulation " << static_cast<int>(f) << ", pass " << pass;
      }
    }
  }
}
