// Dead loads distributed along lines of the tube's mid-surface (issue #15 item 4, "line loads on
// the shell"): along a ring (N per metre of its arc) or along an axial line of nodes (N per metre
// of the axis). Their generalized forces are the consistent ones,
//   Q_e = ∫_edge Sᵀ(ξ, η) f(s) ds,   ds = |∂r̄/∂η| dη on a ring edge (ξ = 0 or 1),
//                                    ds = |∂r̄/∂ξ| dξ on an axial edge (η = 0 or 1),
// S the element's shape functions (core/shell/shape_functions.hpp) and r̄ its reference surface,
// integrated by a 4-point Gauss rule (exact for a cubic S times a constant f on a straight axial
// edge; on a ring edge to the accuracy of the arc's cubic, 2.4e-5 R at 6 around). A radial load
// points along each point's reference radial direction (outward for a positive intensity) and
// keeps it: it is dead, not a follower pressure.
#pragma once

#include <Eigen/Core>

#include "core/mesh/tube_mesh.hpp"

namespace spinflate::model {

/// Q (9 × nodes) of a load along ring `ring` (0 … axial): `force` (N/m, fixed global components)
/// plus `radial` (N/m along the reference outward radial direction), per metre of arc. Throws
/// std::invalid_argument for a ring the mesh does not have.
Eigen::VectorXd ring_line_load(const mesh::ShellMesh& mesh, int ring, const Eigen::Vector3d& force, double radial);

/// Q (9 × nodes) of a load `force` (N/m of the axis, fixed global components) along node column
/// `column` (0 … columns − 1): the axial line of nodes at one polar angle. Throws
/// std::invalid_argument for a column the mesh does not have.
Eigen::VectorXd axial_line_load(const mesh::ShellMesh& mesh, int column, const Eigen::Vector3d& force);

}  // namespace spinflate::model
