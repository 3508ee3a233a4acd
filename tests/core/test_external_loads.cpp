// Kernels of core/model/external_loads.hpp against independent computations: the thruster's
// stiffness against central differences of its load, its load against the force it stands for
// (virtual work of F d at the point), and the rotated gravity field against a rotation matrix.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/body/ncf_body.hpp"
#include "core/model/external_loads.hpp"

namespace {

namespace body = spinflate::body;
namespace model = spinflate::model;

model::Thruster a_thruster() {
  model::Thruster th;
  th.point_coefficients = Eigen::Vector3d(0.3, -0.2, 0.45);
  th.direction_coefficients = Eigen::Vector3d(0.6, -0.48, 0.64);
  return th;
}

body::NcfVector a_state() {
  body::NcfVector e;
  for (int i = 0; i < body::kNcfCoords; ++i) e(i) = 0.4 * std::sin(1.3 * i + 0.5) + (i % 4 == 0 ? 1.0 : 0.0);
  return e;
}

// Q_t is linear in e, so the central difference is exact up to round-off: |ΔQ| ~ ε |Q| / h.
TEST(ExternalLoads, ThrusterStiffnessIsMinusTheDerivativeOfItsLoad) {
  const model::Thruster th = a_thruster();
  const body::NcfVector e = a_state();
  const double F = 7.5, h = 1e-6;
  const body::NcfMatrix K = model::thruster_load_stiffness(th, F);
  for (int j = 0; j < body::kNcfCoords; ++j) {
    body::NcfVector ep = e, em = e;
    ep(j) += h;
    em(j) -= h;
    const body::NcfVector fd = -(model::thruster_load(th, ep, F) - model::thruster_load(th, em, F)) / (2 * h);
    EXPECT_LT((fd - K.col(j)).cwiseAbs().maxCoeff(), 1e-8 * F) << "column " << j;
  }
}

// Virtual work: δe · Q_t = F d · δp with p = C(c) e the point and d = D(α) e the direction.
TEST(ExternalLoads, ThrusterLoadDoesTheWorkOfItsForceAtThePoint) {
  const model::Thruster th = a_thruster();
  const body::NcfVector e = a_state();
  const double F = 3.0;
  const body::NcfVector Q = model::thruster_load(th, e, F);
  const Eigen::Vector3d d = model::body_direction_map(th.direction_coefficients) * e;
  const auto& c = th.point_coefficients;
  for (int j = 0; j < body::kNcfCoords; ++j) {
    body::NcfVector de = body::NcfVector::Zero();
    de(j) = 1.0;
    // p = (1 − c1) r_i + c1 r_j + c2 u + c3 v, so δp from the unit δe_j directly:
    const double w[4] = {1.0 - c(0), c(0), c(1), c(2)};
    const Eigen::Vector3d dp = w[j / 3] * Eigen::Vector3d::Unit(j % 3);
    EXPECT_NEAR(de.dot(Q), F * d.dot(dp), 1e-13 * F) << "coordinate " << j;
  }
}

TEST(ExternalLoads, FieldInARotatedFrameIsTheFieldTurnedBack) {
  const Eigen::Vector3d g(0.3, -9.81, 1.2);
  for (double theta : {0.0, 0.7, -2.1, 3.0}) {
    const Eigen::Vector3d expected = Eigen::AngleAxisd(-theta, Eigen::Vector3d::UnitZ()) * g;
    EXPECT_LT((model::field_in_rotated_frame(g, theta) - expected).norm(), 1e-14 * g.norm()) << theta;
  }
}

}  // namespace
