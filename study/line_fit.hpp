// Least-squares straight line through points, for the estimators of study/ (Southwell's line,
// extrapolation over the ramp rate, the growth rate of an oscillation).
#pragma once

#include <vector>

namespace spinflate::study {

/// y = a + b x by least squares over the pairs (x[k], y[k]); `r2` (if given): the coefficient of
/// determination (1 when the y are all equal). false, and a, b untouched, when the x are all equal.
bool fit_line(const std::vector<double>& x, const std::vector<double>& y, double& a, double& b, double* r2);

}  // namespace spinflate::study
