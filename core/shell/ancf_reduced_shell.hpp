// ANCF gradient-deficient "reduced" thin-shell element: 4 nodes × [r, r_x, r_y] = 36 coordinates.
//
// Sources: seed §1.2, Eqs. (1)–(11), after Liu, Tian & Hu, Nonlinear Dyn. 70:1903–1918 (2012)
// (seed ref. [15]) and Dmitrochenko & Pogorelov, Multibody Syst. Dyn. 10:17–43 (2003) (ref. [29]);
// the corrections to the seed are docs/theory/corrections_to_seed.md §2.1–2.4, the derivation of force and tangent is in
// docs/theory/shell_element.md (equations (S1)–(S14) cited below).
//
// Node order and layout: see shape_functions.hpp. e = [e_1; e_2; e_3; e_4], e_k = [r_k; r_k,x; r_k,y].
//
// Kinematics (Kirchhoff–Love, no transverse shear, hence no shear locking):
//   membrane  E = [½(r_ξ·r_ξ − R_ξ·R_ξ), ½(r_η·r_η − R_η·R_η), r_ξ·r_η − R_ξ·R_η]     (S1)
//   bending   K = [r_ξξ·n̂ − R_ξξ·N̂, r_ηη·n̂ − R_ηη·N̂, 2(r_ξη·n̂ − R_ξη·N̂)]          (S2)
// with the *unit* normal n̂ = r_ξ×r_η/‖r_ξ×r_η‖ (the seed's Eq. 7 omits the normalization) and
// both mapped to a local orthonormal frame of the reference surface by the 3×3 matrix T of
// docs/theory/shell_element.md §5, computed at every quadrature point (the seed's constant "4H" is its special
// case for a flat rectangle on [−1, 1]²). Strains are measured against the element's own
// interpolated reference R = S e0, so the reference is exactly strain-free.
//
// Energy U = ½ Σ_g w_g dA_g [c εᵀE^ε ε + (c³/12) κᵀE^ε κ], ε = T E, κ = T K          (S3)
// F = ∂U/∂e (the elastic force of seed Eq. 9), K_T = ∂F/∂e (symmetric).
//
// Quadrature: an n×n Gauss rule, n a parameter (3…8; the kernel accepts 1…8). n = 4 integrates
// the linearized membrane energy of a flat element exactly; n = 3 under-integrates the membrane
// part, which relieves the membrane locking of the inextensional (ovalization) modes — on the
// seed's 60×6 tube the n = 2 ring mode drops from 23.2 Hz (n = 4) to 20.0 Hz (n = 3), toward the
// converged 18.3 Hz, with the bending modes unchanged to 5 digits and 40 % less work. n = 3 still
// has full rank (9 points × 6 strains ≥ 30 deformation modes; tests check the six zero modes of a
// free tube); n = 2 does not (spurious zero-energy modes) and scenarios reject it. The default is
// n = 3; docs/performance.md measures the trade. The mass matrix always uses max(n, 4), which is
// exact for flat elements.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/shell/shape_functions.hpp"

namespace spinflate::shell {

constexpr int kNodesPerElement = 4;
constexpr int kVectorsPerElement = 12;  // 3-vectors in e: r, r_x, r_y per node
constexpr int kCoordsPerElement = 36;

using ElementVector = Eigen::Matrix<double, kCoordsPerElement, 1>;
using ElementMatrix = Eigen::Matrix<double, kCoordsPerElement, kCoordsPerElement>;
using ElementScalarMatrix = Eigen::Matrix<double, kVectorsPerElement, kVectorsPerElement>;

/// Linear-elastic isotropic wall (plane stress), SI units.
struct ShellMaterial {
  double youngs_modulus = 0.0;  ///< E (Pa)
  double poisson_ratio = 0.0;   ///< ν, in (−1, 0.5)
  double density = 0.0;         ///< ρ (kg/m³)
  double thickness = 0.0;       ///< wall thickness c (m)
};

/// Plane-stress matrix E^ε of seed Eq. (5) (without thickness).
Eigen::Matrix3d plane_stress_matrix(const ShellMaterial& m);

/// Everything a quadrature point needs that depends only on the reference configuration.
struct ShellGaussPoint {
  ShapeSet s;                ///< shape functions and derivatives at (ξ_g, η_g)
  Eigen::Matrix3d T;         ///< covariant → local orthonormal Voigt map (docs/theory/shell_element.md §5)
  Eigen::Matrix3d Cm;        ///< c TᵀE^εT w dA: U_m = ½ EᵀCm E                    (S4)
  Eigen::Matrix3d Cb;        ///< (c³/12) TᵀE^εT w dA: U_b = ½ KᵀCb K              (S4)
  Eigen::Vector3d metric0;   ///< [R_ξ·R_ξ, R_η·R_η, R_ξ·R_η]
  Eigen::Vector3d curv0;     ///< [R_ξξ·N̂, R_ηη·N̂, R_ξη·N̂]
  double w_dA = 0.0;         ///< quadrature weight × reference area element ‖R_ξ×R_η‖
  double xi = 0.0, eta = 0.0;
};

/// Per-element reference data, built once (allocation happens here, never in the kernels).
struct ShellElementReference {
  double a = 0.0, b = 0.0;           ///< parameter lengths: x = aξ, y = bη (m)
  int quadrature = 0;                ///< Gauss points per direction for the stiffness
  Eigen::Matrix3d plane_stress;      ///< E^ε
  double thickness = 0.0;
  std::vector<ShellGaussPoint> gp;   ///< quadrature² points
  ElementScalarMatrix mass_scalar;   ///< m̂_e with M_e = m̂_e ⊗ I3 (seed Eq. 3)       (S5)
  double area = 0.0;                 ///< reference area (m²)
};

/// Builds the reference data from the reference nodal coordinates e0.
/// Throws std::invalid_argument for a degenerate reference (zero area element at a point).
ShellElementReference make_shell_reference(const ElementVector& e0, double a, double b,
                                           const ShellMaterial& material, int quadrature);

/// Elastic energy U(e) (J), seed Eq. (4) corrected (S3). Templated for automatic differentiation.
template <class Scalar>
Scalar shell_energy(const ShellElementReference& ref, const Eigen::Matrix<Scalar, 36, 1>& e);

/// Elastic force F = ∂U/∂e (N), seed Eq. (9)–(11) corrected (S8). Templated for AD checks.
template <class Scalar>
void shell_force(const ShellElementReference& ref, const Eigen::Matrix<Scalar, 36, 1>& e,
                 Eigen::Matrix<Scalar, 36, 1>& force);

/// Elastic force and its analytic tangent K_T = ∂F/∂e (S9)–(S14), written into caller storage.
void shell_force_stiffness(const ShellElementReference& ref, const ElementVector& e,
                           ElementVector& force, ElementMatrix& stiffness);

/// Membrane and bending resultants in the local orthonormal frame at quadrature point g:
/// N = c E^ε T E (N/m) and M = (c³/12) E^ε T K (N·m/m), Voigt order [11, 22, 12].
struct ShellResultants {
  Eigen::Vector3d strain;     ///< ε = T E (membrane strain, 2ε12 last)
  Eigen::Vector3d curvature;  ///< κ = T K (change of curvature, 2κ12 last, 1/m)
  Eigen::Vector3d N;
  Eigen::Vector3d M;
};
ShellResultants shell_resultants(const ShellElementReference& ref, const ElementVector& e, int g);

}  // namespace spinflate::shell
