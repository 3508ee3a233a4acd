// Names a mode of the rigid–flexible structure from its shape, with the share of (approximate)
// kinetic energy behind the name (issue #3 vocabulary):
//   in_plane_bending      the tube bends in the spin plane (⊥ spin axis), bodies swing with it
//   out_of_plane_bending  the tube bends out of the spin plane
//   torsion_breathing     twist of the tube about its axis (and its n = 0 breathing), with the
//                         bodies turning about the tube axis
//   axial                 motion along the tube axis
//   shell_n<n>            deformation of the cross-sections, n the ring harmonic that carries
//                         most of it (shell_n2: ovalization), as for the lone tube
// Tube: nodal displacements with lumped nodal masses (end rings half), each ring split into its
// mean translation (bending / axial) and its deformation (n = 0 tangential: torsion, n = 0 radial:
// breathing, the rest: shell). Bodies: ½m|v_G|² split along the tube frame, and ½ωᵀIω split by
// the components of ω in that frame (cross terms ignored).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "core/model/system_model.hpp"

namespace spinflate::modal {

struct StructureModeLabel {
  std::string label;
  double fraction = 0.0;  ///< share of the kinetic-energy estimate carried by that label
};

/// `shape`: real mode shape in the SystemModel layout; `spin_axis`: unit vector (the seed's Z).
StructureModeLabel label_structure_mode(const model::SystemModel& system, const Eigen::VectorXd& shape,
                                        const Eigen::Vector3d& spin_axis = Eigen::Vector3d::UnitZ());

/// The kinetic-energy estimate behind each label, in the order in_plane_bending,
/// out_of_plane_bending, torsion_breathing, axial, shell: each a quadratic form in `shape`.
std::array<double, 5> structure_mode_energies(const model::SystemModel& system, const Eigen::VectorXd& shape,
                                             const Eigen::Vector3d& spin_axis = Eigen::Vector3d::UnitZ());

/// Two modes of one frequency (a degenerate pair: the two bending planes of an axisymmetric
/// tube) span an eigenspace in which the solver's basis is arbitrary, so that both could carry
/// half of each plane and get the same label. Rotates the pair within its span so that `a`
/// carries the most in-plane bending energy and `b` the least (the planes apart, issue #15).
/// The pair is made M-orthonormal first (Gram–Schmidt); any combination within the eigenspace
/// is still an eigenvector.
void split_degenerate_pair(const model::SystemModel& system, Eigen::VectorXd& a, Eigen::VectorXd& b,
                           const Eigen::Vector3d& spin_axis = Eigen::Vector3d::UnitZ());

}  // namespace spinflate::modal
