// NCF rigid body (core/body/ncf_body.hpp) and satellite mass properties (rigid_shapes.hpp).
// Invariants first (rigid kinetic energy, rigidity of rigid placements, body-point map, virtual
// work of loads), then derivatives against central differences, then golden numbers with their
// sources: quadrature over the solids (independent of Eqs. N3–N4 and R1–R2), the seed's
// sub-satellite J of docs/theory/ncf_bodies_and_constraints.md §2.4, and the constraint-Hessian spectrum of docs/theory/rotating_frame_and_linearization.md §3.3.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/body/ncf_body.hpp"
#include "core/body/rigid_shapes.hpp"

namespace bd = spinflate::body;

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Vector3d random_vector(std::mt19937& rng, double scale) {
  std::normal_distribution<double> n(0.0, scale);
  return Vector3d(n(rng), n(rng), n(rng));
}

Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q.toRotationMatrix();
}

// A body frame off the centroid with non-orthogonal, non-unit u and v.
bd::NcfBodyFrame skew_frame() {
  bd::NcfBodyFrame f;
  f.ri = Vector3d(0.31, -0.22, 0.13);
  f.rj = f.ri + Vector3d(0.52, 0.11, -0.07);
  f.u = Vector3d(0.2, 0.9, 0.1);
  f.v = Vector3d(0.15, -0.3, 1.2);
  return f;
}

// The seed's choice: r_i at the centroid, d = L x̄, u = ȳ, v = z̄ of the given axes.
bd::NcfBodyFrame seed_frame(const Vector3d& centroid, const Matrix3d& axes, double length) {
  bd::NcfBodyFrame f;
  f.ri = centroid;
  f.rj = centroid + length * axes.col(0);
  f.u = axes.col(1);
  f.v = axes.col(2);
  return f;
}

Matrix3d tilted_axes() { return Eigen::AngleAxisd(0.7, Vector3d(1.0, -2.0, 0.5).normalized()).toRotationMatrix(); }

bd::RigidInertia test_box() { return bd::box_inertia(3.7, Vector3d(0.4, 0.3, 0.2), Vector3d(0.1, 0.05, -0.02), tilted_axes()); }

// e of the reference moved rigidly: p ↦ R p + t.
bd::NcfVector moved(const bd::NcfBodyFrame& f, const Matrix3d& rot, const Vector3d& t) {
  bd::NcfVector e;
  e.segment<3>(0) = rot * f.ri;
  e.segment<3>(3) = rot * f.rj;
  e.segment<3>(0) += t;
  e.segment<3>(3) += t;
  e.segment<3>(6) = rot * f.u;
  e.segment<3>(9) = rot * f.v;
  return e;
}

// A quadrature point of a solid: reference position and mass.
struct MassPoint {
  Vector3d p;
  double dm;
};

// Gauss–Legendre 2-point rule on [−½, ½] per cell, `cells` cells per edge: exact for the
// quadratic integrands c̃c̃ᵀ and ρρᵀ.
std::vector<MassPoint> box_points(double mass, const Vector3d& edges, const Vector3d& centroid, const Matrix3d& axes,
                                  int cells) {
  const double g = 0.5 / std::sqrt(3.0);
  std::vector<MassPoint> pts;
  const double dm = mass / (8.0 * cells * cells * cells);
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (int k = 0; k < cells; ++k)
        for (double gi : {-g, g})
          for (double gj : {-g, g})
            for (double gk : {-g, g}) {
              const Vector3d s((i + 0.5 + gi) / cells - 0.5, (j + 0.5 + gj) / cells - 0.5, (k + 0.5 + gk) / cells - 0.5);
              pts.push_back({centroid + axes * edges.cwiseProduct(s), dm});
            }
  return pts;
}

// Regular hexagon of side s (vertices at s(cos kπ/3, sin kπ/3) in the body xy-plane) as a fan of
// six triangles, each with the edge-midpoint rule (exact for quadratics), times the 2-point Gauss
// rule in z: exact for quadratic integrands, independent of the closed form (R2).
std::vector<MassPoint> hex_prism_points(double mass, double side, double height, const Vector3d& centroid,
                                        const Matrix3d& axes) {
  const double pi = std::acos(-1.0);
  const double g = 0.5 / std::sqrt(3.0);
  std::vector<MassPoint> pts;
  const double dm = mass / (6.0 * 3.0 * 2.0);
  for (int k = 0; k < 6; ++k) {
    const Eigen::Vector2d a(side * std::cos(k * pi / 3), side * std::sin(k * pi / 3));
    const Eigen::Vector2d b(side * std::cos((k + 1) * pi / 3), side * std::sin((k + 1) * pi / 3));
    const std::array<Eigen::Vector2d, 3> mids{0.5 * a, 0.5 * b, 0.5 * (a + b)};
    for (const auto& m : mids)
      for (double gz : {-g, g}) pts.push_back({centroid + axes * Vector3d(m.x(), m.y(), gz * height), dm});
  }
  return pts;
}

bd::NcfScalarMatrix quadrature_mass_scalar(const bd::NcfBodyFrame& f, const std::vector<MassPoint>& pts) {
  const Matrix3d xinv = bd::frame_basis(f).inverse();
  bd::NcfScalarMatrix m = bd::NcfScalarMatrix::Zero();
  for (const auto& q : pts) {
    const Vector3d c = xinv * (q.p - f.ri);
    const Eigen::Vector4d ct(1.0 - c(0), c(0), c(1), c(2));
    m += q.dm * ct * ct.transpose();
  }
  return m;
}

Matrix3d quadrature_central_inertia(const std::vector<MassPoint>& pts, const Vector3d& centroid) {
  Matrix3d i = Matrix3d::Zero();
  for (const auto& q : pts) {
    const Vector3d r = q.p - centroid;
    i += q.dm * (r.squaredNorm() * Matrix3d::Identity() - r * r.transpose());
  }
  return i;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// (a) Kinetic energy of rigid motions.

void expect_rigid_kinetic_energy(const bd::NcfBodyFrame& f, const bd::RigidInertia& in, unsigned seed) {
  const bd::NcfScalarMatrix mh = bd::ncf_mass_scalar(f, in);
  const bd::NcfMatrix m = bd::ncf_mass_matrix(mh);
  const Vector3d cg = bd::body_point_coefficients(f, in.centroid);
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 5; ++trial) {
    const Matrix3d rot = random_rotation(rng);
    const bd::NcfVector e = moved(f, rot, random_vector(rng, 1.0));
    const Vector3d vg = random_vector(rng, 2.0), w = random_vector(rng, 3.0);
    const bd::NcfVector edot = bd::rigid_motion_velocity(e, cg, vg, w);
    const double exact =
        0.5 * in.mass * vg.squaredNorm() + 0.5 * w.dot(rot * in.inertia_about_centroid * rot.transpose() * w);
    EXPECT_NEAR(bd::ncf_kinetic_energy(mh, edot), exact, 1e-12 * exact) << "trial " << trial;
    EXPECT_NEAR(0.5 * edot.dot(m * edot), exact, 1e-12 * exact) << "trial " << trial;
  }
}

TEST(NcfBody, KineticEnergyOfRigidMotionOffCentreSkewFrame) { expect_rigid_kinetic_energy(skew_frame(), test_box(), 11u); }

TEST(NcfBody, KineticEnergyOfRigidMotionSeedFrame) {
  const bd::RigidInertia in = test_box();
  expect_rigid_kinetic_energy(seed_frame(in.centroid, tilted_axes(), 0.6), in, 12u);
}

TEST(NcfBody, KineticEnergyOfRigidMotionExplicitInertia) {
  const bd::RigidInertia in = bd::explicit_inertia(5.0, Vector3d(1.0, 2.0, 0.5), Vector3d(6.9, 6.9, 11.8).asDiagonal());
  expect_rigid_kinetic_energy(skew_frame(), in, 13u);
}

TEST(NcfBody, MassMatrixIsSymmetricPositiveDefiniteForASolid) {
  const bd::NcfScalarMatrix mh = bd::ncf_mass_scalar(skew_frame(), test_box());
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < a; ++b) EXPECT_EQ(mh(a, b), mh(b, a)) << a << ", " << b;
  const Eigen::Vector4d eig = Eigen::SelfAdjointEigenSolver<bd::NcfScalarMatrix>(mh).eigenvalues();
  EXPECT_GT(eig(0), 0.0);  // ascending order
}

// ---------------------------------------------------------------------------------------------
// (b) Mass matrix and inertia against quadrature over the solid.

TEST(NcfBody, BoxMassMatrixMatchesQuadrature) {
  const Vector3d edges(0.4, 0.3, 0.2), centroid(0.1, 0.05, -0.02);
  const bd::RigidInertia in = bd::box_inertia(3.7, edges, centroid, tilted_axes());
  const auto pts = box_points(3.7, edges, centroid, tilted_axes(), 4);
  for (const auto& f : {skew_frame(), seed_frame(centroid, tilted_axes(), 0.6)}) {
    const bd::NcfScalarMatrix mq = quadrature_mass_scalar(f, pts);
    EXPECT_LT((bd::ncf_mass_scalar(f, in) - mq).norm(), 1e-12 * mq.norm());
  }
}

TEST(NcfBody, BoxInertiaMatchesQuadrature) {
  const Vector3d edges(0.4, 0.3, 0.2), centroid(0.1, 0.05, -0.02);
  const bd::RigidInertia in = bd::box_inertia(3.7, edges, centroid, tilted_axes());
  const Matrix3d iq = quadrature_central_inertia(box_points(3.7, edges, centroid, tilted_axes(), 4), centroid);
  EXPECT_LT((in.inertia_about_centroid - iq).norm(), 1e-13 * iq.norm());
}

TEST(NcfBody, HexagonalPrismInertiaMatchesQuadrature) {
  // docs/theory/model_facts.md §2: the main satellite is a 20 kg prism of side 0.35 m; the height is a test value.
  const double m = 20.0, s = 0.35, h = 0.3;
  const Vector3d centroid(0.0, 0.0, 0.05);
  const bd::RigidInertia in = bd::hexagonal_prism_inertia(m, s, h, centroid, tilted_axes());
  const Matrix3d iq = quadrature_central_inertia(hex_prism_points(m, s, h, centroid, tilted_axes()), centroid);
  EXPECT_LT((in.inertia_about_centroid - iq).norm(), 1e-13 * iq.norm());
  // In the body axes: I_zz = (5/12) m s² and I_xx = I_yy = m(5s²/24 + h²/12).
  const Matrix3d ib = tilted_axes().transpose() * iq * tilted_axes();
  EXPECT_NEAR(ib(2, 2), 5.0 / 12.0 * m * s * s, 1e-13);
  EXPECT_NEAR(ib(0, 0), m * (5.0 * s * s / 24.0 + h * h / 12.0), 1e-13);
  EXPECT_NEAR(ib(1, 1), m * (5.0 * s * s / 24.0 + h * h / 12.0), 1e-13);
}

// A second, purely geometric check of the hexagon (point-in-polygon on a midpoint grid), so that
// the fan quadrature above is not the only witness of (R2). The midpoint rule converges at O(n⁻¹)
// at the slanted edges, hence the loose tolerance.
TEST(NcfBody, HexagonSectionMomentsMatchMidpointGrid) {
  const double s = 0.35, apothem = s * std::sqrt(3.0) / 2.0;
  const int n = 1000;
  double area = 0.0, ixx = 0.0, iyy = 0.0;
  const double hx = 2.0 * s / n, hy = 2.0 * apothem / n;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = -s + (i + 0.5) * hx, y = -apothem + (j + 0.5) * hy;
      // Vertices at angles kπ/3: the hexagon is |y| ≤ apothem and √3|x| + |y| ≤ √3 s.
      if (std::abs(y) <= apothem && std::sqrt(3.0) * std::abs(x) + std::abs(y) <= std::sqrt(3.0) * s) {
        area += hx * hy;
        ixx += x * x * hx * hy;
        iyy += y * y * hx * hy;
      }
    }
  }
  EXPECT_NEAR(area, 1.5 * std::sqrt(3.0) * s * s, 2e-3 * area);
  EXPECT_NEAR(ixx / area, 5.0 * s * s / 24.0, 3e-3 * ixx / area);
  EXPECT_NEAR(iyy / area, 5.0 * s * s / 24.0, 3e-3 * iyy / area);
}

TEST(NcfBody, HexagonalPrismMassMatrixMatchesQuadrature) {
  const double m = 20.0, s = 0.35, h = 0.3;
  const Vector3d centroid(0.0, 0.0, 0.05);
  const bd::RigidInertia in = bd::hexagonal_prism_inertia(m, s, h, centroid, tilted_axes());
  const auto pts = hex_prism_points(m, s, h, centroid, tilted_axes());
  for (const auto& f : {skew_frame(), seed_frame(centroid, tilted_axes(), 0.2)}) {
    const bd::NcfScalarMatrix mq = quadrature_mass_scalar(f, pts);
    EXPECT_LT((bd::ncf_mass_scalar(f, in) - mq).norm(), 1e-12 * mq.norm());
  }
}

// ---------------------------------------------------------------------------------------------
// (c) Rigidity constraints.

TEST(NcfBody, RigidityVanishesForRigidPlacements) {
  const bd::NcfBodyFrame f = skew_frame();
  std::mt19937 rng(21u);
  EXPECT_LT(bd::rigidity_residual(f, bd::reference_coordinates(f)).norm(), 1e-15);
  for (int trial = 0; trial < 10; ++trial) {
    const bd::NcfVector e = moved(f, random_rotation(rng), random_vector(rng, 5.0));
    EXPECT_LT(bd::rigidity_residual(f, e).cwiseAbs().maxCoeff(), 1e-13) << "trial " << trial;
  }
}

TEST(NcfBody, RigidityDetectsDistortions) {
  const bd::NcfBodyFrame f = skew_frame();
  const Vector3d d0 = f.rj - f.ri;
  const double eps = 1e-2;
  // Stretch of d: Φ1 = ((1+ε)² − 1)|d̄|², Φ4 = ε d̄·ū, Φ5 = ε d̄·v̄.
  bd::NcfVector e = bd::reference_coordinates(f);
  e.segment<3>(3) = f.ri + (1.0 + eps) * d0;
  bd::RigidityVector phi = bd::rigidity_residual(f, e);
  EXPECT_NEAR(phi(0), ((1.0 + eps) * (1.0 + eps) - 1.0) * d0.squaredNorm(), 1e-14);
  EXPECT_NEAR(phi(3), eps * d0.dot(f.u), 1e-14);
  // Shear: u → u + ε v changes |u|, d·u and u·v.
  e = bd::reference_coordinates(f);
  e.segment<3>(6) = f.u + eps * f.v;
  phi = bd::rigidity_residual(f, e);
  EXPECT_NEAR(phi(5), eps * f.v.squaredNorm(), 1e-14);
  EXPECT_NEAR(phi(1), 2.0 * eps * f.u.dot(f.v) + eps * eps * f.v.squaredNorm(), 1e-14);
  // A rotation of v alone about d (keeps |v| and d·v, changes u·v).
  e = bd::reference_coordinates(f);
  e.segment<3>(9) = Eigen::AngleAxisd(0.1, d0.normalized()) * f.v;
  phi = bd::rigidity_residual(f, e);
  EXPECT_LT(std::abs(phi(2)), 1e-14);
  EXPECT_LT(std::abs(phi(4)), 1e-14);
  EXPECT_GT(std::abs(phi(5)), 1e-3);
}

// ---------------------------------------------------------------------------------------------
// (d) Derivatives against central differences (h = 1e-6). The constraints are quadratic, so the
// differences are exact up to round-off and the tolerance is tight.

bd::NcfVector distorted_state(unsigned seed) {
  std::mt19937 rng(seed);
  bd::NcfVector e = moved(skew_frame(), random_rotation(rng), random_vector(rng, 1.0));
  for (int k = 0; k < bd::kNcfCoords; ++k) e(k) += 0.1 * random_vector(rng, 1.0)(0);
  return e;
}

TEST(NcfBody, RigidityJacobianMatchesCentralDifferences) {
  const bd::NcfBodyFrame f = skew_frame();
  const bd::NcfVector e = distorted_state(31u);
  const bd::RigidityJacobian j = bd::rigidity_jacobian(e);
  bd::RigidityJacobian jfd;
  const double h = 1e-6;
  for (int k = 0; k < bd::kNcfCoords; ++k) {
    bd::NcfVector ep = e, em = e;
    ep(k) += h;
    em(k) -= h;
    jfd.col(k) = (bd::rigidity_residual(f, ep) - bd::rigidity_residual(f, em)) / (2.0 * h);
  }
  EXPECT_LT((j - jfd).norm(), 1e-8 * j.norm());
}

TEST(NcfBody, WeightedRigidityHessianMatchesCentralDifferences) {
  const bd::NcfVector e = distorted_state(32u);
  bd::RigidityVector lambda;
  lambda << 295.0, -11.8, 3.1, 0.7, -2.2, 5.4;
  const bd::NcfMatrix hs = bd::rigidity_hessian_weighted(lambda);
  bd::NcfMatrix hfd;
  const double h = 1e-6;
  for (int k = 0; k < bd::kNcfCoords; ++k) {
    bd::NcfVector ep = e, em = e;
    ep(k) += h;
    em(k) -= h;
    hfd.col(k) = (bd::rigidity_jacobian(ep).transpose() * lambda - bd::rigidity_jacobian(em).transpose() * lambda) /
                 (2.0 * h);
  }
  EXPECT_LT((hs - hfd).norm(), 1e-8 * hs.norm());
  EXPECT_LT((hs - hs.transpose()).norm(), 1e-15 * hs.norm());
}

TEST(NcfBody, TorqueJacobianMatchesCentralDifferences) {
  const bd::NcfVector e = distorted_state(33u);
  const Vector3d tau(0.3, -1.2, 0.8);
  const bd::NcfMatrix j = bd::torque_generalized_jacobian(e, tau);
  bd::NcfMatrix jfd;
  const double h = 1e-6;
  for (int k = 0; k < bd::kNcfCoords; ++k) {
    bd::NcfVector ep = e, em = e;
    ep(k) += h;
    em(k) -= h;
    jfd.col(k) = (bd::torque_generalized(ep, tau) - bd::torque_generalized(em, tau)) / (2.0 * h);
  }
  EXPECT_LT((j - jfd).norm(), 1e-7 * j.norm());
}

// ---------------------------------------------------------------------------------------------
// Loads: virtual work.

TEST(NcfBody, PointForceDoesTheWorkOfTheForceAtThePoint) {
  std::mt19937 rng(41u);
  const Vector3d c = random_vector(rng, 1.0), f = random_vector(rng, 10.0);
  bd::NcfVector edot;
  for (int k = 0; k < bd::kNcfCoords; ++k) edot(k) = random_vector(rng, 1.0)(0);
  const bd::NcfVector q = bd::point_force_generalized(c, f);
  EXPECT_NEAR(q.dot(edot), f.dot(bd::body_point_map(c) * edot), 1e-12 * q.norm() * edot.norm());
  EXPECT_LT((q - bd::body_point_map(c).transpose() * f).norm(), 1e-15 * q.norm());
}

TEST(NcfBody, TorqueDoesTheWorkOfTheTorqueInRigidMotions) {
  const bd::NcfBodyFrame f = skew_frame();
  std::mt19937 rng(42u);
  for (int trial = 0; trial < 5; ++trial) {
    const bd::NcfVector e = moved(f, random_rotation(rng), random_vector(rng, 1.0));
    const Vector3d tau = random_vector(rng, 2.0), w = random_vector(rng, 1.0), vp = random_vector(rng, 1.0);
    const Vector3d cp = random_vector(rng, 1.0);
    const bd::NcfVector q = bd::torque_generalized(e, tau);
    // Rotation about an arbitrary body point plus a translation: power τ·ω.
    EXPECT_NEAR(q.dot(bd::rigid_motion_velocity(e, cp, vp, w)), tau.dot(w), 1e-12 * tau.norm() * w.norm());
    // Pure translation: no work.
    EXPECT_NEAR(q.dot(bd::rigid_motion_velocity(e, cp, vp, Vector3d::Zero())), 0.0, 1e-12 * tau.norm() * vp.norm());
  }
}

// ---------------------------------------------------------------------------------------------
// (e) Seed sub-satellite (docs/theory/ncf_bodies_and_constraints.md §2.4): I = diag(6.9, 6.9, 11.8) kg·m², m = 5 kg, r_i at the
// centroid and X = diag(L, 1, 1) give J = (5.9, 5.9, 1.0) kg·m² (corrected seed Eq. 16), i.e.
// M̂ = [[m + J1/L², −J1/L², 0, 0], [·, J1/L², 0, 0], [·, ·, J2, 0], [·, ·, ·, J3]] (seed Eq. 15).

TEST(NcfBody, SeedSubSatelliteSecondMoments) {
  const bd::RigidInertia in = bd::explicit_inertia(5.0, Vector3d::Zero(), Vector3d(6.9, 6.9, 11.8).asDiagonal());
  for (double length : {1.0, 0.2}) {
    const bd::NcfScalarMatrix mh = bd::ncf_mass_scalar(seed_frame(Vector3d::Zero(), Matrix3d::Identity(), length), in);
    EXPECT_NEAR(mh(1, 1) * length * length, 5.9, 1e-12) << "L = " << length;
    EXPECT_NEAR(mh(2, 2), 5.9, 1e-12) << "L = " << length;
    EXPECT_NEAR(mh(3, 3), 1.0, 1e-12) << "L = " << length;
    EXPECT_NEAR(mh(0, 0), 5.0 + 5.9 / (length * length), 1e-12) << "L = " << length;
    EXPECT_NEAR(mh(0, 1), -5.9 / (length * length), 1e-12) << "L = " << length;
    EXPECT_NEAR(mh(0, 2), 0.0, 1e-12) << "L = " << length;
    EXPECT_NEAR(mh(0, 3), 0.0, 1e-12) << "L = " << length;
    EXPECT_NEAR(mh(2, 3), 0.0, 1e-12) << "L = " << length;
  }
}

TEST(NcfBody, SeedHubSecondMoments) {
  const bd::RigidInertia in = bd::explicit_inertia(20.0, Vector3d::Zero(), 0.27 * Matrix3d::Identity());
  const bd::NcfScalarMatrix mh = bd::ncf_mass_scalar(seed_frame(Vector3d::Zero(), Matrix3d::Identity(), 1.0), in);
  EXPECT_NEAR(mh(1, 1), 0.135, 1e-14);
  EXPECT_NEAR(mh(2, 2), 0.135, 1e-14);
  EXPECT_NEAR(mh(3, 3), 0.135, 1e-14);
}

// docs/theory/rotating_frame_and_linearization.md §3.3: the sub-satellite pinned at its centroid, spinning about its 3-axis at Ω = 2 rad/s,
// seen in the rotating frame (L = 0.2 m). The equilibrium multipliers are [295, 11.8, 0, …]; with
// Σλ∇²Φ the spectrum is ±iΩ√((I3−I1)(I3−I2)/(I1I2)) = ±1.42029i (nutation), ±2i and 0, 0;
// without it (seed Eq. 28 as written) a spurious real pair ±2 appears.
namespace {

struct PinnedSpinner {
  bd::NcfMatrix m, g, kc;
  Eigen::Matrix<double, 9, 12> phi_q;
  Eigen::Matrix<double, 9, 1> lambda;
};

PinnedSpinner pinned_spinner(double omega) {
  const bd::RigidInertia in = bd::explicit_inertia(5.0, Vector3d::Zero(), Vector3d(6.9, 6.9, 11.8).asDiagonal());
  const bd::NcfBodyFrame f = seed_frame(Vector3d::Zero(), Matrix3d::Identity(), 0.2);
  const bd::NcfScalarMatrix mh = bd::ncf_mass_scalar(f, in);
  PinnedSpinner s;
  s.m = bd::ncf_mass_matrix(mh);
  s.g = bd::NcfMatrix::Zero();
  s.kc = bd::NcfMatrix::Zero();
  Matrix3d e_z = Matrix3d::Zero();
  e_z(0, 1) = -1.0;
  e_z(1, 0) = 1.0;
  const Matrix3d p = Eigen::Vector3d(1.0, 1.0, 0.0).asDiagonal();
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      s.g.block<3, 3>(3 * a, 3 * b) = mh(a, b) * e_z;
      s.kc.block<3, 3>(3 * a, 3 * b) = -omega * omega * mh(a, b) * p;
    }
  const bd::NcfVector q = bd::reference_coordinates(f);
  s.phi_q.setZero();
  s.phi_q.topRows<6>() = bd::rigidity_jacobian(q);
  s.phi_q.block<3, 3>(6, 0).setIdentity();  // r_i fixed at the origin
  // Relative equilibrium: Φ_qᵀλ = Ω²(M̂⊗P)q = −K̃c q.
  const bd::NcfVector rhs = -s.kc * q;
  s.lambda = s.phi_q.transpose().colPivHouseholderQr().solve(rhs);
  return s;
}

// Eigenvalues of M z̈ + 2ΩG ż + K z = 0 on the null space of Φ_q.
Eigen::VectorXcd constrained_spectrum(const PinnedSpinner& s, const bd::NcfMatrix& k, double omega) {
  const Eigen::JacobiSVD<Eigen::Matrix<double, 9, 12>> svd(s.phi_q, Eigen::ComputeFullV);
  const Eigen::Matrix<double, 12, 3> n = svd.matrixV().rightCols<3>();
  const Matrix3d mr = n.transpose() * s.m * n, cr = 2.0 * omega * n.transpose() * s.g * n, kr = n.transpose() * k * n;
  Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero();
  a.topRightCorner<3, 3>().setIdentity();
  a.bottomLeftCorner<3, 3>() = -mr.inverse() * kr;
  a.bottomRightCorner<3, 3>() = -mr.inverse() * cr;
  return Eigen::EigenSolver<Eigen::Matrix<double, 6, 6>>(a).eigenvalues();
}

}  // namespace

TEST(NcfBody, SpinningSubSatelliteEquilibriumMultipliers) {
  const PinnedSpinner s = pinned_spinner(2.0);
  const bd::NcfVector q = bd::reference_coordinates(seed_frame(Vector3d::Zero(), Matrix3d::Identity(), 0.2));
  EXPECT_LT((s.phi_q.transpose() * s.lambda + s.kc * q).norm(), 1e-12);
  EXPECT_NEAR(s.lambda(0), 295.0, 1e-10);
  EXPECT_NEAR(s.lambda(1), 11.8, 1e-12);
  for (int k = 2; k < 9; ++k) EXPECT_NEAR(s.lambda(k), 0.0, 1e-12) << "k = " << k;
}

TEST(NcfBody, SpinningSubSatelliteSpectrumWithConstraintHessian) {
  const double omega = 2.0;
  const PinnedSpinner s = pinned_spinner(omega);
  const bd::NcfMatrix k = s.kc + bd::rigidity_hessian_weighted(s.lambda.head<6>());
  const Eigen::VectorXcd ev = constrained_spectrum(s, k, omega);
  std::vector<double> im;
  for (int i = 0; i < ev.size(); ++i) {
    EXPECT_LT(std::abs(ev(i).real()), 1e-6) << ev(i);
    im.push_back(std::abs(ev(i).imag()));
  }
  std::sort(im.begin(), im.end());
  const double nutation = omega * (11.8 - 6.9) / 6.9;  // = 1.42029
  EXPECT_NEAR(im[0], 0.0, 1e-6);
  EXPECT_NEAR(im[1], 0.0, 1e-6);
  EXPECT_NEAR(im[2], nutation, 1e-9);
  EXPECT_NEAR(im[3], nutation, 1e-9);
  EXPECT_NEAR(im[4], omega, 1e-9);
  EXPECT_NEAR(im[5], omega, 1e-9);
  EXPECT_NEAR(nutation, 1.42029, 1e-5);
}

TEST(NcfBody, SpinningSubSatelliteSpectrumWithoutConstraintHessianDiverges) {
  const double omega = 2.0;
  const PinnedSpinner s = pinned_spinner(omega);
  const Eigen::VectorXcd ev = constrained_spectrum(s, s.kc, omega);
  double max_real = 0.0;
  for (int i = 0; i < ev.size(); ++i) max_real = std::max(max_real, ev(i).real());
  EXPECT_NEAR(max_real, 2.0, 1e-8);
}

// ---------------------------------------------------------------------------------------------
// (f) Body points and orientation.

TEST(NcfBody, BodyPointMapReproducesRigidlyMovedPoint) {
  const bd::NcfBodyFrame f = skew_frame();
  std::mt19937 rng(51u);
  for (int trial = 0; trial < 5; ++trial) {
    const Vector3d p = random_vector(rng, 0.5);
    const Vector3d c = bd::body_point_coefficients(f, p);
    EXPECT_LT((bd::body_point_map(c) * bd::reference_coordinates(f) - p).norm(), 1e-14);
    const Matrix3d rot = random_rotation(rng);
    const Vector3d t = random_vector(rng, 2.0);
    const bd::NcfVector e = moved(f, rot, t);
    EXPECT_LT((bd::body_point_map(c) * e - (rot * p + t)).norm(), 1e-13) << "trial " << trial;
    EXPECT_LT((bd::body_point_position(c, e) - (rot * p + t)).norm(), 1e-13) << "trial " << trial;
  }
}

TEST(NcfBody, RotationRecoveredFromRigidPlacement) {
  const bd::NcfBodyFrame f = skew_frame();
  std::mt19937 rng(52u);
  for (int trial = 0; trial < 5; ++trial) {
    const Matrix3d rot = random_rotation(rng);
    const bd::NcfVector e = moved(f, rot, random_vector(rng, 2.0));
    EXPECT_LT((bd::rotation_from_ncf(f, e) - rot).norm(), 1e-13) << "trial " << trial;
  }
  // A distorted placement still gives a proper rotation.
  const Matrix3d r = bd::rotation_from_ncf(f, distorted_state(53u));
  EXPECT_LT((r.transpose() * r - Matrix3d::Identity()).norm(), 1e-13);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-13);
}

// ---------------------------------------------------------------------------------------------
// Input checks.

TEST(NcfBody, RejectsInvalidInput) {
  bd::NcfBodyFrame singular;
  singular.v = singular.rj - singular.ri + singular.u;  // coplanar with d and u
  EXPECT_THROW(bd::frame_basis(singular), std::invalid_argument);
  EXPECT_THROW(bd::ncf_mass_scalar(singular, test_box()), std::invalid_argument);
  // Principal moments (1, 1, 3) violate I3 ≤ I1 + I2.
  EXPECT_THROW(bd::explicit_inertia(1.0, Vector3d::Zero(), Vector3d(1.0, 1.0, 3.0).asDiagonal()), std::invalid_argument);
  Matrix3d asym = Matrix3d::Identity();
  asym(0, 1) = 0.1;
  EXPECT_THROW(bd::explicit_inertia(1.0, Vector3d::Zero(), asym), std::invalid_argument);
  EXPECT_THROW(bd::box_inertia(1.0, Vector3d(1.0, 1.0, 1.0), Vector3d::Zero(), 2.0 * Matrix3d::Identity()),
               std::invalid_argument);
  EXPECT_THROW(bd::hexagonal_prism_inertia(1.0, -0.3, 0.2, Vector3d::Zero(), Matrix3d::Identity()),
               std::invalid_argument);
}
