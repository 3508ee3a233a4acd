// End-to-end: scenario file → run → HDF5 on disk, through the library entry point; and the
// command-line contract (exit codes, one-line errors, no partial files) through the binary.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <fstream>
#include <sstream>

#include <hdf5.h>

#include "support/partial_files.hpp"
#include "core/scenario/scenario_loader.hpp"
#include "study/run_scenario.hpp"

namespace fs = std::filesystem;

namespace {
const std::string kSource = SPINFLATE_SOURCE_DIR;
const std::string kBinary = SPINFLATE_BINARY;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("spinflate_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct Result {
  int status;
  std::string out, err;
};

Result run(const std::string& args, const fs::path& dir) {
  const std::string out = (dir / "stdout.txt").string(), err = (dir / "stderr.txt").string();
  const std::string cmd = "cd '" + dir.string() + "' && '" + kBinary + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int rc = std::system(cmd.c_str());
  auto slurp = [](const std::string& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  };
  return {WEXITSTATUS(rc), slurp(out), slurp(err)};
}
}  // namespace

TEST(Cli, FreeTubeRunsEndToEnd) {
  const fs::path dir = temp_dir("ok");
  const auto r = run("run '" + kSource + "/scenarios/free_tube.yaml' -o tube.h5 --set tube.mesh.axial=20", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "tube.h5"));
  EXPECT_TRUE(fs::exists(dir / "tube.xmf"));
  EXPECT_TRUE(spinflate::testing::partial_files(dir).empty());
  EXPECT_NE(r.out.find("rigid-body modes: 6"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bending"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find("times longer than wide"), std::string::npos) << r.err;  // 2.9: no note
}

// Elements more than 8 times longer than wide get a note on stderr (docs/validation.md,
// "Elongated elements"): 12 rows of 0.25 m, 16 around of 19.6 mm, aspect 12.7.
TEST(Cli, ElongatedElementsAreNoted) {
  const fs::path dir = temp_dir("elongated");
  const auto r = run("run '" + kSource + "/scenarios/free_tube.yaml' -o tube.h5 --set tube.mesh.axial=12"
                     " --set tube.mesh.circumferential=16 --set output.xdmf=false", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("spinflate: note: the tube's elements are up to 12.7 times longer than wide"), std::string::npos)
      << r.err;
}

// `-o` never replaces the scenario itself (exit 2, naming output.file) or a symbolic link
// (exit 1, "will not write"); a NUL in output.file is an input error (issue #13).
TEST(Cli, OutputNeverReplacesTheScenarioOrALink) {
  const fs::path dir = temp_dir("outpath");
  fs::copy_file(kSource + "/scenarios/free_tube.yaml", dir / "s.yaml");
  const auto self = run("run s.yaml -o s.yaml --set tube.mesh.axial=10", dir);
  EXPECT_EQ(self.status, 2) << self.err;
  EXPECT_NE(self.err.find("output.file: the output would overwrite the scenario file"), std::string::npos) << self.err;
  std::ifstream kept(dir / "s.yaml");
  EXPECT_NE(std::string(std::istreambuf_iterator<char>(kept), {}).find("free_tube"), std::string::npos);
  std::ofstream(dir / "other.h5") << "not ours";
  fs::create_symlink(dir / "other.h5", dir / "link.h5");
  const auto link = run("run s.yaml -o link.h5 --set tube.mesh.axial=10", dir);
  EXPECT_EQ(link.status, 1) << link.err;
  EXPECT_NE(link.err.find("will not write"), std::string::npos) << link.err;
  EXPECT_TRUE(fs::is_symlink(dir / "link.h5"));
  EXPECT_TRUE(spinflate::testing::partial_files(dir).empty());
  const auto nul = run("run s.yaml --set 'output.file=\"x\\0y.h5\"' --set tube.mesh.axial=10", dir);
  EXPECT_EQ(nul.status, 2) << nul.err;
  EXPECT_NE(nul.err.find("NUL"), std::string::npos) << nul.err;
  EXPECT_FALSE(fs::exists(dir / "x"));
}

TEST(Cli, BadValueGivesOneLineErrorAndNoFile) {
  const fs::path dir = temp_dir("bad");
  const auto r = run("run '" + kSource + "/scenarios/free_tube.yaml' -o tube.h5 --set tube.thickness=-1", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("tube.thickness"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "tube.h5"));
  EXPECT_TRUE(spinflate::testing::partial_files(dir).empty());
}

// More modes than the model has (issue #13: Spectra's "nev must satisfy…" on the lone tube, 69 of
// 2000 modes and exit 0 on the structure): an input error before any solve, naming the key and
// what the model can give — the lone tube n − 7 (6 rigid modes and one Lanczos vector to
// spare), the structure n − m.
TEST(Cli, MoreModesThanTheModelHasIsAnInputError) {
  const fs::path dir = temp_dir("modes");
  const std::string tiny = " --set tube.mesh.axial=2 --set tube.mesh.circumferential=3 --set analyses.0.modes=75";
  const auto tube = run("run '" + kSource + "/scenarios/free_tube.yaml' -o t.h5" + tiny, dir);
  EXPECT_EQ(tube.status, 2) << tube.err;
  EXPECT_NE(tube.err.find("analyses[0].modes: 75 modes asked of a model with 81 coordinates: at most 74 modes"),
            std::string::npos) << tube.err;
  const auto coupled = run("run '" + kSource + "/scenarios/coupled_tube.yaml' -o c.h5" + tiny, dir);
  EXPECT_EQ(coupled.status, 2) << coupled.err;
  EXPECT_NE(coupled.err.find("105 coordinates, 35 constraints: at most 70 modes"), std::string::npos) << coupled.err;
  EXPECT_FALSE(fs::exists(dir / "t.h5"));
  EXPECT_FALSE(fs::exists(dir / "c.h5"));
  const auto fits = run("run '" + kSource + "/scenarios/free_tube.yaml' -o t.h5 --set tube.mesh.axial=2 "
                        "--set tube.mesh.circumferential=3 --set analyses.0.modes=74", dir);
  EXPECT_EQ(fits.status, 0) << fits.err;
}

TEST(Cli, MissingFileAndBadArguments) {
  const fs::path dir = temp_dir("missing");
  const auto r = run("run does_not_exist.yaml", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("does_not_exist.yaml"), std::string::npos) << r.err;
  EXPECT_EQ(run("frobnicate", dir).status, 2);
}

TEST(Cli, UnwritableOutputFailsCleanly) {
  const fs::path dir = temp_dir("unwritable");
  const auto r = run("run '" + kSource + "/scenarios/free_tube.yaml' -o no/such/dir/x.h5 --set tube.mesh.axial=4", dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no/such/dir/x.h5"), std::string::npos) << r.err;
}

TEST(Cli, PrintScenarioShowsOverrides) {
  const fs::path dir = temp_dir("print");
  const auto r = run("run '" + kSource + "/scenarios/free_tube.yaml' --print-scenario --set tube.mesh.axial=7", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("axial: 7"), std::string::npos) << r.out;
}

TEST(Cli, CoupledTubeRunsEndToEnd) {
  const fs::path dir = temp_dir("coupled");
  const auto r = run("run '" + kSource + "/scenarios/coupled_tube.yaml' -o c.h5 --set tube.mesh.axial=20", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "c.h5"));
  EXPECT_TRUE(fs::exists(dir / "c.xmf"));
  EXPECT_NE(r.out.find("2 rigid bodies"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rigid-body modes: 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("torsion_breathing"), std::string::npos) << r.out;
  // Labels and their energy shares are stored; the shapes carry the 24 body coordinates.
  const hid_t f = H5Fopen((dir / "c.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_GT(H5Lexists(f, "/modal/label_fraction", H5P_DEFAULT), 0);
  const hid_t d = H5Dopen2(f, "/modal/shape", H5P_DEFAULT);
  const hid_t sp = H5Dget_space(d);
  hsize_t dims[2];
  H5Sget_simple_extent_dims(sp, dims, nullptr);
  EXPECT_EQ(dims[1], 21u * 6u * 9u + 24u);
  H5Sclose(sp);
  H5Dclose(d);
  H5Fclose(f);
}

TEST(Cli, UnknownBodyInTubeEndsIsAnInputError) {
  const fs::path dir = temp_dir("badbody");
  const auto r = run("run '" + kSource + "/scenarios/coupled_tube.yaml' --set tube.ends.tip=moon", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("tube.ends.tip: no body of that name; got 'moon'"), std::string::npos) << r.err;
}

// The library path: what the run returns is what the table says (the shipped 60x6 scenario).
TEST(RunScenario, ShippedFreeTubeScenario) {
  const fs::path dir = temp_dir("lib");
  auto spec = spinflate::scenario::load_scenario_file(kSource + "/scenarios/free_tube.yaml");
  spinflate::study::RunOptions opt;
  opt.output_path = (dir / "free_tube.h5").string();
  std::ostringstream out, log;
  const auto s = spinflate::study::run_scenario(spec, opt, out, log);
  ASSERT_EQ(s.modal.frequency_hz.size(), 10);
  EXPECT_EQ(s.modal.rigid_frequency_hz.size(), 6);
  EXPECT_NEAR(s.modal.frequency_hz(0), 4.909, 0.005 * 4.909);  // seed Table 2
  EXPECT_NEAR(s.modal.frequency_hz(2), 13.337, 0.005 * 13.337);
  EXPECT_EQ(s.modal.label[0], "bending");
  EXPECT_EQ(s.modal.label[4], "shell_n2");
  EXPECT_EQ(s.modal.vis_displacement.cols(), 3 * 360 * 25);
}

// ---- type: sweep -------------------------------------------------------------------------------
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {
// The structure of scenarios/spin_sweep.yaml on a coarse mesh: 3 spins 0..4 rad/s, 4 modes (~2 s).
const std::string kCoarseSweep = " --set 'tube.mesh={axial: 10, circumferential: 6}' --set analyses.0.to=4"
                                 " --set analyses.0.points=3 --set analyses.0.modes=4";

std::string read_string_attr(hid_t f, const char* object, const char* name) {
  const hid_t a = H5Aopen_by_name(f, object, name, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return "<missing>";
  const hid_t type = H5Aget_type(a);
  char* text = nullptr;
  H5Aread(a, type, &text);
  std::string s = text != nullptr ? text : "";
  const hid_t space = H5Aget_space(a);
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, &text);
  H5Sclose(space);
  H5Tclose(type);
  H5Aclose(a);
  return s;
}

std::vector<double> read_vector(hid_t f, const char* name) {
  const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  if (d < 0) return {};
  const hid_t sp = H5Dget_space(d);
  std::vector<double> v(static_cast<size_t>(H5Sget_simple_extent_npoints(sp)));
  if (!v.empty()) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(sp);
  H5Dclose(d);
  return v;
}

// A lone tube (no bodies, no ends) with a spin sweep.
void write_lone_tube_sweep(const fs::path& file) {
  std::ofstream out(file);
  out << "scenario: lone_sweep\n"
         "tube:\n"
         "  length: 3.0\n"
         "  radius: 0.05\n"
         "  thickness: 1.0e-3\n"
         "  material: {youngs_modulus: 2.0e8, poisson_ratio: 0.3, density: 1600.0}\n"
         "  mesh: {axial: 10, circumferential: 6}\n"
         "analyses:\n"
         "  - type: sweep\n"
         "    parameter: spin\n"
         "    from: 0.0\n"
         "    to: 4.0\n"
         "    points: 3\n"
         "    modes: 4\n";
}

const std::string kTwoSweeps =
    " --set 'analyses=[{type: sweep, parameter: spin, from: 0, to: 4, points: 3, modes: 4},"
    " {type: sweep, parameter: pressure, from: 0, to: 1000, points: 3, modes: 4}]'";
}  // namespace

TEST(CliSweep, CoarseSpinSweepWritesSweepGroup) {
  const fs::path dir = temp_dir("sweep");
  const auto r = run("run '" + kSource + "/scenarios/spin_sweep.yaml' -o s.h5" + kCoarseSweep, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "s.h5"));
  EXPECT_TRUE(spinflate::testing::partial_files(dir).empty());
  EXPECT_FALSE(fs::exists(dir / "s.xmf"));  // the XDMF describes /modal mode shapes only
  EXPECT_NE(r.out.find("sweep: "), std::string::npos) << r.out;
  const bool critical_reported = r.out.find("no critical point") != std::string::npos ||
                                 r.out.find("critical (line") != std::string::npos;
  EXPECT_TRUE(critical_reported) << r.out;
  EXPECT_NE(r.out.find("events: "), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("sweep over spin, 3 points x 1 line(s), 4 tracked modes, linearization correct"), std::string::npos)
      << r.err;

  const hid_t f = H5Fopen((dir / "s.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_GT(H5Lexists(f, "/sweep", H5P_DEFAULT), 0);
  EXPECT_EQ(H5Lexists(f, "/modal", H5P_DEFAULT), 0);
  EXPECT_EQ(read_string_attr(f, "/sweep", "parameter"), "spin_rad_s");
  EXPECT_EQ(read_string_attr(f, "/sweep", "linearization"), "correct");
  // Every tolerance of the point solves is in the file (issue #14); 4 tracked modes compute
  // 4 + max(4, 2) = 8 roots per point.
  const std::string settings = read_string_attr(f, "/sweep", "solver_settings");
  EXPECT_NE(settings.find("statics: Newton tolerance 1e-09"), std::string::npos) << settings;
  EXPECT_NE(settings.find("eigen: krylov (shift-invert Arnoldi), roots 8, Arnoldi tolerance 1e-12"), std::string::npos)
      << settings;
  const std::vector<double> spin = read_vector(f, "/sweep/spin_rad_s");
  ASSERT_GE(spin.size(), 3u);  // the requested points, plus any refinement
  EXPECT_EQ(spin.front(), 0.0);
  EXPECT_EQ(spin.back(), 4.0);
  EXPECT_NE(std::find(spin.begin(), spin.end(), 2.0), spin.end());
  for (double p : read_vector(f, "/sweep/pressure_pa")) EXPECT_EQ(p, 2000.0);
  const std::vector<double> fhz = read_vector(f, "/sweep/frequency_hz");
  EXPECT_EQ(fhz.size(), 4 * spin.size());
  for (double x : fhz) EXPECT_TRUE(std::isfinite(x));
  EXPECT_GT(H5Lexists(f, "/sweep/node_displacement", H5P_DEFAULT), 0);
  EXPECT_GT(H5Lexists(f, "/sweep/events/kind", H5P_DEFAULT), 0);
  EXPECT_GT(H5Lexists(f, "/sweep/critical/kind", H5P_DEFAULT), 0);
  H5Fclose(f);
}

TEST(CliSweep, SeedLinearizationBySetIsStored) {
  const fs::path dir = temp_dir("sweep_seed");
  const auto r = run("run '" + kSource + "/scenarios/spin_sweep.yaml' -o seed.h5" + kCoarseSweep +
                         " --set analyses.0.points=2 --set analyses.0.linearization=seed",
                     dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const hid_t f = H5Fopen((dir / "seed.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(read_string_attr(f, "/sweep", "linearization"), "seed");
  EXPECT_NE(read_string_attr(f, "/", "scenario_yaml").find("linearization: seed"), std::string::npos);
  H5Fclose(f);
}

TEST(CliSweep, SweepOnALoneTubeFailsWithOneLine) {
  const fs::path dir = temp_dir("sweep_lone");
  write_lone_tube_sweep(dir / "lone.yaml");
  const auto r = run("run lone.yaml -o l.h5", dir);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("lone.yaml: analyses[0]: a sweep needs an equilibrium under spin or pressure, which a lone free tube has not"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(fs::exists(dir / "l.h5"));
  EXPECT_TRUE(spinflate::testing::partial_files(dir).empty());
}

TEST(CliSweep, SweepOnALoneTubeIsAnInputError) {
  const fs::path dir = temp_dir("sweep_lone2");
  write_lone_tube_sweep(dir / "lone.yaml");
  EXPECT_EQ(run("run lone.yaml -o l.h5", dir).status, 2);
  EXPECT_EQ(run("run '" + kSource + "/scenarios/spin_sweep.yaml' -o two.h5" + kTwoSweeps, dir).status, 2);
}

TEST(CliSweep, TwoSweepsFailWithClearMessage) {
  const fs::path dir = temp_dir("sweep_two");
  const auto r = run("run '" + kSource + "/scenarios/spin_sweep.yaml' -o two.h5" + kTwoSweeps, dir);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("spin_sweep.yaml: analyses: more than one analysis of one type; allowed: at most one `type: modal` and one `type: sweep`"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "two.h5"));
}

TEST(CliSweep, BadIndexInSetIsAnInputError) {
  const fs::path dir = temp_dir("sweep_index");
  const auto r = run("run '" + kSource + "/scenarios/spin_sweep.yaml' --print-scenario --set analyses.3.modes=4", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--set analyses.3.modes=4: analyses.3.modes: 'analyses' is a list of 1 items; '3' is not an index"),
            std::string::npos)
      << r.err;
}

// The library path: the summary carries the sweep as written to /sweep.
TEST(RunScenario, CoarseSweepSummary) {
  const fs::path dir = temp_dir("lib_sweep");
  auto spec = spinflate::scenario::load_scenario_file(
      kSource + "/scenarios/spin_sweep.yaml",
      {"tube.mesh={axial: 10, circumferential: 6}", "analyses.0.to=4", "analyses.0.points=3", "analyses.0.modes=4"});
  spinflate::study::RunOptions opt;
  opt.output_path = (dir / "s.h5").string();
  std::ostringstream out, log;
  const auto s = spinflate::study::run_scenario(spec, opt, out, log);
  EXPECT_FALSE(s.has_modal);
  ASSERT_TRUE(s.sweep.has_value());
  const auto& w = *s.sweep;
  EXPECT_EQ(w.parameter, "spin_rad_s");
  EXPECT_EQ(w.lines, 1);
  EXPECT_EQ(w.modes, 4);
  EXPECT_EQ(w.frequency_hz.cols(), 4);
  EXPECT_EQ(w.frequency_hz.rows(), w.spin_rad_s.size());
  EXPECT_EQ(w.label.size(), 4u);
  EXPECT_EQ(w.line_message, std::vector<std::string>{""});  // the line is complete
  EXPECT_EQ(w.spin_rad_s(0), 0.0);
  EXPECT_EQ(w.spin_rad_s(w.spin_rad_s.size() - 1), 4.0);
  EXPECT_TRUE((w.frequency_hz.array() > 0.0).all()) << w.frequency_hz;  // no real root at 2000 Pa, 0..4 rad/s
  EXPECT_TRUE((w.mac.array() > 0.5).all()) << w.mac;
  EXPECT_EQ(w.node_displacement.rows(), 4 * w.spin_rad_s.size());
  EXPECT_EQ(w.node_displacement.cols(), 3 * 11 * 6);
  EXPECT_TRUE(fs::exists(dir / "s.h5"));
}

// A scenario whose memory estimate exceeds what the machine (here: SPINFLATE_MEMORY_BYTES) has is
// refused at load time, one line with the estimate, exit 2, nothing written (issue #13: meshes
// and solvers the machine cannot hold ran into std::bad_alloc or the OOM killer).
TEST(Cli, ScenarioLargerThanTheMemoryIsRefusedWithTheEstimate) {
  const fs::path dir = fs::temp_directory_path() / "spinflate_cli_memory";
  fs::remove_all(dir);
  fs::create_directories(dir);
  ::setenv("SPINFLATE_MEMORY_BYTES", "1e6", 1);
  const auto r = run("run '" + kSource + "/scenarios/free_tube.yaml' -o m.h5", dir);
  ::unsetenv("SPINFLATE_MEMORY_BYTES");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("the scenario needs about "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("SPINFLATE_MEMORY_BYTES allows 0.0 GB"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "m.h5"));
  fs::remove_all(dir);
}

// Every result file says which build made it and when (issue #14, provenance): the source
// revision (the checkout's HEAD when built from one), build type and flags, library versions,
// start and end times in ISO 8601 UTC, start no later than end.
TEST(Cli, ResultFilesRecordTheirProvenance) {
  const fs::path dir = temp_dir("provenance");
  const auto r = run("run '" + kSource + "/scenarios/free_tube.yaml' -o p.h5 --set tube.mesh.axial=10", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const hid_t f = H5Fopen((dir / "p.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const std::string revision = read_string_attr(f, "/", "git_revision");
  const std::string build = read_string_attr(f, "/", "build");
  const std::string deps = read_string_attr(f, "/", "dependencies");
  const std::string started = read_string_attr(f, "/", "started_utc");
  const std::string finished = read_string_attr(f, "/", "finished_utc");
  const std::string settings = read_string_attr(f, "/modal", "solver_settings");
  H5Fclose(f);
  EXPECT_NE(settings.find("krylov (shift-invert Lanczos): modes 10, Lanczos tolerance 1e-10"), std::string::npos)
      << settings;
  if (fs::exists(fs::path(kSource) / ".git")) {
    const size_t hex = revision.find_first_not_of("0123456789abcdef");  // 40 hex digits, maybe a note after
    EXPECT_TRUE(hex == std::string::npos ? revision.size() == 40 : hex == 40) << revision;
    std::string head(64, '\0');
    if (std::FILE* p = ::popen(("git -C '" + kSource + "' rev-parse HEAD 2>/dev/null").c_str(), "r")) {
      head.resize(std::fread(head.data(), 1, head.size(), p));
      ::pclose(p);
    }
    EXPECT_EQ(revision.substr(0, 40), head.substr(0, 40)) << "built from another commit than the checkout's HEAD?";
  } else {
    EXPECT_EQ(revision.rfind("unknown", 0), 0u) << revision;
  }
  EXPECT_NE(build.find("; "), std::string::npos) << build;
  for (const char* lib : {"Eigen 3.", "SUNDIALS ", "KLU ", "HDF5 1.", "yaml-cpp ", "Spectra "})
    EXPECT_NE(deps.find(lib), std::string::npos) << lib << " in " << deps;
  auto iso = [](const std::string& t) {
    return t.size() == 20 && t[4] == '-' && t[7] == '-' && t[10] == 'T' && t[13] == ':' && t[16] == ':' && t[19] == 'Z';
  };
  EXPECT_TRUE(iso(started)) << started;
  EXPECT_TRUE(iso(finished)) << finished;
  EXPECT_LE(started, finished);  // same format: text order is time order
  fs::remove_all(dir);
}
