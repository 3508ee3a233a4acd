#include "core/shell/ancf_reduced_shell.hpp"
#include "core/util/skew.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/shell/ancf_reduced_shell_kinematics.hpp"
#include "core/shell/quadrature.hpp"

namespace spinflate::shell {

namespace {

// Pairs (i, l) of Cartesian components with i <= l; the (l, i) block is the transpose.
constexpr std::array<std::array<int, 2>, 6> kComponentPairs{{{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}}};

}  // namespace

Eigen::Matrix3d plane_stress_matrix(const ShellMaterial& m) {
  const double nu = m.poisson_ratio;
  Eigen::Matrix3d d;
  d << 1.0, nu, 0.0, nu, 1.0, 0.0, 0.0, 0.0, 0.5 * (1.0 - nu);
  return d * (m.youngs_modulus / (1.0 - nu * nu));
}

ShellElementReference make_shell_reference(const ElementVector& e0, double a, double b,
                                           const ShellMaterial& material, int quadrature) {
  if (!(a > 0.0) || !(b > 0.0)) throw std::invalid_argument("make_shell_reference: a and b must be > 0");
  const GaussRule01 rule = gauss_legendre_01(quadrature);
  ShellElementReference ref;
  ref.a = a;
  ref.b = b;
  ref.quadrature = quadrature;
  ref.plane_stress = plane_stress_matrix(material);
  ref.thickness = material.thickness;
  const double c = material.thickness;
  const Eigen::Map<const Eigen::Matrix<double, 3, 12>> e0mat(e0.data());

  ref.gp.reserve(static_cast<size_t>(quadrature * quadrature));
  for (int i = 0; i < rule.n; ++i) {
    for (int j = 0; j < rule.n; ++j) {
      ShellGaussPoint gp;
      gp.xi = rule.x[i];
      gp.eta = rule.x[j];
      gp.s = shape_functions(gp.xi, gp.eta, a, b);
      const Eigen::Matrix<double, 3, 5> d = e0mat * gp.s.rightCols<5>();
      const Eigen::Vector3d r_xi = d.col(0), r_eta = d.col(1);
      const Eigen::Vector3d n = r_xi.cross(r_eta);
      const double dA = n.norm();
      if (!(dA > 1e-12 * a * b)) {
        throw std::invalid_argument("make_shell_reference: degenerate reference surface at (xi, eta) = (" +
                                    std::to_string(gp.xi) + ", " + std::to_string(gp.eta) + ")");
      }
      const Eigen::Vector3d nhat = n / dA;
      // Local orthonormal frame and the Jacobian J = [t1 t2]ᵀ[R_ξ R_η] (docs/theory/shell_element.md §5).
      const Eigen::Vector3d t1 = r_xi.normalized();
      const Eigen::Vector3d t2 = nhat.cross(t1);
      Eigen::Matrix2d J;
      J << t1.dot(r_xi), t1.dot(r_eta), t2.dot(r_xi), t2.dot(r_eta);
      const Eigen::Matrix2d Ji = J.inverse();
      const double j11 = Ji(0, 0), j12 = Ji(0, 1), j21 = Ji(1, 0), j22 = Ji(1, 1);
      gp.T << j11 * j11, j21 * j21, j11 * j21,  //
          j12 * j12, j22 * j22, j12 * j22,      //
          2.0 * j11 * j12, 2.0 * j21 * j22, j11 * j22 + j12 * j21;
      gp.w_dA = rule.w[i] * rule.w[j] * dA;
      const Eigen::Matrix3d TtDT = gp.T.transpose() * ref.plane_stress * gp.T;
      gp.Cm = (c * gp.w_dA) * TtDT;
      gp.Cb = (c * c * c / 12.0 * gp.w_dA) * TtDT;
      gp.metric0 << r_xi.squaredNorm(), r_eta.squaredNorm(), r_xi.dot(r_eta);
      gp.curv0 << d.col(2).dot(nhat), d.col(3).dot(nhat), d.col(4).dot(nhat);
      ref.area += gp.w_dA;
      ref.gp.push_back(gp);
    }
  }

  // Mass (S5): m̂_e = ρc ∫ s sᵀ dA; n = max(quadrature, 4) integrates s sᵀ exactly on a flat element.
  const GaussRule01 mrule = gauss_legendre_01(std::max(quadrature, 4));
  ref.mass_scalar.setZero();
  for (int i = 0; i < mrule.n; ++i) {
    for (int j = 0; j < mrule.n; ++j) {
      const ShapeSet s = shape_functions(mrule.x[i], mrule.x[j], a, b);
      const Eigen::Matrix<double, 3, 2> d = e0mat * s.middleCols<2>(kSxi);
      const double dA = d.col(0).cross(d.col(1)).norm();
      ref.mass_scalar.noalias() +=
          (material.density * c * mrule.w[i] * mrule.w[j] * dA) * s.col(kS) * s.col(kS).transpose();
    }
  }
  return ref;
}

// Tangent (S9)–(S14), see docs/theory/shell_element.md. Every term of ∂²U/∂e_j∂e_k has the form
// Σ_pq c_p[j] c_q[k] X_pq with the five shape-derivative columns
//   c = [s_ξ, s_η, s_ξξ, s_ηη, 2 s_ξη]
// and 3×3 blocks X_pq that depend on the state only. So per point we build the 15×15 matrix X
// (material part B̃ C B̃ᵀ plus the geometric blocks) and scatter it as c X^(il) cᵀ for each pair
// of Cartesian components (i, l): the Kronecker structure of S = s ⊗ I3 makes this 3× cheaper
// than a dense 36×15 product.
void shell_force_stiffness(const ShellElementReference& ref, const ElementVector& e, ElementVector& force,
                           ElementMatrix& stiffness) {
  using Eigen::Matrix3d;
  using Eigen::Vector3d;
  force.setZero();
  Eigen::Map<Eigen::Matrix<double, 3, 12>> fmat(force.data());
  // The six 12×12 blocks K^(il), stacked: rows 12·pair .. 12·pair+11.
  Eigen::Matrix<double, 72, 12> k_stack = Eigen::Matrix<double, 72, 12>::Zero();
  Eigen::Matrix<double, 72, 5> w_stack;

  for (const auto& gp : ref.gp) {
    const auto st = shell_point_state<double>(gp, e);
    const Vector3d r_xi = st.d.col(0), r_eta = st.d.col(1);
    const Vector3d N = gp.Cm * st.E;
    const Vector3d M = gp.Cb * st.K;
    const std::array<Vector3d, 3> rho{st.d.col(2), st.d.col(3), 2.0 * st.d.col(4)};
    const Matrix3d P = (Matrix3d::Identity() - st.nhat * st.nhat.transpose()) / st.n_norm;  // ∂n̂/∂n
    const Vector3d rho_bar = M(0) * rho[0] + M(1) * rho[1] + M(2) * rho[2];
    const Vector3d g_bar = P * rho_bar;

    Eigen::Matrix<double, 12, 5> c;
    c.col(0) = gp.s.col(kSxi);
    c.col(1) = gp.s.col(kSeta);
    c.col(2) = gp.s.col(kSxixi);
    c.col(3) = gp.s.col(kSetaeta);
    c.col(4) = 2.0 * gp.s.col(kSxieta);

    // Force (S8).
    const Vector3d v_xi = N(0) * r_xi + N(2) * r_eta + r_eta.cross(g_bar);
    const Vector3d v_eta = N(1) * r_eta + N(2) * r_xi - r_xi.cross(g_bar);
    const Eigen::Matrix<double, 12, 1> m = c.rightCols<3>() * M;
    fmat.noalias() += v_xi * c.col(0).transpose() + v_eta * c.col(1).transpose() + st.nhat * m.transpose();

    // Strain gradients (S10): ∂strain_a/∂e_j = Σ_p c_p[j] B̃(3p..3p+2, a).
    Eigen::Matrix<double, 15, 6> Bt = Eigen::Matrix<double, 15, 6>::Zero();
    Bt.block<3, 1>(0, 0) = r_xi;   // E_ξξ via s_ξ
    Bt.block<3, 1>(0, 2) = r_eta;  // 2E_ξη via s_ξ
    Bt.block<3, 1>(3, 1) = r_eta;  // E_ηη via s_η
    Bt.block<3, 1>(3, 2) = r_xi;   // 2E_ξη via s_η
    for (int a = 0; a < 3; ++a) {
      const Vector3d g = P * rho[a];
      Bt.block<3, 1>(0, 3 + a) = r_eta.cross(g);
      Bt.block<3, 1>(3, 3 + a) = -r_xi.cross(g);
      Bt.block<3, 1>(6 + 3 * a, 3 + a) = st.nhat;
    }
    Eigen::Matrix<double, 6, 6> C6 = Eigen::Matrix<double, 6, 6>::Zero();
    C6.topLeftCorner<3, 3>() = gp.Cm;
    C6.bottomRightCorner<3, 3>() = gp.Cb;
    Eigen::Matrix<double, 15, 15> X;
    X.noalias() = Bt * C6 * Bt.transpose();  // material part (S11)

    // Geometric part (S12)–(S14). W̄ = Σ_a M_a ∂(P ρ_a)/∂n, symmetric.
    const double nr = st.nhat.dot(rho_bar);
    const Matrix3d W = -(rho_bar * st.nhat.transpose() + st.nhat * rho_bar.transpose() +
                         nr * (Matrix3d::Identity() - 3.0 * st.nhat * st.nhat.transpose())) /
                       (st.n_norm * st.n_norm);
    const Matrix3d sx = skew(r_xi), se = skew(r_eta), sg = skew(g_bar);
    const Matrix3d I = Matrix3d::Identity();
    X.block<3, 3>(0, 0) += N(0) * I - se * W * se;
    X.block<3, 3>(3, 3) += N(1) * I - sx * W * sx;
    X.block<3, 3>(0, 3) += N(2) * I - sg + se * W * sx;
    X.block<3, 3>(3, 0) += N(2) * I + sg + sx * W * se;
    const Matrix3d Y_eta = P * sx;   // ∂n̂/∂e_k = P A_k, A_k = s_η[k][r_ξ]× − s_ξ[k][r_η]×
    const Matrix3d Y_xi = -P * se;
    for (int a = 0; a < 3; ++a) {
      X.block<3, 3>(6 + 3 * a, 3) += M(a) * Y_eta;
      X.block<3, 3>(6 + 3 * a, 0) += M(a) * Y_xi;
      X.block<3, 3>(3, 6 + 3 * a) += M(a) * Y_eta.transpose();
      X.block<3, 3>(0, 6 + 3 * a) += M(a) * Y_xi.transpose();
    }

    // Scatter: K^(il) += c X^(il) cᵀ, as one stacked product (72×5)·(5×12) for all six pairs.
    for (size_t pair = 0; pair < kComponentPairs.size(); ++pair) {
      const int ci = kComponentPairs[pair][0], cl = kComponentPairs[pair][1];
      Eigen::Matrix<double, 5, 5> x5;
      for (int p = 0; p < 5; ++p)
        for (int q = 0; q < 5; ++q) x5(p, q) = X(3 * p + ci, 3 * q + cl);
      w_stack.middleRows<12>(12 * static_cast<int>(pair)).noalias() = c * x5;
    }
    k_stack.noalias() += w_stack * c.transpose();
  }

  for (size_t pair = 0; pair < kComponentPairs.size(); ++pair) {
    const int ci = kComponentPairs[pair][0], cl = kComponentPairs[pair][1];
    for (int j = 0; j < 12; ++j) {
      for (int k = 0; k < 12; ++k) {
        const double v = k_stack(12 * static_cast<int>(pair) + j, k);
        stiffness(3 * j + ci, 3 * k + cl) = v;
        stiffness(3 * k + cl, 3 * j + ci) = v;
      }
    }
  }
}

ShellResultants shell_resultants(const ShellElementReference& ref, const ElementVector& e, int g) {
  const ShellGaussPoint& gp = ref.gp.at(static_cast<size_t>(g));
  const auto st = shell_point_state<double>(gp, e);
  ShellResultants r;
  r.strain = gp.T * st.E;
  r.curvature = gp.T * st.K;
  const double c = ref.thickness;
  r.N = c * ref.plane_stress * r.strain;
  r.M = (c * c * c / 12.0) * ref.plane_stress * r.curvature;
  return r;
}

template double shell_energy<double>(const ShellElementReference&, const Eigen::Matrix<double, 36, 1>&);
template void shell_force<double>(const ShellElementReference&, const Eigen::Matrix<double, 36, 1>&,
                                  Eigen::Matrix<double, 36, 1>&);

}  // namespace spinflate::shell
