#include "study/onset_estimates.hpp"

#include <cmath>
#include <algorithm>
#include <cstddef>

#include "study/line_fit.hpp"

namespace spinflate::study {

SouthwellFit southwell_fit(const std::vector<double>& p, const std::vector<double>& w, double low, double high) {
  SouthwellFit f;
  std::vector<double> x, y;
  for (size_t k = 0; k < p.size() && k < w.size(); ++k)
    if (p[k] > 0.0 && p[k] >= low && p[k] <= high) {
      x.push_back(w[k]);
      y.push_back(w[k] / p[k]);
    }
  f.points = static_cast<int>(x.size());
  if (f.points < 3) {
    f.problem = "fewer than 3 frames in the window";
    return f;
  }
  double a = 0.0, b = 0.0;
  if (!fit_line(x, y, a, b, &f.r_squared) || !(b > 0.0)) {
    f.problem = "the deflection does not grow faster than the parameter (no instability ahead)";
    return f;
  }
  f.ok = true;
  f.critical = 1.0 / b;
  f.imperfection = a / b;
  return f;
}

double threshold_crossing(const std::vector<double>& p, const std::vector<double>& w, double threshold) {
  for (size_t k = 0; k < p.size() && k < w.size(); ++k) {
    if (!(w[k] >= threshold)) continue;
    if (k == 0) return p[0];
    const double s = (threshold - w[k - 1]) / (w[k] - w[k - 1]);
    return p[k - 1] + s * (p[k] - p[k - 1]);
  }
  return -1.0;
}

RateExtrapolation extrapolate_to_zero_rate(const std::vector<double>& rate, const std::vector<double>& value) {
  RateExtrapolation e;
  if (rate.empty() || rate.size() != value.size()) return e;
  e.fitted = true;
  if (rate.size() == 1 || !fit_line(rate, value, e.quasi_static, e.slope, nullptr)) {
    double mean = 0.0;
    for (const double v : value) mean += v / static_cast<double>(value.size());
    e.quasi_static = mean;
    e.slope = 0.0;
  }
  return e;
}

Peak interior_peak(const std::vector<double>& p, const std::vector<double>& w, double drop) {
  Peak pk;
  const size_t n = std::min(p.size(), w.size());
  if (n < 3) return pk;
  size_t best = 0;
  for (size_t k = 1; k < n; ++k)
    if (w[k] > w[best]) best = k;
  if (best == 0 || best + 1 >= n) return pk;
  double after = w[best];
  for (size_t k = best + 1; k < n; ++k) after = std::min(after, w[k]);
  if (!(after <= (1.0 - drop) * w[best])) return pk;
  pk.index = static_cast<int>(best);
  pk.parameter = p[best];
  pk.value = w[best];
  return pk;
}

RateExtrapolation extrapolate_peaks_to_zero_rate(const std::vector<double>& rate, const std::vector<double>& peak) {
  RateExtrapolation e;
  if (rate.size() < 2 || rate.size() != peak.size()) return e;
  std::vector<double> root(rate.size());
  for (size_t k = 0; k < rate.size(); ++k) root[k] = std::sqrt(rate[k]);
  e.fitted = fit_line(root, peak, e.quasi_static, e.slope, nullptr);
  return e;
}

}  // namespace spinflate::study
