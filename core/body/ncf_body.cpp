#include "core/body/ncf_body.hpp"
#include "core/util/skew.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>
#include <string>

namespace spinflate::body {

namespace {

// The 3-vector k (0: r_i, 1: r_j, 2: u, 3: v) of e.
Eigen::Vector3d part(const NcfVector& e, int k) { return e.segment<3>(3 * k); }

// B = [d, u, v] of the current coordinates.
Eigen::Matrix3d current_basis(const NcfVector& e) {
  Eigen::Matrix3d b;
  b.col(0) = part(e, 1) - part(e, 0);
  b.col(1) = part(e, 2);
  b.col(2) = part(e, 3);
  return b;
}

// Throws unless the basis is numerically non-singular (relative to the lengths of its columns).
void require_regular(const Eigen::Matrix3d& b, const char* where) {
  const double det = b.determinant();
  const double scale = b.col(0).norm() * b.col(1).norm() * b.col(2).norm();
  if (!(std::abs(det) > 1e-12 * scale)) {
    throw std::invalid_argument(std::string(where) + ": basis [d, u, v] is singular (det = " + std::to_string(det) +
                                ", |d||u||v| = " + std::to_string(scale) + ")");
  }
}

}  // namespace

Eigen::Matrix3d frame_basis(const NcfBodyFrame& ref) {
  Eigen::Matrix3d x;
  x.col(0) = ref.rj - ref.ri;
  x.col(1) = ref.u;
  x.col(2) = ref.v;
  require_regular(x, "frame_basis");
  return x;
}

NcfVector reference_coordinates(const NcfBodyFrame& ref) {
  NcfVector e;
  e << ref.ri, ref.rj, ref.u, ref.v;
  return e;
}

NcfScalarMatrix ncf_mass_scalar(const NcfBodyFrame& ref, const RigidInertia& inertia) {
  const double m = inertia.mass;
  if (!(m >= 0.0)) throw std::invalid_argument("ncf_mass_scalar: mass = " + std::to_string(m) + " must be >= 0");
  const Eigen::Matrix3d xinv = frame_basis(ref).inverse();
  const Eigen::Vector3d dg = inertia.centroid - ref.ri;
  const Eigen::Matrix3d& ic = inertia.inertia_about_centroid;
  // (N4): ∫ρρᵀdm = ½tr(I)𝟙 − I about the centroid, shifted to r_i by the parallel-axis term.
  const Eigen::Matrix3d jbar = 0.5 * ic.trace() * Eigen::Matrix3d::Identity() - ic + m * dg * dg.transpose();
  const Eigen::Vector3d a = m * (xinv * dg);
  Eigen::Matrix3d z = xinv * jbar * xinv.transpose();
  // Exactly symmetric on any vector unit: evaluated into a temporary (z + zᵀ reads z while the
  // assignment writes it, which Eigen does not guard against, and the result then depended on the
  // traversal order the build's vectorization picked: asymmetric in the last bit without AVX).
  z = (0.5 * (z + z.transpose())).eval();
  // (N3)
  NcfScalarMatrix mh;
  mh(0, 0) = m - 2.0 * a(0) + z(0, 0);
  for (int k = 0; k < 3; ++k) {
    mh(0, k + 1) = a(k) - z(0, k);
    mh(k + 1, 0) = mh(0, k + 1);
  }
  mh.bottomRightCorner<3, 3>() = z;
  return mh;
}

NcfMatrix ncf_mass_matrix(const NcfScalarMatrix& mass_scalar) {
  NcfMatrix m = NcfMatrix::Zero();
  for (int a = 0; a < kNcfVectors; ++a) {
    for (int b = 0; b < kNcfVectors; ++b) m.block<3, 3>(3 * a, 3 * b).diagonal().setConstant(mass_scalar(a, b));
  }
  return m;
}

Eigen::Vector3d body_point_coefficients(const NcfBodyFrame& ref, const Eigen::Vector3d& point) {
  return frame_basis(ref).partialPivLu().solve(point - ref.ri);
}

NcfPointMap body_point_map(const Eigen::Vector3d& c) {
  NcfPointMap m = NcfPointMap::Zero();
  const double w[4] = {1.0 - c(0), c(0), c(1), c(2)};
  for (int k = 0; k < kNcfVectors; ++k) m.block<3, 3>(0, 3 * k).diagonal().setConstant(w[k]);
  return m;
}

Eigen::Vector3d body_point_position(const Eigen::Vector3d& c, const NcfVector& e) {
  return (1.0 - c(0)) * part(e, 0) + c(0) * part(e, 1) + c(1) * part(e, 2) + c(2) * part(e, 3);
}

RigidityVector rigidity_residual(const NcfBodyFrame& ref, const NcfVector& e) {
  const Eigen::Vector3d d = part(e, 1) - part(e, 0), u = part(e, 2), v = part(e, 3);
  const Eigen::Vector3d d0 = ref.rj - ref.ri;
  RigidityVector phi;
  phi << d.dot(d) - d0.dot(d0), u.dot(u) - ref.u.dot(ref.u), v.dot(v) - ref.v.dot(ref.v), d.dot(u) - d0.dot(ref.u),
      d.dot(v) - d0.dot(ref.v), u.dot(v) - ref.u.dot(ref.v);
  return phi;
}

RigidityJacobian rigidity_jacobian(const NcfVector& e) {
  const Eigen::Vector3d d = part(e, 1) - part(e, 0), u = part(e, 2), v = part(e, 3);
  RigidityJacobian j = RigidityJacobian::Zero();
  // Φ1 = d·d
  j.block<1, 3>(0, 0) = -2.0 * d.transpose();
  j.block<1, 3>(0, 3) = 2.0 * d.transpose();
  // Φ2 = u·u, Φ3 = v·v
  j.block<1, 3>(1, 6) = 2.0 * u.transpose();
  j.block<1, 3>(2, 9) = 2.0 * v.transpose();
  // Φ4 = d·u
  j.block<1, 3>(3, 0) = -u.transpose();
  j.block<1, 3>(3, 3) = u.transpose();
  j.block<1, 3>(3, 6) = d.transpose();
  // Φ5 = d·v
  j.block<1, 3>(4, 0) = -v.transpose();
  j.block<1, 3>(4, 3) = v.transpose();
  j.block<1, 3>(4, 9) = d.transpose();
  // Φ6 = u·v
  j.block<1, 3>(5, 6) = v.transpose();
  j.block<1, 3>(5, 9) = u.transpose();
  return j;
}

NcfScalarMatrix rigidity_hessian_weighted_scalar(const RigidityVector& lambda) {
  const double l1 = lambda(0), l2 = lambda(1), l3 = lambda(2), l4 = lambda(3), l5 = lambda(4), l6 = lambda(5);
  NcfScalarMatrix h;
  // (N6), order r_i, r_j, u, v
  h << 2.0 * l1, -2.0 * l1, -l4, -l5,  //
      -2.0 * l1, 2.0 * l1, l4, l5,     //
      -l4, l4, 2.0 * l2, l6,           //
      -l5, l5, l6, 2.0 * l3;
  return h;
}

NcfMatrix rigidity_hessian_weighted(const RigidityVector& lambda) {
  return ncf_mass_matrix(rigidity_hessian_weighted_scalar(lambda));
}

NcfVector point_force_generalized(const Eigen::Vector3d& c, const Eigen::Vector3d& f) {
  NcfVector q;
  q << (1.0 - c(0)) * f, c(0) * f, c(1) * f, c(2) * f;
  return q;
}

NcfVector torque_generalized(const NcfVector& e, const Eigen::Vector3d& torque) {
  const Eigen::Matrix3d b = current_basis(e);
  require_regular(b, "torque_generalized");
  const Eigen::Matrix3d dual = b.inverse().transpose();  // columns b^k
  // (N8): f_k = ½ τ × b^k
  Eigen::Matrix3d f;
  for (int k = 0; k < 3; ++k) f.col(k) = 0.5 * torque.cross(dual.col(k));
  NcfVector q;
  q << -f.col(0), f.col(0), f.col(1), f.col(2);
  return q;
}

NcfMatrix torque_generalized_jacobian(const NcfVector& e, const Eigen::Vector3d& torque) {
  const Eigen::Matrix3d b = current_basis(e);
  require_regular(b, "torque_generalized_jacobian");
  const Eigen::Matrix3d dual = b.inverse().transpose();
  const Eigen::Matrix3d half_tau = 0.5 * skew(torque);
  // (N9): ∂f_k/∂b_l = −½[τ]× b^l (b^k)ᵀ; then b_1 = r_j − r_i, b_2 = u, b_3 = v and
  // Q = [−f1; f1; f2; f3], so the (r_i) column block is minus the (r_j) one.
  Eigen::Matrix<double, 3, 3> dfdb[3][3];
  for (int k = 0; k < 3; ++k) {
    for (int l = 0; l < 3; ++l) dfdb[k][l] = -half_tau * dual.col(l) * dual.col(k).transpose();
  }
  NcfMatrix jac;
  // Row blocks: 0 (r_i) = −f1, 1 (r_j) = f1, 2 (u) = f2, 3 (v) = f3.
  const int row_k[4] = {0, 0, 1, 2};
  const double row_sign[4] = {-1.0, 1.0, 1.0, 1.0};
  // Column blocks: 0 (r_i) = −∂/∂b1, 1 (r_j) = ∂/∂b1, 2 (u) = ∂/∂b2, 3 (v) = ∂/∂b3.
  const int col_l[4] = {0, 0, 1, 2};
  const double col_sign[4] = {-1.0, 1.0, 1.0, 1.0};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      jac.block<3, 3>(3 * r, 3 * c) = (row_sign[r] * col_sign[c]) * dfdb[row_k[r]][col_l[c]];
    }
  }
  return jac;
}

NcfVector rigid_motion_velocity(const NcfVector& e, const Eigen::Vector3d& c_p,
                                const Eigen::Vector3d& point_velocity, const Eigen::Vector3d& omega) {
  const Eigen::Vector3d rp = body_point_position(c_p, e);
  const Eigen::Vector3d arm_i = part(e, 0) - rp, arm_j = part(e, 1) - rp;
  NcfVector edot;
  edot.segment<3>(0) = point_velocity + omega.cross(arm_i);
  edot.segment<3>(3) = point_velocity + omega.cross(arm_j);
  edot.segment<3>(6) = omega.cross(part(e, 2));
  edot.segment<3>(9) = omega.cross(part(e, 3));
  return edot;
}

double ncf_kinetic_energy(const NcfScalarMatrix& mass_scalar, const NcfVector& edot) {
  // ½ Σ_ab M̂_ab ė_a·ė_b
  double t = 0.0;
  for (int a = 0; a < kNcfVectors; ++a) {
    for (int b = 0; b < kNcfVectors; ++b) t += mass_scalar(a, b) * part(edot, a).dot(part(edot, b));
  }
  return 0.5 * t;
}

Eigen::Matrix3d rotation_from_ncf(const NcfBodyFrame& ref, const NcfVector& e) {
  const Eigen::Matrix3d x = frame_basis(ref);
  const Eigen::Matrix3d a = current_basis(e) * x.inverse();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d s = Eigen::Matrix3d::Identity();
  s(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return svd.matrixU() * s * svd.matrixV().transpose();
}

}  // namespace spinflate::body
