// /sweep of the result file (docs/output_format.md): a small hand-made SweepData (2 lines,
// 3 tracked modes, 5 points, events, critical points, node shapes) written with
// write_results_h5, read back with the plain HDF5 C API (independent of the writer's wrappers)
// and compared element by element; check_consistent's refusals; /modal beside /sweep; a sweep
// without events or critical points.
#include "support/h5_read.hpp"
#include "support/run_info.hpp"
#include "core/output/h5_writer.hpp"
#include "core/output/sweep_writer.hpp"
#include "core/output/xdmf_writer.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace spinflate::output {
namespace {

namespace fs = std::filesystem;
using spinflate::testing::dims_of;
using spinflate::testing::Doubles;
using spinflate::testing::Ints;
using spinflate::testing::read_doubles;
using spinflate::testing::read_ints;
using spinflate::testing::read_strings;
using spinflate::testing::Strings;

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "text does not contain '" << part << "':\n" << text;
}

// A fresh, empty directory per test, removed afterwards.
class SweepOutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("spinflate_test_sweep_output_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

 public:
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    return names;
  }

 protected:
  fs::path dir_;
};

// Two rings of two nodes (4 nodes), one shell element; no viewing surface.
MeshData synthetic_mesh() {
  MeshData m;
  m.nodes.resize(4, 3);
  for (int i = 0; i < 4; ++i)
    for (int c = 0; c < 3; ++c) m.nodes(i, c) = 10.0 * i + c + 0.5;
  m.quads.resize(1, 4);
  m.quads << 0, 1, 3, 2;
  m.circumferential = 2;
  return m;
}

constexpr int kPoints = 5, kModes = 3, kNodes = 4;

// Line 0: spin 0, 1, 2 rad/s at 2000 Pa (complete); line 1: spin 0, 1 at 5000 Pa (stopped early).
// Every value differs, so a transposed or shifted array is caught.
SweepData synthetic_sweep() {
  SweepData s;
  s.parameter = "spin_rad_s";
  s.linearization = "seed";
  s.lines = 2;
  s.modes = kModes;
  s.spin_rad_s.resize(kPoints);
  s.spin_rad_s << 0.0, 1.0, 2.0, 0.0, 1.0;
  s.pressure_pa.resize(kPoints);
  s.pressure_pa << 2000.0, 2000.0, 2000.0, 5000.0, 5000.0;
  s.line.resize(kPoints);
  s.line << 0, 0, 0, 1, 1;
  s.frequency_hz.resize(kPoints, kModes);
  s.real_part.resize(kPoints, kModes);
  s.mac.resize(kPoints, kModes);
  for (int p = 0; p < kPoints; ++p)
    for (int j = 0; j < kModes; ++j) {
      s.frequency_hz(p, j) = 10.0 * p + j + 0.5;
      s.real_part(p, j) = -1e-3 * (p + 1) * (j + 1);
      s.mac(p, j) = 1.0 - 0.01 * (kModes * p + j);
    }
  s.frequency_hz(2, 0) = -0.75;  // a real root, stored as −|r|/2π
  s.real_part(2, 0) = 4.71;
  const std::vector<std::string> names = {"in_plane_bending", "out_of_plane_bending", "torsion_breathing"};
  s.label = names;
  for (int p = 0; p < kPoints; ++p)
    for (int j = 0; j < kModes; ++j) s.point_label.push_back(names[static_cast<size_t>(j)] + "@" + std::to_string(p));
  s.newton_iterations.resize(kPoints);
  s.newton_iterations << 0, 4, 5, 3, 6;
  s.residual.resize(kPoints);
  s.residual << 0.0, 1e-12, 2e-12, 3e-11, 4e-10;
  s.node_displacement.resize(kPoints * kModes, 3 * kNodes);
  for (int r = 0; r < kPoints * kModes; ++r)
    for (int c = 0; c < 3 * kNodes; ++c) s.node_displacement(r, c) = 100.0 * r + c;
  s.line_message = {"", "point 3: no static equilibrium"};
  s.events.push_back({"crossing", 0, 2, 0, 0.4, 3.25, 0.0});
  s.events.push_back({"veering", 1, 2, 1, 0.6, 12.5, 0.125});
  s.events.push_back({"switch", 0, 1, 0, 1.5, 7.0, 0.0});
  s.critical.push_back({"divergence", "in_plane_bending", "divergence of tracked mode 1 (in_plane_bending) at 1.9 rad/s",
                        0, 0, 1.9, 1.9, 2000.0, 1.9e-3});
  s.critical.push_back({"flutter", "torsion_breathing", "flutter of tracked mode 3 (torsion_breathing) at 0.7 rad/s", 2, 1,
                        0.7, 0.7, 5000.0, 7e-4});
  return s;
}

ModalData synthetic_modes() {
  ModalData d;
  d.frequency_hz.resize(2);
  d.frequency_hz << 4.9, 13.3;
  d.eigenvalue.resize(2, 2);
  d.eigenvalue << -0.01, 30.8, -0.02, 83.6;
  d.label = {"in_plane_bending", "torsion_breathing"};
  d.shape = Eigen::MatrixXd::Constant(2, 9 * kNodes, 0.25);
  d.rigid_frequency_hz.resize(0);
  d.rigid_shape.resize(0, 9 * kNodes);
  d.solver = "krylov";
  return d;
}

RunInfo synthetic_run() {
  return spinflate::testing::test_run_info("scenario: sweep_unit\n", "spinflate run sweep_unit.yaml");
}

std::string read_string_attribute(hid_t file, const std::string& object, const std::string& name) {
  const hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(a, 0) << object << "@" << name;
  if (a < 0) return "";
  const hid_t type = H5Aget_type(a);
  EXPECT_TRUE(H5Tis_variable_str(type) > 0) << object << "@" << name;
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

int read_int_attribute(hid_t file, const std::string& object, const std::string& name) {
  const hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(a, 0) << object << "@" << name;
  if (a < 0) return -1;
  const hid_t type = H5Aget_type(a);
  EXPECT_EQ(H5Tget_class(type), H5T_INTEGER) << object << "@" << name;
  H5Tclose(type);
  int v = -1;
  EXPECT_GE(H5Aread(a, H5T_NATIVE_INT, &v), 0);
  H5Aclose(a);
  return v;
}

bool exists(hid_t file, const std::string& name) { return H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0; }
bool attribute_exists(hid_t file, const std::string& object, const std::string& name) {
  return H5Aexists_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

// Element (r, c) of a row-major [rows, cols] array equals m(r, c).
void expect_matrix(const Doubles& a, const Eigen::MatrixXd& m, const std::string& name) {
  ASSERT_EQ(a.dims, (std::vector<hsize_t>{static_cast<hsize_t>(m.rows()), static_cast<hsize_t>(m.cols())})) << name;
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      EXPECT_EQ(a.values[static_cast<std::size_t>(r * m.cols() + c)], m(r, c)) << name << "(" << r << ", " << c << ")";
}

std::vector<double> std_vector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }
std::vector<int> std_vector(const Eigen::VectorXi& v) { return {v.data(), v.data() + v.size()}; }

// ---- the written file ------------------------------------------------------------------------
class H5Sweep : public SweepOutputTest {
 protected:
  void SetUp() override {
    SweepOutputTest::SetUp();
    write_results_h5(path("sweep.h5"), synthetic_run(), mesh_, nullptr, &sweep_);
    file_ = H5Fopen(path("sweep.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file_, 0);
  }
  void TearDown() override {
    if (file_ >= 0) H5Fclose(file_);
    SweepOutputTest::TearDown();
  }
  MeshData mesh_ = synthetic_mesh();
  SweepData sweep_ = synthetic_sweep();
  hid_t file_ = -1;
};

TEST_F(H5Sweep, OnlyTheFinalFileRemains) { EXPECT_EQ(files(), std::vector<std::string>{"sweep.h5"}); }

TEST_F(H5Sweep, RootMeshAndNoModal) {
  EXPECT_EQ(read_string_attribute(file_, "/", "scenario_yaml"), "scenario: sweep_unit\n");
  EXPECT_EQ(read_string_attribute(file_, "/", "version"), "0.1.0-test");
  EXPECT_EQ(read_string_attribute(file_, "/", "command"), "spinflate run sweep_unit.yaml");
  EXPECT_TRUE(exists(file_, "/mesh/nodes"));
  EXPECT_EQ(read_int_attribute(file_, "/mesh", "circumferential"), 2);
  EXPECT_FALSE(exists(file_, "/modal"));
}

TEST_F(H5Sweep, GroupAttributes) {
  EXPECT_EQ(read_string_attribute(file_, "/sweep", "parameter"), "spin_rad_s");
  EXPECT_EQ(read_string_attribute(file_, "/sweep", "linearization"), "seed");
  EXPECT_EQ(read_int_attribute(file_, "/sweep", "lines"), 2);
  EXPECT_EQ(read_int_attribute(file_, "/sweep", "modes"), 3);
}

TEST_F(H5Sweep, PerPointVectors) {
  const Doubles w = read_doubles(file_, "/sweep/spin_rad_s");
  EXPECT_EQ(w.dims, std::vector<hsize_t>{kPoints});
  EXPECT_EQ(w.values, std_vector(sweep_.spin_rad_s));
  const Doubles p = read_doubles(file_, "/sweep/pressure_pa");
  EXPECT_EQ(p.dims, std::vector<hsize_t>{kPoints});
  EXPECT_EQ(p.values, std_vector(sweep_.pressure_pa));
  const Ints line = read_ints(file_, "/sweep/line");
  EXPECT_EQ(line.dims, std::vector<hsize_t>{kPoints});
  EXPECT_EQ(line.values, (std::vector<int>{0, 0, 0, 1, 1}));
  const Ints it = read_ints(file_, "/sweep/newton_iterations");
  EXPECT_EQ(it.dims, std::vector<hsize_t>{kPoints});
  EXPECT_EQ(it.values, std_vector(sweep_.newton_iterations));
  const Doubles res = read_doubles(file_, "/sweep/residual");
  EXPECT_EQ(res.dims, std::vector<hsize_t>{kPoints});
  EXPECT_EQ(res.values, std_vector(sweep_.residual));
}

TEST_F(H5Sweep, TrackedMatricesArePointsByModes) {
  expect_matrix(read_doubles(file_, "/sweep/frequency_hz"), sweep_.frequency_hz, "frequency_hz");
  expect_matrix(read_doubles(file_, "/sweep/real_part"), sweep_.real_part, "real_part");
  expect_matrix(read_doubles(file_, "/sweep/mac"), sweep_.mac, "mac");
  // The real root keeps its negative sign (never 0 Hz).
  EXPECT_EQ(read_doubles(file_, "/sweep/frequency_hz").values[2 * kModes + 0], -0.75);
}

TEST_F(H5Sweep, LabelsAndPointLabels) {
  const Strings label = read_strings(file_, "/sweep/label");
  EXPECT_EQ(label.dims, std::vector<hsize_t>{kModes});
  EXPECT_EQ(label.values, sweep_.label);
  const Strings pl = read_strings(file_, "/sweep/point_label");
  ASSERT_EQ(pl.dims, (std::vector<hsize_t>{kPoints, kModes}));  // 2-D strings
  EXPECT_EQ(pl.values, sweep_.point_label);                      // row-major: point p, mode j at p·modes + j
  EXPECT_EQ(pl.values[4 * kModes + 1], "out_of_plane_bending@4");
}

TEST_F(H5Sweep, NodeDisplacementIsPointsModesNodes3) {
  const Doubles v = read_doubles(file_, "/sweep/node_displacement", 4);  // single precision, as kept
  ASSERT_EQ(v.dims, (std::vector<hsize_t>{kPoints, kModes, kNodes, 3}));
  for (int p = 0; p < kPoints; ++p)
    for (int j = 0; j < kModes; ++j)
      for (int n = 0; n < kNodes; ++n)
        for (int c = 0; c < 3; ++c)
          EXPECT_EQ(v.values[static_cast<size_t>(((p * kModes + j) * kNodes + n) * 3 + c)],
                    static_cast<double>(static_cast<float>(sweep_.node_displacement(p * kModes + j, 3 * n + c))))
              << p << " " << j << " " << n << " " << c;
}

// /sweep/view holds each shape as a [nodes, 3] dataset of its own (what the sweep .xmf reads):
// the same f32 values as /sweep/node_displacement.
TEST_F(H5Sweep, ViewDatasetsRepeatTheShapes) {
  for (int p = 0; p < kPoints; ++p)
    for (int j = 0; j < kModes; ++j) {
      const std::string name = "/sweep/view/point_" + std::to_string(p) + "_mode_" + std::to_string(j + 1);
      const Doubles v = read_doubles(file_, name, 4);
      ASSERT_EQ(v.dims, (std::vector<hsize_t>{kNodes, 3})) << name;
      for (int c = 0; c < 3 * kNodes; ++c)
        EXPECT_EQ(v.values[static_cast<size_t>(c)],
                  static_cast<double>(static_cast<float>(sweep_.node_displacement(p * kModes + j, c))))
            << name << " " << c;
    }
  EXPECT_FALSE(exists(file_, "/sweep/view/point_" + std::to_string(kPoints) + "_mode_1"));
}

// The sweep .xmf: one grid per point (Time = its index), the coarse mesh, one vector per track
// from /sweep/view, and the point's numbers as field data.
TEST_F(H5Sweep, XdmfNamesOneDatasetPerShape) {
  write_sweep_xdmf(path("sweep_sweep.xmf"), "sweep.h5", mesh_, sweep_);
  std::ifstream in(path("sweep_sweep.xmf"));
  const std::string x((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(x.find("<Time Value=\"4\" />"), std::string::npos);
  EXPECT_EQ(x.find("<Time Value=\"5\" />"), std::string::npos);
  EXPECT_NE(x.find(">sweep.h5:/sweep/view/point_4_mode_3<"), std::string::npos);
  EXPECT_NE(x.find("<Attribute Name=\"mode_3\" AttributeType=\"Vector\" Center=\"Node\">"), std::string::npos);
  EXPECT_NE(x.find("<Attribute Name=\"spin_rad_s\" AttributeType=\"Scalar\" Center=\"Grid\">"), std::string::npos);
  EXPECT_EQ(x.find("HyperSlab"), std::string::npos);
  size_t refs = 0;
  for (size_t i = x.find("Format=\"HDF\">"); i != std::string::npos; i = x.find("Format=\"HDF\">", i + 1)) {
    const size_t at = i + 13;
    const std::string dataset = x.substr(at + 9, x.find('<', at) - at - 9);  // after "sweep.h5:"
    EXPECT_TRUE(exists(file_, dataset)) << dataset;
    ++refs;
  }
  EXPECT_EQ(refs, static_cast<size_t>(kPoints) * (2 + kModes));  // quads, nodes and the shapes
  SweepData none = sweep_;
  none.node_displacement.resize(0, 0);
  EXPECT_THROW(write_sweep_xdmf(path("x.xmf"), "sweep.h5", mesh_, none), std::invalid_argument);
}

TEST_F(H5Sweep, LineMessages) {
  const Strings m = read_strings(file_, "/sweep/line_message");
  EXPECT_EQ(m.dims, std::vector<hsize_t>{2});
  EXPECT_EQ(m.values, (std::vector<std::string>{"", "point 3: no static equilibrium"}));
}

TEST_F(H5Sweep, Events) {
  const Strings kind = read_strings(file_, "/sweep/events/kind");
  EXPECT_EQ(kind.dims, std::vector<hsize_t>{3});
  EXPECT_EQ(kind.values, (std::vector<std::string>{"crossing", "veering", "switch"}));
  EXPECT_EQ(read_ints(file_, "/sweep/events/mode_a").values, (std::vector<int>{0, 1, 0}));
  EXPECT_EQ(read_ints(file_, "/sweep/events/mode_b").values, (std::vector<int>{2, 2, 1}));
  EXPECT_EQ(read_ints(file_, "/sweep/events/line").values, (std::vector<int>{0, 1, 0}));
  EXPECT_EQ(read_doubles(file_, "/sweep/events/parameter").values, (std::vector<double>{0.4, 0.6, 1.5}));
  EXPECT_EQ(read_doubles(file_, "/sweep/events/frequency_hz").values, (std::vector<double>{3.25, 12.5, 7.0}));
  EXPECT_EQ(read_doubles(file_, "/sweep/events/gap_hz").values, (std::vector<double>{0.0, 0.125, 0.0}));
}

TEST_F(H5Sweep, CriticalPoints) {
  const Strings kind = read_strings(file_, "/sweep/critical/kind");
  EXPECT_EQ(kind.dims, std::vector<hsize_t>{2});
  EXPECT_EQ(kind.values, (std::vector<std::string>{"divergence", "flutter"}));
  EXPECT_EQ(read_strings(file_, "/sweep/critical/label").values,
            (std::vector<std::string>{"in_plane_bending", "torsion_breathing"}));
  EXPECT_EQ(read_ints(file_, "/sweep/critical/mode").values, (std::vector<int>{0, 2}));
  EXPECT_EQ(read_ints(file_, "/sweep/critical/line").values, (std::vector<int>{0, 1}));
  EXPECT_EQ(read_doubles(file_, "/sweep/critical/parameter").values, (std::vector<double>{1.9, 0.7}));
  EXPECT_EQ(read_doubles(file_, "/sweep/critical/spin_rad_s").values, (std::vector<double>{1.9, 0.7}));
  EXPECT_EQ(read_doubles(file_, "/sweep/critical/pressure_pa").values, (std::vector<double>{2000.0, 5000.0}));
  EXPECT_EQ(read_doubles(file_, "/sweep/critical/bracket").values, (std::vector<double>{1.9e-3, 7e-4}));
  EXPECT_EQ(read_string_attribute(file_, "/sweep/critical", "critical_1"), sweep_.critical[0].description);
  EXPECT_EQ(read_string_attribute(file_, "/sweep/critical", "critical_2"), sweep_.critical[1].description);
  EXPECT_FALSE(attribute_exists(file_, "/sweep/critical", "critical_0"));  // numbered from 1
  EXPECT_FALSE(attribute_exists(file_, "/sweep/critical", "critical_3"));
}

TEST_F(H5Sweep, UnitsOnEveryDataset) {
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"/sweep/spin_rad_s", "rad/s"},
      {"/sweep/pressure_pa", "Pa"},
      {"/sweep/line", "1"},
      {"/sweep/frequency_hz", "Hz"},
      {"/sweep/real_part", "1/s"},
      {"/sweep/mac", "1"},
      {"/sweep/label", "1"},
      {"/sweep/point_label", "1"},
      {"/sweep/newton_iterations", "1"},
      {"/sweep/residual", "1"},
      {"/sweep/node_displacement", "kg^-1/2 (mass-normalized)"},
      {"/sweep/line_message", "1"},
      {"/sweep/events/kind", "1"},
      {"/sweep/events/mode_a", "1"},
      {"/sweep/events/mode_b", "1"},
      {"/sweep/events/line", "1"},
      {"/sweep/events/parameter", "rad/s"},
      {"/sweep/events/frequency_hz", "Hz"},
      {"/sweep/events/gap_hz", "Hz"},
      {"/sweep/critical/kind", "1"},
      {"/sweep/critical/label", "1"},
      {"/sweep/critical/mode", "1"},
      {"/sweep/critical/line", "1"},
      {"/sweep/critical/parameter", "rad/s"},
      {"/sweep/critical/spin_rad_s", "rad/s"},
      {"/sweep/critical/pressure_pa", "Pa"},
      {"/sweep/critical/bracket", "rad/s"},
  };
  for (const auto& [dataset, units] : expected) EXPECT_EQ(read_string_attribute(file_, dataset, "units"), units) << dataset;
}

// The parameter's units follow the swept parameter.
TEST_F(SweepOutputTest, PressureSweepUnits) {
  SweepData s = synthetic_sweep();
  s.parameter = "pressure_pa";
  write_results_h5(path("p.h5"), synthetic_run(), synthetic_mesh(), nullptr, &s);
  const hid_t f = H5Fopen(path("p.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(read_string_attribute(f, "/sweep", "parameter"), "pressure_pa");
  EXPECT_EQ(read_string_attribute(f, "/sweep/events/parameter", "units"), "Pa");
  EXPECT_EQ(read_string_attribute(f, "/sweep/critical/parameter", "units"), "Pa");
  EXPECT_EQ(read_string_attribute(f, "/sweep/critical/bracket", "units"), "Pa");
  EXPECT_EQ(read_string_attribute(f, "/sweep/spin_rad_s", "units"), "rad/s");  // always rad/s
  H5Fclose(f);
}

TEST_F(SweepOutputTest, ModalAndSweepInOneFile) {
  const SweepData s = synthetic_sweep();
  const ModalData m = synthetic_modes();
  write_results_h5(path("both.h5"), synthetic_run(), synthetic_mesh(), &m, &s);
  const hid_t f = H5Fopen(path("both.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  EXPECT_EQ(read_doubles(f, "/modal/frequency_hz").values, (std::vector<double>{4.9, 13.3}));
  EXPECT_EQ(read_string_attribute(f, "/modal", "solver"), "krylov");
  expect_matrix(read_doubles(f, "/sweep/frequency_hz"), s.frequency_hz, "frequency_hz");
  EXPECT_EQ(read_int_attribute(f, "/sweep", "lines"), 2);
  H5Fclose(f);
  EXPECT_EQ(files(), std::vector<std::string>{"both.h5"});
}

TEST_F(SweepOutputTest, NoEventsNoCriticalNoShapes) {
  SweepData s = synthetic_sweep();
  s.events.clear();
  s.critical.clear();
  s.node_displacement.resize(0, 0);
  write_results_h5(path("quiet.h5"), synthetic_run(), synthetic_mesh(), nullptr, &s);
  const hid_t f = H5Fopen(path("quiet.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  // The groups and their datasets are there, each of length 0, so readers need no special case.
  for (const std::string name : {"kind", "mode_a", "mode_b", "line", "parameter", "frequency_hz", "gap_hz"}) {
    ASSERT_TRUE(exists(f, "/sweep/events/" + name)) << name;
    const hid_t d = H5Dopen2(f, ("/sweep/events/" + name).c_str(), H5P_DEFAULT);
    EXPECT_EQ(dims_of(d), std::vector<hsize_t>{0}) << name;
    H5Dclose(d);
  }
  for (const std::string name : {"kind", "label", "mode", "line", "parameter", "spin_rad_s", "pressure_pa", "bracket"}) {
    ASSERT_TRUE(exists(f, "/sweep/critical/" + name)) << name;
    const hid_t d = H5Dopen2(f, ("/sweep/critical/" + name).c_str(), H5P_DEFAULT);
    EXPECT_EQ(dims_of(d), std::vector<hsize_t>{0}) << name;
    H5Dclose(d);
  }
  EXPECT_TRUE(read_strings(f, "/sweep/events/kind").values.empty());
  EXPECT_FALSE(attribute_exists(f, "/sweep/critical", "critical_1"));
  EXPECT_FALSE(exists(f, "/sweep/node_displacement"));  // optional
  expect_matrix(read_doubles(f, "/sweep/frequency_hz"), s.frequency_hz, "frequency_hz");
  H5Fclose(f);
}

// ---- check_consistent ------------------------------------------------------------------------
// `s` is refused by write_results_h5 with std::invalid_argument containing `part`, before the
// disk is touched.
void expect_refused(const SweepOutputTest& t, const SweepData& s, const std::string& part) {
  try {
    write_results_h5(t.path("bad.h5"), synthetic_run(), synthetic_mesh(), nullptr, &s);
    ADD_FAILURE() << "no error for a sweep that should contain '" << part << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(Contains(e.what(), "sweep results: "));
    EXPECT_TRUE(Contains(e.what(), part));
  }
  EXPECT_TRUE(t.files().empty());
}

TEST_F(SweepOutputTest, ConsistentSweepPasses) {
  EXPECT_NO_THROW(check_consistent(synthetic_mesh(), synthetic_sweep()));
  SweepData s = synthetic_sweep();
  s.node_displacement.resize(0, 0);  // optional
  EXPECT_NO_THROW(check_consistent(synthetic_mesh(), s));
}

TEST_F(SweepOutputTest, MismatchedSizesRejected) {
  SweepData s = synthetic_sweep();
  s.parameter = "spin";
  expect_refused(*this, s, "parameter 'spin'");

  s = synthetic_sweep();
  s.pressure_pa.resize(4);
  expect_refused(*this, s, "pressure_pa / line sizes differ");
  s = synthetic_sweep();
  s.line.resize(6);
  expect_refused(*this, s, "pressure_pa / line sizes differ");

  s = synthetic_sweep();
  s.frequency_hz.conservativeResize(4, kModes);
  expect_refused(*this, s, "a [points, modes] array is 4 x 3, expected 5 x 3");
  s = synthetic_sweep();
  s.real_part.conservativeResize(kPoints, 2);
  expect_refused(*this, s, "is 5 x 2, expected 5 x 3");
  s = synthetic_sweep();
  s.mac = s.mac.transpose().eval();
  expect_refused(*this, s, "is 3 x 5, expected 5 x 3");

  s = synthetic_sweep();
  s.label.pop_back();
  expect_refused(*this, s, "2 labels for 3 modes");
  s = synthetic_sweep();
  s.point_label.pop_back();
  expect_refused(*this, s, "point_label size");
  s = synthetic_sweep();
  s.newton_iterations.resize(4);
  expect_refused(*this, s, "per-point statistics size");
  s = synthetic_sweep();
  s.residual.resize(6);
  expect_refused(*this, s, "per-point statistics size");
  s = synthetic_sweep();
  s.node_displacement.conservativeResize(kPoints * kModes, 3 * kNodes - 3);  // one node short
  expect_refused(*this, s, "node_displacement is 15 x 9");
  s = synthetic_sweep();
  s.node_displacement.conservativeResize(kPoints * kModes - 1, 3 * kNodes);
  expect_refused(*this, s, "node_displacement is 14 x 12");
  s = synthetic_sweep();
  s.line_message.pop_back();
  expect_refused(*this, s, "line_message size");
}

TEST_F(SweepOutputTest, NonFiniteValuesRejected) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  SweepData s = synthetic_sweep();
  s.frequency_hz(3, 1) = nan;
  expect_refused(*this, s, "non-finite values");
  s = synthetic_sweep();
  s.real_part(0, 2) = inf;
  expect_refused(*this, s, "non-finite values");
  s = synthetic_sweep();
  s.mac(4, 0) = nan;
  expect_refused(*this, s, "non-finite values");
}

}  // namespace
}  // namespace spinflate::output
