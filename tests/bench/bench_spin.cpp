// Spinning, inflated structure (seed §3): the pressure kernel, the rotating-frame statics and one
// sweep point (warm-started equilibrium + linearization + tracked roots), at the seed's mesh.
#include <benchmark/benchmark.h>


#include "core/scenario/scenario_loader.hpp"
#include "core/shell/pressure_load.hpp"
#include "modal/sweep/operating_point.hpp"
#include "modal/sweep/sweep.hpp"
#include "study/build_model.hpp"

namespace {

namespace md = spinflate::modal;

spinflate::scenario::ScenarioSpec seed_structure(int axial, int circ) {
  return spinflate::scenario::load_scenario_file(
      SPINFLATE_SOURCE_DIR "/scenarios/spin_sweep.yaml",
      {"tube.mesh.axial=" + std::to_string(axial), "tube.mesh.circumferential=" + std::to_string(circ)});
}

// Wall pressure load and load stiffness of one element (5×5 Gauss, exact).
void BM_PressureElementLoadStiffness(benchmark::State& state) {
  const auto ref = spinflate::shell::make_pressure_reference(0.05, 0.05236, static_cast<int>(state.range(0)));
  spinflate::shell::ElementVector e, q;
  for (int i = 0; i < 36; ++i) e(i) = 0.01 * std::sin(1.0 + i);
  spinflate::shell::ElementMatrix k;
  for (auto _ : state) {
    spinflate::shell::pressure_load_stiffness(ref, e, 2000.0, q, k);
    benchmark::DoNotOptimize(k.data());
  }
}
BENCHMARK(BM_PressureElementLoadStiffness)->Arg(3)->Arg(5)->ArgName("order");

// Equilibrium at (Ω, 2000 Pa) from the reference (cold) and from the neighbour at Ω − 1 (warm).
void BM_Statics(benchmark::State& state) {
  const auto sys = spinflate::study::build_system(seed_structure(60, 6));
  const spinflate::integrators::StaticSolver solver(sys);
  spinflate::integrators::StaticOptions so;
  const double spin = static_cast<double>(state.range(0));
  so.spin = spin - 1.0;
  so.pressure = 2000.0;
  const auto start = solver.solve(so);
  const bool warm = state.range(1) != 0;
  int iterations = 0;
  for (auto _ : state) {
    spinflate::integrators::StaticOptions o;
    o.spin = spin;
    o.pressure = 2000.0;
    if (warm) {
      o.start_q = start.q;
      o.start_lambda = start.lambda;
      o.start_spin = spin - 1.0;
      o.start_pressure = 2000.0;
    }
    const auto r = solver.solve(o);
    iterations = r.newton_iterations;
    benchmark::DoNotOptimize(r.q.data());
  }
  state.counters["newton"] = iterations;
}
BENCHMARK(BM_Statics)->Args({10, 0})->Args({10, 1})->ArgNames({"spin", "warm"})->Unit(benchmark::kMillisecond);

// One sweep point: warm-started equilibrium, linearization and the 15 roots a 10-mode sweep tracks.
void BM_SweepPoint(benchmark::State& state) {
  const auto sys = spinflate::study::build_system(seed_structure(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))));
  const spinflate::integrators::StaticSolver solver(sys);
  md::OperatingPointOptions po;
  po.eigen.modes = 15;
  po.eigen.max_zero_modes = 2;
  const md::OperatingPoint previous = md::analyse_operating_point(solver, {9.0, 2000.0}, po);
  double statics = 0, eigen = 0;
  for (auto _ : state) {
    const md::OperatingPoint p = md::analyse_operating_point(solver, {10.0, 2000.0}, po, &previous);
    statics = p.statics_seconds;
    eigen = p.eigen_seconds;
    benchmark::DoNotOptimize(p.eigen.r.data());
  }
  state.counters["statics_s"] = statics;
  state.counters["eigen_s"] = eigen;
  state.counters["coords"] = sys.n_coordinates();
}
BENCHMARK(BM_SweepPoint)->Args({60, 6})->Args({120, 12})->Unit(benchmark::kMillisecond)->Iterations(3);

// Two sweep lines (0 and 2000 Pa, Ω = 0..10 rad/s in 6 points) on 1 and 2 threads.
void BM_SweepTwoLines(benchmark::State& state) {
  const auto sys = spinflate::study::build_system(seed_structure(60, 6));
  md::SweepOptions so;
  so.values = {0, 2, 4, 6, 8, 10};
  so.lines = {0.0, 2000.0};
  so.threads = static_cast<int>(state.range(0));
  so.keep_shapes = false;
  for (auto _ : state) {
    const auto r = md::run_sweep(sys, so);
    benchmark::DoNotOptimize(r.lines.data());
  }
}
BENCHMARK(BM_SweepTwoLines)->Arg(1)->Arg(2)->ArgName("threads")->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
