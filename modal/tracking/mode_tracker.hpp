// One step of mode tracking along a sweep (docs/theory/tracking_and_critical_points.md §2): match the tracked modes of the previous
// point to the roots computed at the current point.
//
// The score of track i and candidate j is
//
//   s_ij = MAC_ij − w_f · |f_j − f_i| / max(|f_i|, |f_j|, f_floor),
//
// maximized in total by the Hungarian method (assignment.hpp). The MAC says which shape is the
// same; the relative frequency jump breaks near-ties between similar shapes in favour of the
// nearer frequency (w_f = 0.1 lets a 10 % jump cost 0.01 of MAC). f_floor keeps the jump finite
// near 0 Hz. Frequencies follow the convention of constrained_eigen: a real root (divergence) is
// given as −|r| / 2π, so the jump between a real root and an oscillatory one is large.
//
// The step is flagged ambiguous — the caller should halve the parameter step — when the shapes
// did not carry over clearly: an assigned MAC below ambiguous_mac, or a track whose best two
// candidates have MAC above 0.5 within ambiguity_margin of each other (two similar shapes; the
// choice between them rests on the frequency penalty alone).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace spinflate::modal {

struct ModeTrackerOptions {
  double frequency_weight = 0.1;  ///< w_f ≥ 0, penalty per unit relative frequency jump
  double f_floor_hz = 1e-3;       ///< > 0, floor of the denominator of the relative jump (Hz)
  double ambiguous_mac = 0.8;     ///< an assigned MAC below this is ambiguous, in [0, 1]
  double ambiguity_margin = 0.1;  ///< best and second-best MAC (both > 0.5) closer than this: ambiguous
};

struct TrackStep {
  std::vector<int> assignment;  ///< [tracks] index of the current candidate; -1 if none was left
  Eigen::VectorXd mac;          ///< [tracks] MAC of each track to its assigned candidate (0 if none)
  bool ambiguous = false;
  std::string reason;           ///< why ambiguous, one clause per offending track; empty otherwise
};

/// mac: [tracks, candidates] MAC between the previous tracked shapes and the current candidates
/// (mac_matrix). previous_hz: [tracks], current_hz: [candidates] frequencies (Hz; real roots
/// negative). With more tracks than candidates some tracks get -1 (and make the step ambiguous).
/// Throws std::invalid_argument for inconsistent sizes, out-of-range options or non-finite input.
TrackStep track_step(const Eigen::MatrixXd& mac, const Eigen::VectorXd& previous_hz,
                     const Eigen::VectorXd& current_hz, const ModeTrackerOptions& options = {});

}  // namespace spinflate::modal
