// Benchmarks of the hot kernels (Google Benchmark). Numbers go into docs/performance.md with the
// command that produced them; nothing here is asserted.
//   ./build/release/tests/bench/bench_spinflate --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include "core/model/shell_model.hpp"
#include "core/shell/ancf_reduced_shell_kinematics.hpp"
#include "modal/free_vibration.hpp"

namespace sh = spinflate::shell;
namespace ms = spinflate::mesh;

namespace {
const sh::ShellMaterial kMat{2e8, 0.3, 1600, 1e-3};

ms::TubeGeometry tube(int na, int nc) {
  ms::TubeGeometry g;
  g.length = 3.0;
  g.radius = 0.05;
  g.axial = na;
  g.circumferential = nc;
  return g;
}

// A deformed curved element (element 0 of a 1×6 tube, perturbed).
struct ElementCase {
  sh::ShellElementReference ref;
  sh::ElementVector e;
};
ElementCase element_case(int order) {
  const auto m = ms::mesh_tube(tube(1, 6));
  sh::ElementVector e0;
  for (int k = 0; k < 4; ++k) e0.segment<9>(9 * k) = m.node_coords[static_cast<size_t>(m.elements[0][static_cast<size_t>(k)])];
  ElementCase c{sh::make_shell_reference(e0, m.element_a[0], m.element_b[0], kMat, order), e0};
  for (int i = 0; i < 36; ++i) c.e(i) += 1e-3 * std::sin(3.1 * i);
  return c;
}
}  // namespace

static void BM_ElementForce(benchmark::State& state) {
  const auto c = element_case(static_cast<int>(state.range(0)));
  sh::ElementVector f;
  for (auto _ : state) {
    sh::shell_force(c.ref, c.e, f);
    benchmark::DoNotOptimize(f.data());
  }
}
BENCHMARK(BM_ElementForce)->DenseRange(2, 6)->ArgName("order");

static void BM_ElementForceStiffness(benchmark::State& state) {
  const auto c = element_case(static_cast<int>(state.range(0)));
  sh::ElementVector f;
  sh::ElementMatrix k;
  for (auto _ : state) {
    sh::shell_force_stiffness(c.ref, c.e, f, k);
    benchmark::DoNotOptimize(k.data());
  }
}
BENCHMARK(BM_ElementForceStiffness)->DenseRange(2, 6)->ArgName("order");

static void BM_AssembleForceStiffness(benchmark::State& state) {
  const spinflate::model::ShellModel model(ms::mesh_tube(tube(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)))), kMat, 4);
  auto K = spinflate::model::make_matrix(model);
  Eigen::VectorXd F;
  for (auto _ : state) {
    spinflate::model::assemble_elastic_force_stiffness(model, model.reference_coordinates(), F, K);
    benchmark::DoNotOptimize(K.valuePtr());
  }
  state.counters["coords"] = model.n_coordinates();
}
BENCHMARK(BM_AssembleForceStiffness)->Args({60, 6})->Args({120, 8})->Unit(benchmark::kMillisecond);

static void BM_EigenSolve10(benchmark::State& state) {
  const spinflate::model::ShellModel model(ms::mesh_tube(tube(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)))), kMat, 4);
  auto K = spinflate::model::make_matrix(model), M = spinflate::model::make_matrix(model);
  Eigen::VectorXd F;
  spinflate::model::assemble_mass(model, M);
  spinflate::model::assemble_elastic_force_stiffness(model, model.reference_coordinates(), F, K);
  spinflate::modal::FreeVibrationOptions opt;
  opt.modes = 10;
  opt.coordinates_per_node = static_cast<int>(state.range(2));  // 1: scalar AMD; 9: node-graph AMD
  for (auto _ : state) {
    auto r = spinflate::modal::free_vibration(K, M, opt);
    benchmark::DoNotOptimize(r.omega2.data());
  }
  state.counters["coords"] = model.n_coordinates();
}
BENCHMARK(BM_EigenSolve10)
    ->ArgsProduct({{60}, {6, 24}, {1, 9}})
    ->Args({120, 8, 9})
    ->ArgNames({"axial", "circ", "block"})
    ->Unit(benchmark::kMillisecond);

// Start to finish: mesh, reference data, assembly, eigen solve (no file output).
static void BM_FreeTubeModalEndToEnd(benchmark::State& state) {
  for (auto _ : state) {
    const spinflate::model::ShellModel model(ms::mesh_tube(tube(60, 6)), kMat, 4);
    auto K = spinflate::model::make_matrix(model), M = spinflate::model::make_matrix(model);
    Eigen::VectorXd F;
    spinflate::model::assemble_mass(model, M);
    spinflate::model::assemble_elastic_force_stiffness(model, model.reference_coordinates(), F, K);
    spinflate::modal::FreeVibrationOptions opt;
    auto r = spinflate::modal::free_vibration(K, M, opt);
    benchmark::DoNotOptimize(r.omega2.data());
  }
}
BENCHMARK(BM_FreeTubeModalEndToEnd)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
