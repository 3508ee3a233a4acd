// Point kinematics of the reduced ANCF shell, templated on the scalar so that the force can be
// checked against automatic differentiation of the energy (tests/core/test_shell_derivatives).
// Included by ancf_reduced_shell.hpp users that instantiate shell_energy / shell_force with a
// scalar other than double.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "core/shell/ancf_reduced_shell.hpp"

namespace spinflate::shell {

template <class Scalar>
struct ShellPointState {
  using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
  Eigen::Matrix<Scalar, 3, 5> d;  ///< r_ξ, r_η, r_ξξ, r_ηη, r_ξη
  Vec3 n;                         ///< r_ξ × r_η
  Scalar n_norm;                  ///< ‖n‖
  Vec3 nhat;                      ///< unit normal
  Vec3 E;                         ///< membrane strains (S1), Voigt [ξξ, ηη, 2ξη]
  Vec3 K;                         ///< bending strains (S2), Voigt [ξξ, ηη, 2ξη]
};

/// Evaluates (S1)–(S2) at quadrature point gp for element coordinates e.
template <class Scalar>
ShellPointState<Scalar> shell_point_state(const ShellGaussPoint& gp,
                                          const Eigen::Matrix<Scalar, 36, 1>& e) {
  using std::sqrt;
  ShellPointState<Scalar> st;
  const Eigen::Map<const Eigen::Matrix<Scalar, 3, 12>> emat(e.data());
  st.d.noalias() = emat * gp.s.template rightCols<5>().template cast<Scalar>();
  const auto r_xi = st.d.col(0);
  const auto r_eta = st.d.col(1);
  st.n = r_xi.cross(r_eta);
  st.n_norm = sqrt(st.n.squaredNorm());
  st.nhat = st.n / st.n_norm;
  st.E(0) = Scalar(0.5) * (r_xi.squaredNorm() - gp.metric0(0));
  st.E(1) = Scalar(0.5) * (r_eta.squaredNorm() - gp.metric0(1));
  st.E(2) = r_xi.dot(r_eta) - gp.metric0(2);
  st.K(0) = st.d.col(2).dot(st.nhat) - gp.curv0(0);
  st.K(1) = st.d.col(3).dot(st.nhat) - gp.curv0(1);
  st.K(2) = Scalar(2) * (st.d.col(4).dot(st.nhat) - gp.curv0(2));
  return st;
}

template <class Scalar>
Scalar shell_energy(const ShellElementReference& ref, const Eigen::Matrix<Scalar, 36, 1>& e) {
  Scalar u(0);
  for (const auto& gp : ref.gp) {
    const auto st = shell_point_state(gp, e);
    u += Scalar(0.5) * st.E.dot(gp.Cm.template cast<Scalar>() * st.E) +
         Scalar(0.5) * st.K.dot(gp.Cb.template cast<Scalar>() * st.K);
  }
  return u;
}

// Force (S8): with N = Cm E, M = Cb K, ρ̄ = M1 r_ξξ + M2 r_ηη + 2 M3 r_ξη and
// ḡ = (I − n̂n̂ᵀ) ρ̄ / ‖n‖, the force on 3-vector j of e is
//   f_j = s_ξ[j] (N1 r_ξ + N3 r_η + r_η × ḡ) + s_η[j] (N2 r_η + N3 r_ξ − r_ξ × ḡ) + m_j n̂,
// m_j = M1 s_ξξ[j] + M2 s_ηη[j] + 2 M3 s_ξη[j].
template <class Scalar>
void shell_force(const ShellElementReference& ref, const Eigen::Matrix<Scalar, 36, 1>& e,
                 Eigen::Matrix<Scalar, 36, 1>& force) {
  using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
  force.setZero();
  Eigen::Map<Eigen::Matrix<Scalar, 3, 12>> fmat(force.data());
  for (const auto& gp : ref.gp) {
    const auto st = shell_point_state(gp, e);
    const Vec3 N = gp.Cm.template cast<Scalar>() * st.E;
    const Vec3 M = gp.Cb.template cast<Scalar>() * st.K;
    const Vec3 rho = M(0) * st.d.col(2) + M(1) * st.d.col(3) + Scalar(2) * M(2) * st.d.col(4);
    const Vec3 g = (rho - st.nhat * st.nhat.dot(rho)) / st.n_norm;
    const Vec3 v_xi = N(0) * st.d.col(0) + N(2) * st.d.col(1) + st.d.col(1).cross(g);
    const Vec3 v_eta = N(1) * st.d.col(1) + N(2) * st.d.col(0) - st.d.col(0).cross(g);
    const Eigen::Matrix<Scalar, 12, 1> m =
        M(0) * gp.s.col(kSxixi).template cast<Scalar>() + M(1) * gp.s.col(kSetaeta).template cast<Scalar>() +
        Scalar(2) * M(2) * gp.s.col(kSxieta).template cast<Scalar>();
    fmat.noalias() += v_xi * gp.s.col(kSxi).transpose().template cast<Scalar>();
    fmat.noalias() += v_eta * gp.s.col(kSeta).transpose().template cast<Scalar>();
    fmat.noalias() += st.nhat * m.transpose();
  }
}

}  // namespace spinflate::shell
