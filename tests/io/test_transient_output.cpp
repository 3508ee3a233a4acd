// Transient writer: frames appended to /transient, read back with the plain HDF5 C API
// (independent of the writer's wrappers); flush-and-kill readability (a forked child that exits
// without finish()); read_last_frame; restart by reopen_transient; the transient XDMF.
#include "support/run_info.hpp"
#include "support/partial_files.hpp"
#include "core/output/transient_writer.hpp"
#include "core/output/transient_xdmf.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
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
  return ::testing::AssertionFailure() << "text does not contain '" << part << "'";
}

class TransientTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / (std::string("spinflate_test_transient_") + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// 4 nodes (two rings of two), one quad, 2 extra (body) coordinates: C = 38.
constexpr int kNodes = 4;
constexpr int kCoordinates = 9 * kNodes + 2;

MeshData synthetic_mesh() {
  MeshData m;
  m.nodes.resize(kNodes, 3);
  for (int i = 0; i < kNodes; ++i)
    for (int c = 0; c < 3; ++c) m.nodes(i, c) = 10.0 * i + c + 0.5;
  m.quads.resize(1, 4);
  m.quads << 0, 1, 3, 2;
  m.circumferential = 2;
  return m;
}

RunInfo synthetic_run() {
  return spinflate::testing::test_run_info("scenario: spinup\n# comment\n", "spinflate run spinup.yaml");
}

// Frame k: every field a distinct function of k, so a row mix-up shows.
TransientFrame frame(int k, double time) {
  TransientFrame f;
  f.time = time;
  f.q.resize(kCoordinates);
  f.v.resize(kCoordinates);
  for (int i = 0; i < kCoordinates; ++i) {
    f.q[i] = 1000.0 * k + i;
    f.v[i] = -0.5 * k + 0.01 * i;
  }
  f.spin_rate = 0.1 * k;
  f.kinetic = 1.0 + k;
  f.strain = 2.0 + k;
  f.pressure_work = 3.0 + k;
  f.external_work = 4.0 + k;
  f.dissipated = 5.0 + k;
  f.balance_error = 1e-9 * k;
  f.constraint_norm = 1e-12 * (k + 1);
  f.velocity_constraint_norm = 2e-12 * (k + 1);
  f.wrinkle_indicator = 0.05 * k;
  f.pressure = 100.0 * k;
  f.step_size = 1e-3 * (k + 1);
  f.order = 1 + k % 5;
  return f;
}
TransientFrame frame(int k) { return frame(k, 0.01 * k); }

// ---- plain C API readers -----------------------------------------------------------------
struct File {
  explicit File(const std::string& p) {
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_file_locking(fapl, false, true);
    id = H5Fopen(p.c_str(), H5F_ACC_RDONLY, fapl);
    H5Pclose(fapl);
  }
  ~File() {
    if (id >= 0) H5Fclose(id);
  }
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  hid_t id;
};

std::vector<hsize_t> dims_of(hid_t file, const std::string& name) {
  const hid_t d = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (d < 0) return {};
  const hid_t space = H5Dget_space(d);
  std::vector<hsize_t> dims(static_cast<size_t>(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  H5Dclose(d);
  return dims;
}

std::vector<double> read_doubles(hid_t file, const std::string& name) {
  const hid_t d = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << name;
  if (d < 0) return {};
  const hid_t space = H5Dget_space(d);
  const auto n = static_cast<size_t>(H5Sget_simple_extent_npoints(space));
  H5Sclose(space);
  std::vector<double> v(n);
  if (n > 0) {
    EXPECT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0) << name;
  }
  H5Dclose(d);
  return v;
}

std::vector<int> read_ints(hid_t file, const std::string& name) {
  const hid_t d = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << name;
  const hid_t space = H5Dget_space(d);
  const auto n = static_cast<size_t>(H5Sget_simple_extent_npoints(space));
  H5Sclose(space);
  std::vector<int> v(n);
  if (n > 0) {
    EXPECT_GE(H5Dread(d, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0) << name;
  }
  H5Dclose(d);
  return v;
}

std::vector<std::string> read_strings(hid_t file, const std::string& name) {
  const hid_t d = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << name;
  const hid_t space = H5Dget_space(d);
  const auto n = static_cast<size_t>(H5Sget_simple_extent_npoints(space));
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  std::vector<char*> p(n, nullptr);
  if (n > 0) {
    EXPECT_GE(H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()), 0);
  }
  std::vector<std::string> out(p.begin(), p.end());
  if (n > 0) H5Dvlen_reclaim(type, space, H5P_DEFAULT, p.data());
  H5Tclose(type);
  H5Sclose(space);
  H5Dclose(d);
  return out;
}

// A string attribute on object `object` ("/" or "/transient" or a dataset path).
std::string string_attribute(hid_t file, const std::string& object, const std::string& name) {
  const hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return "<missing " + object + "@" + name + ">";
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  char* text = nullptr;
  H5Aread(a, type, &text);
  std::string s = text ? text : "";
  H5free_memory(text);
  H5Tclose(type);
  H5Aclose(a);
  return s;
}

int int_attribute(hid_t file, const std::string& object, const std::string& name) {
  const hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  int v = -999;
  if (a >= 0) {
    H5Aread(a, H5T_NATIVE_INT, &v);
    H5Aclose(a);
  }
  return v;
}

std::string read_text(const std::string& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

using Dims = std::vector<hsize_t>;

const std::vector<std::pair<std::string, std::string>> kScalarUnits = {
    {"transient/time", "s"},
    {"transient/spin_rate_rad_s", "rad/s"},
    {"transient/pressure_pa", "Pa"},
    {"transient/energy/kinetic", "J"},
    {"transient/energy/strain", "J"},
    {"transient/energy/pressure_work", "J"},
    {"transient/energy/external_work", "J"},
    {"transient/energy/dissipated", "J"},
    {"transient/energy/balance_error", "J"},
    {"transient/constraint_norm", "m"},
    {"transient/velocity_constraint_norm", "m/s"},
    {"transient/wrinkle_indicator", "1"},
    {"transient/step_size", "s"},
    {"transient/order", "1"},
};

// ---- layout and round trip ----------------------------------------------------------------
TEST_F(TransientTest, EmptyFileHasLayoutAndRunningStatus) {
  TransientWriter w(path("run.h5"), synthetic_run(), synthetic_mesh(), kCoordinates);
  EXPECT_EQ(w.frames(), 0);
  const File f(path("run.h5"));  // flushed by the constructor: readable at once
  ASSERT_GE(f.id, 0);
  EXPECT_EQ(string_attribute(f.id, "/transient", "status"), "running");
  EXPECT_EQ(dims_of(f.id, "transient/q"), (Dims{0, kCoordinates}));
  EXPECT_EQ(dims_of(f.id, "transient/time"), (Dims{0}));
  EXPECT_EQ(dims_of(f.id, "mesh/nodes"), (Dims{kNodes, 3}));
}

TEST_F(TransientTest, AllDatasetsHaveUnitsAndShapesAfterAppends) {
  const int n = 7;
  {
    TransientWriter w(path("run.h5"), synthetic_run(), synthetic_mesh(), kCoordinates, 3);
    for (int k = 0; k < n; ++k) w.append(frame(k));
    EXPECT_EQ(w.frames(), n);
    w.finish("complete");
  }
  const File f(path("run.h5"));
  ASSERT_GE(f.id, 0);
  for (const auto& [name, units] : kScalarUnits) {
    EXPECT_EQ(dims_of(f.id, name), (Dims{n})) << name;
    EXPECT_EQ(string_attribute(f.id, name, "units"), units) << name;
  }
  EXPECT_EQ(dims_of(f.id, "transient/q"), (Dims{n, kCoordinates}));
  EXPECT_EQ(dims_of(f.id, "transient/v"), (Dims{n, kCoordinates}));
  EXPECT_EQ(dims_of(f.id, "transient/node_position"), (Dims{n, kNodes, 3}));
  EXPECT_EQ(string_attribute(f.id, "transient/node_position", "units"), "m");
  EXPECT_TRUE(Contains(string_attribute(f.id, "transient/q", "units"), "m"));
  EXPECT_TRUE(Contains(string_attribute(f.id, "transient/v", "units"), "m/s"));
  for (const char* e : {"transient/events/name", "transient/events/time", "transient/events/value"}) {
    EXPECT_EQ(dims_of(f.id, e), (Dims{0})) << e;
    EXPECT_NE(string_attribute(f.id, e, "units").rfind("<missing", 0), 0u) << e;
  }
  EXPECT_EQ(int_attribute(f.id, "/transient", "n_coordinates"), kCoordinates);
  EXPECT_EQ(int_attribute(f.id, "/transient", "nodes"), kNodes);
  EXPECT_EQ(int_attribute(f.id, "/transient", "coords_per_node"), 9);
  EXPECT_EQ(string_attribute(f.id, "/", "scenario_yaml"), synthetic_run().scenario_yaml);
  EXPECT_EQ(string_attribute(f.id, "/", "version"), "0.1.0-test");
  EXPECT_EQ(string_attribute(f.id, "/", "command"), "spinflate run spinup.yaml");
  EXPECT_EQ(int_attribute(f.id, "/mesh", "circumferential"), 2);
}

TEST_F(TransientTest, ValuesRoundTrip) {
  const int n = 5;
  {
    TransientWriter w(path("run.h5"), synthetic_run(), synthetic_mesh(), kCoordinates);
    for (int k = 0; k < n; ++k) w.append(frame(k));
    w.set_attribute("formulation", "index3");
    w.set_attribute("formulation", "stabilized_index2");  // replaced, not duplicated
    w.add_event("wrinkle_onset", 0.025, 1.0);
    w.add_event("max_spin", 0.04, 0.4);
    w.finish("complete");
  }
  const File f(path("run.h5"));
  ASSERT_GE(f.id, 0);
  const std::vector<double> t = read_doubles(f.id, "transient/time");
  const std::vector<double> q = read_doubles(f.id, "transient/q");
  const std::vector<double> v = read_doubles(f.id, "transient/v");
  const std::vector<double> x = read_doubles(f.id, "transient/node_position");
  const std::vector<int> order = read_ints(f.id, "transient/order");
  ASSERT_EQ(t.size(), static_cast<size_t>(n));
  ASSERT_EQ(q.size(), static_cast<size_t>(n * kCoordinates));
  ASSERT_EQ(x.size(), static_cast<size_t>(n * kNodes * 3));
  for (int k = 0; k < n; ++k) {
    const TransientFrame e = frame(k);
    EXPECT_EQ(t[k], e.time);
    EXPECT_EQ(order[k], e.order);
    for (int i = 0; i < kCoordinates; ++i) {
      EXPECT_EQ(q[k * kCoordinates + i], e.q[i]) << k << " " << i;
      EXPECT_EQ(v[k * kCoordinates + i], e.v[i]) << k << " " << i;
    }
    // node_position is the r part (first 3 of 9) of each node's coordinates.
    for (int node = 0; node < kNodes; ++node)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(x[(k * kNodes + node) * 3 + c], e.q[9 * node + c]) << k << " " << node;
  }
  const std::vector<std::pair<std::string, double TransientFrame::*>> fields = {
      {"transient/spin_rate_rad_s", &TransientFrame::spin_rate},
      {"transient/pressure_pa", &TransientFrame::pressure},
      {"transient/energy/kinetic", &TransientFrame::kinetic},
      {"transient/energy/strain", &TransientFrame::strain},
      {"transient/energy/pressure_work", &TransientFrame::pressure_work},
      {"transient/energy/external_work", &TransientFrame::external_work},
      {"transient/energy/dissipated", &TransientFrame::dissipated},
      {"transient/energy/balance_error", &TransientFrame::balance_error},
      {"transient/constraint_norm", &TransientFrame::constraint_norm},
      {"transient/velocity_constraint_norm", &TransientFrame::velocity_constraint_norm},
      {"transient/wrinkle_indicator", &TransientFrame::wrinkle_indicator},
      {"transient/step_size", &TransientFrame::step_size},
  };
  for (const auto& [name, member] : fields) {
    const std::vector<double> values = read_doubles(f.id, name);
    ASSERT_EQ(values.size(), static_cast<size_t>(n)) << name;
    for (int k = 0; k < n; ++k) EXPECT_EQ(values[k], frame(k).*member) << name << " frame " << k;
  }
  EXPECT_EQ(string_attribute(f.id, "/transient", "formulation"), "stabilized_index2");
  EXPECT_EQ(string_attribute(f.id, "/transient", "status"), "complete");
  EXPECT_EQ(read_strings(f.id, "transient/events/name"), (std::vector<std::string>{"wrinkle_onset", "max_spin"}));
  EXPECT_EQ(read_doubles(f.id, "transient/events/time"), (std::vector<double>{0.025, 0.04}));
  EXPECT_EQ(read_doubles(f.id, "transient/events/value"), (std::vector<double>{1.0, 0.4}));
}

// Large q rows (15 000 coordinates) span several chunks; 300 frames cross chunk boundaries.
TEST_F(TransientTest, LargeRowsAcrossChunks) {
  MeshData mesh = synthetic_mesh();
  const int C = 15000;
  {
    TransientWriter w(path("big.h5"), synthetic_run(), mesh, C, 50);
    TransientFrame fr = frame(0);
    fr.q = Eigen::VectorXd::LinSpaced(C, 0.0, 1.0);
    fr.v = Eigen::VectorXd::Zero(C);
    for (int k = 0; k < 300; ++k) {
      fr.time = k;
      fr.q[C - 1] = k;
      w.append(fr);
    }
    w.finish("complete");
  }
  const TransientState s = read_last_frame(path("big.h5"));
  EXPECT_EQ(s.frames, 300);
  EXPECT_EQ(s.time, 299.0);
  ASSERT_EQ(s.q.size(), C);
  EXPECT_EQ(s.q[C - 1], 299.0);
  EXPECT_EQ(s.q[1], 1.0 / (C - 1));
}

TEST_F(TransientTest, FinishStatusStrings) {
  for (const std::string status : {"complete", "stopped: Newton failed at t = 1.25 s"}) {
    {
      TransientWriter w(path("run.h5"), synthetic_run(), synthetic_mesh(), kCoordinates);
      w.append(frame(0));
      w.finish(status);
      EXPECT_THROW(w.append(frame(1)), std::logic_error);
      EXPECT_THROW(w.finish("complete"), std::logic_error);
    }
    const File f(path("run.h5"));
    EXPECT_EQ(string_attribute(f.id, "/transient", "status"), status);
  }
  {  // destroyed without finish(): all frames kept, status still "running"
    TransientWriter w(path("run.h5"), synthetic_run(), synthetic_mesh(), kCoordinates, 100);
    for (int k = 0; k < 3; ++k) w.append(frame(k));
  }
  const File f(path("run.h5"));
  EXPECT_EQ(string_attribute(f.id, "/transient", "status"), "running");
  EXPECT_EQ(dims_of(f.id, "transient/time"), (Dims{3}));
}

TEST_F(TransientTest, RejectsBadInput) {
  EXPECT_THROW(TransientWriter(path("a.h5"), synthetic_run(), synthetic_mesh(), 9 * kNodes - 1), std::invalid_argument);
  EXPECT_THROW(TransientWriter(path("a.h5"), synthetic_run(), synthetic_mesh(), kCoordinates, 0), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path("a.h5")));  // checked before touching the disk
  TransientWriter w(path("run.h5"), synthetic_run(), synthetic_mesh(), kCoordinates);
  TransientFrame bad = frame(0);
  bad.q.resize(kCoordinates - 1);
  EXPECT_THROW(w.append(bad), std::invalid_argument);
  w.append(frame(1));
  EXPECT_THROW(w.append(frame(1)), std::invalid_argument);           // same time again
  EXPECT_THROW(w.append(frame(2, 0.0)), std::invalid_argument);      // earlier
  EXPECT_THROW(w.append(frame(2, std::nan(""))), std::invalid_argument);
  EXPECT_THROW(w.set_attribute("status", "complete"), std::invalid_argument);
  EXPECT_EQ(w.frames(), 1);
  w.finish("complete");
  EXPECT_EQ(read_last_frame(path("run.h5")).frames, 1);
}

TEST_F(TransientTest, CreateFailureNamesPath) {
  try {
    TransientWriter w("/nonexistent_spinflate_dir/t.h5", synthetic_run(), synthetic_mesh(), kCoordinates);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), "/nonexistent_spinflate_dir/t.h5"));
  }
}

// ---- crash safety -------------------------------------------------------------------------
// A child process writes 25 frames with flush_every 10 and exits without finish() or any
// destructor (_exit): the parent must find at least the 20 flushed frames, status "running".
TEST_F(TransientTest, KilledProcessLeavesFlushedFrames) {
  const std::string file = path("killed.h5");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    int code = 0;
    try {
      auto* w = new TransientWriter(file, synthetic_run(), synthetic_mesh(), kCoordinates, 10);  // never deleted
      for (int k = 0; k < 25; ++k) w->append(frame(k));
    } catch (...) {
      code = 3;
    }
    _exit(code);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);

  const TransientState s = read_last_frame(file);
  EXPECT_GE(s.frames, 20);
  EXPECT_LE(s.frames, 25);
  EXPECT_EQ(s.status, "running");
  EXPECT_EQ(s.scenario_yaml, synthetic_run().scenario_yaml);
  const TransientFrame last = frame(s.frames - 1);
  EXPECT_EQ(s.time, last.time);
  ASSERT_EQ(s.q.size(), kCoordinates);
  EXPECT_EQ(s.q[kCoordinates - 1], last.q[kCoordinates - 1]);
  EXPECT_EQ(s.v[3], last.v[3]);
  const File f(file);
  ASSERT_GE(f.id, 0);
  const std::vector<double> t = read_doubles(f.id, "transient/time");
  ASSERT_GE(t.size(), 20u);
  for (size_t k = 0; k < 20; ++k) EXPECT_EQ(t[k], frame(static_cast<int>(k)).time);
  EXPECT_EQ(dims_of(f.id, "transient/node_position")[0], t.size());
}

// While the writer is still open: a copy of the file taken after a flush is a valid file.
TEST_F(TransientTest, CopyOfRunningFileAfterFlushIsReadable) {
  TransientWriter w(path("live.h5"), synthetic_run(), synthetic_mesh(), kCoordinates, 10);
  for (int k = 0; k < 20; ++k) w.append(frame(k));  // flushed at 10 and 20
  fs::copy_file(path("live.h5"), path("copy.h5"));
  for (int k = 20; k < 23; ++k) w.append(frame(k));
  const TransientState s = read_last_frame(path("copy.h5"));
  EXPECT_EQ(s.frames, 20);
  EXPECT_EQ(s.status, "running");
  EXPECT_EQ(s.time, frame(19).time);
  w.finish("complete");
  EXPECT_EQ(read_last_frame(path("live.h5")).frames, 23);
}

// h5py (Debian's /usr/bin/python3) reads a file that this process is still writing.
TEST_F(TransientTest, H5pyReadsRunningFile) {
  if (std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") != 0) GTEST_SKIP() << "no h5py";
  TransientWriter w(path("live.h5"), synthetic_run(), synthetic_mesh(), kCoordinates, 10);
  for (int k = 0; k < 24; ++k) w.append(frame(k));
  const std::string script =
      "import sys, h5py\n"  // default settings: the writer takes no file lock
      "f = h5py.File(sys.argv[1], 'r')\n"
      "n = f['transient/time'].shape[0]\n"
      "s = f['transient'].attrs['status']\n"
      "s = s.decode() if isinstance(s, bytes) else s\n"
      "ok = n >= 20 and s == 'running' and f['transient/q'].shape == (n, " +
      std::to_string(kCoordinates) +
      ") and f['transient/q'][19, 5] == 19005.0\n"
      "sys.exit(0 if ok else 1)\n";
  std::ofstream(path("check.py")) << script;
  EXPECT_EQ(std::system(("/usr/bin/python3 " + path("check.py") + " " + path("live.h5")).c_str()), 0);
  w.finish("complete");
}

// ---- checksums ----------------------------------------------------------------------------
// Flipped bits in a journal's frames are reported by the reader (--resume reads the last frame
// through read_last_frame), not taken as a state to go on from.
// Where a chunk sits in the file (address, bytes on disk).
std::pair<haddr_t, hsize_t> chunk_place(const std::string& file, const char* dataset, hsize_t index) {
  const File f(file);
  const hid_t d = H5Dopen2(f.id, dataset, H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  hsize_t offset[2];
  unsigned mask = 0;
  haddr_t address = HADDR_UNDEF;
  hsize_t bytes = 0;
  EXPECT_GE(H5Dget_chunk_info(d, space, index, offset, &mask, &address, &bytes), 0);
  H5Sclose(space);
  H5Dclose(d);
  return {address, bytes};
}

void flip_bytes(const std::string& file, haddr_t at, int count) {
  std::fstream io(file, std::ios::in | std::ios::out | std::ios::binary);
  std::vector<char> block(static_cast<size_t>(count));
  io.seekg(static_cast<std::streamoff>(at));
  io.read(block.data(), count);
  for (char& c : block) c = static_cast<char>(c ^ 0x10);
  io.seekp(static_cast<std::streamoff>(at));
  io.write(block.data(), count);
  ASSERT_TRUE(io.good());
}

// Damage in a complete chunk is reported by the checksum: `time` holds 256 frames per chunk, so
// with 300 frames its first chunk is complete, and read_last_frame reads every time.
TEST_F(TransientTest, DamagedFramesAreReportedWhenRead) {
  const std::string file = path("damaged.h5");
  {
    TransientWriter w(file, synthetic_run(), synthetic_mesh(), kCoordinates, 10);
    for (int k = 0; k < 300; ++k) w.append(frame(k));
    w.finish("complete");
  }
  const auto [address, bytes] = chunk_place(file, "transient/time", 0);
  ASSERT_GE(bytes, 256u * 8);
  flip_bytes(file, address + 64, 16);  // inside the first chunk's rows
  try {
    read_last_frame(file);
    FAIL() << "damage not detected";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), file)) << e.what();
    EXPECT_TRUE(Contains(e.what(), "checksum")) << e.what();
  }
}

// A run killed while it rewrote the journal's last chunk leaves that chunk's checksum stale over
// rows that are intact (they were rewritten with the bytes they had; CliTransient.KilledRun… saw
// it under load). Simulated by flipping the chunk's checksum (its last 4 bytes): the journal still
// reads, says so, and a resume rewrites the chunk with a fresh checksum.
TEST_F(TransientTest, TornLastChunkIsReadAndRenewedOnResume) {
  const std::string file = path("torn.h5");
  {
    TransientWriter w(file, synthetic_run(), synthetic_mesh(), kCoordinates, 10);
    for (int k = 0; k < 30; ++k) w.append(frame(k));
    w.finish("interrupted: test");
  }
  const auto [address, bytes] = chunk_place(file, "transient/q", 0);
  flip_bytes(file, address + bytes - 4, 4);
  const auto s = read_last_frame(file);
  EXPECT_TRUE(s.unchecked_last_chunk);
  EXPECT_EQ(s.frames, 30);
  EXPECT_TRUE(s.q.isApprox(frame(29).q, 0.0)) << "the torn chunk's rows are the bytes written";
  {
    auto w = reopen_transient(file, s.time, 10);
    w->append(frame(30));
    w->finish("complete");
  }
  const auto e = read_last_frame(file);
  EXPECT_FALSE(e.unchecked_last_chunk) << "the resumed writer renewed the checksum";
  EXPECT_EQ(e.frames, 31);
  EXPECT_TRUE(e.q.isApprox(frame(30).q, 0.0));
}

// ---- one writer per file ------------------------------------------------------------------
// A second writer on a file that is being written (a second run with the same -o, a --resume
// of a running file) is refused before it touches the file; the first run's frames stay its own.
TEST_F(TransientTest, SecondWriterOnOneFileIsRefusedAndTheFirstRunIsIntact) {
  const std::string file = path("shared.h5");
  TransientWriter first(file, synthetic_run(), synthetic_mesh(), kCoordinates, 2);
  for (int k = 0; k < 5; ++k) first.append(frame(k));
  RunInfo other = synthetic_run();
  other.scenario_yaml = "scenario: other\n";
  for (int attempt = 0; attempt < 2; ++attempt) {
    try {
      if (attempt == 0) TransientWriter second(file, other, synthetic_mesh(), kCoordinates, 2);
      if (attempt == 1) reopen_transient(file, 0.0);
      FAIL() << "attempt " << attempt << ": a second writer was let in";
    } catch (const std::runtime_error& e) {
      EXPECT_TRUE(Contains(e.what(), "'" + file + "' is being written by another run")) << e.what();
    }
  }
  for (int k = 5; k < 8; ++k) first.append(frame(k));
  first.finish("complete");
  const TransientState s = read_last_frame(file);
  EXPECT_EQ(s.frames, 8);
  EXPECT_EQ(s.status, "complete");
  EXPECT_EQ(s.scenario_yaml, synthetic_run().scenario_yaml);
  EXPECT_EQ(s.q[kCoordinates - 1], frame(7).q[kCoordinates - 1]);
  // The claim ends with the writer: the file can be resumed and then rewritten.
  reopen_transient(file, 1.0)->finish("complete");
  EXPECT_NO_THROW(TransientWriter(file, other, synthetic_mesh(), kCoordinates, 2).finish("complete"));
}

// The same between two processes, and the claim dies with its process (no stale lock).
TEST_F(TransientTest, WriterInAnotherProcessIsRespectedUntilItEnds) {
  const std::string file = path("other_process.h5");
  int ready[2], go[2];
  ASSERT_EQ(pipe(ready), 0);
  ASSERT_EQ(pipe(go), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(go[1]);  // else the parent closing its end would not end the read below
    auto* w = new TransientWriter(file, synthetic_run(), synthetic_mesh(), kCoordinates, 1);  // never deleted
    w->append(frame(0));
    char c = 'r';
    if (write(ready[1], &c, 1) != 1) _exit(3);
    if (read(go[0], &c, 1) < 0) _exit(4);  // until the parent has tried
    _exit(0);
  }
  char c = 0;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  EXPECT_THROW(TransientWriter(file, synthetic_run(), synthetic_mesh(), kCoordinates, 1), std::runtime_error);
  EXPECT_EQ(read_last_frame(file).frames, 1);  // readers are not blocked
  close(go[1]);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_NO_THROW(reopen_transient(file, 1.0)->finish("complete"));
  for (int fd : {ready[0], ready[1], go[0]}) close(fd);
}

// ---- read_last_frame and restart ----------------------------------------------------------
TEST_F(TransientTest, ReadLastFrame) {
  {
    TransientWriter w(path("run.h5"), synthetic_run(), synthetic_mesh(), kCoordinates);
    for (int k = 0; k < 4; ++k) w.append(frame(k));
    w.finish("stopped: user interrupt");
  }
  const TransientState s = read_last_frame(path("run.h5"));
  EXPECT_EQ(s.frames, 4);
  EXPECT_EQ(s.time, frame(3).time);
  EXPECT_EQ(s.status, "stopped: user interrupt");
  EXPECT_EQ(s.scenario_yaml, synthetic_run().scenario_yaml);
  ASSERT_EQ(s.q.size(), kCoordinates);
  ASSERT_EQ(s.v.size(), kCoordinates);
  for (int i = 0; i < kCoordinates; ++i) {
    EXPECT_EQ(s.q[i], frame(3).q[i]);
    EXPECT_EQ(s.v[i], frame(3).v[i]);
  }
}

TEST_F(TransientTest, ReadLastFrameErrorsNameThePath) {
  for (const std::string name : {"missing.h5", "empty.h5", "no_transient.h5"}) {
    if (name == "empty.h5") {
      TransientWriter w(path(name), synthetic_run(), synthetic_mesh(), kCoordinates);
      w.finish("complete");
    }
    if (name == "no_transient.h5") {
      const hid_t f = H5Fcreate(path(name).c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
      H5Fclose(f);
    }
    try {
      read_last_frame(path(name));
      ADD_FAILURE() << name << ": no error";
    } catch (const std::runtime_error& e) {
      EXPECT_TRUE(Contains(e.what(), path(name))) << e.what();
    }
  }
}

TEST_F(TransientTest, ReopenTruncatesAndContinues) {
  {
    TransientWriter w(path("run.h5"), synthetic_run(), synthetic_mesh(), kCoordinates, 4);
    for (int k = 0; k < 12; ++k) w.append(frame(k));  // times 0, 0.01, ..., 0.11
    w.add_event("wrinkle_onset", 0.035, 1.02);
    w.add_event("late", 0.1, 7.0);
    w.set_attribute("formulation", "index3");
  }  // no finish(): as after a crash
  const double t_restart = 0.055;  // keeps frames 0..5
  {
    std::unique_ptr<TransientWriter> w = reopen_transient(path("run.h5"), t_restart);
    EXPECT_EQ(w->frames(), 6);
    EXPECT_EQ(read_last_frame(path("run.h5")).status, "running");
    EXPECT_THROW(w->append(frame(5)), std::invalid_argument);  // not later than the last kept
    for (int k = 6; k < 9; ++k) w->append(frame(k, 0.06 + 0.02 * (k - 6) + 1e-3));
    EXPECT_EQ(w->frames(), 9);
    w->finish("complete");
  }
  const File f(path("run.h5"));
  ASSERT_GE(f.id, 0);
  const std::vector<double> t = read_doubles(f.id, "transient/time");
  ASSERT_EQ(t.size(), 9u);
  for (size_t k = 1; k < t.size(); ++k) EXPECT_GT(t[k], t[k - 1]) << k;
  for (int k = 0; k < 6; ++k) EXPECT_EQ(t[k], frame(k).time);
  EXPECT_EQ(t[6], 0.061);
  for (const auto& [name, units] : kScalarUnits) EXPECT_EQ(dims_of(f.id, name), (Dims{9})) << name;
  EXPECT_EQ(dims_of(f.id, "transient/q"), (Dims{9, kCoordinates}));
  EXPECT_EQ(dims_of(f.id, "transient/node_position"), (Dims{9, kNodes, 3}));
  const std::vector<double> q = read_doubles(f.id, "transient/q");
  EXPECT_EQ(q[5 * kCoordinates], frame(5).q[0]);  // kept row
  EXPECT_EQ(q[6 * kCoordinates], frame(6).q[0]);  // new row
  // Events after t_restart are dropped; the restart is recorded.
  EXPECT_EQ(read_strings(f.id, "transient/events/name"), (std::vector<std::string>{"wrinkle_onset", "restart"}));
  EXPECT_EQ(read_doubles(f.id, "transient/events/time"), (std::vector<double>{0.035, frame(5).time}));
  EXPECT_EQ(read_doubles(f.id, "transient/events/value"), (std::vector<double>{1.02, 6.0}));
  EXPECT_EQ(int_attribute(f.id, "/transient", "restarts"), 1);
  EXPECT_EQ(string_attribute(f.id, "/transient", "status"), "complete");
  EXPECT_EQ(string_attribute(f.id, "/transient", "formulation"), "index3");
}

TEST_F(TransientTest, ReopenAfterKilledChild) {
  const std::string file = path("killed.h5");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto* w = new TransientWriter(file, synthetic_run(), synthetic_mesh(), kCoordinates, 10);
    for (int k = 0; k < 25; ++k) w->append(frame(k));
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  const TransientState s = read_last_frame(file);
  ASSERT_GE(s.frames, 20);
  std::unique_ptr<TransientWriter> w = reopen_transient(file, s.time);
  EXPECT_EQ(w->frames(), s.frames);
  w->append(frame(s.frames));
  w->finish("complete");
  const TransientState after = read_last_frame(file);
  EXPECT_EQ(after.frames, s.frames + 1);
  EXPECT_EQ(after.status, "complete");
}

TEST_F(TransientTest, ReopenMissingFileNamesPath) {
  try {
    reopen_transient(path("missing.h5"), 1.0);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), path("missing.h5")));
  }
}

// ---- XDMF ----------------------------------------------------------------------------------
// A minimal XML well-formedness check: tags balance, attributes quoted, one root element.
::testing::AssertionResult WellFormedXml(const std::string& x) {
  std::vector<std::string> stack;
  int roots = 0;
  size_t i = 0;
  while ((i = x.find('<', i)) != std::string::npos) {
    const size_t j = x.find('>', i);
    if (j == std::string::npos) return ::testing::AssertionFailure() << "unclosed '<' at " << i;
    const std::string tag = x.substr(i + 1, j - i - 1);
    i = j + 1;
    if (tag.empty()) return ::testing::AssertionFailure() << "empty tag";
    if (tag[0] == '?' || tag[0] == '!') continue;
    if (std::count(tag.begin(), tag.end(), '"') % 2 != 0)
      return ::testing::AssertionFailure() << "unbalanced quotes in <" << tag << ">";
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (stack.empty() || stack.back() != name)
        return ::testing::AssertionFailure() << "</" << name << "> closes " << (stack.empty() ? "nothing" : stack.back());
      stack.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    if (stack.empty()) ++roots;
    if (tag.back() != '/') stack.push_back(name);
  }
  if (!stack.empty()) return ::testing::AssertionFailure() << "<" << stack.back() << "> not closed";
  if (roots != 1) return ::testing::AssertionFailure() << roots << " root elements";
  return ::testing::AssertionSuccess();
}

// Every HDF reference of `x` names a dataset of `h5` whose shape is the declared Dimensions;
// returns how many there are.
size_t check_references(const std::string& x, const std::string& h5_path, const std::string& h5_name) {
  const File f(h5_path);
  EXPECT_GE(f.id, 0);
  size_t refs = 0, i = 0;
  while ((i = x.find("Format=\"HDF\">", i)) != std::string::npos) {
    const size_t dim_at = x.rfind("Dimensions=\"", i) + 12;
    const std::string dims_text = x.substr(dim_at, x.find('"', dim_at) - dim_at);
    i += 13;
    const std::string ref = x.substr(i, x.find('<', i) - i);
    EXPECT_EQ(ref.rfind(h5_name + ":", 0), 0u) << ref;
    const std::string dataset = ref.substr(h5_name.size() + 1);
    std::istringstream ds(dims_text);
    Dims declared;
    for (hsize_t d; ds >> d;) declared.push_back(d);
    EXPECT_EQ(dims_of(f.id, dataset), declared) << dataset;
    ++refs;
  }
  return refs;
}

size_t count(const std::string& x, const std::string& what) {
  size_t n = 0;
  for (size_t i = x.find(what); i != std::string::npos; i = x.find(what, i + 1)) ++n;
  return n;
}

// Without a viewing surface each frame shows the coarse node mesh, its positions turned from
// q's frame into the inertial one by the frame angle, each a dataset of its own.
TEST_F(TransientTest, XdmfParsesAndReferencesExistingDatasets) {
  {
    TransientWriter w(path("run.h5"), synthetic_run(), synthetic_mesh(), kCoordinates, 2);
    w.write_xdmf_on_flush(path("run.xmf"));
    for (int k = 0; k < 3; ++k) {
      TransientFrame fr = frame(k);
      fr.frame_angle = 0.5 * std::acos(-1.0) * k;  // a quarter turn per frame
      w.append(fr);
    }
    w.finish("complete");
  }
  EXPECT_TRUE(spinflate::testing::partial_files(dir_).empty());
  const std::string x = read_text(path("run.xmf"));
  EXPECT_TRUE(WellFormedXml(x));
  EXPECT_TRUE(Contains(x, "<Xdmf Version=\"3.0\""));
  EXPECT_TRUE(Contains(x, "CollectionType=\"Temporal\""));
  EXPECT_TRUE(Contains(x, "<Time Value=\"0\" />"));
  EXPECT_TRUE(Contains(x, "<Time Value=\"0.01\" />"));
  EXPECT_TRUE(Contains(x, "<Time Value=\"0.02\" />"));
  EXPECT_FALSE(Contains(x, "HyperSlab"));
  EXPECT_FALSE(Contains(x, "Function"));
  EXPECT_TRUE(Contains(x, "run.h5:/transient/surface/position_2<"));
  EXPECT_FALSE(Contains(x, "position_3"));
  EXPECT_TRUE(Contains(x, "<Attribute Name=\"spin_rate_rad_s\" AttributeType=\"Scalar\" Center=\"Grid\">"));
  EXPECT_TRUE(Contains(x, "Format=\"XML\">0.20000000000000001<"));  // frame 2's spin, as stored
  EXPECT_EQ(check_references(x, path("run.h5"), "run.h5"), 3u * 2);  // per frame: quads, positions

  // Frame 1's positions are the nodes' r turned by a quarter turn about Z: (x, y) -> (-y, x).
  const File f(path("run.h5"));
  std::vector<double> p(3 * kNodes);
  const hid_t d = H5Dopen2(f.id, "/transient/surface/position_1", H5P_DEFAULT);
  ASSERT_GE(d, 0);
  ASSERT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()), 0);
  H5Dclose(d);
  const TransientFrame f1 = frame(1);
  for (int n = 0; n < kNodes; ++n) {
    // f32 storage: relative 2^-24 of values up to ~1e3.
    EXPECT_NEAR(p[3 * n], -f1.q[9 * n + 1], 1e-4);
    EXPECT_NEAR(p[3 * n + 1], f1.q[9 * n], 1e-4);
    EXPECT_NEAR(p[3 * n + 2], f1.q[9 * n + 2], 1e-4);
  }
}

// With a viewing surface: position and displacement per frame; the .xmf exists from the first
// frame on and names only flushed frames, also when the run dies; a restart drops the later
// frames' surfaces and lists the kept ones.
TEST_F(TransientTest, XdmfFollowsTheJournal) {
  MeshData mesh = synthetic_mesh();
  mesh.vis_points.resize(6, 3);
  mesh.vis_points.setRandom();
  mesh.vis_quads.resize(2, 4);
  mesh.vis_quads << 0, 1, 2, 3, 2, 3, 4, 5;
  auto with_surface = [&](int k) {
    TransientFrame fr = frame(k);
    fr.surface_position = Eigen::VectorXd::Constant(18, 1.0 + k);
    fr.surface_displacement = Eigen::VectorXd::Constant(18, 0.1 * k);
    return fr;
  };
  {
    TransientWriter w(path("run.h5"), synthetic_run(), mesh, kCoordinates, 3);
    w.write_xdmf_on_flush(path("run.xmf"));
    EXPECT_EQ(count(read_text(path("run.xmf")), "<Grid Name=\"frame_"), 0u);  // there from the start
    EXPECT_TRUE(WellFormedXml(read_text(path("run.xmf"))));
    w.append(with_surface(0));
    EXPECT_EQ(count(read_text(path("run.xmf")), "<Grid Name=\"frame_"), 1u);  // the first frame at once
    for (int k = 1; k < 5; ++k) w.append(with_surface(k));
    // Flushed after the first frame and every third (flush_every 3): frames 0..2 are listed, 3 and 4 not yet.
    const std::string x = read_text(path("run.xmf"));
    EXPECT_EQ(count(x, "<Grid Name=\"frame_"), 3u);
    EXPECT_TRUE(Contains(x, "run.h5:/mesh/vis_quads<"));
    EXPECT_TRUE(Contains(x, "Dimensions=\"6 3\" NumberType=\"Float\" Precision=\"4\" Format=\"HDF\">run.h5:/transient/surface/displacement_2<"));
    EXPECT_FALSE(Contains(x, "displacement_3"));
    EXPECT_THROW(w.append([&] {
                   TransientFrame bad = with_surface(5);
                   bad.surface_displacement.resize(3);
                   return bad;
                 }()),
                 std::invalid_argument);
  }  // destroyed without finish(): a killed run
  {
    const std::string x = read_text(path("run.xmf"));
    EXPECT_EQ(count(x, "<Grid Name=\"frame_"), 3u);
    EXPECT_EQ(check_references(x, path("run.h5"), "run.h5"), 3u * 3);  // quads, positions, displacement
  }
  auto w = reopen_transient(path("run.h5"), 0.015);  // keeps frames 0 and 1
  w->write_xdmf_on_flush(path("run.xmf"));
  {
    const std::string x = read_text(path("run.xmf"));
    EXPECT_EQ(count(x, "<Grid Name=\"frame_"), 2u);
    EXPECT_EQ(check_references(x, path("run.h5"), "run.h5"), 2u * 3);
    EXPECT_TRUE(Contains(x, "Format=\"XML\">100<"));  // frame 1's pressure, read back from the file
    const File f(path("run.h5"));
    EXPECT_EQ(dims_of(f.id, "transient/surface/position_1"), (Dims{6, 3}));
    EXPECT_TRUE(dims_of(f.id, "transient/surface/position_2").empty());
  }
  w->append(with_surface(2));
  w->finish("complete");
  const std::string x = read_text(path("run.xmf"));
  EXPECT_EQ(count(x, "<Grid Name=\"frame_"), 3u);
  EXPECT_EQ(check_references(x, path("run.h5"), "run.h5"), 3u * 3);
}

// A long run does not spend its time rewriting the .xmf: past 100 frames it is rewritten once the
// file holds 10 % more frames than it lists, so it lags by at most that, and finish() lists all.
TEST_F(TransientTest, XdmfOfALongRunLagsByAtMostATenth) {
  TransientWriter w(path("long.h5"), synthetic_run(), synthetic_mesh(), kCoordinates, 1);  // a flush every frame
  w.write_xdmf_on_flush(path("long.xmf"));
  for (int k = 0; k < 100; ++k) w.append(frame(k));
  EXPECT_EQ(count(read_text(path("long.xmf")), "<Grid Name=\"frame_"), 100u);  // every flush up to 100
  for (int k = 100; k < 250; ++k) w.append(frame(k));
  const size_t listed = count(read_text(path("long.xmf")), "<Grid Name=\"frame_");
  EXPECT_GE(listed, 228u);  // 250 / 1.1 rounded up
  EXPECT_LE(listed, 250u);
  EXPECT_LT(listed, 250u);  // it did skip rewrites
  w.finish("complete");
  EXPECT_EQ(count(read_text(path("long.xmf")), "<Grid Name=\"frame_"), 250u);
}

TEST_F(TransientTest, XdmfRejectsBadTimes) {
  const TransientXdmfMesh mesh{0, 0, 4, 1};
  EXPECT_THROW(write_transient_xdmf(path("a.xmf"), "a.h5", mesh, {{0, 0.0}, {1, 0.0}}), std::invalid_argument);
  EXPECT_THROW(write_transient_xdmf(path("a.xmf"), "a.h5", mesh, {{0, 0.0, 0, 0, 0, 0, 0, true}}), std::invalid_argument);
  EXPECT_FALSE(fs::exists(path("a.xmf")));
  EXPECT_TRUE(WellFormedXml(transient_xdmf_text("a&b.h5", mesh, {})));
  EXPECT_TRUE(Contains(transient_xdmf_text("a&b.h5", mesh, {{0, 1.0}}), "a&amp;b.h5:/mesh/quads<"));
}

}  // namespace
}  // namespace spinflate::output
