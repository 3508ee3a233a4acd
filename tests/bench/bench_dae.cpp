// The structure's DAE (integrators/dae/multibody_dae.hpp) at the seed's mesh: the residual and the
// Newton matrix ∂F/∂y + c_j ∂F/∂ẏ that IDAS asks for at every step / Jacobian update, in the
// co-rotating frame of scenarios/spinup.yaml (index 3 and GGL index 2), with pressure and the thruster.
#include <benchmark/benchmark.h>

#include "core/scenario/scenario_loader.hpp"
#include "integrators/dae/multibody_dae.hpp"
#include "study/build_model.hpp"

namespace {

namespace in = spinflate::integrators;

struct DaeFixture {
  spinflate::model::SystemModel sys;
  in::MultibodyDae dae;
  Eigen::VectorXd y, yp;
  static spinflate::model::SystemModel make(int axial) {
    return spinflate::study::build_system(spinflate::scenario::load_scenario_file(
        SPINFLATE_SOURCE_DIR "/scenarios/spinup.yaml", {"tube.mesh.axial=" + std::to_string(axial)}));
  }
  static in::MultibodyDaeOptions options(const spinflate::model::SystemModel& s, bool index3) {
    in::MultibodyDaeOptions o;
    o.formulation = index3 ? in::MultibodyDaeOptions::Formulation::Index3 : in::MultibodyDaeOptions::Formulation::Index2;
    o.spin = 10.0;
    o.pressure = [](double) { return 2000.0; };
    in::Thruster th;
    th.body = 1;
    th.point_coefficients = spinflate::body::body_point_coefficients(s.bodies()[1].frame, Eigen::Vector3d(3.503109, 0, 0));
    th.direction_coefficients = Eigen::Vector3d(0.0, 1.0 / s.bodies()[1].frame.u.norm(), 0.0);
    th.magnitude = [](double) { return 2.0; };
    o.thrusters.push_back(th);
    return o;
  }
  DaeFixture(int axial, bool index3) : sys(make(axial)), dae(sys, options(sys, index3)) {
    y = Eigen::VectorXd::Zero(dae.size());
    yp = Eigen::VectorXd::Zero(dae.size());
    y.head(dae.n()) = sys.reference_coordinates();
    for (int i = 0; i < dae.n(); ++i) y(i) += 1e-4 * std::sin(0.3 * i);
  }
};

void BM_DaeResidual(benchmark::State& state) {
  DaeFixture f(static_cast<int>(state.range(0)), state.range(1) == 3);
  Eigen::VectorXd r(f.dae.size());
  for (auto _ : state) {
    f.dae.residual(0.0, f.y, f.yp, r);
    benchmark::DoNotOptimize(r.data());
  }
  state.counters["unknowns"] = f.dae.size();
}
BENCHMARK(BM_DaeResidual)->Args({60, 3})->Args({60, 2})->Args({120, 3})->ArgNames({"axial", "index"})->Unit(benchmark::kMillisecond);

void BM_DaeJacobian(benchmark::State& state) {
  DaeFixture f(static_cast<int>(state.range(0)), state.range(1) == 3);
  in::SparseMatrix J = f.dae.jacobian_pattern();
  for (auto _ : state) {
    f.dae.jacobian(0.0, 1e3, f.y, f.yp, J);
    benchmark::DoNotOptimize(J.valuePtr());
  }
  state.counters["nnz"] = static_cast<double>(J.nonZeros());
}
BENCHMARK(BM_DaeJacobian)->Args({60, 3})->Args({60, 2})->Args({120, 3})->ArgNames({"axial", "index"})->Unit(benchmark::kMillisecond);

}  // namespace
