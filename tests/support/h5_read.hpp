// Plain HDF5 C API readers for tests that check what a file holds independently of the
// writer's own wrappers: numeric and string datasets of any rank, in C order, with their dims.
// Failures are gtest expectations naming the dataset.
#pragma once

#include <gtest/gtest.h>
#include <hdf5.h>

#include <string>
#include <vector>

namespace spinflate::testing {

inline std::vector<hsize_t> dims_of(hid_t dataset) {
  const hid_t space = H5Dget_space(dataset);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  return dims;
}

inline hsize_t count_of(const std::vector<hsize_t>& dims) {
  hsize_t n = 1;
  for (hsize_t x : dims) n *= x;
  return n;
}

struct Doubles {
  std::vector<hsize_t> dims;
  std::vector<double> values;
};

// `bytes`: the stored float size (8, or 4 for the single-precision node displacements).
inline Doubles read_doubles(hid_t file, const std::string& name, size_t bytes = 8) {
  Doubles a;
  const hid_t d = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << name;
  if (d < 0) return a;
  const hid_t type = H5Dget_type(d);
  EXPECT_EQ(H5Tget_class(type), H5T_FLOAT) << name;
  EXPECT_EQ(H5Tget_size(type), bytes) << name;
  H5Tclose(type);
  a.dims = dims_of(d);
  a.values.resize(count_of(a.dims));
  if (!a.values.empty()) {
    EXPECT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.values.data()), 0);
  }
  H5Dclose(d);
  return a;
}

struct Ints {
  std::vector<hsize_t> dims;
  std::vector<int> values;
};

inline Ints read_ints(hid_t file, const std::string& name) {
  Ints a;
  const hid_t d = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << name;
  if (d < 0) return a;
  const hid_t type = H5Dget_type(d);
  EXPECT_EQ(H5Tget_class(type), H5T_INTEGER) << name;
  EXPECT_EQ(H5Tget_size(type), 4u) << name;
  H5Tclose(type);
  a.dims = dims_of(d);
  a.values.resize(count_of(a.dims));
  if (!a.values.empty()) {
    EXPECT_GE(H5Dread(d, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.values.data()), 0);
  }
  H5Dclose(d);
  return a;
}

struct Strings {
  std::vector<hsize_t> dims;
  std::vector<std::string> values;
};

// Variable-length strings of any rank, in C order.
inline Strings read_strings(hid_t file, const std::string& name) {
  Strings a;
  const hid_t d = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << name;
  if (d < 0) return a;
  a.dims = dims_of(d);
  const hid_t type = H5Dget_type(d);
  EXPECT_TRUE(H5Tis_variable_str(type) > 0) << name;
  std::vector<char*> raw(count_of(a.dims), nullptr);
  if (!raw.empty()) {
    EXPECT_GE(H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()), 0);
    for (char* p : raw) a.values.emplace_back(p != nullptr ? p : "");
    const hid_t space = H5Dget_space(d);
    H5Dvlen_reclaim(type, space, H5P_DEFAULT, raw.data());
    H5Sclose(space);
  }
  H5Tclose(type);
  H5Dclose(d);
  return a;
}

}  // namespace spinflate::testing
