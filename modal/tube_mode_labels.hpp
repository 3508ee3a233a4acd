// Names a tube mode from its shape: the nodal displacements are resolved into axial, radial and
// tangential parts and Fourier-analysed around every ring; the circumferential harmonic n and
// component that hold most of the (position) energy decide the label:
//   n = 0: axial | torsion | breathing,   n = 1: bending,   n >= 2: shell_n<n> (ovalization n = 2).
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/mesh/tube_mesh.hpp"

namespace spinflate::modal {

struct TubeModeLabel {
  std::string label;       ///< "bending", "shell_n2", "torsion", "axial", "breathing"
  int wave_number = 0;     ///< dominant circumferential harmonic n
  double fraction = 0.0;   ///< share of the squared nodal displacement carried by that label
};

/// shape: the mode's coordinates in the ShellModel layout (9 per node).
TubeModeLabel label_tube_mode(const mesh::ShellMesh& mesh, const Eigen::VectorXd& shape);

/// The ring-harmonic energy of a shape: [n = 0 … circumferential/2, component] with the
/// components axial, radial, tangential (squared Fourier amplitudes around each ring, summed
/// along the tube with each ring's axial share). `shape` in the ShellModel layout; a longer
/// vector (a structure's, bodies after the tube) is read for its tube part.
Eigen::MatrixXd ring_harmonic_energy(const mesh::ShellMesh& mesh, const Eigen::VectorXd& shape);

}  // namespace spinflate::modal
