// Scale and phase of a complex mode shape. A mode of a spinning (gyroscopic) structure is complex:
// its motion is Re(v e^{iωt}), and the real part alone — what the result files store as the shape,
// what the labels and node displacements are computed from — shows the motion only when the
// phase is chosen for it. The earlier rule (the largest coefficient real) could leave the
// dominant motion in the discarded imaginary part (issue #15: a flapwise mode of a rotating
// cantilever stored as 2 % flap, 49 % twist, 49 % ring).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace spinflate::modal {

/// Normalizes `v` in place: vᴴ M v = 1 (or |v| = 1 when vᴴ M v is not positive), then the
/// phase e^{iθ} that maximizes the mass-weighted real part. With v = a + ib, A = aᵀMa,
/// B = bᵀMb, C = aᵀMb, ‖Re(e^{iθ}v)‖²_M = (A+B)/2 + (A−B)/2 cos 2θ − C sin 2θ is largest at
/// θ = ½ atan2(−2C, A − B); then the real part carries at least half of the mass norm and is
/// M-orthogonal to the imaginary part, and a real mode given an arbitrary phase is recovered
/// real. Last the sign: the real part's largest entry is made positive.
void normalize_mode(Eigen::VectorXcd& v, const Eigen::SparseMatrix<double>& M);

}  // namespace spinflate::modal
