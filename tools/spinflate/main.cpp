// spinflate — command line.
//
// Sample runs:
//   spinflate run scenarios/free_tube.yaml
//   spinflate run scenarios/free_tube.yaml -o /tmp/fine.h5 --set tube.mesh.circumferential=12
//   spinflate run scenarios/free_tube.yaml --print-scenario
//   spinflate run scenarios/spinup.yaml --resume          (after a kill: goes on from spinup.h5)
//
// Exit status: 0 on success, 2 for bad input (scenario or command line), 1 for a failed run, 3 when
// a transient integration stopped (at an instability; the frames up to then are saved), 128 + the
// signal (130 SIGINT, 143 SIGTERM, 129 SIGHUP) when a transient or onset run was interrupted
// (frames kept, status "interrupted: …", --resume goes on; a second signal kills at once); the
// reason is one line on stderr.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <csignal>
#include <iostream>
#include <variant>

#include "core/linalg/allocator_tuning.hpp"
#include "core/output/h5_file.hpp"
#include "core/scenario/scenario_loader.hpp"
#include "study/run_scenario.hpp"
#include "study/run_transient.hpp"

namespace {

// Set by the signal handler, polled by the transient between steps. Lock-free, so the store is
// async-signal-safe.
std::atomic<int> g_interrupt{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_signal(int sig) { g_interrupt.store(sig); }

// SA_RESETHAND: the first signal asks for a clean stop, a second one acts as usual.
void catch_stop_signals() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  spinflate::output::h5::skip_library_cleanup_at_exit();  // before any HDF5 call: a failed flush must not crash at exit
  spinflate::linalg::keep_freed_memory();  // factorizations reuse freed blocks (core/linalg/allocator_tuning.hpp)
  CLI::App app{"spinflate " SPINFLATE_VERSION " — inflatable spinning structures: ANCF shell tubes, modal analysis"};
  app.set_version_flag("--version", SPINFLATE_VERSION);
  app.require_subcommand(1);
  auto* run = app.add_subcommand("run", "Run every analysis a scenario lists and write HDF5 (+ XDMF) results");
  std::string scenario_path, output_path;
  std::vector<std::string> overrides;
  bool print_scenario = false, resume = false;
  run->add_option("SCENARIO", scenario_path, "Scenario YAML file (SI units)")->required();
  run->add_option("-o,--output", output_path, "HDF5 output file (default: output.file of the scenario)");
  run->add_option("--set", overrides, "Override a scenario value: key.path=value (repeatable)");
  run->add_flag("--print-scenario", print_scenario, "Print the effective scenario (after --set) and exit");
  run->add_flag("--resume", resume,
                "Transient: go on from the last frame saved in the output file (after a kill or a stop), appending to it");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  bool resumable = false;  // a lone transient goes on with --resume; onset studies and maps start over
  try {
    const auto spec = spinflate::scenario::load_scenario_file(scenario_path, overrides);
    if (print_scenario) {
      std::cout << spec.effective_yaml;
      if (!spec.effective_yaml.empty() && spec.effective_yaml.back() != '\n') std::cout << '\n';
      return 0;
    }
    spinflate::study::RunOptions opt;
    opt.output_path = output_path;
    opt.command = command;
    opt.resume = resume;
    // Only a run that writes as it goes can stop cleanly; the others die as usual (their files
    // are written atomically at the end, so nothing half-written is left).
    const bool writes_as_it_goes =
        std::any_of(spec.analyses.begin(), spec.analyses.end(), [](const spinflate::scenario::AnalysisSpec& a) {
          return std::holds_alternative<spinflate::scenario::TransientAnalysisSpec>(a) ||
                 std::holds_alternative<spinflate::scenario::OnsetAnalysisSpec>(a) ||
                 std::holds_alternative<spinflate::scenario::StabilityMapSpec>(a);
        });
    resumable = std::holds_alternative<spinflate::scenario::TransientAnalysisSpec>(spec.analyses.front());
    if (writes_as_it_goes) {
      catch_stop_signals();
      opt.interrupt = &g_interrupt;
    }
    spinflate::study::run_scenario(spec, opt, std::cout, std::cerr);
  } catch (const spinflate::scenario::ScenarioError& e) {
    std::cerr << "spinflate: error: " << e.what() << "\n";
    return 2;
  } catch (const spinflate::study::Interrupted& e) {
    std::cerr << "spinflate: " << e.what()
              << (resumable ? "; the frames are saved, --resume goes on\n"
                            : "; the finished runs and the frames so far are saved (a new run starts the study over)\n");
    return 128 + e.signal;
  } catch (const spinflate::study::SolverStopped& e) {
    std::cerr << "spinflate: stopped: " << e.what() << " (results up to then are saved)\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "spinflate: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
