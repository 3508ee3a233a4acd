#include "core/output/transient_writer.hpp"
#include "core/output/transient_xdmf.hpp"

#include "core/output/h5_file.hpp"
#include "core/output/atomic_file.hpp"
#include "core/output/h5_writer.hpp"
#include "core/output/writer_lock.hpp"
#include "core/output/utc_time.hpp"

#include <hdf5.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace spinflate::output {
namespace {

using h5::check_id;
using h5::check_status;
using h5::Handle;
using h5::vlen_string_type;

// An h5::Object over a handle opened here with the plain C API (h5_file.hpp only creates).
class Obj : public h5::Object {
 public:
  explicit Obj(Handle handle) : Object(std::move(handle)) {}
};


Handle plist(hid_t cls, const std::string& where) {
  return Handle(check_id(H5Pcreate(cls), "H5Pcreate", where), H5Pclose, "H5Pclose", where);
}

template <typename T>  // Handle or h5::Object
Handle space_of(const T& dataset) {
  return Handle(check_id(H5Dget_space(dataset.id()), "H5Dget_space", dataset.where()), H5Sclose, "H5Sclose",
                dataset.where());
}

/// Opens `path` without HDF5's file locking, writer and readers alike: a file that a running
/// writer holds open stays readable by any reader (h5py with default settings included, and
/// read_last_frame in the writer's own process, where HDF5 requires equal locking flags).
Obj open_file(const std::string& path, bool writable) {
  h5::silence_error_printing();
  const std::string where = path + ":/";
  const Handle fapl = plist(H5P_FILE_ACCESS, where);
  check_status(H5Pset_file_locking(fapl.id(), false, true), "H5Pset_file_locking", where);
  const hid_t id = H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, fapl.id());
  return Obj(Handle(check_id(id, "H5Fopen", path), H5Fclose, "H5Fclose", where));
}

Obj open_group(const h5::Object& parent, const std::string& name) {
  const std::string where = h5::child_path(parent.where(), name);
  return Obj(Handle(check_id(H5Gopen2(parent.id(), name.c_str(), H5P_DEFAULT), "H5Gopen2", where), H5Gclose,
                    "H5Gclose", where));
}

bool has_link(const h5::Object& parent, const std::string& name) {
  return H5Lexists(parent.id(), name.c_str(), H5P_DEFAULT) > 0;
}

bool has_attribute(const h5::Object& object, const std::string& name) {
  const htri_t e = H5Aexists(object.id(), name.c_str());
  check_status(e, "H5Aexists", object.where() + "@" + name);
  return e > 0;
}

template <typename T>
void replace_attribute(const h5::Object& object, const std::string& name, const T& value) {
  if (has_attribute(object, name)) {
    check_status(H5Adelete(object.id(), name.c_str()), "H5Adelete", object.where() + "@" + name);
  }
  h5::write_attribute(object, name, value);
}

Handle open_attribute(const h5::Object& object, const std::string& name) {
  const std::string where = object.where() + "@" + name;
  return Handle(check_id(H5Aopen(object.id(), name.c_str(), H5P_DEFAULT), "H5Aopen", where), H5Aclose, "H5Aclose",
                where);
}

// A scalar string attribute, variable- or fixed-length.
std::string read_string_attribute(const h5::Object& object, const std::string& name) {
  const Handle attribute = open_attribute(object, name);
  const std::string& where = attribute.where();
  const Handle type(check_id(H5Aget_type(attribute.id()), "H5Aget_type", where), H5Tclose, "H5Tclose", where);
  if (H5Tget_class(type.id()) != H5T_STRING) throw std::runtime_error("'" + where + "' is not a string attribute");
  if (H5Tis_variable_str(type.id()) > 0) {
    const Handle memory = vlen_string_type(where);
    char* text = nullptr;
    check_status(H5Aread(attribute.id(), memory.id(), &text), "H5Aread", where);
    std::string value = text != nullptr ? text : "";
    H5free_memory(text);
    return value;
  }
  const size_t size = H5Tget_size(type.id());
  std::string value(size, '\0');
  const Handle memory(check_id(H5Tcopy(H5T_C_S1), "H5Tcopy", where), H5Tclose, "H5Tclose", where);
  check_status(H5Tset_size(memory.id(), size), "H5Tset_size", where);
  check_status(H5Aread(attribute.id(), memory.id(), value.data()), "H5Aread", where);
  value.resize(std::min(value.find('\0'), value.size()));
  return value;
}

int read_int_attribute(const h5::Object& object, const std::string& name) {
  const Handle attribute = open_attribute(object, name);
  int value = 0;
  check_status(H5Aread(attribute.id(), H5T_NATIVE_INT, &value), "H5Aread", attribute.where());
  return value;
}

// Rows per chunk: up to 256, and about 512 KiB per chunk.
hsize_t chunk_rows(hsize_t row_bytes) {
  const hsize_t target = 512 * 1024;
  return std::clamp<hsize_t>(target / std::max<hsize_t>(row_bytes, 1), 1, 256);
}

/// One dataset extendible along its first dimension (the frames); every row has shape `row`.
class Series {
 public:
  enum class Kind { f64, i32, string };

  static Series create(const h5::Object& parent, const std::string& name, std::vector<hsize_t> row, Kind kind,
                       const std::string& units) {
    const std::string where = h5::child_path(parent.where(), name);
    Handle type = file_type(kind, where);
    std::vector<hsize_t> dims{0}, max_dims{H5S_UNLIMITED}, chunk;
    hsize_t row_values = 1;
    for (hsize_t d : row) {
      dims.push_back(d);
      // An empty row (no tube nodes: rigid bodies alone) still needs a positive chunk, which a
      // fixed dimension of 0 cannot hold: that dimension is declared extendible instead.
      max_dims.push_back(d > 0 ? d : H5S_UNLIMITED);
      row_values *= d;
    }
    const hsize_t value_bytes = bytes_per_value(kind);
    chunk.push_back(chunk_rows(row_values * value_bytes));
    for (hsize_t d : row) chunk.push_back(std::max<hsize_t>(d, 1));
    const Handle space(check_id(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max_dims.data()),
                                "H5Screate_simple", where),
                       H5Sclose, "H5Sclose", where);
    const Handle dcpl = plist(H5P_DATASET_CREATE, where);
    check_status(H5Pset_chunk(dcpl.id(), static_cast<int>(chunk.size()), chunk.data()), "H5Pset_chunk", where);
    // Numbers carry a checksum as in every result file (h5_file.hpp); for strings it would
    // cover only the heap references, not the text.
    if (kind != Kind::string) check_status(H5Pset_fletcher32(dcpl.id()), "H5Pset_fletcher32", where);
    const Handle dapl = access_plist(chunk, value_bytes, where);
    Handle dataset(check_id(H5Dcreate2(parent.id(), name.c_str(), type.id(), space.id(), H5P_DEFAULT, dcpl.id(),
                                       dapl.id()),
                            "H5Dcreate2", where),
                   H5Dclose, "H5Dclose", where);
    Series s(Obj(std::move(dataset)), kind, std::move(row));
    s.rows_per_chunk_ = chunk[0];
    h5::write_attribute(s.object_, "units", units);
    return s;
  }

  static Series open(const h5::Object& parent, const std::string& name, Kind kind) {
    const std::string where = h5::child_path(parent.where(), name);
    Handle dataset(check_id(H5Dopen2(parent.id(), name.c_str(), H5P_DEFAULT), "H5Dopen2", where), H5Dclose,
                   "H5Dclose", where);
    const Handle space = space_of(dataset);
    const int rank = H5Sget_simple_extent_ndims(space.id());
    check_status(rank, "H5Sget_simple_extent_ndims", where);
    std::vector<hsize_t> dims(static_cast<size_t>(rank));
    check_status(H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr), "H5Sget_simple_extent_dims", where);
    if (dims.empty()) throw std::runtime_error("'" + where + "' is a scalar, expected [frames, ...]");
    Series s(Obj(std::move(dataset)), kind, std::vector<hsize_t>(dims.begin() + 1, dims.end()));
    s.rows_ = dims[0];
    const Handle dcpl(check_id(H5Dget_create_plist(s.object_.id()), "H5Dget_create_plist", where), H5Pclose,
                      "H5Pclose", where);
    std::vector<hsize_t> chunk(static_cast<size_t>(rank), 1);
    if (H5Pget_layout(dcpl.id()) == H5D_CHUNKED)
      check_status(H5Pget_chunk(dcpl.id(), rank, chunk.data()), "H5Pget_chunk", where);
    s.rows_per_chunk_ = std::max<hsize_t>(chunk[0], 1);
    return s;
  }

  hsize_t rows() const { return rows_; }
  const std::vector<hsize_t>& row() const { return row_; }
  hsize_t row_values() const {
    hsize_t n = 1;
    for (hsize_t d : row_) n *= d;
    return n;
  }
  /// Bytes of one chunk on disk, allocated whole when a frame starts it.
  hsize_t chunk_bytes() const { return rows_per_chunk_ * row_values() * bytes_per_value(kind_); }
  const std::string& where() const { return object_.where(); }

  /// Appends one row from `data` (row_values() doubles / ints / const char*).
  void append(const void* data) {
    resize(rows_ + 1);
    write_row(rows_ - 1, data);
  }

  void resize(hsize_t rows) {
    std::vector<hsize_t> dims{rows};
    dims.insert(dims.end(), row_.begin(), row_.end());
    check_status(H5Dset_extent(object_.id(), dims.data()), "H5Dset_extent", where());
    rows_ = rows;
  }

  // A journal's last chunk is rewritten in place at every flush. A run killed during that write
  // leaves it torn: its rows up to the last flush hold the bytes they had (rewritten unchanged),
  // but its Fletcher32 checksum no longer matches. So rows in complete chunks are read with their
  // checksums checked (damage there is an error), and the last chunk, where its checksum fails,
  // is read unchecked and counted (unchecked_reads()).
  void read_row(hsize_t index, void* data) const { read_rows(index, 1, data); }
  /// All rows (doubles), row-major.
  std::vector<double> read_all_doubles() const {
    std::vector<double> values(static_cast<size_t>(rows_ * row_values()));
    if (!values.empty()) read_rows(0, rows_, values.data());
    return values;
  }
  /// Reads that had to skip the last chunk's checksum (a write cut short, see above).
  int unchecked_reads() const { return unchecked_reads_; }
  std::vector<std::string> read_all_strings() const {
    std::vector<std::string> values;
    if (rows_ == 0) return values;
    const Handle type = vlen_string_type(where());
    std::vector<char*> pointers(static_cast<size_t>(rows_ * row_values()), nullptr);
    check_status(H5Dread(object_.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()), "H5Dread", where());
    for (char* p : pointers) values.emplace_back(p != nullptr ? p : "");
    const Handle all = space_of(object_);
    H5Dvlen_reclaim(type.id(), all.id(), H5P_DEFAULT, pointers.data());
    return values;
  }

  void close() { object_.close(); }

 private:
  static hsize_t bytes_per_value(Kind kind) { return kind == Kind::f64 ? 8 : kind == Kind::i32 ? 4 : sizeof(char*); }

  Series(Obj object, Kind kind, std::vector<hsize_t> row)
      : object_(std::move(object)), kind_(kind), row_(std::move(row)), unchecked_(plist(H5P_DATASET_XFER, where())) {
    check_status(H5Pset_edc_check(unchecked_.id(), H5Z_DISABLE_EDC), "H5Pset_edc_check", where());
  }

  static Handle file_type(Kind kind, const std::string& where) {
    switch (kind) {
      case Kind::f64: return Handle(check_id(H5Tcopy(H5T_IEEE_F64LE), "H5Tcopy", where), H5Tclose, "H5Tclose", where);
      case Kind::i32: return Handle(check_id(H5Tcopy(H5T_STD_I32LE), "H5Tcopy", where), H5Tclose, "H5Tclose", where);
      case Kind::string: break;
    }
    return vlen_string_type(where);
  }

  // The raw-data chunk cache holds four chunks (at least 1 MiB), and a fully written chunk
  // is the first to go (w0 = 1): frames are written row after row.
  static Handle access_plist(const std::vector<hsize_t>& chunk, hsize_t value_bytes, const std::string& where) {
    Handle dapl = plist(H5P_DATASET_ACCESS, where);
    hsize_t bytes = value_bytes;
    for (hsize_t c : chunk) bytes *= c;
    check_status(H5Pset_chunk_cache(dapl.id(), 521, std::max<size_t>(4 * bytes, 1 << 20), 1.0), "H5Pset_chunk_cache",
                 where);
    return dapl;
  }

  void write_row(hsize_t index, const void* data) { transfer(index, 1, const_cast<void*>(data), true, true); }

  void read_rows(hsize_t first, hsize_t count, void* data) const {
    try {
      transfer(first, count, data, false, true);
    } catch (const std::runtime_error&) {
      const hsize_t last = rows_ == 0 ? 0 : (rows_ - 1) / rows_per_chunk_ * rows_per_chunk_;
      if (kind_ == Kind::string || first + count <= last) throw;
      if (first < last) transfer(first, last - first, data, false, true);  // complete chunks: checked
      const hsize_t from = std::max(first, last);
      auto* bytes = static_cast<char*>(data) + (from - first) * row_values() * bytes_per_value(kind_);
      transfer(from, first + count - from, bytes, false, false);
      ++unchecked_reads_;
    }
  }

  // Rows [first, first + count) from or to `data`. `check`: verify the chunks' checksums on read.
  // Writes never verify: a write into the last chunk reads it first, and after a torn write its
  // checksum is stale until this write renews it.
  void transfer(hsize_t first, hsize_t count, void* data, bool write, bool check) const {
    const Handle file_space = space_of(object_);
    std::vector<hsize_t> start(row_.size() + 1, 0), counts{count};
    start[0] = first;
    counts.insert(counts.end(), row_.begin(), row_.end());
    check_status(H5Sselect_hyperslab(file_space.id(), H5S_SELECT_SET, start.data(), nullptr, counts.data(), nullptr),
                 "H5Sselect_hyperslab", where());
    const Handle memory_space(check_id(H5Screate_simple(static_cast<int>(counts.size()), counts.data(), nullptr),
                                       "H5Screate_simple", where()),
                              H5Sclose, "H5Sclose", where());
    Handle string_type;
    hid_t memory_type = H5T_NATIVE_DOUBLE;
    if (kind_ == Kind::i32) memory_type = H5T_NATIVE_INT;
    if (kind_ == Kind::string) {
      string_type = vlen_string_type(where());
      memory_type = string_type.id();
    }
    const hid_t dxpl = write || !check ? unchecked_.id() : H5P_DEFAULT;
    if (write) {
      check_status(H5Dwrite(object_.id(), memory_type, memory_space.id(), file_space.id(), dxpl, data),
                   "H5Dwrite", where());
    } else {
      check_status(H5Dread(object_.id(), memory_type, memory_space.id(), file_space.id(), dxpl, data),
                   "H5Dread", where());
    }
  }

  Obj object_;
  Kind kind_;
  std::vector<hsize_t> row_;
  hsize_t rows_ = 0;
  hsize_t rows_per_chunk_ = 1;
  Handle unchecked_;  // transfer property list without checksum verification (writes, torn last chunks)
  mutable int unchecked_reads_ = 0;
};

using Kind = Series::Kind;

// The scalar f64 series of a frame: name under /transient, units, member.
struct ScalarField {
  const char* name;
  const char* units;
  double TransientFrame::*member;
};
const ScalarField kScalars[] = {
    {"spin_rate_rad_s", "rad/s", &TransientFrame::spin_rate},
    {"pressure_pa", "Pa", &TransientFrame::pressure},
    {"energy/kinetic", "J", &TransientFrame::kinetic},
    {"energy/strain", "J", &TransientFrame::strain},
    {"energy/pressure_work", "J", &TransientFrame::pressure_work},
    {"energy/external_work", "J", &TransientFrame::external_work},
    {"energy/dissipated", "J", &TransientFrame::dissipated},
    {"energy/balance_error", "J", &TransientFrame::balance_error},
    {"constraint_norm", "m", &TransientFrame::constraint_norm},
    {"velocity_constraint_norm", "m/s", &TransientFrame::velocity_constraint_norm},
    {"wrinkle_indicator", "1", &TransientFrame::wrinkle_indicator},
    {"axis_deflection", "m", &TransientFrame::axis_deflection},
    {"step_size", "s", &TransientFrame::step_size},
    {"frame_rate_rad_s", "rad/s", &TransientFrame::frame_rate},
    {"frame_angle_rad", "rad", &TransientFrame::frame_angle},
    {"min_membrane_stress_pa", "Pa", &TransientFrame::min_membrane_stress},
    {"buckling_ratio", "1", &TransientFrame::buckling_ratio},
    {"angular_momentum_z", "kg m^2/s", &TransientFrame::angular_momentum},
    {"angular_momentum_error", "kg m^2/s", &TransientFrame::angular_momentum_error},
};

const char* const kModeSeries[] = {"time", "spin_rate_rad_s", "frequency_hz", "growth_rate"};

std::string number(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

// Creates the file with everything but frames; closed again before the writer opens it.
void create_transient_file(const std::string& path, const RunInfo& run, const MeshData& mesh, int n_coordinates) {
  h5::File file = h5::File::create(path);
  write_run_header(file, run, mesh, false);  // finished_utc: by finish()
  h5::Group transient = h5::Group::create(file, "transient");
  h5::write_attribute(transient, "status", std::string("running"));
  h5::write_attribute(transient, "n_coordinates", n_coordinates);
  h5::write_attribute(transient, "nodes", static_cast<int>(mesh.nodes.rows()));
  h5::write_attribute(transient, "coords_per_node", mesh.coords_per_node);
  h5::write_attribute(transient, "restarts", 0);
  // The viewing meshes' sizes, for the .xmf of a resumed run (transient_xdmf.hpp).
  h5::write_attribute(transient, "surface_points", static_cast<int>(mesh.vis_points.rows()));
  h5::write_attribute(transient, "surface_cells", static_cast<int>(mesh.vis_quads.rows()));
  h5::write_attribute(transient, "quads", static_cast<int>(mesh.quads.rows()));
  h5::Group surface = h5::Group::create(transient, "surface");
  surface.close();
  const auto C = static_cast<hsize_t>(n_coordinates);
  const auto N = static_cast<hsize_t>(mesh.nodes.rows());
  Series::create(transient, "time", {}, Kind::f64, "s").close();
  Series::create(transient, "q", {C}, Kind::f64, "m, 1 (r: m; r_x, r_y: 1)").close();
  Series::create(transient, "v", {C}, Kind::f64, "m/s, 1/s (r: m/s; r_x, r_y: 1/s)").close();
  Series::create(transient, "node_position", {N, 3}, Kind::f64, "m").close();
  h5::Group energy = h5::Group::create(transient, "energy");
  energy.close();
  for (const ScalarField& f : kScalars) Series::create(transient, f.name, {}, Kind::f64, f.units).close();
  Series::create(transient, "order", {}, Kind::i32, "1").close();
  h5::Group events = h5::Group::create(transient, "events");
  Series::create(events, "name", {}, Kind::string, "1").close();
  Series::create(events, "time", {}, Kind::f64, "s").close();
  Series::create(events, "value", {}, Kind::f64, "1").close();
  events.close();
  transient.close();
  file.close();
}

}  // namespace

// ---------------------------------------------------------------------------------------------
struct TransientWriter::Impl {
  // Declaration order matters: members are destroyed in reverse, so the datasets close
  // before their groups and the file, and the file before the claim on it is given up.
  WriterLock lock;
  std::string path;
  Obj file;
  Obj transient;
  Obj events;
  Series time, q, v, node_position, order;
  std::vector<Series> scalars;  // kScalars order
  Series event_name, event_time, event_value;
  std::vector<Series> modes;  // /transient/modes: time, spin_rate_rad_s, frequency_hz, growth_rate (empty: none yet)
  std::optional<Obj> modes_group;
  std::optional<Obj> surface;   // /transient/surface (absent in files of older versions)
  TransientXdmfMesh xdmf_mesh;  // sizes of the meshes the frames' surfaces use
  std::vector<TransientXdmfFrame> xdmf_frames;  // every frame in the file that has a surface
  std::string xmf_path;         // "" until write_xdmf_on_flush
  int xmf_frames_listed = 0;    // frames the .xmf on disk lists
  int n_coordinates = 0, nodes = 0, coords_per_node = 9;
  int flush_every = 10, frames = 0, since_flush = 0;
  double room_needed = 0.0;  // bytes, TransientWriter::room_needed (constant: set once the series are open)
  double last_time = -std::numeric_limits<double>::infinity();
  bool finished = false;
  std::vector<double> row;  // node_position buffer

  Impl(WriterLock claim, std::string file_path, Obj file_object, Obj transient_group, Obj events_group)
      : lock(std::move(claim)),
        path(std::move(file_path)),
        file(std::move(file_object)),
        transient(std::move(transient_group)),
        events(std::move(events_group)),
        time(Series::open(transient, "time", Kind::f64)),
        q(Series::open(transient, "q", Kind::f64)),
        v(Series::open(transient, "v", Kind::f64)),
        node_position(Series::open(transient, "node_position", Kind::f64)),
        order(Series::open(transient, "order", Kind::i32)),
        event_name(Series::open(events, "name", Kind::string)),
        event_time(Series::open(events, "time", Kind::f64)),
        event_value(Series::open(events, "value", Kind::f64)) {
    for (const ScalarField& f : kScalars) scalars.push_back(Series::open(transient, f.name, Kind::f64));
    n_coordinates = read_int_attribute(transient, "n_coordinates");
    nodes = read_int_attribute(transient, "nodes");
    coords_per_node = read_int_attribute(transient, "coords_per_node");
    if (q.row() != std::vector<hsize_t>{static_cast<hsize_t>(n_coordinates)} ||
        v.row() != q.row() || node_position.row() != std::vector<hsize_t>{static_cast<hsize_t>(nodes), 3}) {
      throw std::runtime_error("'" + path + "': /transient/q, v, node_position do not match the attributes "
                               "n_coordinates = " + std::to_string(n_coordinates) + ", nodes = " +
                               std::to_string(nodes));
    }
    auto size_attribute = [&](const char* name) {
      return has_attribute(transient, name) ? read_int_attribute(transient, name) : 0;
    };
    xdmf_mesh = {size_attribute("surface_points"), size_attribute("surface_cells"), nodes, size_attribute("quads")};
    if (has_link(transient, "surface")) surface.emplace(open_group(transient, "surface"));
    row.resize(3 * static_cast<size_t>(nodes));
    // New chunks are allocated whole when a frame starts one (for each per-frame dataset at
    // once, in the worst case), plus the metadata of a flush: twice that, and 1 MiB.
    double chunks = 0.0;
    for (Series* s : per_frame()) chunks += static_cast<double>(s->chunk_bytes());
    // A frame's surface datasets (position and displacement, f32) are written whole.
    const double surface_bytes = 2.0 * 12.0 * static_cast<double>(std::max<long long>(xdmf_mesh.surface_points, nodes));
    room_needed = 2.0 * chunks + surface_bytes + 1024.0 * 1024.0;
    if (has_link(transient, "modes")) {
      modes_group.emplace(open_group(transient, "modes"));
      for (const char* name : kModeSeries) modes.push_back(Series::open(*modes_group, name, Kind::f64));
    }
  }

  std::vector<Series*> per_frame() {
    std::vector<Series*> all{&time, &q, &v, &node_position, &order};
    for (Series& s : scalars) all.push_back(&s);
    return all;
  }

  // `claim`: this writer's lock on `path` (WriterLock::acquire), taken before the file was
  // created or opened.
  static std::unique_ptr<Impl> open(const std::string& path, int flush_every, WriterLock claim) {
    if (flush_every < 1) throw std::invalid_argument("TransientWriter: flush_every must be >= 1, got " + std::to_string(flush_every));
    Obj file = open_file(path, true);
    Obj transient = open_group(file, "transient");
    Obj events = open_group(transient, "events");
    auto impl = std::make_unique<Impl>(std::move(claim), path, std::move(file), std::move(transient), std::move(events));
    impl->flush_every = flush_every;
    return impl;
  }

  // `xmf_now`: rewrite the .xmf whatever it lists (the first frame, the end, a new .xmf). Else
  // it is rewritten at every flush while it lists fewer than 100 frames, then once the file holds
  // 10 % more frames than it lists: ever more rarely, so that a run of N frames
  // writes O(N) text in all (about 10 times the final file), not O(N²/flush_every).
  void flush(bool xmf_now = false) {
    check_status(H5Fflush(file.id(), H5F_SCOPE_LOCAL), "H5Fflush", file.where());
    since_flush = 0;
    const int listed = xmf_frames_listed;
    const int held = static_cast<int>(xdmf_frames.size());
    if (xmf_path.empty() || !(xmf_now || held - listed >= (listed < 100 ? 1 : listed / 10))) return;
    // After the flush, so that the .xmf never names a frame the .h5 on disk does not hold.
    write_transient_xdmf(xmf_path, std::filesystem::path(path).filename().string(), xdmf_mesh, xdmf_frames);
    xmf_frames_listed = held;
  }

  // Before anything of the frame is written: a surface of the wrong size.
  void check_surface(const TransientFrame& frame) const {
    const Eigen::Index n = frame.surface_position.size();
    if (n == 0 && frame.surface_displacement.size() == 0) return;
    if (n != 3 * xdmf_mesh.surface_points || frame.surface_displacement.size() != n)
      throw std::invalid_argument("TransientWriter::append: the surface has " + std::to_string(n) + " position and " +
                                  std::to_string(frame.surface_displacement.size()) + " displacement values, expected " +
                                  std::to_string(3 * xdmf_mesh.surface_points) + " each ('" + path + "')");
  }

  // Frame k's surface datasets (TransientFrame::surface_position), in single precision: what a
  // picture needs, half the bytes.
  void write_surface(const TransientFrame& frame) {
    if (!surface || xmf_path.empty()) return;  // only for a viewer (write_xdmf_on_flush)
    const bool fine = frame.surface_position.size() > 0;
    const TransientXdmfFrame x{frames, frame.time, frame.spin_rate, frame.pressure, frame.wrinkle_indicator,
                               frame.buckling_ratio, frame.frame_angle, fine};
    auto write = [&](const std::string& name, const double* data, hsize_t points) {
      h5::Dataset d = h5::write_doubles_as_single_compressed(*surface, name, {points, 3}, data);
      h5::write_attribute(d, "units", std::string("m"));
      d.close();
    };
    if (fine) {
      const auto points = static_cast<hsize_t>(xdmf_mesh.surface_points);
      write(surface_position_name(frames), frame.surface_position.data(), points);
      write(surface_displacement_name(frames), frame.surface_displacement.data(), points);
    } else {  // the nodes' r, turned from q's frame into the inertial one
      const double c = std::cos(frame.frame_angle), s = std::sin(frame.frame_angle);
      std::vector<double> inertial(row.size());
      for (size_t n = 0; n < row.size(); n += 3) {
        inertial[n] = c * row[n] - s * row[n + 1];
        inertial[n + 1] = s * row[n] + c * row[n + 1];
        inertial[n + 2] = row[n + 2];
      }
      write(surface_position_name(frames), inertial.data(), static_cast<hsize_t>(nodes));
    }
    xdmf_frames.push_back(x);
  }

  void require_open(const char* what) const {
    if (finished) throw std::logic_error(std::string("TransientWriter::") + what + " after finish() for '" + path + "'");
  }

  void close() {
    for (Series* s : per_frame()) s->close();
    for (Series& s : modes) s.close();
    if (modes_group) modes_group->close();
    if (surface) surface->close();
    event_name.close();
    event_time.close();
    event_value.close();
    events.close();
    transient.close();
    file.close();
  }
};

TransientWriter::TransientWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

TransientWriter::TransientWriter(const std::string& path, const RunInfo& run, const MeshData& mesh, int n_coordinates,
                                 int flush_every, WriterLock claim) {
  const long long node_coords = static_cast<long long>(mesh.coords_per_node) * mesh.nodes.rows();
  if (mesh.coords_per_node < 3)
    throw std::invalid_argument("TransientWriter: coords_per_node is " + std::to_string(mesh.coords_per_node) + ", need >= 3");
  // No nodes: a scene of rigid bodies alone (/transient/node_position is then N x 0 x 3).
  if (n_coordinates < node_coords)
    throw std::invalid_argument("TransientWriter: n_coordinates = " + std::to_string(n_coordinates) + " < " +
                                std::to_string(node_coords) + " (coords_per_node · nodes)");
  if (flush_every < 1)
    throw std::invalid_argument("TransientWriter: flush_every must be >= 1, got " + std::to_string(flush_every));
  check_replaceable(path);
  if (!claim.held()) claim = WriterLock::acquire(path);  // before HDF5 truncates it: never another run's journal
  const bool created = claim.created();
  try {
    create_transient_file(path, run, mesh, n_coordinates);
    impl_ = Impl::open(path, flush_every, std::move(claim));
  } catch (...) {
    if (created) std::remove(path.c_str());  // an empty or half-made file this call made
    throw;
  }
}

TransientWriter::~TransientWriter() = default;
TransientWriter::TransientWriter(TransientWriter&&) noexcept = default;
TransientWriter& TransientWriter::operator=(TransientWriter&&) noexcept = default;

void TransientWriter::append(const TransientFrame& frame) {
  Impl& w = *impl_;
  w.require_open("append");
  if (frame.q.size() != w.n_coordinates || frame.v.size() != w.n_coordinates) {
    throw std::invalid_argument("TransientWriter::append: q has " + std::to_string(frame.q.size()) + " and v " +
                                std::to_string(frame.v.size()) + " values, expected " +
                                std::to_string(w.n_coordinates) + " ('" + w.path + "')");
  }
  if (!std::isfinite(frame.time) || !(frame.time > w.last_time)) {
    throw std::invalid_argument("TransientWriter::append: time " + number(frame.time) +
                                " is not finite or not later than the previous frame's " + number(w.last_time) +
                                " ('" + w.path + "')");
  }
  w.check_surface(frame);
  for (int n = 0; n < w.nodes; ++n)
    for (int c = 0; c < 3; ++c) w.row[3 * n + c] = frame.q[static_cast<Eigen::Index>(w.coords_per_node) * n + c];
  w.time.append(&frame.time);
  w.q.append(frame.q.data());
  w.v.append(frame.v.data());
  w.node_position.append(w.row.data());
  w.order.append(&frame.order);
  for (size_t k = 0; k < w.scalars.size(); ++k) w.scalars[k].append(&(frame.*kScalars[k].member));
  w.write_surface(frame);
  w.last_time = frame.time;
  ++w.frames;
  if (++w.since_flush >= w.flush_every) {
    w.flush();
  } else if (w.frames == 1) {  // the first frame at once, so that a viewer has something to open from the start
    const int since = w.since_flush;
    w.flush(true);
    w.since_flush = since;  // the cadence stays every flush_every frames
  }
}

void TransientWriter::set_attribute(const std::string& name, const std::string& value) {
  impl_->require_open("set_attribute");
  if (name == "status") throw std::invalid_argument("TransientWriter::set_attribute: 'status' is set by finish()");
  replace_attribute(impl_->transient, name, value);
}

void TransientWriter::add_event(const std::string& name, double time, double value) {
  Impl& w = *impl_;
  w.require_open("add_event");
  const char* text = name.c_str();
  w.event_name.append(&text);
  w.event_time.append(&time);
  w.event_value.append(&value);
}

void TransientWriter::add_modal_snapshot(double time, double spin_rate, const Eigen::VectorXd& frequency_hz,
                                         const Eigen::VectorXd& growth_rate) {
  Impl& w = *impl_;
  w.require_open("add_modal_snapshot");
  const auto m = static_cast<hsize_t>(frequency_hz.size());
  if (growth_rate.size() != frequency_hz.size() || m == 0)
    throw std::invalid_argument("TransientWriter::add_modal_snapshot: " + std::to_string(frequency_hz.size()) +
                                " frequencies and " + std::to_string(growth_rate.size()) + " growth rates ('" + w.path + "')");
  if (w.modes.empty()) {
    h5::Group g = h5::Group::create(w.transient, "modes");
    Series::create(g, "time", {}, Kind::f64, "s").close();
    Series::create(g, "spin_rate_rad_s", {}, Kind::f64, "rad/s").close();
    Series::create(g, "frequency_hz", {m}, Kind::f64, "Hz").close();
    Series::create(g, "growth_rate", {m}, Kind::f64, "1/s").close();
    g.close();
    w.modes_group.emplace(open_group(w.transient, "modes"));
    for (const char* name : kModeSeries) w.modes.push_back(Series::open(*w.modes_group, name, Kind::f64));
  }
  if (w.modes[2].row() != std::vector<hsize_t>{m})
    throw std::invalid_argument("TransientWriter::add_modal_snapshot: " + std::to_string(m) + " modes, the file has " +
                                std::to_string(w.modes[2].row_values()) + " ('" + w.path + "')");
  w.modes[0].append(&time);
  w.modes[1].append(&spin_rate);
  w.modes[2].append(frequency_hz.data());
  w.modes[3].append(growth_rate.data());
}

void TransientWriter::flush() {
  impl_->require_open("flush");
  impl_->flush();
}

void TransientWriter::write_xdmf_on_flush(const std::string& xmf_path) {
  impl_->require_open("write_xdmf_on_flush");
  impl_->xmf_path = xmf_path;
  impl_->flush(true);
}

void TransientWriter::finish(const std::string& status) {
  Impl& w = *impl_;
  w.require_open("finish");
  replace_attribute(w.transient, "status", status);
  replace_attribute(w.file, "finished_utc", utc_now());
  w.flush(true);
  w.finished = true;
  w.close();
  w.lock.release();  // the run is over: the file may be resumed or rewritten at once
}

double TransientWriter::room_left() const {
  const std::string& path = impl_->path;
  double room = std::numeric_limits<double>::infinity();
  std::string directory = std::filesystem::path(path).parent_path().string();
  if (directory.empty()) directory = ".";
  struct statvfs fs {};
  if (::statvfs(directory.c_str(), &fs) == 0)
    room = static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize);
  struct rlimit limit {};
  struct stat file {};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY && ::stat(path.c_str(), &file) == 0)
    room = std::min(room, static_cast<double>(limit.rlim_cur) - static_cast<double>(file.st_size));
  return std::max(room, 0.0);
}

double TransientWriter::room_needed() const { return impl_->room_needed; }

int TransientWriter::frames() const { return impl_->frames; }
const std::string& TransientWriter::path() const { return impl_->path; }

// ---------------------------------------------------------------------------------------------
TransientState read_last_frame(const std::string& path) {
  try {
    Obj file = open_file(path, false);
    if (!has_link(file, "transient")) throw std::runtime_error("no /transient group");
    Obj transient = open_group(file, "transient");
    const Series time = Series::open(transient, "time", Kind::f64);
    const Series q = Series::open(transient, "q", Kind::f64);
    const Series v = Series::open(transient, "v", Kind::f64);
    // After a crash between flushes the datasets may disagree; the shortest one counts.
    const hsize_t frames = std::min({time.rows(), q.rows(), v.rows()});
    if (frames == 0) throw std::runtime_error("no frames in /transient");
    TransientState s;
    s.frames = static_cast<int>(frames);
    time.read_row(frames - 1, &s.time);
    s.q.resize(static_cast<Eigen::Index>(q.row_values()));
    s.v.resize(static_cast<Eigen::Index>(v.row_values()));
    q.read_row(frames - 1, s.q.data());
    v.read_row(frames - 1, s.v.data());
    s.times = time.read_all_doubles();
    s.times.resize(frames);
    s.last.time = s.time;
    s.last.q = s.q;
    s.last.v = s.v;
    for (const ScalarField& f : kScalars) {
      if (!has_link(transient, f.name)) continue;
      const Series series = Series::open(transient, f.name, Kind::f64);
      if (series.rows() >= frames) series.read_row(frames - 1, &(s.last.*f.member));
      if (series.unchecked_reads() > 0) s.unchecked_last_chunk = true;
    }
    if (time.unchecked_reads() + q.unchecked_reads() + v.unchecked_reads() > 0) s.unchecked_last_chunk = true;
    s.status = has_attribute(transient, "status") ? read_string_attribute(transient, "status") : "";
    s.scenario_yaml = has_attribute(file, "scenario_yaml") ? read_string_attribute(file, "scenario_yaml") : "";
    s.model_fingerprint =
        has_attribute(transient, "model_fingerprint") ? read_string_attribute(transient, "model_fingerprint") : "";
    return s;
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    // A file cut short (the disk filled or a size limit hit while it was written) cannot be gone on from.
    const std::string hint = what.find("truncated file") != std::string::npos
                                 ? " (the file was cut short, e.g. by a full disk: run again without --resume)"
                             : what == "no frames in /transient"
                                 ? " (the run stopped before its first frame: nothing to go on from, run again without "
                                   "--resume)"
                                 : "";
    throw std::runtime_error("read_last_frame: cannot read a transient frame from '" + path + "': " + what + hint);
  }
}

std::unique_ptr<TransientWriter> reopen_transient(const std::string& path, double t_restart, int flush_every,
                                                  WriterLock claim) {
  std::unique_ptr<TransientWriter::Impl> w;
  try {
    if (!claim.held()) claim = WriterLock::acquire(path, false);
    w = TransientWriter::Impl::open(path, flush_every, std::move(claim));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("reopen_transient: cannot open '" + path + "' for a restart: " + e.what());
  }
  // Kept: the leading frames with time <= t_restart (and strictly increasing), no more than
  // the shortest per-frame dataset holds.
  const std::vector<double> times = w->time.read_all_doubles();
  hsize_t keep = 0;
  while (keep < times.size() && times[keep] <= t_restart && (keep == 0 || times[keep] > times[keep - 1])) ++keep;
  for (Series* s : w->per_frame()) keep = std::min(keep, s->rows());
  for (Series* s : w->per_frame()) s->resize(keep);
  w->frames = static_cast<int>(keep);
  if (w->surface) {  // the kept frames' surfaces stay (and go into the .xmf); later ones go
    for (int k = static_cast<int>(keep);; ++k) {
      const std::string p = surface_position_name(k), d = surface_displacement_name(k);
      if (!has_link(*w->surface, p)) break;
      check_status(H5Ldelete(w->surface->id(), p.c_str(), H5P_DEFAULT), "H5Ldelete", w->surface->where());
      if (has_link(*w->surface, d))
        check_status(H5Ldelete(w->surface->id(), d.c_str(), H5P_DEFAULT), "H5Ldelete", w->surface->where());
    }
    std::vector<std::vector<double>> values;
    for (const char* name : {"spin_rate_rad_s", "pressure_pa", "wrinkle_indicator", "buckling_ratio", "frame_angle_rad"})
      for (size_t i = 0; i < std::size(kScalars); ++i)
        if (std::string(kScalars[i].name) == name) values.push_back(w->scalars[i].read_all_doubles());
    for (hsize_t k = 0; k < keep; ++k) {
      const int i = static_cast<int>(k);
      if (!has_link(*w->surface, surface_position_name(i))) continue;
      auto at = [&](size_t series) { return k < values[series].size() ? values[series][k] : 0.0; };
      w->xdmf_frames.push_back({i, times[k], at(0), at(1), at(2), at(3), at(4),
                                has_link(*w->surface, surface_displacement_name(i))});
    }
  }
  w->last_time = keep > 0 ? times[keep - 1] : -std::numeric_limits<double>::infinity();

  // Events after t_restart will happen again (or not) in the continued run.
  const hsize_t n_events = std::min({w->event_name.rows(), w->event_time.rows(), w->event_value.rows()});
  std::vector<std::string> names = w->event_name.read_all_strings();
  std::vector<double> event_times = w->event_time.read_all_doubles();
  std::vector<double> event_values = w->event_value.read_all_doubles();
  if (!w->modes.empty()) {  // modal snapshots after t_restart are computed again
    const std::vector<double> mt = w->modes[0].read_all_doubles();
    hsize_t k = 0;
    while (k < mt.size() && mt[k] <= t_restart) ++k;
    for (Series& s : w->modes) s.resize(std::min(k, s.rows()));
  }
  w->event_name.resize(0);
  w->event_time.resize(0);
  w->event_value.resize(0);
  TransientWriter writer(std::move(w));
  for (hsize_t k = 0; k < n_events; ++k) {
    if (event_times[k] <= t_restart) writer.add_event(names[k], event_times[k], event_values[k]);
  }
  TransientWriter::Impl& impl = *writer.impl_;
  writer.add_event("restart", keep > 0 ? impl.last_time : t_restart, static_cast<double>(keep));
  const int restarts = has_attribute(impl.transient, "restarts") ? read_int_attribute(impl.transient, "restarts") : 0;
  replace_attribute(impl.transient, "restarts", restarts + 1);
  replace_attribute(impl.transient, "status", std::string("running"));
  impl.flush();
  return std::make_unique<TransientWriter>(std::move(writer));
}

std::unique_ptr<TransientWriter> reopen_transient(const std::string& path, double t_restart) {
  return reopen_transient(path, t_restart, 10);
}

}  // namespace spinflate::output
