// The cross-product matrix: skew(v) · x = v × x.
#pragma once

#include <Eigen/Core>

namespace spinflate {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v(2), v(1), v(2), 0.0, -v(0), -v(1), v(0), 0.0;
  return m;
}

}  // namespace spinflate
