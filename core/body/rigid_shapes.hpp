// Mass properties of the satellites (docs/theory/model_facts.md §2): uniform solids of the stated shapes, or an
// explicitly given inertia tensor (the seed's §3.1 values).
//
// Central inertia tensors in the body axes (uniform density, A = axes, I = A I_body Aᵀ):
//   box with edges (a, b, c):  I_body = m/12 · diag(b² + c², a² + c², a² + b²)              (R1)
//   regular hexagonal prism, side s in the body xy-plane, height h along body z:
//     area A = (3√3/2)s², polar area moment J_p = (5√3/8)s⁴, so I_zz = m J_p/A = (5/12) m s²,
//     and by the in-plane isotropy of the hexagon (a 6-fold symmetric section has equal
//     second moments about every in-plane axis) ∫x²dA = J_p/2, so
//     I_xx = I_yy = m (5s²/24 + h²/12)                                                       (R2)
// The in-plane orientation of the hexagon (where its vertices are) does not change the inertia.
// tests/body/test_ncf_body.cpp checks (R1)–(R2) against quadrature over the solids.
#pragma once

#include <Eigen/Core>

#include "core/body/ncf_body.hpp"

namespace spinflate::body {

/// Uniform box of total mass `mass` (kg) with edge lengths `edges` (m) along the columns of
/// `axes` (orthonormal, global components), centred at `centroid` (m), Eq. (R1).
/// Throws std::invalid_argument for mass ≤ 0, an edge ≤ 0 or non-orthonormal axes.
RigidInertia box_inertia(double mass, const Eigen::Vector3d& edges, const Eigen::Vector3d& centroid,
                         const Eigen::Matrix3d& axes);

/// Uniform regular hexagonal prism: side `side` (m) in the plane of axes columns 0 and 1,
/// height `height` (m) along axes column 2, centroid `centroid`, Eq. (R2).
/// Throws std::invalid_argument for mass, side or height ≤ 0 or non-orthonormal axes.
RigidInertia hexagonal_prism_inertia(double mass, double side, double height, const Eigen::Vector3d& centroid,
                                     const Eigen::Matrix3d& axes);

/// A given central inertia tensor (global components, kg·m²). Throws std::invalid_argument
/// unless mass > 0 and the tensor is symmetric with principal moments ≥ 0 that satisfy the
/// triangle inequalities I_a ≤ I_b + I_c (i.e. the second-moment tensor ½tr(I)𝟙 − I is positive
/// semi-definite, so that M̂ is), all to a relative tolerance of 1e-10.
RigidInertia explicit_inertia(double mass, const Eigen::Vector3d& centroid, const Eigen::Matrix3d& inertia);

}  // namespace spinflate::body
