// Rigid body in natural coordinates (NCF): 12 coordinates e = [r_i; r_j; u; v].
//
// Sources: seed Eqs. (12)–(16), after García de Jalón & Bayo, "Kinematic and Dynamic Simulation
// of Multibody Systems" (1994), ch. 3, and García de Jalón, Multibody Syst. Dyn. 18:15–33 (2007);
// the corrected formulation is docs/theory/ncf_bodies_and_constraints.md (equations (N1)–(N9) below are numbered here).
//
// Layout: four 3-vectors in the order [r_i, r_j, u, v], so every 12×12 matrix that treats the
// three Cartesian components alike is m̂ ⊗ I3 with a 4×4 scalar m̂ (as for the ANCF shell).
//
//        v
//        ^   u
//        |  /
//        | /
//   r_i  o-----------o r_j        d = r_j − r_i
//
// Reference placement and body frame: the body frame *is* the reference placement. A body-fixed
// point is named by its reference global position p̄; its constant coefficients are
//   c = X⁻¹(p̄ − r̄_i),  X = [r̄_j − r̄_i, ū, v̄]   (non-singular; need not be orthogonal)   (N1)
// and its current position is
//   r = r_i + c1 d + c2 u + c3 v = C(c) e,  C(c) = [(1−c1)I, c1 I, c2 I, c3 I]   (seed 13)  (N2)
//
// Mass matrix (constant), docs/theory/ncf_bodies_and_constraints.md §2.1: M = M̂ ⊗ I3, M̂ = ∫ c̃ c̃ᵀ dm, c̃ = [1−c1, c1, c2, c3]ᵀ.
// With J̄ = ∫(p̄−r̄_i)(p̄−r̄_i)ᵀ dm, a = m X⁻¹(p̄_G − r̄_i), Z = X⁻¹ J̄ X⁻ᵀ:
//   M̂ = [[m − 2a1 + Z11, a1 − Z11, a2 − Z12, a3 − Z13], [·, Z11, Z12, Z13], [·, ·, Z22, Z23],
//        [·, ·, ·, Z33]]                                                                     (N3)
// and, from the central inertia tensor I = ∫(|ρ|²𝟙 − ρρᵀ)dm (ρ = p̄ − p̄_G),
//   J̄ = ½ tr(I) 𝟙 − I + m (p̄_G − r̄_i)(p̄_G − r̄_i)ᵀ.                                         (N4)
// For r_i at the centroid and X = diag(L, 1, 1) this is the seed's Eq. (15) with the corrected
// Eq. (16): J = ½[[−1,1,1],[1,−1,1],[1,1,−1]] [I_ξ, I_η, I_ζ]ᵀ (docs/theory/corrections_to_seed.md §2.6).
//
// Rigidity constraints (six, quadratic), docs/theory/ncf_bodies_and_constraints.md §3, against the reference values so that
// non-unit, non-orthogonal reference vectors are allowed:
//   Φ = [d·d − d̄·d̄, u·u − ū·ū, v·v − v̄·v̄, d·u − d̄·ū, d·v − d̄·v̄, u·v − ū·v̄]           (N5)
// Their Hessians are constant: Σ λ_k ∇²Φ_k = Ĥ(λ) ⊗ I3 with (order r_i, r_j, u, v)
//   Ĥ = [[2λ1, −2λ1, −λ4, −λ5], [·, 2λ1, λ4, λ5], [·, ·, 2λ2, λ6], [·, ·, ·, 2λ3]].          (N6)
//
// Loads, docs/theory/ncf_bodies_and_constraints.md §5. A force f at body point c: Q = C(c)ᵀ f.                                (N7)
// A torque τ (global components) is applied as forces on the basis vectors b1 = d, b2 = u,
// b3 = v. With the dual basis b^k (b^k·b_l = δ_kl, i.e. the columns of B⁻ᵀ, B = [d, u, v]) every
// rigid virtual rotation δb_k = δθ × b_k satisfies δθ = ½ Σ_k b^k × δb_k, hence
//   τ·δθ = Σ_k f_k·δb_k,  f_k = ½ τ × b^k,  Q = [−f1; f1; f2; f3].                          (N8)
// Q does no work in translations and gives Qᵀė = τ·ω for every rigid motion; its components
// normal to the rigidity manifold are taken up by the multipliers. Q depends on e through B⁻ᵀ:
//   ∂f_k/∂b_l = −½ [τ]× b^l (b^k)ᵀ.                                                           (N9)
#pragma once

#include <Eigen/Core>

namespace spinflate::body {

constexpr int kNcfVectors = 4;    // 3-vectors in e: r_i, r_j, u, v
constexpr int kNcfCoords = 12;
constexpr int kRigidityConstraints = 6;

using NcfVector = Eigen::Matrix<double, kNcfCoords, 1>;
using NcfMatrix = Eigen::Matrix<double, kNcfCoords, kNcfCoords>;
using NcfScalarMatrix = Eigen::Matrix<double, kNcfVectors, kNcfVectors>;
using NcfPointMap = Eigen::Matrix<double, 3, kNcfCoords>;
using RigidityVector = Eigen::Matrix<double, kRigidityConstraints, 1>;
using RigidityJacobian = Eigen::Matrix<double, kRigidityConstraints, kNcfCoords>;

/// Reference placement of the NCF body (global frame). (r_j − r_i), u, v must be linearly
/// independent; they need not be orthogonal or of unit length. It also serves as the body frame:
/// body-fixed points are named by their reference global positions (N1).
struct NcfBodyFrame {
  Eigen::Vector3d ri = Eigen::Vector3d::Zero();
  Eigen::Vector3d rj = Eigen::Vector3d::UnitX();
  Eigen::Vector3d u = Eigen::Vector3d::UnitY();
  Eigen::Vector3d v = Eigen::Vector3d::UnitZ();
};

/// Mass properties in the reference placement (global frame), SI units.
struct RigidInertia {
  double mass = 0.0;                                                  ///< m (kg)
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();                 ///< p̄_G (m)
  Eigen::Matrix3d inertia_about_centroid = Eigen::Matrix3d::Zero();  ///< I = ∫(|ρ|²𝟙 − ρρᵀ)dm (kg·m²)
};

/// X = [r̄_j − r̄_i, ū, v̄] (3×3). Throws std::invalid_argument when X is (numerically) singular:
/// |det X| ≤ 1e-12 ‖d̄‖‖ū‖‖v̄‖.
Eigen::Matrix3d frame_basis(const NcfBodyFrame& ref);

/// The reference coordinates ē = [r̄_i; r̄_j; ū; v̄].
NcfVector reference_coordinates(const NcfBodyFrame& ref);

/// M̂ (4×4, kg) with M = M̂ ⊗ I3, Eqs. (N3)–(N4). Throws std::invalid_argument for a singular
/// frame or a negative mass.
NcfScalarMatrix ncf_mass_scalar(const NcfBodyFrame& ref, const RigidInertia& inertia);

/// M = M̂ ⊗ I3 (12×12) in the layout of e.
NcfMatrix ncf_mass_matrix(const NcfScalarMatrix& mass_scalar);

/// c = X⁻¹(p̄ − r̄_i) of the body-fixed point with reference position `point`, Eq. (N1).
Eigen::Vector3d body_point_coefficients(const NcfBodyFrame& ref, const Eigen::Vector3d& point);

/// C(c) = [(1−c1)I, c1 I, c2 I, c3 I] (3×12): r = C e, ṙ = C ė, Eq. (N2).
NcfPointMap body_point_map(const Eigen::Vector3d& c);

/// r = C(c) e, without forming C.
Eigen::Vector3d body_point_position(const Eigen::Vector3d& c, const NcfVector& e);

/// Rigidity residual Φ(e) (6), Eq. (N5): zero for every rigid placement of the reference.
RigidityVector rigidity_residual(const NcfBodyFrame& ref, const NcfVector& e);

/// Φ_e (6×12); row k is ∇Φ_k. Independent of the reference values.
RigidityJacobian rigidity_jacobian(const NcfVector& e);

/// Ĥ(λ) (4×4) with Σ_k λ_k ∇²Φ_k = Ĥ(λ) ⊗ I3, Eq. (N6).
NcfScalarMatrix rigidity_hessian_weighted_scalar(const RigidityVector& lambda);

/// Σ_k λ_k ∇²Φ_k (12×12, constant), Eq. (N6).
NcfMatrix rigidity_hessian_weighted(const RigidityVector& lambda);

/// Generalized force Q = C(c)ᵀ f (12) of a force f (N, global) at body point c, Eq. (N7).
NcfVector point_force_generalized(const Eigen::Vector3d& c, const Eigen::Vector3d& f);

/// Generalized force (12) of a torque τ (N·m, global components) at the current e, Eq. (N8).
/// Throws std::invalid_argument when [d, u, v] is singular.
NcfVector torque_generalized(const NcfVector& e, const Eigen::Vector3d& torque);

/// ∂Q/∂e (12×12) of torque_generalized for a constant global τ, Eq. (N9). The load stiffness
/// is its negative.
NcfMatrix torque_generalized_jacobian(const NcfVector& e, const Eigen::Vector3d& torque);

/// ė of the rigid motion with velocity `point_velocity` of body point c_p and angular velocity
/// ω (global) at the configuration e: ṙ_i = v_p + ω×(r_i − r_p), ṙ_j = v_p + ω×(r_j − r_p),
/// u̇ = ω×u, v̇ = ω×v, with r_p = C(c_p) e.
NcfVector rigid_motion_velocity(const NcfVector& e, const Eigen::Vector3d& c_p,
                                const Eigen::Vector3d& point_velocity, const Eigen::Vector3d& omega);

/// T = ½ ėᵀ (M̂ ⊗ I3) ė (J), without forming the 12×12 matrix.
double ncf_kinetic_energy(const NcfScalarMatrix& mass_scalar, const NcfVector& edot);

/// Rotation R with [d, u, v] = R X, i.e. the orthogonal polar factor of B X⁻¹ (B = [d, u, v]).
/// When Φ(e) = 0, B X⁻¹ is itself a proper rotation and R equals it to round-off; otherwise R is
/// the nearest rotation (Frobenius norm). Throws std::invalid_argument when X is singular.
Eigen::Matrix3d rotation_from_ncf(const NcfBodyFrame& ref, const NcfVector& e);

}  // namespace spinflate::body
