// The judgement KluLu and UmfpackLu share after a numeric factorization: a reciprocal condition
// estimate (min |U_ii| / max |U_ii|) at or below `min_rcond` counts as numerically singular.
#pragma once

#include <string>

namespace spinflate::linalg {

/// True where rc > min_rcond; otherwise `why` says which solver found the matrix singular.
inline bool rcond_acceptable(double rc, double min_rcond, const char* solver, std::string& why) {
  if (rc > min_rcond) return true;
  why = std::string("the matrix is numerically singular (") + solver + " rcond " + std::to_string(rc) + ")";
  return false;
}

}  // namespace spinflate::linalg
