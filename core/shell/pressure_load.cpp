#include "core/shell/pressure_load.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <stdexcept>

#include "core/shell/quadrature.hpp"
#include "core/util/skew.hpp"

namespace spinflate::shell {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using EMat = Eigen::Matrix<double, 3, 12>;  // e as twelve 3-vector columns

}  // namespace

PressureReference make_pressure_reference(double a, double b, int quadrature) {
  if (!(a > 0.0) || !(b > 0.0)) throw std::invalid_argument("make_pressure_reference: a and b must be > 0");
  const GaussRule01 rule = gauss_legendre_01(quadrature);  // throws for n out of 1..8
  PressureReference ref;
  ref.a = a;
  ref.b = b;
  ref.quadrature = quadrature;
  ref.n_points = quadrature * quadrature;
  int g = 0;
  for (int i = 0; i < quadrature; ++i) {
    for (int j = 0; j < quadrature; ++j, ++g) {
      const ShapeSet s = shape_functions(rule.x[static_cast<size_t>(i)], rule.x[static_cast<size_t>(j)], a, b);
      ref.s[static_cast<size_t>(g)].col(0) = s.col(kS);
      ref.s[static_cast<size_t>(g)].col(1) = s.col(kSxi);
      ref.s[static_cast<size_t>(g)].col(2) = s.col(kSeta);
      ref.w[static_cast<size_t>(g)] = rule.w[static_cast<size_t>(i)] * rule.w[static_cast<size_t>(j)];
    }
  }
  return ref;
}

void pressure_load(const PressureReference& ref, const ElementVector& e, double pressure, ElementVector& load) {
  const Eigen::Map<const EMat> em(e.data());
  Eigen::Map<EMat> qm(load.data());
  qm.setZero();
  for (int g = 0; g < ref.n_points; ++g) {
    const PressureShape& s = ref.s[static_cast<size_t>(g)];
    const Vector3d r_xi = em * s.col(1), r_eta = em * s.col(2);
    const Vector3d n = (pressure * ref.w[static_cast<size_t>(g)]) * r_xi.cross(r_eta);
    qm.noalias() += n * s.col(0).transpose();
  }
}

void pressure_load_stiffness(const PressureReference& ref, const ElementVector& e, double pressure,
                             ElementVector& load, ElementMatrix& stiffness) {
  const Eigen::Map<const EMat> em(e.data());
  Eigen::Map<EMat> qm(load.data());
  qm.setZero();
  stiffness.setZero();
  for (int g = 0; g < ref.n_points; ++g) {
    const PressureShape& s = ref.s[static_cast<size_t>(g)];
    const double pw = pressure * ref.w[static_cast<size_t>(g)];
    const Vector3d r_xi = em * s.col(1), r_eta = em * s.col(2);
    qm.noalias() += (pw * r_xi.cross(r_eta)) * s.col(0).transpose();
    // K_jk = −P w S_j (S_η,k [r_ξ]× − S_ξ,k [r_η]×)   (P2)
    const Matrix3d sx = (-pw) * skew(r_xi), se = (-pw) * skew(r_eta);
    for (int k = 0; k < 12; ++k) {
      const Matrix3d dk = s(k, 2) * sx - s(k, 1) * se;  // −P w ∂N/∂e_k
      for (int j = 0; j < 12; ++j) {
        if (s(j, 0) == 0.0) continue;
        stiffness.block<3, 3>(3 * j, 3 * k) += s(j, 0) * dk;
      }
    }
  }
}

double enclosed_volume(const PressureReference& ref, const ElementVector& e) {
  const Eigen::Map<const EMat> em(e.data());
  double v = 0.0;
  for (int g = 0; g < ref.n_points; ++g) {
    const PressureShape& s = ref.s[static_cast<size_t>(g)];
    const Vector3d r = em * s.col(0), r_xi = em * s.col(1), r_eta = em * s.col(2);
    v += ref.w[static_cast<size_t>(g)] * r.dot(r_xi.cross(r_eta));
  }
  return v / 3.0;
}

double enclosed_volume_gradient(const PressureReference& ref, const ElementVector& e, ElementVector& gradient) {
  const Eigen::Map<const EMat> em(e.data());
  Eigen::Map<EMat> gm(gradient.data());
  gm.setZero();
  double v = 0.0;
  for (int g = 0; g < ref.n_points; ++g) {
    const PressureShape& s = ref.s[static_cast<size_t>(g)];
    const double w3 = ref.w[static_cast<size_t>(g)] / 3.0;
    const Vector3d r = em * s.col(0), r_xi = em * s.col(1), r_eta = em * s.col(2);
    const Vector3d n = r_xi.cross(r_eta);
    v += w3 * r.dot(n);
    // (P4): S_k N + S_ξ,k (r_η × r) + S_η,k (r × r_ξ)
    gm.noalias() += (w3 * n) * s.col(0).transpose() + (w3 * r_eta.cross(r)) * s.col(1).transpose() +
                    (w3 * r.cross(r_xi)) * s.col(2).transpose();
  }
  return v;
}

PressureCap make_pressure_cap(const body::NcfBodyFrame& ref, double area, const Vector3d& centroid,
                              const Vector3d& outward_normal) {
  if (!(area > 0.0)) throw std::invalid_argument("make_pressure_cap: area must be > 0");
  const double nn = outward_normal.norm();
  if (!(nn > 0.0)) throw std::invalid_argument("make_pressure_cap: zero normal");
  const Matrix3d x = body::frame_basis(ref);  // throws for a singular frame
  PressureCap cap;
  cap.area = area;
  cap.centroid_coefficients = body::body_point_coefficients(ref, centroid);
  cap.normal_coefficients = x.fullPivLu().solve(outward_normal / nn);
  return cap;
}

body::NcfPointMap cap_normal_map(const PressureCap& cap) {
  // G = C(α) − C(0) = [−α1 I, α1 I, α2 I, α3 I]
  body::NcfPointMap g = body::body_point_map(cap.normal_coefficients);
  g.block<3, 3>(0, 0) -= Matrix3d::Identity();
  return g;
}

Vector3d cap_normal(const PressureCap& cap, const body::NcfVector& e) {
  const Vector3d& al = cap.normal_coefficients;
  return al(0) * (e.segment<3>(3) - e.segment<3>(0)) + al(1) * e.segment<3>(6) + al(2) * e.segment<3>(9);
}

void cap_pressure_load(const PressureCap& cap, const body::NcfVector& e, double pressure, body::NcfVector& load) {
  load = body::point_force_generalized(cap.centroid_coefficients, (pressure * cap.area) * cap_normal(cap, e));
}

void cap_pressure_load_stiffness(const PressureCap& cap, const body::NcfVector& e, double pressure,
                                 body::NcfVector& load, body::NcfMatrix& stiffness) {
  cap_pressure_load(cap, e, pressure, load);
  stiffness.noalias() = (-pressure * cap.area) * body::body_point_map(cap.centroid_coefficients).transpose() *
                        cap_normal_map(cap);
}

double cap_enclosed_volume(const PressureCap& cap, const body::NcfVector& e) {
  return cap.area / 3.0 * body::body_point_position(cap.centroid_coefficients, e).dot(cap_normal(cap, e));
}

double cap_enclosed_volume_gradient(const PressureCap& cap, const body::NcfVector& e, body::NcfVector& gradient) {
  const body::NcfPointMap c = body::body_point_map(cap.centroid_coefficients);
  const body::NcfPointMap g = cap_normal_map(cap);
  const Vector3d p = c * e, n = g * e;
  gradient.noalias() = (cap.area / 3.0) * (c.transpose() * n + g.transpose() * p);
  return cap.area / 3.0 * p.dot(n);
}

}  // namespace spinflate::shell
