// Symmetry of a mode shape under the reflection z → −z about the spin plane (docs/theory/tracking_and_critical_points.md §3.4).
//
// Every coordinate of the model is a 3-vector (ANCF r, r_x, r_y per node; NCF r_i, r_j, u, v per
// body), so the reflection P flips the sign of every third entry. When the structure is
// symmetric about z = 0, in-plane motion is even (Pφ = φ) and out-of-plane bending and tube
// torsion are odd (Pφ = −φ); modes of different parity do not couple, so their curves cross.
//
// Since P is real, ‖Pφ ∓ φ‖ / ‖φ‖ is unchanged when φ is multiplied by any complex scalar: the
// test needs no phase normalization. With φ = φ_xy + φ_z, ‖Pφ − φ‖ = 2‖φ_z‖ and
// ‖Pφ + φ‖ = 2‖φ_xy‖.
#pragma once

#include <Eigen/Core>

namespace spinflate::modal {

/// phi: [3k] coordinate vector (the q part of a mode shape). Returns +1 (even, in-plane) if
/// ‖Pφ − φ‖ ≤ tolerance‖φ‖, −1 (odd, out-of-plane) if ‖Pφ + φ‖ ≤ tolerance‖φ‖, 0 otherwise (mixed)
/// and for φ = 0. Throws std::invalid_argument when the length is not a multiple of 3 or
/// tolerance is outside [0, 1] (for tolerance < √2 at most one of the two tests can hold).
int z_parity(const Eigen::VectorXcd& phi, double tolerance = 0.2);

}  // namespace spinflate::modal
