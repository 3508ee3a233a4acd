#include "modal/tracking/mode_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "modal/tracking/assignment.hpp"

namespace spinflate::modal {

namespace {

void check(const Eigen::MatrixXd& mac, const Eigen::VectorXd& previous_hz, const Eigen::VectorXd& current_hz,
           const ModeTrackerOptions& o) {
  if (mac.rows() != previous_hz.size() || mac.cols() != current_hz.size())
    throw std::invalid_argument("track_step: MAC is " + std::to_string(mac.rows()) + "x" +
                                std::to_string(mac.cols()) + ", but there are " +
                                std::to_string(previous_hz.size()) + " tracks and " +
                                std::to_string(current_hz.size()) + " candidates");
  if (!previous_hz.allFinite() || !current_hz.allFinite())
    throw std::invalid_argument("track_step: a frequency is not finite");
  if (!(o.frequency_weight >= 0.0 && std::isfinite(o.frequency_weight)))
    throw std::invalid_argument("track_step: frequency_weight must be finite and >= 0");
  if (!(o.f_floor_hz > 0.0)) throw std::invalid_argument("track_step: f_floor_hz must be > 0");
  if (!(o.ambiguous_mac >= 0.0 && o.ambiguous_mac <= 1.0))
    throw std::invalid_argument("track_step: ambiguous_mac must be in [0, 1]");
  if (!(o.ambiguity_margin >= 0.0 && o.ambiguity_margin <= 1.0))
    throw std::invalid_argument("track_step: ambiguity_margin must be in [0, 1]");
}

std::string format(const char* pattern, int track, double x, double y) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, pattern, track, x, y);
  return buffer;
}

void add_reason(TrackStep& step, const std::string& clause) {
  step.ambiguous = true;
  if (!step.reason.empty()) step.reason += "; ";
  step.reason += clause;
}

}  // namespace

TrackStep track_step(const Eigen::MatrixXd& mac, const Eigen::VectorXd& previous_hz,
                     const Eigen::VectorXd& current_hz, const ModeTrackerOptions& options) {
  check(mac, previous_hz, current_hz, options);
  const Eigen::Index tracks = mac.rows(), candidates = mac.cols();

  Eigen::MatrixXd score(tracks, candidates);
  for (Eigen::Index j = 0; j < candidates; ++j)
    for (Eigen::Index i = 0; i < tracks; ++i) {
      const double fi = previous_hz(i), fj = current_hz(j);
      const double scale = std::max({std::abs(fi), std::abs(fj), options.f_floor_hz});
      score(i, j) = mac(i, j) - options.frequency_weight * std::abs(fj - fi) / scale;
    }

  TrackStep step;
  step.assignment = max_weight_assignment(score);  // throws on a non-finite MAC
  step.mac = Eigen::VectorXd::Zero(tracks);
  for (Eigen::Index i = 0; i < tracks; ++i) {
    const int j = step.assignment[i];
    const int t = static_cast<int>(i);
    if (j < 0) {
      add_reason(step, "track " + std::to_string(t) + ": no candidate left");
      continue;
    }
    step.mac(i) = mac(i, j);
    if (step.mac(i) < options.ambiguous_mac)
      add_reason(step, format("track %d: assigned MAC %.3g < %.3g", t, step.mac(i), options.ambiguous_mac));

    // Best and second-best MAC of this track over all candidates.
    double best = -1.0, second = -1.0;
    for (Eigen::Index c = 0; c < candidates; ++c) {
      const double x = mac(i, c);
      if (x > best) {
        second = best;
        best = x;
      } else if (x > second) {
        second = x;
      }
    }
    if (second > 0.5 && best - second < options.ambiguity_margin)
      add_reason(step, format("track %d: two candidates with MAC %.3g and %.3g", t, best, second));
  }
  return step;
}

}  // namespace spinflate::modal
