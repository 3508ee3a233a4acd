// spinflate-mpi: `spinflate run` with the lines of a sweep (modal/sweep/sweep_mpi.hpp) and the
// points of a stability map (study/stability_map_mpi.hpp) dealt out to MPI ranks. Rank 0 prints and writes the result file, which is identical to
// the one `spinflate run` writes; the other ranks compute silently. Usage:
//   mpirun -np 4 spinflate-mpi run SCENARIO.yaml [-o OUT.h5] [--set key=value]...
// Modal analyses (one operating point) run on every rank; only rank 0 writes them.
#include <mpi.h>

#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

#include "core/scenario/scenario_error.hpp"
#include "core/linalg/allocator_tuning.hpp"
#include "core/output/h5_file.hpp"
#include "core/scenario/scenario_loader.hpp"
#include "modal/sweep/sweep_mpi.hpp"
#include "study/stability_map_mpi.hpp"
#include "study/run_scenario.hpp"

int main(int argc, char** argv) {
  spinflate::output::h5::skip_library_cleanup_at_exit();  // before any HDF5 call: a failed flush must not crash at exit
  spinflate::linalg::keep_freed_memory();  // factorizations reuse freed blocks (core/linalg/allocator_tuning.hpp)
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  CLI::App app{"spinflate-mpi: spinflate run with sweep lines and stability-map points spread over MPI ranks"};
  app.require_subcommand(1);
  auto* run = app.add_subcommand("run", "Run every analysis a scenario lists; sweep lines and map points go to the ranks");
  std::string scenario_path, output_path;
  std::vector<std::string> overrides;
  run->add_option("SCENARIO", scenario_path, "Scenario YAML file (SI units)")->required();
  run->add_option("-o,--output", output_path, "HDF5 output file (default: output.file of the scenario)");
  run->add_option("--set", overrides, "Override a scenario value: key.path=value (repeatable)");
  int code = 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    code = rank == 0 ? (app.exit(e) == 0 ? 0 : 2) : 2;
    MPI_Finalize();
    return code;
  }
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  std::ostringstream quiet;
  std::ostream& out = rank == 0 ? std::cout : quiet;
  std::ostream& log = rank == 0 ? std::cerr : quiet;
  try {
    const auto spec = spinflate::scenario::load_scenario_file(scenario_path, overrides);
    spinflate::study::RunOptions opt;
    opt.output_path = output_path;
    opt.command = command + " (" + std::to_string(size) + " MPI ranks)";
    opt.writer = rank == 0;
    opt.sweep_runner = [](const spinflate::model::SystemModel& sys, const spinflate::modal::SweepOptions& o) {
      return spinflate::modal::run_sweep_mpi(sys, o, MPI_COMM_WORLD);
    };
    opt.map_runner = [](size_t n, int threads, const spinflate::study::MapPointFunction& point) {
      return spinflate::study::run_points_mpi(n, threads, point, MPI_COMM_WORLD);
    };
    if (rank == 0) log << "spinflate-mpi: " << size << " ranks\n";
    spinflate::study::run_scenario(spec, opt, out, log);
  } catch (const spinflate::scenario::ScenarioError& e) {
    if (rank == 0) std::cerr << "spinflate: error: " << e.what() << "\n";
    code = 2;
  } catch (const std::exception& e) {
    if (rank == 0) std::cerr << "spinflate: error: " << e.what() << "\n";
    code = 1;
  }
  MPI_Finalize();
  return code;
}
