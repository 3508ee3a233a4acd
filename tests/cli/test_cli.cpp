// End-to-end: scenario file → run → HDF5 on disk, through the library entry point; and the
// command-line contract (exit codes, one-line errors, no partial files) through the binary.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <hdf5.h>

#include "core/scenario/scenario_loader.hpp"
#include "tools/spinflate/run_scenario.hpp"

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
  EXPECT_FALSE(fs::exists(dir / "tube.h5.partial"));
  EXPECT_NE(r.out.find("rigid-body modes: 6"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bending"), std::string::npos) << r.out;
}

TEST(Cli, BadValueGivesOneLineErrorAndNoFile) {
  const fs::path dir = temp_dir("bad");
  const auto r = run("run '" + kSource + "/scenarios/free_tube.yaml' -o tube.h5 --set tube.thickness=-1", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("tube.thickness"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(dir / "tube.h5"));
  EXPECT_FALSE(fs::exists(dir / "tube.h5.partial"));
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
  spinflate::app::RunOptions opt;
  opt.output_path = (dir / "free_tube.h5").string();
  std::ostringstream out, log;
  const auto s = spinflate::app::run_scenario(spec, opt, out, log);
  ASSERT_EQ(s.modal.frequency_hz.size(), 10);
  EXPECT_EQ(s.modal.rigid_frequency_hz.size(), 6);
  EXPECT_NEAR(s.modal.frequency_hz(0), 4.909, 0.005 * 4.909);  // seed Table 2
  EXPECT_NEAR(s.modal.frequency_hz(2), 13.337, 0.005 * 13.337);
  EXPECT_EQ(s.modal.label[0], "bending");
  EXPECT_EQ(s.modal.label[4], "shell_n2");
  EXPECT_EQ(s.modal.vis_displacement.cols(), 3 * 360 * 25);
}
