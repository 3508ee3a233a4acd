// HDF5 and XDMF writers: write small synthetic results, read them back with the plain HDF5
// C API (independent of the writer's wrappers) and compare element by element.
#include "support/h5_read.hpp"
#include "support/run_info.hpp"
#include "core/output/atomic_file.hpp"
#include "core/output/h5_file.hpp"
#include "core/output/h5_writer.hpp"
#include "core/output/xdmf_writer.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace spinflate::output {
namespace {

namespace fs = std::filesystem;

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "text does not contain '" << part << "':\n" << text;
}

// A fresh, empty directory per test, removed afterwards.
class OutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("spinflate_test_output_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    return names;
  }
  fs::path dir_;
};

// Two rings of two nodes (4 nodes, deliberately non-square matrices everywhere), one shell
// element, 2 elastic modes with 2 extra non-node coordinates, 1 rigid mode, 5 vis points.
MeshData synthetic_mesh() {
  MeshData m;
  m.nodes.resize(4, 3);
  for (int i = 0; i < 4; ++i)
    for (int c = 0; c < 3; ++c) m.nodes(i, c) = 10.0 * i + c + 0.5;
  m.quads.resize(1, 4);
  m.quads << 0, 1, 3, 2;
  m.vis_points.resize(5, 3);
  for (int i = 0; i < 5; ++i)
    for (int c = 0; c < 3; ++c) m.vis_points(i, c) = -1.0 * i + 0.1 * c;
  m.vis_quads.resize(2, 4);
  m.vis_quads << 0, 1, 2, 3, 1, 2, 3, 4;
  return m;
}

ModalData synthetic_modes() {
  ModalData d;
  d.frequency_hz.resize(2);
  d.frequency_hz << 4.9, 13.3;
  d.eigenvalue.resize(2, 2);
  d.eigenvalue << -0.01, 30.8, -0.02, 83.6;
  d.label = {"in_plane_bending", "torsion_breathing"};
  d.shape.resize(2, 9 * 4 + 2);
  for (int r = 0; r < d.shape.rows(); ++r)
    for (int c = 0; c < d.shape.cols(); ++c) d.shape(r, c) = 100.0 * r + c;
  d.vis_displacement.resize(2, 15);
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 15; ++c) d.vis_displacement(r, c) = 1000.0 * r + 0.25 * c;
  d.rigid_frequency_hz.resize(1);
  d.rigid_frequency_hz << 1e-6;
  d.rigid_shape = Eigen::MatrixXd::Constant(1, d.shape.cols(), 0.5);
  d.solver = "dense";
  return d;
}

RunInfo synthetic_run() {
  return spinflate::testing::test_run_info("scenario: unit\n# comment\n", "spinflate run unit.yaml");
}

// ---- plain C API readers (tests/support/h5_read.hpp) --------------------------------------
using Array = spinflate::testing::Doubles;
using spinflate::testing::read_doubles;

std::vector<int> read_ints(hid_t file, const std::string& name, std::vector<hsize_t>* dims) {
  const auto a = spinflate::testing::read_ints(file, name);
  *dims = a.dims;
  return a.values;
}

std::string read_string_attribute(hid_t file, const std::string& object, const std::string& name) {
  const hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(a, 0) << object << "@" << name;
  if (a < 0) return "";
  const hid_t type = H5Aget_type(a);
  EXPECT_TRUE(H5Tis_variable_str(type) > 0);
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

std::vector<std::string> read_strings(hid_t file, const std::string& name) {
  return spinflate::testing::read_strings(file, name).values;
}

// Element (r, c) of a row-major [rows, cols] array equals m(r, c).
void expect_matrix(const Array& a, const Eigen::MatrixXd& m, const std::string& name) {
  ASSERT_EQ(a.dims.size(), 2u) << name;
  ASSERT_EQ(a.dims[0], static_cast<hsize_t>(m.rows())) << name;
  ASSERT_EQ(a.dims[1], static_cast<hsize_t>(m.cols())) << name;
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      EXPECT_EQ(a.values[static_cast<std::size_t>(r * m.cols() + c)], m(r, c)) << name << "(" << r << ", " << c << ")";
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// ---- HDF5 ----------------------------------------------------------------------------------
class H5Output : public OutputTest {
 protected:
  void SetUp() override {
    OutputTest::SetUp();
    write_modal_h5(path("run.h5"), synthetic_run(), mesh_, modes_);
    file_ = H5Fopen(path("run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file_, 0);
  }
  void TearDown() override {
    if (file_ >= 0) H5Fclose(file_);
    OutputTest::TearDown();
  }
  MeshData mesh_ = synthetic_mesh();
  ModalData modes_ = synthetic_modes();
  hid_t file_ = -1;
};

TEST_F(H5Output, NoPartialFileRemains) {
  EXPECT_EQ(files(), std::vector<std::string>{"run.h5"});
}

TEST_F(H5Output, RootAttributes) {
  EXPECT_EQ(read_string_attribute(file_, "/", "scenario_yaml"), "scenario: unit\n# comment\n");
  EXPECT_EQ(read_string_attribute(file_, "/", "version"), "0.1.0-test");
  EXPECT_EQ(read_string_attribute(file_, "/", "command"), "spinflate run unit.yaml");
  EXPECT_EQ(read_string_attribute(file_, "/modal", "solver"), "dense");
}

TEST_F(H5Output, MeshValues) {
  expect_matrix(read_doubles(file_, "/mesh/nodes"), mesh_.nodes, "nodes");
  expect_matrix(read_doubles(file_, "/mesh/vis_points"), mesh_.vis_points, "vis_points");
  std::vector<hsize_t> dims;
  const std::vector<int> quads = read_ints(file_, "/mesh/vis_quads", &dims);
  ASSERT_EQ(dims, (std::vector<hsize_t>{2, 4}));
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(quads[static_cast<std::size_t>(4 * r + c)], mesh_.vis_quads(r, c));
  EXPECT_EQ(read_ints(file_, "/mesh/quads", &dims), (std::vector<int>{0, 1, 3, 2}));
}

TEST_F(H5Output, ModalValues) {
  const Array f = read_doubles(file_, "/modal/frequency_hz");
  ASSERT_EQ(f.dims, std::vector<hsize_t>{2});
  EXPECT_EQ(f.values, (std::vector<double>{4.9, 13.3}));
  expect_matrix(read_doubles(file_, "/modal/eigenvalue"), modes_.eigenvalue, "eigenvalue");
  expect_matrix(read_doubles(file_, "/modal/shape"), modes_.shape, "shape");
  expect_matrix(read_doubles(file_, "/modal/rigid_shape"), modes_.rigid_shape, "rigid_shape");
  EXPECT_EQ(read_doubles(file_, "/modal/rigid_frequency_hz").values, std::vector<double>{1e-6});
  EXPECT_EQ(read_strings(file_, "/modal/label"), modes_.label);
}

TEST_F(H5Output, VisDisplacementIsModesByPointsBy3) {
  const Array v = read_doubles(file_, "/modal/vis_displacement");
  ASSERT_EQ(v.dims, (std::vector<hsize_t>{2, 5, 3}));
  for (int k = 0; k < 2; ++k)
    for (int p = 0; p < 5; ++p)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(v.values[static_cast<std::size_t>((k * 5 + p) * 3 + c)], modes_.vis_displacement(k, 3 * p + c));
}

TEST_F(H5Output, NodeDisplacementIsPositionPartOfShape) {
  const Array v = read_doubles(file_, "/modal/node_displacement");
  ASSERT_EQ(v.dims, (std::vector<hsize_t>{2, 4, 3}));
  for (int k = 0; k < 2; ++k)
    for (int n = 0; n < 4; ++n)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(v.values[static_cast<std::size_t>((k * 4 + n) * 3 + c)], modes_.shape(k, 9 * n + c));
}

TEST_F(H5Output, UnitsOnEveryDataset) {
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"/mesh/nodes", "m"},
      {"/mesh/quads", "1"},
      {"/mesh/vis_points", "m"},
      {"/mesh/vis_quads", "1"},
      {"/modal/frequency_hz", "Hz"},
      {"/modal/eigenvalue", "1/s"},
      {"/modal/label", "1"},
      {"/modal/shape", "kg^-1/2 (mass-normalized)"},
      {"/modal/vis_displacement", "kg^-1/2 (mass-normalized)"},
      {"/modal/node_displacement", "kg^-1/2 (mass-normalized)"},
      {"/modal/rigid_frequency_hz", "Hz"},
      {"/modal/rigid_shape", "kg^-1/2 (mass-normalized)"},
  };
  for (const auto& [dataset, units] : expected) {
    EXPECT_EQ(read_string_attribute(file_, dataset, "units"), units) << dataset;
  }
}

TEST_F(OutputTest, NoVisDataMeansNoVisDatasets) {
  MeshData mesh = synthetic_mesh();
  ModalData modes = synthetic_modes();
  mesh.vis_points.resize(0, 3);
  mesh.vis_quads.resize(0, 4);
  modes.vis_displacement.resize(0, 0);
  modes.label.clear();  // empty labels are written as empty strings
  write_modal_h5(path("plain.h5"), synthetic_run(), mesh, modes);
  const hid_t file = H5Fopen(path("plain.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(H5Lexists(file, "/mesh/vis_points", H5P_DEFAULT), 0);
  EXPECT_EQ(H5Lexists(file, "/modal/vis_displacement", H5P_DEFAULT), 0);
  EXPECT_EQ(read_strings(file, "/modal/label"), (std::vector<std::string>{"", ""}));
  H5Fclose(file);
}

TEST_F(OutputTest, MissingDirectoryThrowsAndLeavesNothing) {
  const std::string target = path("no_such_dir/run.h5");
  try {
    write_modal_h5(target, synthetic_run(), synthetic_mesh(), synthetic_modes());
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), target));
    EXPECT_TRUE(Contains(e.what(), "does not exist"));
  }
  EXPECT_TRUE(files().empty());
}

TEST_F(OutputTest, FailedRenameRemovesPartial) {
  fs::create_directories(path("run.h5/occupied"));  // a non-empty directory where the file should go
  EXPECT_THROW(write_modal_h5(path("run.h5"), synthetic_run(), synthetic_mesh(), synthetic_modes()),
               std::runtime_error);
  EXPECT_EQ(files(), std::vector<std::string>{"run.h5"});
  EXPECT_TRUE(fs::is_directory(path("run.h5")));
}

TEST_F(OutputTest, InconsistentSizesRejectedBeforeWriting) {
  ModalData modes = synthetic_modes();
  modes.eigenvalue.resize(3, 2);
  EXPECT_THROW(write_modal_h5(path("bad.h5"), synthetic_run(), synthetic_mesh(), modes), std::invalid_argument);
  ModalData short_shape = synthetic_modes();
  short_shape.shape.resize(2, 10);
  EXPECT_THROW(write_modal_h5(path("bad.h5"), synthetic_run(), synthetic_mesh(), short_shape), std::invalid_argument);
  EXPECT_TRUE(files().empty());
}

TEST(H5File, FailureNamesFunctionAndPath) {
  try {
    h5::File::create("/nonexistent_spinflate_dir/x.h5");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), "H5Fcreate failed for '/nonexistent_spinflate_dir/x.h5'"));
  }
}

// ---- checksums ----------------------------------------------------------------------------
// The chunk shapes follow the rule stated in h5_file.hpp: 2^20 bytes per chunk, the trailing
// dimensions whole while they fit.
TEST(H5File, ChecksumChunksAreAboutOneMebibyteWithWholeTrailingDimensions) {
  using D = std::vector<hsize_t>;
  EXPECT_EQ(h5::checksum_chunk({10, 3}, 8), (D{10, 3}));            // small: one chunk
  EXPECT_EQ(h5::checksum_chunk({1000000}, 8), (D{131072}));         // 2^20 / 8
  EXPECT_EQ(h5::checksum_chunk({300, 1000}, 8), (D{131, 1000}));    // floor(2^20 / 8000) rows
  EXPECT_EQ(h5::checksum_chunk({2, 200000}, 8), (D{1, 131072}));    // a row over 1 MiB is split
  EXPECT_EQ(h5::checksum_chunk({7, 0}, 4), (D{7, 0}));              // empty: (never chunked)
}

// A 4 KiB run of flipped bits inside a result file's data is reported when the data are read
// (it gave wrong numbers silently before the datasets carried Fletcher32 checksums).
TEST_F(OutputTest, DamagedDataIsReportedByTheChecksum) {
  const std::string file = path("damaged.h5");
  const std::vector<hsize_t> dims{300, 1000};
  std::vector<double> values(300 * 1000);
  for (size_t k = 0; k < values.size(); ++k) values[k] = 0.5 * static_cast<double>(k);
  {
    h5::File f = h5::File::create(file);
    h5::write_doubles(f, "x", dims, values.data()).close();
    f.close();
  }
  haddr_t address = HADDR_UNDEF;
  hsize_t bytes = 0;
  {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t d = H5Dopen2(f, "x", H5P_DEFAULT);
    const hid_t dcpl = H5Dget_create_plist(d);
    unsigned flags = 0, config = 0;
    size_t n = 0;
    EXPECT_GE(H5Pget_filter_by_id2(dcpl, H5Z_FILTER_FLETCHER32, &flags, &n, nullptr, 0, nullptr, &config), 0);
    hsize_t offset[2];
    unsigned mask = 0;
    const hid_t space = H5Dget_space(d);
    ASSERT_GE(H5Dget_chunk_info(d, space, 0, offset, &mask, &address, &bytes), 0);
    H5Sclose(space);
    std::vector<double> back(values.size());
    EXPECT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, back.data()), 0);
    EXPECT_EQ(back, values);
    H5Pclose(dcpl);
    H5Dclose(d);
    H5Fclose(f);
  }
  ASSERT_GT(bytes, 8192u);
  {
    std::fstream io(file, std::ios::in | std::ios::out | std::ios::binary);
    const auto at = static_cast<std::streamoff>(address + bytes / 2);
    std::vector<char> block(4096);
    io.seekg(at);
    io.read(block.data(), 4096);
    for (char& c : block) c = static_cast<char>(~c);
    io.seekp(at);
    io.write(block.data(), 4096);
    ASSERT_TRUE(io.good());
  }
  h5::silence_error_printing();
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, "x", H5P_DEFAULT);
  std::vector<double> back(values.size());
  EXPECT_LT(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, back.data()), 0);
  H5Dclose(d);
  H5Fclose(f);
}

// ---- XDMF ----------------------------------------------------------------------------------
TEST_F(OutputTest, XdmfReferencesVisData) {
  write_modal_xdmf(path("run.xmf"), "run.h5", synthetic_mesh(), synthetic_modes());
  EXPECT_EQ(files(), std::vector<std::string>{"run.xmf"});
  const std::string x = read_text(path("run.xmf"));
  EXPECT_TRUE(Contains(x, "<Xdmf Version=\"3.0\""));
  EXPECT_TRUE(Contains(x, "CollectionType=\"Temporal\""));
  EXPECT_TRUE(Contains(x, "<Time Value=\"1\" />"));
  EXPECT_TRUE(Contains(x, "<Time Value=\"2\" />"));
  EXPECT_FALSE(Contains(x, "<Time Value=\"3\" />"));
  EXPECT_TRUE(Contains(x, "TopologyType=\"Quadrilateral\" NumberOfElements=\"2\""));
  EXPECT_TRUE(Contains(x, "Dimensions=\"2 4\" NumberType=\"Int\" Precision=\"4\" Format=\"HDF\">run.h5:/mesh/vis_quads<"));
  EXPECT_TRUE(Contains(x, "Dimensions=\"5 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">run.h5:/mesh/vis_points<"));
  // One whole dataset per mode: the Xdmf3 readers skip HyperSlab and Function items.
  EXPECT_TRUE(Contains(x, "Dimensions=\"5 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">run.h5:/modal/view/mode_1<"));
  EXPECT_TRUE(Contains(x, "Dimensions=\"5 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">run.h5:/modal/view/mode_2<"));
  EXPECT_FALSE(Contains(x, "HyperSlab"));
  EXPECT_FALSE(Contains(x, "Function"));
  EXPECT_TRUE(Contains(x, "<Attribute Name=\"mode_shape\" AttributeType=\"Vector\" Center=\"Node\">"));
  // Field data: the frequency, the mode number and the label's character codes.
  EXPECT_TRUE(Contains(x, "<Attribute Name=\"frequency_hz\" AttributeType=\"Scalar\" Center=\"Grid\">"));
  EXPECT_TRUE(Contains(x, "Format=\"XML\">13.300000000000001<"));  // 17 digits: the stored double
  EXPECT_TRUE(Contains(x, "<Attribute Name=\"mode_number\" AttributeType=\"Scalar\" Center=\"Grid\">"));
  std::string codes;  // "torsion_breathing" as the UChar item spells it
  for (char c : std::string("torsion_breathing")) codes += (codes.empty() ? "" : " ") + std::to_string(int(c));
  EXPECT_TRUE(Contains(x, "NumberType=\"UChar\" Precision=\"1\" Format=\"XML\">" + codes + "<"));
}

TEST_F(OutputTest, XdmfFallsBackToNodes) {
  MeshData mesh = synthetic_mesh();
  ModalData modes = synthetic_modes();
  mesh.vis_points.resize(0, 3);
  mesh.vis_quads.resize(0, 4);
  modes.vis_displacement.resize(0, 0);
  const std::string x = modal_xdmf_text("a&b.h5", mesh, modes);
  EXPECT_TRUE(Contains(x, "a&amp;b.h5:/mesh/quads<"));
  EXPECT_TRUE(Contains(x, "Dimensions=\"4 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">a&amp;b.h5:/mesh/nodes<"));
  EXPECT_TRUE(Contains(x, "Dimensions=\"4 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">a&amp;b.h5:/modal/view/mode_2<"));
  EXPECT_FALSE(Contains(x, "vis_"));
}

}  // namespace
// Results replace regular files only (issue #13: `-o` onto a symlink, a FIFO or a device replaced
// it with a regular file): each is refused with a message naming what it is, and left as it was.
TEST_F(OutputTest, OnlyRegularFilesAreReplaced) {
  std::ofstream(path("target.h5")) << "keep";
  fs::create_symlink(path("target.h5"), path("link.h5"));
  ASSERT_EQ(::mkfifo(path("fifo.h5").c_str(), 0600), 0);
  fs::create_directories(path("dir.h5"));
  for (const char* name : {"link.h5", "fifo.h5", "dir.h5"}) {
    SCOPED_TRACE(name);
    try {
      write_modal_h5(path(name), synthetic_run(), synthetic_mesh(), synthetic_modes());
      ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
      EXPECT_TRUE(Contains(e.what(), "will not write")) << e.what();
    }
  }
  EXPECT_TRUE(fs::is_symlink(path("link.h5")));
  EXPECT_TRUE(fs::is_fifo(path("fifo.h5")));
  std::ifstream kept(path("target.h5"));
  std::string text;
  kept >> text;
  EXPECT_EQ(text, "keep");
  EXPECT_THROW(check_replaceable("/dev/null"), std::runtime_error);
  EXPECT_NO_THROW(check_replaceable(path("target.h5")));
  EXPECT_NO_THROW(check_replaceable(path("absent.h5")));
}

// Two writers of one file (two runs with the same -o) never share a partial name.
TEST(AtomicFile, PartialNamesAreUniquePerProcessAndWrite) {
  const std::string a = partial_name("out.h5"), b = partial_name("out.h5");
  EXPECT_NE(a, b);
  EXPECT_EQ(a.rfind("out.h5.partial." + std::to_string(::getpid()) + ".", 0), 0u) << a;
}

}  // namespace spinflate::output
