// Shared element fixtures for the shell tests: a flat rectangle and a cylinder element, plus a
// reproducible "strongly deformed" state.
#pragma once

#include <Eigen/Geometry>
#include <random>

#include "core/mesh/tube_mesh.hpp"
#include "core/model/shell_model.hpp"
#include "core/shell/ancf_reduced_shell.hpp"

namespace spinflate::testing {

inline shell::ShellMaterial seed_material(double thickness = 1e-3) {
  return shell::ShellMaterial{2.0e8, 0.3, 1600.0, thickness};  // seed §1.1
}

/// Flat a × b rectangle in the XY plane, nodal gradients e_x, e_y.
inline shell::ElementVector flat_element(double a, double b) {
  shell::ElementVector e;
  const Eigen::Vector3d pos[4] = {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}};
  for (int k = 0; k < 4; ++k) {
    e.segment<3>(9 * k) = pos[k];
    e.segment<3>(9 * k + 3) = Eigen::Vector3d::UnitX();
    e.segment<3>(9 * k + 6) = Eigen::Vector3d::UnitY();
  }
  return e;
}

/// Element 0 of a tube mesh (curved reference), with its a and b.
struct CurvedElement {
  shell::ElementVector e0;
  double a, b;
};
inline CurvedElement curved_element(int circumferential = 6, double radius = 0.05, double length = 0.3) {
  mesh::TubeGeometry g;
  g.length = length;
  g.radius = radius;
  g.axial = 1;
  g.circumferential = circumferential;
  const auto m = mesh::mesh_tube(g);
  CurvedElement c;
  for (int k = 0; k < 4; ++k) c.e0.segment<9>(9 * k) = m.node_coords[static_cast<size_t>(m.elements[0][static_cast<size_t>(k)])];
  c.a = m.element_a[0];
  c.b = m.element_b[0];
  return c;
}

/// e0 plus a random perturbation: positions by up to `amp`·size, gradients by up to `amp`.
inline shell::ElementVector perturbed(const shell::ElementVector& e0, double size, double amp, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  shell::ElementVector e = e0;
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < 3; ++i) e(9 * k + i) += amp * size * u(gen);
    for (int i = 3; i < 9; ++i) e(9 * k + i) += amp * u(gen);
  }
  return e;
}

/// Applies x → R x + t to positions and R to gradients.
inline shell::ElementVector rigid_motion(const shell::ElementVector& e, const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  shell::ElementVector out;
  for (int k = 0; k < 4; ++k) {
    out.segment<3>(9 * k) = R * e.segment<3>(9 * k) + t;
    out.segment<3>(9 * k + 3) = R * e.segment<3>(9 * k + 3);
    out.segment<3>(9 * k + 6) = R * e.segment<3>(9 * k + 6);
  }
  return out;
}

}  // namespace spinflate::testing
