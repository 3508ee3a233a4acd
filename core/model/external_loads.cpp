#include "core/model/external_loads.hpp"

#include <cmath>

#include <Eigen/LU>

namespace spinflate::model {

Eigen::Vector3d body_direction_coefficients(const body::NcfBodyFrame& f, const Eigen::Vector3d& direction) {
  Eigen::Matrix3d X;
  X << f.rj - f.ri, f.u, f.v;
  return X.fullPivLu().solve(direction);
}

body::NcfPointMap body_direction_map(const Eigen::Vector3d& a) {
  body::NcfPointMap D;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  D << -a(0) * I, a(0) * I, a(1) * I, a(2) * I;
  return D;
}

body::NcfVector thruster_load(const Thruster& th, const body::NcfVector& e, double force) {
  const Eigen::Vector3d d = body_direction_map(th.direction_coefficients) * e;
  return body::point_force_generalized(th.point_coefficients, force * d);
}

body::NcfMatrix thruster_load_stiffness(const Thruster& th, double force) {
  return -force * body::body_point_map(th.point_coefficients).transpose() * body_direction_map(th.direction_coefficients);
}

body::NcfVector space_load(const SpaceLoad& l, const body::NcfVector& e, double scale, double theta) {
  body::NcfVector Q = body::point_force_generalized(l.point_coefficients, scale * field_in_rotated_frame(l.force, theta));
  if (!l.torque.isZero(0.0)) Q += body::torque_generalized(e, scale * field_in_rotated_frame(l.torque, theta));
  return Q;
}

body::NcfMatrix space_load_stiffness(const SpaceLoad& l, const body::NcfVector& e, double scale, double theta) {
  if (l.torque.isZero(0.0)) return body::NcfMatrix::Zero();
  return -body::torque_generalized_jacobian(e, scale * field_in_rotated_frame(l.torque, theta));
}

Eigen::MatrixXd uniform_field_coordinates(const SystemModel& sys) {
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(sys.n_coordinates(), 3);
  for (int k = 0; k + 8 < sys.n_tube_coordinates(); k += 9) T.block<3, 3>(k, 0).setIdentity();
  for (const auto& b : sys.bodies()) {
    T.block<3, 3>(b.offset, 0).setIdentity();
    T.block<3, 3>(b.offset + 3, 0).setIdentity();
  }
  return T;
}

Eigen::Vector3d field_in_rotated_frame(const Eigen::Vector3d& g, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return Eigen::Vector3d(c * g.x() + s * g.y(), -s * g.x() + c * g.y(), g.z());
}

SparseMatrix rayleigh_damping(const SystemModel& sys, double alpha_mass, double beta_stiffness) {
  // K_0 = K_T(q̄), a constant of the model.
  SparseMatrix D = beta_stiffness == 0.0
                       ? SparseMatrix(alpha_mass * sys.mass_matrix())
                       : SparseMatrix(alpha_mass * sys.mass_matrix() +
                                      beta_stiffness * sys.reference_stiffness());
  D.prune(0.0);
  return D;
}

}  // namespace spinflate::model
