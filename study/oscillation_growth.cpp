#include "study/oscillation_growth.hpp"

#include <cmath>
#include <stdexcept>

#include "study/line_fit.hpp"

namespace spinflate::study {

namespace {

struct Extreme {
  double t, w;
};

// Interior extremes of the samples, each refined by the parabola through its three samples.
std::vector<Extreme> extremes(const std::vector<double>& t, const std::vector<double>& w) {
  std::vector<Extreme> out;
  for (size_t k = 1; k + 1 < w.size(); ++k) {
    const double a = w[k - 1], b = w[k], c = w[k + 1];
    if (!((b - a) * (c - b) < 0.0)) continue;  // not a strict turn (a plateau counts once, at its end)
    // Vertex of the parabola through (−h1, a), (0, b), (h2, c) for unequal spacing h1, h2.
    const double h1 = t[k] - t[k - 1], h2 = t[k + 1] - t[k];
    const double d1 = (b - a) / h1, d2 = (c - b) / h2;
    const double curvature = (d2 - d1) / (0.5 * (h1 + h2));  // w''
    double s = 0.0, ws = b;
    if (curvature != 0.0) {
      const double slope = d1 + 0.5 * curvature * h1;  // w'(t_k)
      s = -slope / curvature;
      if (std::abs(s) > std::max(h1, h2)) s = 0.0;  // not a parabola's vertex near t_k: keep the sample
      ws = b + slope * s + 0.5 * curvature * s * s;
    }
    out.push_back({t[k] + s, ws});
  }
  return out;
}

}  // namespace

OscillationGrowth fit_oscillation_growth(const std::vector<double>& t, const std::vector<double>& w, double from,
                                         double until_amplitude) {
  if (t.size() != w.size()) throw std::invalid_argument("fit_oscillation_growth: t and w differ in size");
  for (size_t k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1])) throw std::invalid_argument("fit_oscillation_growth: times must increase");
  const std::vector<Extreme> e = extremes(t, w);
  std::vector<double> tm, lnh, spacing;
  OscillationGrowth g;
  for (size_t k = 1; k < e.size(); ++k) {
    const double mid = 0.5 * (e[k].t + e[k - 1].t), h = 0.5 * std::abs(e[k].w - e[k - 1].w);
    if (mid < from) continue;
    if (until_amplitude > 0.0 && h > until_amplitude) break;
    if (!(h > 0.0)) continue;
    if (tm.empty()) g.first_amplitude = h;
    g.last_amplitude = h;
    tm.push_back(mid);
    lnh.push_back(std::log(h));
    spacing.push_back(e[k].t - e[k - 1].t);
  }
  const int n = static_cast<int>(tm.size());
  if (n < 3)
    throw std::invalid_argument("fit_oscillation_growth: " + std::to_string(n) + " half-cycle(s) from t = " +
                                std::to_string(from) + " s" +
                                (until_amplitude > 0.0 ? " below an amplitude of " + std::to_string(until_amplitude) + " m" : "") +
                                " (" + std::to_string(e.size()) + " extremes in all); at least 3 are needed: start earlier, "
                                "run longer, raise the amplitude limit or write frames more often");
  double intercept = 0.0, mean_spacing = 0.0;
  fit_line(tm, lnh, intercept, g.rate, &g.r_squared);  // the midpoints increase: never all equal
  for (const double s : spacing) mean_spacing += s / n;
  g.angular_frequency = std::acos(-1.0) / mean_spacing;
  g.half_cycles = n;
  g.from = tm.front();
  g.to = tm.back();
  return g;
}

}  // namespace spinflate::study
