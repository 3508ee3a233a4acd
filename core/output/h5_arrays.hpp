// Eigen arrays into HDF5 datasets with their `units` attribute (shared by the writers).
// HDF5 stores C order; Eigen's default is column-major, so matrices are copied row-major first.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/output/h5_file.hpp"

namespace spinflate::output::h5 {

template <typename Derived>
Eigen::Matrix<typename Derived::Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> row_major(
    const Eigen::MatrixBase<Derived>& m) {
  return m;
}

inline std::vector<hsize_t> dims2(Eigen::Index rows, Eigen::Index cols) {
  return {static_cast<hsize_t>(rows), static_cast<hsize_t>(cols)};
}

/// `single`: stored as 32-bit floats (write_doubles_as_single).
inline void write_matrix(const Object& group, const std::string& name, const Eigen::MatrixXd& m,
                         const std::string& units, const std::vector<hsize_t>& dims = {}, bool single = false) {
  const auto rm = row_major(m);
  const std::vector<hsize_t> shape = dims.empty() ? dims2(m.rows(), m.cols()) : dims;
  Dataset d = single ? write_doubles_as_single(group, name, shape, rm.data()) : write_doubles(group, name, shape, rm.data());
  write_attribute(d, "units", units);
  d.close();
}

inline void write_index_matrix(const Object& group, const std::string& name, const Eigen::MatrixXi& m) {
  const auto rm = row_major(m);
  Dataset d = write_ints(group, name, dims2(m.rows(), m.cols()), rm.data());
  write_attribute(d, "units", std::string("1"));
  d.close();
}

inline void write_vector(const Object& group, const std::string& name, const Eigen::VectorXd& v,
                         const std::string& units) {
  Dataset d = write_doubles(group, name, {static_cast<hsize_t>(v.size())}, v.data());
  write_attribute(d, "units", units);
  d.close();
}

inline void write_index_vector(const Object& group, const std::string& name, const Eigen::VectorXi& v) {
  Dataset d = write_ints(group, name, {static_cast<hsize_t>(v.size())}, v.data());
  write_attribute(d, "units", std::string("1"));
  d.close();
}

inline void write_string_vector(const Object& group, const std::string& name, const std::vector<std::string>& v) {
  Dataset d = write_strings(group, name, v);
  write_attribute(d, "units", std::string("1"));
  d.close();
}

/// Scalars and arrays with their `units` attribute in one call (shape `dims`, row-major data;
/// no dims: a scalar).
inline void write_doubles(const Object& group, const std::string& name, const std::vector<hsize_t>& dims,
                          const double* data, const std::string& units) {
  Dataset d = write_doubles(group, name, dims, data);
  write_attribute(d, "units", units);
  d.close();
}

inline void write_ints(const Object& group, const std::string& name, const std::vector<hsize_t>& dims, const int* data,
                       const std::string& units) {
  Dataset d = write_ints(group, name, dims, data);
  write_attribute(d, "units", units);
  d.close();
}

}  // namespace spinflate::output::h5
