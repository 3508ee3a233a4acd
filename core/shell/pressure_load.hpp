// Follower pressure on the reduced ANCF shell and on a flat rigid end cap (docs/theory/follower_pressure_and_caps.md).
//
// Shell element (seed Eq. 18, corrected). With N = r_ξ × r_η (unnormalized: ‖N‖ dξdη is the
// current area element) and r = Σ_j S_j e_j (e as twelve 3-vectors, shape_functions.hpp):
//   Q_j = P ∫∫ S_j N dξdη                                                                  (P1)
// Positive P pushes along N, i.e. outward for the tube mesh (mesh_tube orients r_x × r_y out).
// Since δN = δr_ξ × r_η + r_ξ × δr_η = −[r_η]× δr_ξ + [r_ξ]× δr_η,
//   ∂Q_j/∂e_k = P ∫∫ S_j (S_η,k [r_ξ]× − S_ξ,k [r_η]×) dξdη,   K_p = −∂Q/∂e  (36×36)          (P2)
// K_p is not symmetric for an open patch; its skew part is a boundary integral.
//
// Enclosed volume (divergence theorem; exact for a closed, watertight union of patches):
//   V_e = ⅓ ∫∫ r·N dξdη                                                                     (P3)
//   ∂V_e/∂e_k = ⅓ ∫∫ [S_k N + S_ξ,k (r_η × r) + S_η,k (r × r_ξ)] dξdη                        (P4)
// Integrating (P4) by parts gives ∫∫ S_k N plus a boundary term ⅓∮(…); on a closed surface the
// boundary terms cancel, so Q_total = P ∂V_total/∂q and K_total = −P ∂²V/∂q² is symmetric.
//
// Polynomial degrees per direction: r ≤ 3, N ≤ 5, S·N ≤ 8, r·N ≤ 8, S S_η r_ξ ≤ 8. A rule with
// n ≥ 5 points per direction is therefore exact for (P1)–(P4); kDefaultPressureQuadrature = 5.
//
// Rigid end cap (an NCF body face, docs/theory/follower_pressure_and_caps.md §2): a flat face of area A_c, centroid c̄ and
// reference outward unit normal n̄. With d = r_j − r_i and the body frame X = [d̄, ū, v̄],
// n̄ = α1 d̄ + α2 ū + α3 v̄ (α = X⁻¹ n̄), and the current normal is the same combination
//   n(e) = α1 d + α2 u + α3 v = G e,  G = [−α1 I, α1 I, α2 I, α3 I]  (3×12, constant)          (P5)
// which is exact (a rotation of n̄) for every rigid placement e. Then
//   Q_cap = P A_c C(c)ᵀ n(e),  K_cap = −∂Q_cap/∂e = −P A_c C(c)ᵀ G  (constant)                 (P6)
//   V_cap = ⅓ A_c (C(c) e)·(G e),  ∂V_cap/∂e = ⅓ A_c (CᵀG + GᵀC) e                            (P7)
// (V_cap is the cone from the global origin over the face; r·n is constant on a flat face.)
// Off the rigidity manifold n(e) is not the area vector of the deformed face, so the closed-
// surface identities (Q = P∇V, symmetric K) hold on the tangent space of the constrained
// system (caps rigid, tube end rings attached to them), not in the unconstrained coordinates.
#pragma once

#include <Eigen/Core>
#include <array>

#include "core/body/ncf_body.hpp"
#include "core/shell/ancf_reduced_shell.hpp"
#include "core/shell/shape_functions.hpp"

namespace spinflate::shell {

constexpr int kDefaultPressureQuadrature = 5;

/// Shape functions S, S_ξ, S_η (columns) at one point.
using PressureShape = Eigen::Matrix<double, 12, 3>;

/// Reference data of the pressure kernels: depends only on a, b and the rule (no allocation;
/// the table is a fixed-size array of up to 8×8 points).
struct PressureReference {
  static constexpr int kMaxPoints = 64;
  double a = 0.0, b = 0.0;
  int quadrature = 0;  ///< Gauss points per direction
  int n_points = 0;    ///< quadrature²
  std::array<PressureShape, kMaxPoints> s{};
  std::array<double, kMaxPoints> w{};  ///< tensor-product weights on [0,1]² (sum to 1)
};

/// Builds the table for an a × b element with an n × n Gauss rule, 1 ≤ n ≤ 8 (n ≥ 5 is exact).
/// Throws std::invalid_argument for a, b ≤ 0 or n out of range.
PressureReference make_pressure_reference(double a, double b, int quadrature = kDefaultPressureQuadrature);

/// Q (36) of Eq. (P1) for pressure P (Pa) at the current element coordinates e.
void pressure_load(const PressureReference& ref, const ElementVector& e, double pressure, ElementVector& load);

/// Q (P1) and the load stiffness K_p = −∂Q/∂e (P2), written into caller storage.
void pressure_load_stiffness(const PressureReference& ref, const ElementVector& e, double pressure,
                             ElementVector& load, ElementMatrix& stiffness);

/// Element contribution V_e (P3) to the enclosed volume (m³), measured as a cone from the origin.
double enclosed_volume(const PressureReference& ref, const ElementVector& e);

/// V_e (P3) and its gradient ∂V_e/∂e (P4).
double enclosed_volume_gradient(const PressureReference& ref, const ElementVector& e, ElementVector& gradient);

/// Flat pressurized face of an NCF body (rigid end cap), Eqs. (P5)–(P7).
struct PressureCap {
  double area = 0.0;                                       ///< A_c (m²)
  Eigen::Vector3d centroid_coefficients = Eigen::Vector3d::Zero();  ///< c of the face centroid (N1)
  Eigen::Vector3d normal_coefficients = Eigen::Vector3d::Zero();    ///< α: n = α1 d + α2 u + α3 v
};

/// Builds the cap from the body's reference frame, the face area, the reference centroid and
/// the reference outward normal (normalized here). Throws std::invalid_argument for a singular
/// frame, area ≤ 0 or a zero normal.
PressureCap make_pressure_cap(const body::NcfBodyFrame& ref, double area, const Eigen::Vector3d& centroid,
                              const Eigen::Vector3d& outward_normal);

/// G (3×12) of Eq. (P5): n(e) = G e.
body::NcfPointMap cap_normal_map(const PressureCap& cap);

/// Current outward normal n(e) (P5); unit length on the rigidity manifold.
Eigen::Vector3d cap_normal(const PressureCap& cap, const body::NcfVector& e);

/// Q_cap (12) of Eq. (P6).
void cap_pressure_load(const PressureCap& cap, const body::NcfVector& e, double pressure, body::NcfVector& load);

/// Q_cap and K_cap = −∂Q_cap/∂e (P6).
void cap_pressure_load_stiffness(const PressureCap& cap, const body::NcfVector& e, double pressure,
                                 body::NcfVector& load, body::NcfMatrix& stiffness);

/// V_cap (P7), the cone from the origin over the face (m³).
double cap_enclosed_volume(const PressureCap& cap, const body::NcfVector& e);

/// V_cap and ∂V_cap/∂e (P7).
double cap_enclosed_volume_gradient(const PressureCap& cap, const body::NcfVector& e, body::NcfVector& gradient);

}  // namespace spinflate::shell
