// Follower pressure on the reduced ANCF shell and on rigid end caps (core/shell/pressure_load.hpp):
//  (a) K_p = −∂Q/∂e and ∂V/∂e against central differences at strongly deformed elements;
//  (b) a uniformly stretched flat element against the closed form Q_j = P N ∫∫S_j;
//  (c) K_p of an open patch is clearly non-symmetric;
//  (d) a closed tube (4×6 wall elements + two NCF end caps): enclosed volume, zero net force and
//      moment, Q = P ∂V/∂q and a symmetric load stiffness on the tangent space of the watertight
//      configurations (caps rigid, end rings attached to the caps).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "../core/shell_fixtures.hpp"
#include "core/body/ncf_body.hpp"
#include "core/mesh/tube_mesh.hpp"
#include "core/shell/pressure_load.hpp"
#include "core/shell/quadrature.hpp"

namespace sh = spinflate::shell;
namespace st = spinflate::testing;
namespace bd = spinflate::body;
namespace ms = spinflate::mesh;

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;
using Eigen::MatrixXd;

namespace {

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
// (a) Element derivatives.

struct ElementCase {
  const char* name;
  bool curved;
  int order;
  unsigned seed;
};

class PressureDerivatives : public ::testing::TestWithParam<ElementCase> {};

TEST_P(PressureDerivatives, StiffnessAndVolumeGradientMatchCentralDifferences) {
  const auto& c = GetParam();
  sh::ElementVector e0;
  double a, b, size;
  if (c.curved) {
    const auto ce = st::curved_element();
    e0 = ce.e0;
    a = ce.a;
    b = ce.b;
    size = ce.a;
  } else {
    a = 0.3;
    b = 0.2;
    e0 = st::flat_element(a, b);
    size = a;
  }
  const auto ref = sh::make_pressure_reference(a, b, c.order);
  const double p = 3.0e4;
  const auto e = st::perturbed(e0, size, 0.3, c.seed);  // strongly deformed

  sh::ElementVector q, q2, gv;
  sh::ElementMatrix k;
  sh::pressure_load_stiffness(ref, e, p, q, k);
  sh::pressure_load(ref, e, p, q2);
  EXPECT_LT((q - q2).norm(), 1e-14 * q.norm());
  const double v = sh::enclosed_volume_gradient(ref, e, gv);
  EXPECT_NEAR(v, sh::enclosed_volume(ref, e), 1e-15 * std::abs(v) + 1e-300);

  const double h = 1e-6;
  sh::ElementMatrix kfd;
  sh::ElementVector gfd;
  for (int i = 0; i < 36; ++i) {
    sh::ElementVector ep = e, em = e, qp, qm;
    ep(i) += h;
    em(i) -= h;
    sh::pressure_load(ref, ep, p, qp);
    sh::pressure_load(ref, em, p, qm);
    kfd.col(i) = -(qp - qm) / (2 * h);
    gfd(i) = (sh::enclosed_volume(ref, ep) - sh::enclosed_volume(ref, em)) / (2 * h);
  }
  const double ek = (k - kfd).norm() / k.norm(), eg = (gv - gfd).norm() / gv.norm();
  std::printf("[%s] K_p vs FD: %.2e   dV/de vs FD: %.2e\n", c.name, ek, eg);
  EXPECT_LT(ek, 1e-7) << c.name;
  EXPECT_LT(eg, 1e-7) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Elements, PressureDerivatives,
                         ::testing::Values(ElementCase{"flat_n5_s1", false, 5, 1u}, ElementCase{"flat_n3_s2", false, 3, 2u},
                                           ElementCase{"flat_n6_s3", false, 6, 3u}, ElementCase{"curved_n5_s1", true, 5, 1u},
                                           ElementCase{"curved_n4_s4", true, 4, 4u}, ElementCase{"curved_n8_s5", true, 8, 5u}),
                         [](const ::testing::TestParamInfo<ElementCase>& pi) { return std::string(pi.param.name); });

TEST(Pressure, QuadratureFiveIsExact) {
  // Q is integrated exactly with n >= 5 points (degree 8 per direction): n = 5 and n = 8 agree.
  const auto ce = st::curved_element();
  const auto e = st::perturbed(ce.e0, ce.a, 0.3, 9);
  sh::ElementVector q5, q8, g5, g8;
  sh::pressure_load(sh::make_pressure_reference(ce.a, ce.b, 5), e, 1.0, q5);
  sh::pressure_load(sh::make_pressure_reference(ce.a, ce.b, 8), e, 1.0, q8);
  EXPECT_LT((q5 - q8).norm(), 1e-13 * q8.norm());
  const double v5 = sh::enclosed_volume_gradient(sh::make_pressure_reference(ce.a, ce.b, 5), e, g5);
  const double v8 = sh::enclosed_volume_gradient(sh::make_pressure_reference(ce.a, ce.b, 8), e, g8);
  EXPECT_NEAR(v5, v8, 1e-13 * std::abs(v8));
  EXPECT_LT((g5 - g8).norm(), 1e-13 * g8.norm());
}

TEST(Pressure, ObjectiveUnderRigidMotion) {
  // Q(Re + t) = R Q(e) blockwise; K_p(Re + t) = (I⊗R) K_p (I⊗Rᵀ).
  const auto ce = st::curved_element();
  const auto ref = sh::make_pressure_reference(ce.a, ce.b);
  const auto e = st::perturbed(ce.e0, ce.a, 0.2, 11);
  const Matrix3d r = Eigen::AngleAxisd(0.7, Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  const auto er = st::rigid_motion(e, r, Vector3d(0.3, -0.1, 2.0));
  sh::ElementVector q, qr;
  sh::ElementMatrix k, kr;
  sh::pressure_load_stiffness(ref, e, 1e3, q, k);
  sh::pressure_load_stiffness(ref, er, 1e3, qr, kr);
  sh::ElementMatrix big = sh::ElementMatrix::Zero();
  for (int j = 0; j < 12; ++j) big.block<3, 3>(3 * j, 3 * j) = r;
  EXPECT_LT((qr - big * q).norm(), 1e-12 * q.norm());
  EXPECT_LT((kr - big * k * big.transpose()).norm(), 1e-12 * k.norm());
}

// ---------------------------------------------------------------------------------------------
// (b) Closed form for a uniformly stretched flat element.

TEST(Pressure, UniformlyStretchedFlatElementClosedForm) {
  const double a = 0.3, b = 0.2, l1 = 1.3, l2 = 0.85, p = 1.7e3;
  sh::ElementVector e = st::flat_element(a, b);
  for (int k = 0; k < 4; ++k) {
    e(9 * k) *= l1;
    e(9 * k + 1) *= l2;
    e.segment<3>(9 * k + 3) *= l1;  // r_x = λ1 e_x
    e.segment<3>(9 * k + 6) *= l2;  // r_y = λ2 e_y
  }
  // r = (λ1 a ξ, λ2 b η, 0): N = λ1 λ2 a b e_z, current area λ1 λ2 a b. ∫∫S_j (sympy):
  // [1/4, a/24, b/24, 1/4, −a/24, b/24, 1/4, −a/24, −b/24, 1/4, a/24, −b/24].
  const double int_s[12] = {0.25, a / 24, b / 24, 0.25, -a / 24, b / 24, 0.25, -a / 24, -b / 24, 0.25, a / 24, -b / 24};
  const Vector3d n = l1 * l2 * a * b * Vector3d::UnitZ();
  for (int order : {2, 3, 5}) {
    sh::ElementVector q;
    sh::pressure_load(sh::make_pressure_reference(a, b, order), e, p, q);
    Vector3d f = Vector3d::Zero();
    for (int k = 0; k < 4; ++k) f += q.segment<3>(9 * k);
    EXPECT_LT((f - p * n).norm(), 1e-13 * p * n.norm()) << "order " << order;
    for (int j = 0; j < 12; ++j) EXPECT_LT((q.segment<3>(3 * j) - p * int_s[j] * n).norm(), 1e-13 * p * n.norm()) << j;
  }
  // Volume of the cone from the origin over a patch through the origin plane z = 0 is zero; shift by z0.
  sh::ElementVector ez = e;
  for (int k = 0; k < 4; ++k) ez(9 * k + 2) += 0.4;
  EXPECT_NEAR(sh::enclosed_volume(sh::make_pressure_reference(a, b), ez), 0.4 * l1 * l2 * a * b / 3.0, 1e-15);
}

// ---------------------------------------------------------------------------------------------
// (c) Open patch: non-symmetric.

TEST(Pressure, OpenPatchStiffnessIsNotSymmetric) {
  const double a = 0.3, b = 0.2;
  sh::ElementVector q;
  sh::ElementMatrix k;
  sh::pressure_load_stiffness(sh::make_pressure_reference(a, b), st::flat_element(a, b), 1.0, q, k);
  const double asym_flat = (k - k.transpose()).norm() / k.norm();
  const auto ce = st::curved_element();
  sh::pressure_load_stiffness(sh::make_pressure_reference(ce.a, ce.b), ce.e0, 1.0, q, k);
  const double asym_curved = (k - k.transpose()).norm() / k.norm();
  std::printf("open patch ||K-K^T||/||K||: flat %.4f, curved %.4f\n", asym_flat, asym_curved);
  EXPECT_GT(asym_flat, 0.5);
  EXPECT_GT(asym_curved, 0.5);
}

// ---------------------------------------------------------------------------------------------
// (d) Closed tube + two rigid caps.

Matrix3d exp_so3(const Vector3d& th) {
  const double t = th.norm();
  if (t == 0.0) return Matrix3d::Identity();
  return Eigen::AngleAxisd(t, th / t).toRotationMatrix();
}

class ClosedTube {
 public:
  static constexpr int kAxial = 4, kCirc = 6;
  double radius = 0.05, length = 0.3;
  ms::ShellMesh mesh;
  std::vector<sh::PressureReference> refs;
  bd::NcfBodyFrame frame[2];
  sh::PressureCap cap[2];
  double ring_area = 0.0;
  int n_wall = 0, n_total = 0;
  // Slaved ("ring") coordinates: r and r_y of the end-ring nodes, per cap.
  std::vector<int> ring_nodes[2];
  std::vector<int> free_dofs;  // wall coordinates that are not slaved

  ClosedTube() {
    ms::TubeGeometry g;
    g.length = length;
    g.radius = radius;
    g.origin = Vector3d(0.1, -0.2, 0.05);
    g.axis = Vector3d(1.0, 0.3, -0.2);
    g.axial = kAxial;
    g.circumferential = kCirc;
    mesh = ms::mesh_tube(g);
    n_wall = 9 * mesh.n_nodes;
    n_total = n_wall + 24;
    for (size_t e = 0; e < mesh.elements.size(); ++e) refs.push_back(sh::make_pressure_reference(mesh.element_a[e], mesh.element_b[e]));
    // Area enclosed by the end ring (cubic Hermite arcs): ½|∮ (r − o) × r_η dη · axis| over the ξ = 0 edges of row 0.
    const GaussRuleHolder rule;
    Vector3d avec = Vector3d::Zero();
    for (int j = 0; j < kCirc; ++j) {
      const sh::ElementVector ee = reference_wall_element(j);  // element (0, j)
      const Eigen::Map<const Eigen::Matrix<double, 3, 12>> em(ee.data());
      for (int gp = 0; gp < rule.r.n; ++gp) {
        const auto s = sh::shape_functions(0.0, rule.r.x[static_cast<size_t>(gp)], mesh.element_a[static_cast<size_t>(j)],
                                           mesh.element_b[static_cast<size_t>(j)]);
        const Vector3d r = em * s.col(sh::kS) - mesh.origin, r_eta = em * s.col(sh::kSeta);
        avec += 0.5 * rule.r.w[static_cast<size_t>(gp)] * r.cross(r_eta);
      }
    }
    ring_area = std::abs(avec.dot(mesh.axis));
    // Cap bodies: deliberately offset, non-orthogonal, non-unit frames.
    const Vector3d ax = mesh.axis, e1 = mesh.radial1, e2 = mesh.radial2;
    const Vector3d centre[2] = {mesh.origin, mesh.origin + length * ax};
    const Vector3d normal[2] = {-ax, ax};
    for (int c = 0; c < 2; ++c) {
      const double sgn = c == 0 ? -1.0 : 1.0;
      frame[c].ri = centre[c] + 0.02 * e1 + sgn * 0.01 * ax;
      frame[c].rj = frame[c].ri + sgn * 0.07 * ax + 0.01 * e2;
      frame[c].u = 0.8 * e1 + 0.3 * ax;
      frame[c].v = 1.1 * e2 - 0.2 * e1 + 0.1 * ax;
      cap[c] = sh::make_pressure_cap(frame[c], ring_area, centre[c], normal[c]);
      for (int j = 0; j < kCirc; ++j) ring_nodes[c].push_back(mesh.node(c == 0 ? 0 : kAxial, j));
    }
    std::vector<bool> slaved(static_cast<size_t>(n_wall), false);
    for (int c = 0; c < 2; ++c)
      for (int n : ring_nodes[c])
        for (int i : {0, 1, 2, 6, 7, 8}) slaved[static_cast<size_t>(9 * n + i)] = true;
    for (int i = 0; i < n_wall; ++i)
      if (!slaved[static_cast<size_t>(i)]) free_dofs.push_back(i);
  }

  struct GaussRuleHolder {
    spinflate::GaussRule01 r = spinflate::gauss_legendre_01(5);
  };

  sh::ElementVector reference_wall_element(int e) const {
    sh::ElementVector out;
    for (int k = 0; k < 4; ++k) out.segment<9>(9 * k) = mesh.node_coords[static_cast<size_t>(mesh.elements[static_cast<size_t>(e)][static_cast<size_t>(k)])];
    return out;
  }

  VectorXd reference_q() const {
    VectorXd q(n_total);
    for (int n = 0; n < mesh.n_nodes; ++n) q.segment<9>(9 * n) = mesh.node_coords[static_cast<size_t>(n)];
    for (int c = 0; c < 2; ++c) q.segment<12>(n_wall + 12 * c) = bd::reference_coordinates(frame[c]);
    return q;
  }

  sh::ElementVector gather(const VectorXd& q, size_t e) const {
    sh::ElementVector out;
    for (int k = 0; k < 4; ++k) out.segment<9>(9 * k) = q.segment<9>(9 * mesh.elements[e][static_cast<size_t>(k)]);
    return out;
  }

  double volume(const VectorXd& q) const {
    double v = 0.0;
    for (size_t e = 0; e < refs.size(); ++e) v += sh::enclosed_volume(refs[e], gather(q, e));
    for (int c = 0; c < 2; ++c) v += sh::cap_enclosed_volume(cap[c], q.segment<12>(n_wall + 12 * c));
    return v;
  }

  // Dense assembly of Q, K_p and ∂V/∂q; returns V.
  double assemble(const VectorXd& q, double p, VectorXd& load, MatrixXd& stiff, VectorXd& grad) const {
    load.setZero(n_total);
    stiff.setZero(n_total, n_total);
    grad.setZero(n_total);
    double v = 0.0;
    for (size_t e = 0; e < refs.size(); ++e) {
      const sh::ElementVector ee = gather(q, e);
      sh::ElementVector qe, ge;
      sh::ElementMatrix ke;
      sh::pressure_load_stiffness(refs[e], ee, p, qe, ke);
      v += sh::enclosed_volume_gradient(refs[e], ee, ge);
      for (int a = 0; a < 4; ++a) {
        const int ga = 9 * mesh.elements[e][static_cast<size_t>(a)];
        load.segment<9>(ga) += qe.segment<9>(9 * a);
        grad.segment<9>(ga) += ge.segment<9>(9 * a);
        for (int b = 0; b < 4; ++b) {
          const int gb = 9 * mesh.elements[e][static_cast<size_t>(b)];
          stiff.block<9, 9>(ga, gb) += ke.block<9, 9>(9 * a, 9 * b);
        }
      }
    }
    for (int c = 0; c < 2; ++c) {
      const int o = n_wall + 12 * c;
      const bd::NcfVector ec = q.segment<12>(o);
      bd::NcfVector qc, gc;
      bd::NcfMatrix kc;
      sh::cap_pressure_load_stiffness(cap[c], ec, p, qc, kc);
      v += sh::cap_enclosed_volume_gradient(cap[c], ec, gc);
      load.segment<12>(o) += qc;
      grad.segment<12>(o) += gc;
      stiff.block<12, 12>(o, o) += kc;
    }
    return v;
  }

  // Watertight configurations: s = [free wall coords (offsets); θ0, t0, θ1, t1]. Cap c is placed by
  // x ↦ exp([θ_c]×) R0_c x̄ + t0_c + t_c, its end ring (r, r_y) rigidly with it.
  int n_params() const { return static_cast<int>(free_dofs.size()) + 12; }

  VectorXd placed(const VectorXd& base_free, const Matrix3d r0[2], const Vector3d t0[2], const VectorXd& s) const {
    VectorXd q = reference_q();
    for (size_t i = 0; i < free_dofs.size(); ++i) q(free_dofs[i]) = base_free(static_cast<Eigen::Index>(i)) + s(static_cast<Eigen::Index>(i));
    const int nf = static_cast<int>(free_dofs.size());
    for (int c = 0; c < 2; ++c) {
      const Matrix3d r = exp_so3(s.segment<3>(nf + 6 * c)) * r0[c];
      const Vector3d t = t0[c] + s.segment<3>(nf + 6 * c + 3);
      const int o = n_wall + 12 * c;
      q.segment<3>(o) = r * frame[c].ri + t;
      q.segment<3>(o + 3) = r * frame[c].rj + t;
      q.segment<3>(o + 6) = r * frame[c].u;
      q.segment<3>(o + 9) = r * frame[c].v;
      for (int n : ring_nodes[c]) {
        const auto& x = mesh.node_coords[static_cast<size_t>(n)];
        q.segment<3>(9 * n) = r * x.segment<3>(0) + t;
        q.segment<3>(9 * n + 6) = r * x.segment<3>(6);
      }
    }
    return q;
  }

  // T = ∂q/∂s at s = 0 (analytic): δx = δθ × (x − t) + δt for points, δθ × w for vectors.
  MatrixXd tangent(const VectorXd& q, const Vector3d t0[2]) const {
    const int nf = static_cast<int>(free_dofs.size());
    MatrixXd t = MatrixXd::Zero(n_total, n_params());
    for (int i = 0; i < nf; ++i) t(free_dofs[static_cast<size_t>(i)], i) = 1.0;
    for (int c = 0; c < 2; ++c) {
      const int o = n_wall + 12 * c;
      std::vector<std::pair<int, bool>> items = {{o, true}, {o + 3, true}, {o + 6, false}, {o + 9, false}};
      for (int n : ring_nodes[c]) {
        items.push_back({9 * n, true});
        items.push_back({9 * n + 6, false});
      }
      for (int a = 0; a < 3; ++a) {
        const Vector3d ea = Vector3d::Unit(a);
        for (const auto& [row, is_point] : items) {
          const Vector3d x = q.segment<3>(row);
          t.block<3, 1>(row, nf + 6 * c + a) = ea.cross(is_point ? Vector3d(x - t0[c]) : x);
          if (is_point) t.block<3, 1>(row, nf + 6 * c + 3 + a) = ea;
        }
      }
    }
    return t;
  }
};

struct ClosedState {
  VectorXd base_free;
  Matrix3d r0[2];
  Vector3d t0[2];
};

ClosedState deformed_state(const ClosedTube& tube, bool deform) {
  ClosedState s;
  const VectorXd q0 = tube.reference_q();
  s.base_free.resize(static_cast<Eigen::Index>(tube.free_dofs.size()));
  std::mt19937 gen(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (size_t i = 0; i < tube.free_dofs.size(); ++i) {
    const int d = tube.free_dofs[i];
    const bool position = (d % 9) < 3;
    const double amp = deform ? (position ? 0.15 * tube.radius : 0.15) : 0.0;
    s.base_free(static_cast<Eigen::Index>(i)) = q0(d) + amp * u(gen);
  }
  if (deform) {
    s.r0[0] = exp_so3(Vector3d(0.10, -0.05, 0.08));
    s.r0[1] = exp_so3(Vector3d(-0.07, 0.12, 0.03));
    s.t0[0] = Vector3d(0.004, -0.003, 0.006);
    s.t0[1] = Vector3d(0.02, 0.01, -0.015);
  } else {
    for (int c = 0; c < 2; ++c) {
      s.r0[c] = Matrix3d::Identity();
      s.t0[c] = Vector3d::Zero();
    }
  }
  return s;
}

// Net force: position components of the wall (r blocks) plus the caps' r_i + r_j blocks.
// Net moment about the origin: Σ x × Q_x over points and w × Q_w over gradient/direction vectors.
void net_force_moment(const ClosedTube& tube, const VectorXd& q, const VectorXd& load, Vector3d& f, Vector3d& m) {
  f.setZero();
  m.setZero();
  for (int n = 0; n < tube.mesh.n_nodes; ++n) {
    f += load.segment<3>(9 * n);
    for (int k = 0; k < 3; ++k) m += Vector3d(q.segment<3>(9 * n + 3 * k)).cross(Vector3d(load.segment<3>(9 * n + 3 * k)));
  }
  for (int c = 0; c < 2; ++c) {
    const int o = tube.n_wall + 12 * c;
    f += load.segment<3>(o) + load.segment<3>(o + 3);
    for (int k = 0; k < 4; ++k) m += Vector3d(q.segment<3>(o + 3 * k)).cross(Vector3d(load.segment<3>(o + 3 * k)));
  }
}

TEST(ClosedTubePressure, VolumeIsCylinderVolume) {
  const ClosedTube tube;
  const VectorXd q = tube.reference_q();
  const double v = tube.volume(q);
  const double v_cyl = kPi * tube.radius * tube.radius * tube.length;
  const double rel_disc = v / v_cyl - 1.0;
  const double rel_prism = v / (tube.ring_area * tube.length) - 1.0;
  std::printf("closed tube 4x6: V = %.10e, pi R^2 L = %.10e, rel. diff %.3e (ring area / pi R^2 - 1 = %.3e); "
              "V vs ring_area*L: %.2e\n",
              v, v_cyl, rel_disc, tube.ring_area / (kPi * tube.radius * tube.radius) - 1.0, rel_prism);
  EXPECT_LT(std::abs(rel_prism), 1e-12);  // exact: the reference wall is a straight prism over the ring
  EXPECT_LT(std::abs(rel_disc), 1e-4);    // cubic-arc (Tangent4) discretization of the circle
  // Invariance of the enclosed volume under a rigid motion of the whole closed system.
  const ClosedState st = deformed_state(tube, true);
  const VectorXd qd = tube.placed(st.base_free, st.r0, st.t0, VectorXd::Zero(tube.n_params()));
  const double vd = tube.volume(qd);
  const Matrix3d r = exp_so3(Vector3d(0.4, -0.3, 0.9));
  const Vector3d t(0.5, 1.0, -0.7);
  VectorXd qm = qd;
  for (int n = 0; n < tube.mesh.n_nodes; ++n) {
    qm.segment<3>(9 * n) = r * qd.segment<3>(9 * n) + t;
    qm.segment<3>(9 * n + 3) = r * qd.segment<3>(9 * n + 3);
    qm.segment<3>(9 * n + 6) = r * qd.segment<3>(9 * n + 6);
  }
  for (int c = 0; c < 2; ++c) {
    const int o = tube.n_wall + 12 * c;
    qm.segment<3>(o) = r * qd.segment<3>(o) + t;
    qm.segment<3>(o + 3) = r * qd.segment<3>(o + 3) + t;
    qm.segment<3>(o + 6) = r * qd.segment<3>(o + 6);
    qm.segment<3>(o + 9) = r * qd.segment<3>(o + 9);
  }
  EXPECT_NEAR(tube.volume(qm), vd, 1e-13 * vd);
}

class ClosedTubeState : public ::testing::TestWithParam<bool> {};

TEST_P(ClosedTubeState, NoNetForceOrMoment) {
  const ClosedTube tube;
  const ClosedState st = deformed_state(tube, GetParam());
  const VectorXd q = tube.placed(st.base_free, st.r0, st.t0, VectorXd::Zero(tube.n_params()));
  const double p = 2.5e3;
  VectorXd load, grad;
  MatrixXd k;
  tube.assemble(q, p, load, k, grad);
  Vector3d f, m;
  net_force_moment(tube, q, load, f, m);
  const double scale = p * 2 * kPi * tube.radius * tube.length;  // |P| × wall area
  std::printf("[%s] net force %.2e N, net moment %.2e N m (scale P*A_wall = %.3e N)\n", GetParam() ? "deformed" : "reference",
              f.norm(), m.norm(), scale);
  EXPECT_LT(f.norm(), 1e-12 * scale);
  EXPECT_LT(m.norm(), 1e-12 * scale * tube.length);
}

TEST_P(ClosedTubeState, LoadIsPressureTimesVolumeGradientAndStiffnessIsSymmetric) {
  const ClosedTube tube;
  const ClosedState st = deformed_state(tube, GetParam());
  const int np = tube.n_params();
  const VectorXd q = tube.placed(st.base_free, st.r0, st.t0, VectorXd::Zero(np));
  const double p = 2.5e3;
  VectorXd load, grad;
  MatrixXd k;
  tube.assemble(q, p, load, k, grad);
  const MatrixXd t = tube.tangent(q, st.t0);

  // Analytic tangent against central differences of the parametrization.
  {
    const double h = 1e-6;
    double err = 0.0;
    for (int i = 0; i < np; ++i) {
      VectorXd sp = VectorXd::Zero(np), sm = VectorXd::Zero(np);
      sp(i) = h;
      sm(i) = -h;
      err = std::max(err, ((tube.placed(st.base_free, st.r0, st.t0, sp) - tube.placed(st.base_free, st.r0, st.t0, sm)) / (2 * h) -
                           t.col(i)).norm());
    }
    EXPECT_LT(err, 1e-8);
  }

  // Q = P ∂V/∂q on watertight configurations: Tᵀ Q against central differences of V(q(s)).
  const VectorXd q_red = t.transpose() * load;
  VectorXd g_fd(np);
  const double h = 1e-6;
  for (int i = 0; i < np; ++i) {
    VectorXd sp = VectorXd::Zero(np), sm = VectorXd::Zero(np);
    sp(i) = h;
    sm(i) = -h;
    g_fd(i) = (tube.volume(tube.placed(st.base_free, st.r0, st.t0, sp)) - tube.volume(tube.placed(st.base_free, st.r0, st.t0, sm))) /
              (2 * h);
  }
  const double err_q = (q_red - p * g_fd).norm() / q_red.norm();
  const double err_g = (t.transpose() * grad - g_fd).norm() / g_fd.norm();
  // Load stiffness on the same tangent space: Tᵀ K T (the curvature term Σ Q_i ∂²q_i/∂s² is symmetric).
  const MatrixXd k_red = t.transpose() * k * t;
  const double asym_red = (k_red - k_red.transpose()).norm() / k_red.norm();
  // Control: without the cap loads (open tube) the same projection is clearly non-symmetric.
  MatrixXd k_wall = k;
  k_wall.bottomRightCorner(24, 24).setZero();
  const MatrixXd k_wall_red = t.transpose() * k_wall * t;
  const double asym_open = (k_wall_red - k_wall_red.transpose()).norm() / k_wall_red.norm();
  EXPECT_GT(asym_open, 1e-3);
  // For comparison, in the unconstrained coordinates (end rings detached from the caps).
  const double asym_full = (k - k.transpose()).norm() / k.norm();
  // Unconstrained Q = P ∂V/∂q holds exactly for coordinates that do not move the end-ring trace.
  VectorXd g_full(tube.n_total);
  for (int i = 0; i < tube.n_total; ++i) {
    VectorXd qp = q, qm = q;
    qp(i) += h;
    qm(i) -= h;
    g_full(i) = (tube.volume(qp) - tube.volume(qm)) / (2 * h);
  }
  double err_free = 0.0;
  for (int d : tube.free_dofs) err_free = std::max(err_free, std::abs(load(d) - p * g_full(d)));
  err_free /= load.lpNorm<Eigen::Infinity>();
  const double err_full = (load - p * g_full).norm() / load.norm();
  std::printf("[%s] T^T Q vs P dV/ds (FD): %.2e; T^T dV/dq vs FD: %.2e; ||K_red-K_red^T||/||K_red|| = %.2e (without caps %.3f); "
              "unconstrained: ||K-K^T||/||K|| = %.3f, |Q - P dV/dq| on free coords %.2e, overall %.3f\n",
              GetParam() ? "deformed" : "reference", err_q, err_g, asym_red, asym_open, asym_full, err_free, err_full);
  EXPECT_LT(err_q, 1e-7);
  EXPECT_LT(err_g, 1e-7);
  EXPECT_LT(asym_red, 1e-10);
  EXPECT_LT(err_free, 1e-7);
}

INSTANTIATE_TEST_SUITE_P(States, ClosedTubeState, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& pi) { return std::string(pi.param ? "Deformed" : "Reference"); });

TEST(PressureCap, RigidNormalAndDerivatives) {
  bd::NcfBodyFrame f;
  f.ri = Vector3d(0.1, 0.2, -0.3);
  f.rj = Vector3d(0.5, 0.1, -0.2);
  f.u = Vector3d(0.2, 1.0, 0.1);
  f.v = Vector3d(-0.3, 0.2, 0.9);
  const Vector3d nbar = Vector3d(0.3, -0.5, 0.8).normalized();
  const auto cap = sh::make_pressure_cap(f, 0.02, Vector3d(0.3, 0.0, 0.1), 2.0 * nbar);
  const bd::NcfVector e0 = bd::reference_coordinates(f);
  EXPECT_LT((sh::cap_normal(cap, e0) - nbar).norm(), 1e-14);
  // Rigid motion: n = R n̄, the load is P A C(c)ᵀ R n̄.
  const Matrix3d r = exp_so3(Vector3d(0.3, 0.8, -0.4));
  const Vector3d tr(1.0, -2.0, 0.5);
  bd::NcfVector e;
  e.segment<3>(0) = r * f.ri + tr;
  e.segment<3>(3) = r * f.rj + tr;
  e.segment<3>(6) = r * f.u;
  e.segment<3>(9) = r * f.v;
  EXPECT_LT((sh::cap_normal(cap, e) - r * nbar).norm(), 1e-14);
  bd::NcfVector q, g;
  bd::NcfMatrix k;
  sh::cap_pressure_load_stiffness(cap, e, 1e3, q, k);
  EXPECT_LT((q - bd::point_force_generalized(cap.centroid_coefficients, 1e3 * 0.02 * r * nbar)).norm(), 1e-12);
  const Vector3d cen = r * Vector3d(0.3, 0.0, 0.1) + tr;
  EXPECT_NEAR(sh::cap_enclosed_volume_gradient(cap, e, g), 0.02 / 3.0 * cen.dot(r * nbar), 1e-15);
  const double h = 1e-6;
  bd::NcfMatrix kfd;
  bd::NcfVector gfd;
  for (int i = 0; i < 12; ++i) {
    bd::NcfVector ep = e, em = e, qp, qm;
    ep(i) += h;
    em(i) -= h;
    sh::cap_pressure_load(cap, ep, 1e3, qp);
    sh::cap_pressure_load(cap, em, 1e3, qm);
    kfd.col(i) = -(qp - qm) / (2 * h);
    gfd(i) = (sh::cap_enclosed_volume(cap, ep) - sh::cap_enclosed_volume(cap, em)) / (2 * h);
  }
  EXPECT_LT((k - kfd).norm(), 1e-7 * k.norm());
  EXPECT_LT((g - gfd).norm(), 1e-7 * g.norm());
  EXPECT_THROW(sh::make_pressure_cap(f, 0.0, Vector3d::Zero(), nbar), std::invalid_argument);
  EXPECT_THROW(sh::make_pressure_cap(f, 1.0, Vector3d::Zero(), Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(sh::make_pressure_reference(0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(sh::make_pressure_reference(1.0, 1.0, 9), std::invalid_argument);
}

}  // namespace
