#include "core/output/h5_file.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace spinflate::output::h5 {
namespace {

// H5Ewalk2 visits the error stack; walking upward, entry 0 is the innermost failure,
// which carries the specific reason (e.g. the errno text of a failed open).
herr_t take_innermost(unsigned n, const H5E_error2_t* error, void* client_data) {
  auto* message = static_cast<std::string*>(client_data);
  if (n == 0 && error != nullptr && error->desc != nullptr) *message = error->desc;
  return 0;
}

std::string innermost_message() {
  std::string message;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, take_innermost, &message);
  H5Eclear2(H5E_DEFAULT);
  // HDF5's write failures carry a newline and the byte counts; keep one line, up to the errno text.
  for (char& c : message)
    if (c == '\n') c = ' ';
  const size_t buf = message.find(", buf = ");
  if (buf != std::string::npos) message.erase(buf);
  return message;
}

std::string child_where(const Object& parent, const std::string& name) { return child_path(parent.where(), name); }

// No dims: a scalar (one value, rank 0).
Handle simple_space(const std::vector<hsize_t>& dims, const std::string& where) {
  if (dims.empty()) return Handle(check_id(H5Screate(H5S_SCALAR), "H5Screate", where), H5Sclose, "H5Sclose", where);
  return Handle(check_id(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), "H5Screate_simple",
                         where),
                H5Sclose, "H5Sclose", where);
}

hsize_t element_count(const std::vector<hsize_t>& dims) {
  return std::accumulate(dims.begin(), dims.end(), hsize_t{1}, [](hsize_t a, hsize_t b) { return a * b; });
}

}  // namespace

std::vector<hsize_t> checksum_chunk(const std::vector<hsize_t>& dims, size_t value_bytes) {
  // About 1 MiB per chunk: the checksum then localizes damage to a small part of a large
  // array, and a reader of one row does not decode the whole array.
  const hsize_t target = hsize_t{1} << 20;
  std::vector<hsize_t> chunk(dims);
  if (element_count(dims) == 0) return chunk;  // nothing to chunk (and no division by zero)
  for (size_t i = 0; i < chunk.size(); ++i) {
    hsize_t rest = std::max<size_t>(value_bytes, 1);
    for (size_t j = i + 1; j < chunk.size(); ++j) rest *= chunk[j];
    chunk[i] = std::clamp<hsize_t>(target / rest, 1, std::max<hsize_t>(dims[i], 1));
    if (chunk[i] == dims[i]) break;  // the remaining dimensions are whole
  }
  return chunk;
}

Handle checksummed_layout(const std::vector<hsize_t>& dims, size_t value_bytes, const std::string& where) {
  Handle dcpl(check_id(H5Pcreate(H5P_DATASET_CREATE), "H5Pcreate", where), H5Pclose, "H5Pclose", where);
  // A scalar cannot be chunked, nor can an empty array: those two stay contiguous, unchecked.
  if (dims.empty() || element_count(dims) == 0) return dcpl;
  const std::vector<hsize_t> chunk = checksum_chunk(dims, value_bytes);
  check_status(H5Pset_chunk(dcpl.id(), static_cast<int>(chunk.size()), chunk.data()), "H5Pset_chunk", where);
  check_status(H5Pset_fletcher32(dcpl.id()), "H5Pset_fletcher32", where);
  return dcpl;
}

namespace {

Handle write_numeric(const Object& parent, const std::string& name, const std::vector<hsize_t>& dims,
                     hid_t file_type, hid_t memory_type, const void* data, bool compress = false) {
  const std::string where = child_where(parent, name);
  const Handle space = simple_space(dims, where);
  const Handle dcpl = checksummed_layout(dims, H5Tget_size(file_type), where);
  if (compress && element_count(dims) > 0) {  // byte shuffle, then deflate: the checksum (already set) comes last
    check_status(H5Premove_filter(dcpl.id(), H5Z_FILTER_FLETCHER32), "H5Premove_filter", where);
    check_status(H5Pset_shuffle(dcpl.id()), "H5Pset_shuffle", where);
    check_status(H5Pset_deflate(dcpl.id(), 4), "H5Pset_deflate", where);
    check_status(H5Pset_fletcher32(dcpl.id()), "H5Pset_fletcher32", where);
  }
  Handle dataset(check_id(H5Dcreate2(parent.id(), name.c_str(), file_type, space.id(), H5P_DEFAULT, dcpl.id(),
                                     H5P_DEFAULT),
                          "H5Dcreate2", where),
                 H5Dclose, "H5Dclose", where);
  // An empty dataset keeps its shape (e.g. [0, coordinates]) but has nothing to write.
  if (element_count(dims) > 0) {
    check_status(H5Dwrite(dataset.id(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "H5Dwrite", where);
  }
  return dataset;
}

}  // namespace

std::string child_path(const std::string& where, const std::string& name) {
  return where + (!where.empty() && where.back() == '/' ? "" : "/") + name;
}

Handle vlen_string_type(const std::string& where) {
  Handle type(check_id(H5Tcopy(H5T_C_S1), "H5Tcopy", where), H5Tclose, "H5Tclose", where);
  check_status(H5Tset_size(type.id(), H5T_VARIABLE), "H5Tset_size", where);
  check_status(H5Tset_cset(type.id(), H5T_CSET_UTF8), "H5Tset_cset", where);
  return type;
}

void fail(const std::string& function, const std::string& where) {
  const std::string detail = innermost_message();
  throw std::runtime_error(function + " failed for '" + where + "'" + (detail.empty() ? "" : ": " + detail));
}

hid_t check_id(hid_t id, const char* function, const std::string& where) {
  if (id < 0) fail(function, where);
  return id;
}

void check_status(herr_t status, const char* function, const std::string& where) {
  if (status < 0) fail(function, where);
}

void silence_error_printing() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

void skip_library_cleanup_at_exit() { H5dont_atexit(); }

// ---------------------------------------------------------------------------------------------
Handle::Handle(hid_t id, Closer closer, const char* closer_name, std::string where)
    : id_(id), closer_(closer), closer_name_(closer_name), where_(std::move(where)) {}

Handle::~Handle() {
  // Only reached without close() on an error path, where the first exception matters.
  if (id_ >= 0 && closer_ != nullptr) closer_(id_);
}

Handle::Handle(Handle&& other) noexcept
    : id_(other.id_), closer_(other.closer_), closer_name_(other.closer_name_), where_(std::move(other.where_)) {
  other.id_ = H5I_INVALID_HID;
}

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    if (id_ >= 0 && closer_ != nullptr) closer_(id_);
    id_ = other.id_;
    closer_ = other.closer_;
    closer_name_ = other.closer_name_;
    where_ = std::move(other.where_);
    other.id_ = H5I_INVALID_HID;
  }
  return *this;
}

void Handle::close() {
  if (id_ < 0) return;
  const hid_t id = id_;
  id_ = H5I_INVALID_HID;
  check_status(closer_(id), closer_name_, where_);
}

// ---------------------------------------------------------------------------------------------
File File::create(const std::string& path) {
  silence_error_printing();
  const hid_t id = check_id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), "H5Fcreate", path);
  return File(Handle(id, H5Fclose, "H5Fclose", path + ":/"));
}

Group Group::create(const Object& parent, const std::string& name) {
  const std::string where = child_where(parent, name);
  const hid_t id =
      check_id(H5Gcreate2(parent.id(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "H5Gcreate2", where);
  return Group(Handle(id, H5Gclose, "H5Gclose", where));
}

Dataset write_doubles(const Object& parent, const std::string& name, const std::vector<hsize_t>& dims,
                      const double* data) {
  return Dataset(write_numeric(parent, name, dims, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data));
}

Dataset write_doubles_as_single(const Object& parent, const std::string& name, const std::vector<hsize_t>& dims,
                                const double* data) {
  return Dataset(write_numeric(parent, name, dims, H5T_IEEE_F32LE, H5T_NATIVE_DOUBLE, data));
}

Dataset write_doubles_as_single_compressed(const Object& parent, const std::string& name,
                                           const std::vector<hsize_t>& dims, const double* data) {
  return Dataset(write_numeric(parent, name, dims, H5T_IEEE_F32LE, H5T_NATIVE_DOUBLE, data, true));
}

Dataset write_ints(const Object& parent, const std::string& name, const std::vector<hsize_t>& dims, const int* data) {
  return Dataset(write_numeric(parent, name, dims, H5T_STD_I32LE, H5T_NATIVE_INT, data));
}

Dataset write_strings(const Object& parent, const std::string& name, const std::vector<std::string>& values,
                      const std::vector<hsize_t>& dims) {
  const std::string where = child_where(parent, name);
  hsize_t count = 1;
  for (hsize_t d : dims) count *= d;
  if (!dims.empty() && count != values.size())
    throw std::invalid_argument("write_strings: dims do not match the number of strings for '" + where + "'");
  const Handle type = vlen_string_type(where);
  const Handle space = simple_space(dims.empty() ? std::vector<hsize_t>{static_cast<hsize_t>(values.size())} : dims, where);
  Handle dataset(check_id(H5Dcreate2(parent.id(), name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT,
                                     H5P_DEFAULT),
                          "H5Dcreate2", where),
                 H5Dclose, "H5Dclose", where);
  if (!values.empty()) {
    std::vector<const char*> pointers;
    pointers.reserve(values.size());
    for (const auto& v : values) pointers.push_back(v.c_str());
    check_status(H5Dwrite(dataset.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()), "H5Dwrite",
                 where);
  }
  return Dataset(std::move(dataset));
}

void write_attribute(const Object& object, const std::string& name, const std::string& value) {
  const std::string where = object.where() + "@" + name;
  const Handle type = vlen_string_type(where);
  const Handle space(check_id(H5Screate(H5S_SCALAR), "H5Screate", where), H5Sclose, "H5Sclose", where);
  Handle attribute(
      check_id(H5Acreate2(object.id(), name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT), "H5Acreate2",
               where),
      H5Aclose, "H5Aclose", where);
  const char* text = value.c_str();
  check_status(H5Awrite(attribute.id(), type.id(), &text), "H5Awrite", where);
  attribute.close();
}

void write_attribute(const Object& object, const std::string& name, int value) {
  const std::string where = object.where() + "@" + name;
  const Handle space(check_id(H5Screate(H5S_SCALAR), "H5Screate", where), H5Sclose, "H5Sclose", where);
  Handle attribute(check_id(H5Acreate2(object.id(), name.c_str(), H5T_STD_I32LE, space.id(), H5P_DEFAULT, H5P_DEFAULT),
                            "H5Acreate2", where),
                   H5Aclose, "H5Aclose", where);
  check_status(H5Awrite(attribute.id(), H5T_NATIVE_INT, &value), "H5Awrite", where);
  attribute.close();
}

}  // namespace spinflate::output::h5
