#include "modal/sweep/critical_points.hpp"

#include <cmath>

namespace spinflate::modal {

namespace {

double signed_frequency(const ModeState& s) { return s.whirl < 0.0 ? -s.frequency_hz : s.frequency_hz; }

// Is the change `kind` present between a and b? (The sign test the bisection keeps bracketed.)
bool shows(CriticalPoint::Kind kind, const ModeState& a, const ModeState& b, double tol) {
  switch (kind) {
    case CriticalPoint::Kind::Divergence:
      return (a.frequency_hz > 0.0) != (b.frequency_hz > 0.0);
    case CriticalPoint::Kind::Flutter:
      return (std::abs(a.real_part) > tol) != (std::abs(b.real_part) > tol);
    case CriticalPoint::Kind::ZeroFrequency:
      return (signed_frequency(a) > 0.0) != (signed_frequency(b) > 0.0);
  }
  return false;
}

}  // namespace

std::optional<CriticalPoint::Kind> critical_change(const ModeState& a, const ModeState& b, double tol) {
  if (a.frequency_hz > 0.0 && b.frequency_hz < 0.0) return CriticalPoint::Kind::Divergence;
  if (a.frequency_hz > 0.0 && b.frequency_hz > 0.0) {
    // |Re r|: a conservative gyroscopic system has its roots in quadruples ±β ± iω, and the
    // tracked representative may be either one of a flutter pair.
    if (std::abs(a.real_part) <= tol && std::abs(b.real_part) > tol) return CriticalPoint::Kind::Flutter;
    if (a.whirl != 0.0 && b.whirl != 0.0 && (a.whirl > 0.0) != (b.whirl > 0.0)) return CriticalPoint::Kind::ZeroFrequency;
  }
  return std::nullopt;
}

std::optional<double> locate_critical(CriticalPoint::Kind kind, double pa, const ModeState& sa, double pb,
                                      const ModeState& sb, const ModeProbe& probe, double tol_flutter,
                                      double tolerance, double& bracket, bool& rejected) {
  rejected = false;
  ModeState left = sa, right = sb;
  const double f0 = std::max(std::abs(sa.frequency_hz), std::abs(sb.frequency_hz));
  double f_min = std::min(std::abs(sa.frequency_hz), std::abs(sb.frequency_hz));  // lowest seen on the way in
  auto accept = [&](double p) -> std::optional<double> {
    if (kind == CriticalPoint::Kind::ZeroFrequency && f_min > 0.02 * f0) {
      rejected = true;
      return std::nullopt;
    }
    return p;
  };
  for (int it = 0; it < 60; ++it) {
    bracket = pb - pa;
    const double scale = std::max(std::abs(pa), std::abs(pb));
    if (bracket <= tolerance * scale) return accept(0.5 * (pa + pb));
    const double pm = 0.5 * (pa + pb);
    const std::optional<ModeState> sm = probe(pm);
    if (!sm) return std::nullopt;
    f_min = std::min(f_min, std::abs(sm->frequency_hz));
    if (shows(kind, left, *sm, tol_flutter)) {
      pb = pm;
      right = *sm;
    } else {
      pa = pm;
      left = *sm;
    }
  }
  bracket = pb - pa;
  return accept(0.5 * (pa + pb));
}

}  // namespace spinflate::modal
