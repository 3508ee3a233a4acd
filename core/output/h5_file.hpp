// Thin RAII wrappers over the HDF5 C API, just what the writers need.
//
// Every HDF5 call is checked; a failure throws std::runtime_error naming the HDF5 function,
// the file and object path, and HDF5's own innermost message, e.g.
//   H5Fcreate failed for 'out/run.h5.partial': unable to open file: ... No such file or directory
// HDF5's automatic printing of its error stack to stderr is switched off by File::create, since
// library code must not print and the exception carries the message.
//
// Arrays are passed row-major (C order), which is what HDF5 stores; callers holding Eigen's
// default column-major matrices convert first (see h5_writer.cpp).
#pragma once

#include <hdf5.h>

#include <string>
#include <utility>
#include <vector>

namespace spinflate::output::h5 {

/// Throws std::runtime_error "<function> failed for '<where>': <HDF5 message>" and clears
/// HDF5's error stack.
[[noreturn]] void fail(const std::string& function, const std::string& where);

/// Returns `id` if it is valid (>= 0), else fail(function, where).
hid_t check_id(hid_t id, const char* function, const std::string& where);
/// Does nothing if `status` >= 0, else fail(function, where).
void check_status(herr_t status, const char* function, const std::string& where);

/// For programs, first thing in main(): HDF5 then installs no exit handler. Its handler closes
/// the files still open at exit, and a file whose flush failed (disk full, file-size limit)
/// makes HDF5 1.10 crash there (SIGSEGV after our clean error message). Every file this program
/// opens is closed by its Handle, so nothing is lost by skipping it. Must precede any other
/// HDF5 call (it has no effect afterwards).
void skip_library_cleanup_at_exit();

/// Stops HDF5 from printing its error stack to stderr (it would do so on every failure).
void silence_error_printing();

/// Owns one HDF5 identifier and releases it with the matching H5*close function.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer, const char* closer_name, std::string where);
  ~Handle();
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  hid_t id() const { return id_; }
  const std::string& where() const { return where_; }
  /// Closes now and throws if HDF5 reports a failure (the destructor cannot throw).
  void close();

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
  const char* closer_name_ = "";
  std::string where_;
};

/// An open file, group or dataset: a handle plus "file:/path" for messages.
class Object {
 public:
  hid_t id() const { return handle_.id(); }
  const std::string& where() const { return handle_.where(); }
  void close() { handle_.close(); }

 protected:
  explicit Object(Handle handle) : handle_(std::move(handle)) {}

 private:
  Handle handle_;
};

/// The path of `name` below the object at path `where` (for messages and lookups).
std::string child_path(const std::string& where, const std::string& name);

/// The type of variable-length UTF-8 strings; a new copy per use, closed by its Handle.
Handle vlen_string_type(const std::string& where);

class File : public Object {
 public:
  /// Creates (truncating) the file at `path`.
  static File create(const std::string& path);

 private:
  using Object::Object;
};

class Group : public Object {
 public:
  /// Creates group `name` (one level, no '/') inside `parent`.
  static Group create(const Object& parent, const std::string& name);

 private:
  using Object::Object;
};

class Dataset : public Object {
 private:
  friend Dataset write_doubles(const Object&, const std::string&, const std::vector<hsize_t>&, const double*);
  friend Dataset write_ints(const Object&, const std::string&, const std::vector<hsize_t>&, const int*);
  friend Dataset write_doubles_as_single(const Object&, const std::string&, const std::vector<hsize_t>&, const double*);
  friend Dataset write_doubles_as_single_compressed(const Object&, const std::string&, const std::vector<hsize_t>&,
                                                    const double*);
  friend Dataset write_strings(const Object&, const std::string&, const std::vector<std::string>&,
                               const std::vector<hsize_t>&);
  using Object::Object;
};

/// Numeric datasets carry HDF5's Fletcher32 checksum (docs/output_format.md, "Checksums"): a
/// damaged file is reported by every reader (H5Dread fails with "data error detected by
/// Fletcher32 checksum"; h5py raises OSError) instead of giving wrong numbers. The filter needs
/// a chunked layout; these are the chunk dimensions for an array of shape `dims` (about 1 MiB
/// per chunk, trailing dimensions whole where they fit).
std::vector<hsize_t> checksum_chunk(const std::vector<hsize_t>& dims, size_t value_bytes);
/// A dataset-creation property list: chunked (checksum_chunk) with Fletcher32, or the default
/// contiguous layout for a scalar or an empty array (which cannot be chunked).
Handle checksummed_layout(const std::vector<hsize_t>& dims, size_t value_bytes, const std::string& where);

/// A dataset of 64-bit floats with shape `dims`, from `data` in row-major order
/// (product(dims) values; `data` may be null when that product is 0). No dims: a scalar.
Dataset write_doubles(const Object& parent, const std::string& name, const std::vector<hsize_t>& dims,
                      const double* data);
/// The same stored as 32-bit floats (HDF5 rounds each value on writing): for values that carry
/// single precision only, so that the file's type says what the numbers are worth.
Dataset write_doubles_as_single(const Object& parent, const std::string& name, const std::vector<hsize_t>& dims,
                                const double* data);
/// The same, byte-shuffled and deflated (zlib level 4) before the checksum: for bulky viewing data
/// (the transient's per-frame surfaces) that every HDF5 reader decodes transparently.
Dataset write_doubles_as_single_compressed(const Object& parent, const std::string& name,
                                           const std::vector<hsize_t>& dims, const double* data);
/// The same for 32-bit integers.
Dataset write_ints(const Object& parent, const std::string& name, const std::vector<hsize_t>& dims, const int* data);
/// A dataset of variable-length UTF-8 strings: one-dimensional, or of shape `dims` (row-major,
/// product(dims) == values.size()).
Dataset write_strings(const Object& parent, const std::string& name, const std::vector<std::string>& values,
                      const std::vector<hsize_t>& dims = {});

/// A scalar variable-length UTF-8 string attribute on `object`.
void write_attribute(const Object& object, const std::string& name, const std::string& value);
/// A scalar 32-bit integer attribute on `object`.
void write_attribute(const Object& object, const std::string& name, int value);

}  // namespace spinflate::output::h5
