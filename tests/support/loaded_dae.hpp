// The structure's DAE options with loads of every kind the Jacobian and solver tests exercise:
// a frame spinning at 1.3 rad/s, a rising pressure, a thruster off the sub-satellite's centre
// with a slanted body-fixed direction, a force and a torque fixed in inertial space on the
// sub-satellite (seen turning in the frame), and Rayleigh damping. Body 1 is the sub-satellite.
#pragma once

#include "core/model/system_model.hpp"
#include "integrators/dae/multibody_dae.hpp"

namespace spinflate::testing {

inline integrators::MultibodyDaeOptions loaded_dae_options(integrators::MultibodyDaeOptions::Formulation f,
                                                           const model::SystemModel& sys) {
  integrators::MultibodyDaeOptions o;
  o.formulation = f;
  o.spin = 1.3;
  o.pressure = [](double t) { return 1500.0 + 100.0 * t; };
  integrators::Thruster th;
  th.body = 1;
  th.point_coefficients = body::body_point_coefficients(sys.bodies()[1].frame, Eigen::Vector3d(3.5, 0.1, 0.05));
  th.direction_coefficients = Eigen::Vector3d(0.1, 0.9, 0.2);
  th.magnitude = [](double t) { return 2.0 + t; };
  o.thrusters.push_back(th);
  model::SpaceLoad l;
  l.body = 1;
  l.force = Eigen::Vector3d(0.3, -1.1, 0.7);
  l.torque = Eigen::Vector3d(0.8, 0.4, -1.5);
  l.point_coefficients = body::body_point_coefficients(sys.bodies()[1].frame, Eigen::Vector3d(3.4, -0.1, 0.12));
  l.scale = [](double t) { return 1.0 + 0.5 * t; };
  o.space_loads.push_back(l);
  o.frame_angle = [](double t) { return 1.3 * t; };
  o.rayleigh_mass = 0.05;
  o.rayleigh_stiffness = 1e-4;
  return o;
}

}  // namespace spinflate::testing
