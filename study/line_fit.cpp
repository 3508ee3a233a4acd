#include "study/line_fit.hpp"

#include <cstddef>

namespace spinflate::study {

bool fit_line(const std::vector<double>& x, const std::vector<double>& y, double& a, double& b, double* r2) {
  const double n = static_cast<double>(x.size());
  double mx = 0.0, my = 0.0;
  for (size_t k = 0; k < x.size(); ++k) {
    mx += x[k] / n;
    my += y[k] / n;
  }
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (size_t k = 0; k < x.size(); ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
    syy += (y[k] - my) * (y[k] - my);
  }
  if (!(sxx > 0.0)) return false;
  b = sxy / sxx;
  a = my - b * mx;
  if (r2) *r2 = syy > 0.0 ? sxy * sxy / (sxx * syy) : 1.0;
  return true;
}

}  // namespace spinflate::study
