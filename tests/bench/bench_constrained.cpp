// Constrained modal solve of the coupled structure (seed Table 3 model): assembly + the
// augmented-pencil shift-invert Krylov solve, across mesh sizes, numbers of modes and shifts α.
#include <benchmark/benchmark.h>

#include "core/scenario/scenario_loader.hpp"
#include "modal/constrained/constrained_eigen.hpp"
#include "support/structure_scenario.hpp"
#include "study/build_model.hpp"

namespace {
void run(benchmark::State& state, int axial, int circ, int modes, double alpha_factor) {
  const auto spec = spinflate::scenario::load_scenario_string(spinflate::testing::structure_yaml("{type: revolute, axis: [0, 0, 1]}", axial, circ), "bench.yaml");
  int n = 0, applications = 0;
  for (auto _ : state) {
    const auto sys = spinflate::study::build_system(spec);  // includes reference data and assembly
    spinflate::modal::ConstrainedProblem p;
    p.M = sys.mass_matrix();
    p.K = sys.tangent_stiffness(sys.reference_coordinates(), Eigen::VectorXd());
    p.Phi_q = sys.constraint_jacobian(sys.reference_coordinates());
    spinflate::modal::ConstrainedEigenOptions opt;
    opt.modes = modes;
    if (alpha_factor > 0) opt.shift_alpha = alpha_factor;  // absolute α (1/s)
    const auto r = spinflate::modal::constrained_eigen(p, opt);
    benchmark::DoNotOptimize(r.r.data());
    n = sys.n_coordinates();
    applications = r.operator_applications;
  }
  state.counters["coords"] = n;
  state.counters["solves"] = applications;
}
}  // namespace

// Mesh sizes at 10 modes, automatic α.
static void BM_ConstrainedModal(benchmark::State& s) { run(s, static_cast<int>(s.range(0)), static_cast<int>(s.range(1)), 10, 0); }
BENCHMARK(BM_ConstrainedModal)->Args({60, 6})->Args({120, 12})->Args({240, 16})->Args({240, 24})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// Number of modes at 60×6.
static void BM_ConstrainedModalModes(benchmark::State& s) { run(s, 60, 6, static_cast<int>(s.range(0)), 0); }
BENCHMARK(BM_ConstrainedModalModes)->Arg(5)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond)->Iterations(2);

// Shift α (1/s) at 60×6, 10 modes: the lowest mode is at 1.16 rad/s, the tenth at 93.6 rad/s.
static void BM_ConstrainedModalShift(benchmark::State& s) { run(s, 60, 6, 10, static_cast<double>(s.range(0)) / 10.0); }
BENCHMARK(BM_ConstrainedModalShift)->Arg(1)->Arg(4)->Arg(16)->Arg(100)->Arg(400)->Unit(benchmark::kMillisecond)->Iterations(2);
