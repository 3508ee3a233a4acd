#include "modal/tracking/curve_events.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>

namespace spinflate::modal {

const char* to_string(CurveEvent::Kind kind) {
  switch (kind) {
    case CurveEvent::Kind::Crossing: return "crossing";
    case CurveEvent::Kind::Veering: return "veering";
    case CurveEvent::Kind::Switch: return "switch";
  }
  return "?";
}

namespace {

constexpr double kHalfPi = 1.57079632679489661923;

void check(const std::vector<double>& parameter, const Eigen::MatrixXd& f, const std::vector<Eigen::VectorXi>& parity,
           const std::vector<Eigen::MatrixXd>& step_mac, const CurveEventOptions& o) {
  const std::size_t points = parameter.size();
  const Eigen::Index tracks = f.cols();
  const auto fail = [](const std::string& what) { throw std::invalid_argument("classify_curve_events: " + what); };
  if (static_cast<std::size_t>(f.rows()) != points)
    fail("frequency_hz has " + std::to_string(f.rows()) + " rows for " + std::to_string(points) + " points");
  if (parity.size() != points)
    fail("parity has " + std::to_string(parity.size()) + " entries for " + std::to_string(points) + " points");
  for (std::size_t k = 0; k < points; ++k)
    if (parity[k].size() != tracks)
      fail("parity[" + std::to_string(k) + "] has " + std::to_string(parity[k].size()) + " entries for " +
           std::to_string(tracks) + " tracks");
  const std::size_t steps = points == 0 ? 0 : points - 1;
  if (step_mac.size() != steps)
    fail("step_mac has " + std::to_string(step_mac.size()) + " matrices for " + std::to_string(steps) + " steps");
  for (std::size_t k = 0; k < steps; ++k)
    if (step_mac[k].rows() != tracks || step_mac[k].cols() != tracks)
      fail("step_mac[" + std::to_string(k) + "] is " + std::to_string(step_mac[k].rows()) + "x" +
           std::to_string(step_mac[k].cols()) + " for " + std::to_string(tracks) + " tracks");
  if (!f.allFinite()) fail("a frequency is not finite");
  for (std::size_t k = 1; k < points; ++k)
    if (!(parameter[k] > parameter[k - 1])) fail("parameter is not strictly increasing at " + std::to_string(k));
  const auto unit = [](double x) { return x >= 0.0 && x <= 1.0; };
  if (!unit(o.cross_mac_small) || !unit(o.cross_mac_large) || !unit(o.veering_gap))
    fail("cross_mac_small, cross_mac_large and veering_gap must be in [0, 1]");
  if (o.window < 1) fail("window must be >= 1, is " + std::to_string(o.window));
}

bool different_symmetry(int pa, int pb) { return pa != 0 && pb != 0 && pa != pb; }

// +1 if both frequencies are ≥ 0, −1 if both are < 0 (two real roots), 0 for one of each.
int side(double fa, double fb) {
  if (fa >= 0.0 && fb >= 0.0) return +1;
  if (fa < 0.0 && fb < 0.0) return -1;
  return 0;
}

// Sign changes of d = f_a − f_b between consecutive points with d ≠ 0 (see the header).
void sign_changes(int a, int b, const std::vector<double>& parameter, const Eigen::MatrixXd& f,
                  const std::vector<Eigen::VectorXi>& parity, const std::vector<Eigen::MatrixXd>& step_mac,
                  const CurveEventOptions& o, std::vector<CurveEvent>& events) {
  const int points = static_cast<int>(parameter.size());
  int last = -1;  // last point with d ≠ 0 on the current side
  for (int j = 0; j < points; ++j) {
    const int s = side(f(j, a), f(j, b));
    if (s == 0 || (last >= 0 && side(f(last, a), f(last, b)) != s)) last = -1;  // no order across sides
    if (s == 0) continue;
    const double dj = f(j, a) - f(j, b);
    if (dj == 0.0) continue;
    if (last >= 0) {
      const double dl = f(last, a) - f(last, b);
      if ((dl < 0.0) != (dj < 0.0)) {
        // d is linear between last and j: it vanishes at t = d_l / (d_l − d_j).
        const double t = dl / (dl - dj);
        CurveEvent e;
        e.a = a;
        e.b = b;
        e.interval = last;
        e.parameter = parameter[last] + t * (parameter[j] - parameter[last]);
        e.frequency_hz = (1.0 - t) * f(last, a) + t * f(j, a);
        e.gap_hz = 0.0;
        bool shapes_apart = true;
        for (int k = last; k < j; ++k)
          shapes_apart = shapes_apart && step_mac[k](a, b) < o.cross_mac_small && step_mac[k](b, a) < o.cross_mac_small;
        const bool symmetry_apart =
            different_symmetry(parity[last](a), parity[last](b)) && different_symmetry(parity[j](a), parity[j](b));
        e.kind = (symmetry_apart || shapes_apart) ? CurveEvent::Kind::Crossing : CurveEvent::Kind::Switch;
        events.push_back(e);
      }
    }
    last = j;
  }
}

// Exchange MAC of tracks a and b over the steps [first, last] (see the header): the shape turns
// by asin √c_s per step, and sin² of the total turn estimates MAC(a before, b after).
double exchange_mac(int a, int b, int first, int last, const std::vector<Eigen::MatrixXd>& step_mac) {
  double angle = 0.0;
  for (int s = first; s <= last; ++s) {
    const double c = std::clamp(std::max(step_mac[s](a, b), step_mac[s](b, a)), 0.0, 1.0);
    angle += std::asin(std::sqrt(c));
  }
  const double turn = std::min(kHalfPi, angle);
  return std::sin(turn) * std::sin(turn);
}

void veerings(int a, int b, const std::vector<double>& parameter, const Eigen::MatrixXd& f,
              const std::vector<Eigen::VectorXi>& parity, const std::vector<Eigen::MatrixXd>& step_mac,
              const CurveEventOptions& o, std::vector<CurveEvent>& events) {
  const int points = static_cast<int>(parameter.size());
  for (int k = 1; k + 1 < points; ++k) {
    bool positive = true;
    for (int i = k - 1; i <= k + 1; ++i) positive = positive && f(i, a) > 0.0 && f(i, b) > 0.0;
    if (!positive) continue;
    const double d0 = f(k - 1, a) - f(k - 1, b), d1 = f(k, a) - f(k, b), d2 = f(k + 1, a) - f(k + 1, b);
    const bool one_sign = (d0 > 0.0 && d1 > 0.0 && d2 > 0.0) || (d0 < 0.0 && d1 < 0.0 && d2 < 0.0);
    if (!one_sign) continue;
    const double g0 = std::abs(d0), g1 = std::abs(d1), g2 = std::abs(d2);
    if (!(g1 <= g0 && g1 < g2)) continue;
    const double mean = 0.5 * (f(k, a) + f(k, b));
    if (!(g1 < o.veering_gap * mean)) continue;
    if (different_symmetry(parity[k](a), parity[k](b))) continue;
    const int first = std::max(0, k - o.window), last = std::min(points - 2, k + o.window - 1);
    if (!(exchange_mac(a, b, first, last, step_mac) > o.cross_mac_large)) continue;
    CurveEvent e;
    e.kind = CurveEvent::Kind::Veering;
    e.a = a;
    e.b = b;
    e.interval = k;
    e.parameter = parameter[k];
    e.frequency_hz = mean;
    e.gap_hz = g1;
    events.push_back(e);
  }
}

}  // namespace

std::vector<CurveEvent> classify_curve_events(const std::vector<double>& parameter, const Eigen::MatrixXd& frequency_hz,
                                              const std::vector<Eigen::VectorXi>& parity,
                                              const std::vector<Eigen::MatrixXd>& step_mac,
                                              const CurveEventOptions& options) {
  check(parameter, frequency_hz, parity, step_mac, options);
  std::vector<CurveEvent> events;
  const int tracks = static_cast<int>(frequency_hz.cols());
  for (int a = 0; a < tracks; ++a)
    for (int b = a + 1; b < tracks; ++b) {
      sign_changes(a, b, parameter, frequency_hz, parity, step_mac, options, events);
      veerings(a, b, parameter, frequency_hz, parity, step_mac, options, events);
    }
  std::stable_sort(events.begin(), events.end(), [](const CurveEvent& x, const CurveEvent& y) {
    return std::tie(x.parameter, x.a, x.b) < std::tie(y.parameter, y.a, y.b);
  });
  return events;
}

}  // namespace spinflate::modal
