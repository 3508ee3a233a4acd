// Someone else's program on the installed library: a free-free tube from a YAML string, its
// modal analysis through the study layer, the first elastic frequency printed; exit 0 when it is
// the 10×6 tube's (tests/install checks the text).
#include <spinflate/core/scenario/scenario_loader.hpp>
#include <spinflate/study/run_scenario.hpp>

#include <cstdio>
#include <sstream>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const char* yaml = R"(scenario: consumer
tube:
  length: 3.0
  radius: 0.05
  thickness: 1.0e-3
  material: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 1600.0}
  mesh: {axial: 10, circumferential: 6}
analyses:
  - {type: modal, modes: 4}
output: {xdmf: false}
)";
  const auto spec = spinflate::scenario::load_scenario_string(yaml, "consumer.yaml");
  spinflate::study::RunOptions options;
  options.output_path = argv[1];
  std::ostringstream out, log;
  const auto result = spinflate::study::run_scenario(spec, options, out, log);
  std::printf("first elastic frequency %.6g Hz, %d modes, file %s\n", result.modal.frequency_hz[0],
              static_cast<int>(result.modal.frequency_hz.size()), result.h5_path.c_str());
  return result.modal.frequency_hz.size() == 4 && result.modal.frequency_hz[0] > 0.0 ? 0 : 1;
}
