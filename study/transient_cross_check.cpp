#include "study/transient_cross_check.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "modal/sweep/sweep.hpp"

namespace spinflate::study {

namespace {

std::string with_unit(double x, bool spin) {
  char b[64];
  if (spin) std::snprintf(b, sizeof b, "%.3g rad/s", x);
  else std::snprintf(b, sizeof b, "%.4g Pa", x);
  return b;
}

}  // namespace

CrossCheck modal_cross_check(const model::SystemModel& sys, const scenario::TransientAnalysisSpec& t, double to,
                             int points, std::ostream& log) {
  const auto t0 = std::chrono::steady_clock::now();
  CrossCheck c;
  c.over_spin = !t.thrusters.empty() || t.spin.from != t.spin.to;
  c.fixed = c.over_spin ? t.pressure.at(0.0) : t.spin.at(0.0);
  c.to = to;
  for (model::Linearization lin : {model::Linearization::Correct, model::Linearization::Seed}) {
    modal::SweepOptions o;
    o.parameter = c.over_spin ? modal::SweepParameter::Spin : modal::SweepParameter::Pressure;
    for (int k = 0; k < points; ++k) o.values.push_back(c.from + (to - c.from) * k / (points - 1));
    o.lines = {c.fixed};
    o.modes = 10;
    o.point.linearization = lin;
    o.keep_shapes = false;
    o.threads = 1;
    CrossCheckMethod m;
    m.linearization = lin == model::Linearization::Correct ? "correct" : "seed";
    log << "spinflate: cross-check: modal sweep over " << (c.over_spin ? "spin" : "pressure") << " to "
        << with_unit(to, c.over_spin) << ", " << m.linearization << " linearization\n" << std::flush;
    const modal::SweepResult r = modal::run_sweep(sys, o);
    if (!r.lines.empty() && !r.lines[0].complete) m.message = r.lines[0].message;
    std::vector<modal::CriticalPoint> later;
    const double eps = 1e-9 * std::max(1.0, std::abs(to - c.from));
    for (const auto& p : r.critical) {
      // A root unstable from the first value on is no change of stability along the sweep (the
      // seed linearization's spurious real pair, docs/theory/model_facts.md §4.2): listed apart.
      if (p.parameter <= c.from + eps) m.at_start.push_back(p.label);
      else later.push_back(p);
    }
    std::sort(later.begin(), later.end(), [](const auto& a, const auto& b) { return a.parameter < b.parameter; });
    // The first point where the stability changes; a zero_frequency point (a critical speed,
    // gyroscopically stable in the rotating frame) counts too: the seed's criterion.
    for (size_t k = 0; k < later.size(); ++k) {
      const auto& p = later[k];
      if (k == 0) {
        m.found = true;
        m.value = p.parameter;
        m.kind = modal::to_string(p.kind);
        m.label = p.label;
        m.description = p.description;
      } else {
        m.others.push_back(std::string(modal::to_string(p.kind)) + " at " + with_unit(p.parameter, c.over_spin) +
                           (p.label.empty() ? "" : " (" + p.label + ")"));
      }
    }
    c.methods.push_back(m);
  }
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return c;
}

std::vector<std::string> cross_check_lines(const CrossCheck& c, double onset, double reached) {
  std::vector<std::string> lines;
  const bool s = c.over_spin;
  lines.push_back(std::string("cross-check (") + (s ? "spin" : "pressure") + " at onset vs modal critical point, " +
                  (s ? "P = " + with_unit(c.fixed, false) : "spin " + with_unit(c.fixed, true)) + "):");
  lines.push_back(onset >= 0.0 ? "  time domain: wrinkling onset at " + with_unit(onset, s)
                               : "  time domain: no wrinkling up to " + with_unit(reached, s));
  for (const auto& m : c.methods) {
    std::string l = "  modal, " + m.linearization + " linearization: ";
    if (!m.found) {
      l += "no critical point up to " + with_unit(c.to, s);
      if (!m.message.empty()) l += " (sweep stopped: " + m.message + ")";
      if (onset < 0.0) l += " — agrees with the time domain";
    } else {
      l += m.kind + " at " + with_unit(m.value, s) + (m.label.empty() ? "" : " (" + m.label + ")");
      if (onset >= 0.0) {
        char b[64];
        std::snprintf(b, sizeof b, "; onset differs by %+.1f %%", 100.0 * (onset - m.value) / m.value);
        l += b;
      } else if (reached > m.value) {
        l += "; the time domain passed it without wrinkling (to " + with_unit(reached, s) + ")";
      } else {
        l += "; beyond the run's range (" + with_unit(reached, s) + ")";
      }
    }
    lines.push_back(l);
    if (!m.others.empty()) {
      std::string o = "    later:";
      for (const auto& x : m.others) o += " " + x + ";";
      lines.push_back(o);
    }
    if (!m.at_start.empty()) {
      std::string o = "    unstable from " + with_unit(c.from, s) + " on (no change along the sweep):";
      for (const auto& x : m.at_start) o += " " + (x.empty() ? std::string("unlabelled") : x) + ";";
      lines.push_back(o);
    }
  }
  return lines;
}

}  // namespace spinflate::study
