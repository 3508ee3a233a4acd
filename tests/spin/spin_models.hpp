// Scenario text and small helpers for the tube tests of tests/spin: a straight tube of the seed's
// section (R = 0.05 m, t = 1 mm, E = 2e8 Pa, ν = 0.3, ρ = 1600 kg/m³; scenarios/coupled_tube.yaml)
// with its root ring pinned to a fixed box and an optional tip body.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <sstream>
#include <string>

#include "core/model/system_model.hpp"
#include "core/scenario/scenario_loader.hpp"
#include "spin/closed_form_spin.hpp"
#include "study/build_model.hpp"

namespace spinflate::testing::spin {

struct TubeCase {
  double length = 3.0, radius = 0.05, thickness = 1e-3;
  double E = 2e8, nu = 0.3, rho = 1600.0;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
  int axial = 30, circumferential = 6;
  bool caps = true;
  bool rigid_ring = false;  ///< tube.ends.ring: rigid (ring tangents tied to the bodies) instead of pinned
  std::string root_support = "fixed";  ///< root body (a 0.2 m box behind the root ring)
  bool tip_body = false;
  std::string tip_support = "free";
  double tip_mass = 1.0, tip_edge = 0.1;
  double tip_inertia = 0.0;  ///< 0: the uniform box's; else diag(J, J, J) (kg·m²)

  double area() const { return 2 * kPi * radius * thickness; }   // wall section (m²)
  double I() const { return kPi * std::pow(radius, 3) * thickness; }  // thin-wall second moment (m⁴)
  double EI() const { return E * I(); }
  double rhoA() const { return rho * area(); }
  double bending_scale() const { return std::sqrt(EI() / (rhoA() * std::pow(length, 4))); }  // ω = μ · this

  std::string yaml() const {
    std::ostringstream s;
    s.precision(12);
    auto vec = [&](const Eigen::Vector3d& v) {
      std::ostringstream o;
      o.precision(12);
      o << "[" << v(0) << ", " << v(1) << ", " << v(2) << "]";
      return o.str();
    };
    const Eigen::Vector3d a = axis.normalized();
    s << "scenario: spin_test\n";
    s << "bodies:\n";
    s << "  - {name: root, shape: box, mass: 10.0, edges: [0.2, 0.2, 0.2], centroid: " << vec(-0.1 * a)
      << ", support: " << root_support << "}\n";
    if (tip_body) {
      s << "  - {name: tip, shape: box, mass: " << tip_mass << ", edges: [" << tip_edge << ", " << tip_edge << ", "
        << tip_edge << "], centroid: " << vec(length * a);
      if (tip_inertia > 0)
        s << ", inertia: [[" << tip_inertia << ", 0, 0], [0, " << tip_inertia << ", 0], [0, 0, " << tip_inertia
          << "]]";
      s << ", support: " << tip_support << "}\n";
    }
    s << "tube:\n";
    s << "  length: " << length << "\n  radius: " << radius << "\n  thickness: " << thickness << "\n";
    s << "  origin: [0, 0, 0]\n  axis: " << vec(a) << "\n";
    s << "  material: {youngs_modulus: " << E << ", poisson_ratio: " << nu << ", density: " << rho << "}\n";
    s << "  mesh: {axial: " << axial << ", circumferential: " << circumferential << "}\n";
    s << "  ends: {root: root" << (tip_body ? ", tip: tip" : "") << (rigid_ring ? ", ring: rigid" : "") << "}\n";
    s << "  caps: " << (caps ? "true" : "false") << "\n";
    s << "analyses: [{type: modal}]\n";
    return s.str();
  }
  model::SystemModel build() const { return study::build_system(scenario::load_scenario_string(yaml(), "spin_test.yaml")); }
};

/// Fractions of Σ|v|² of the tube nodes' position coordinates along global x, y, z for a shape.
inline Eigen::Vector3d translation_fractions(const model::SystemModel& sys, const Eigen::VectorXcd& v) {
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  const int nodes = sys.tube().mesh().n_nodes;
  for (int n = 0; n < nodes; ++n)
    for (int c = 0; c < 3; ++c) s(c) += std::norm(v(9 * n + c));
  return s / s.sum();
}

}  // namespace spinflate::testing::spin
