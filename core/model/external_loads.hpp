// The loads of a transient besides pressure (pressure_load.hpp) and the frame's fictitious forces
// (rotating_frame.hpp): thrusters on the bodies, uniform gravity, Rayleigh damping. Kernels here,
// assembled by the DAE (integrators/dae/multibody_dae.hpp).
//
// Thruster: a force of magnitude F(t) at a body point p = C(c) e along a body-fixed direction
//   d(e) = α1 (r_j − r_i) + α2 u + α3 v = D(α) e        (D(α) = [−α1 I, α1 I, α2 I, α3 I], 3×12)
// (unit in the reference, so it stays unit on the rigidity manifold), with the generalized force
//   Q_t = C(c)ᵀ F D(α) e,   −∂Q_t/∂e = −F C(c)ᵀ D(α)   (constant in e; a follower load, so unsymmetric).
//
// Gravity: a uniform field g acts on every position coordinate — each tube node's r (of its
// [r, r_x, r_y]) and each body's r_i, r_j (of [r_i, r_j, u, v]) — not on gradients and directions,
// so with e_g = T g (T the n×3 map of a unit uniform field) Q_g = M T g = ∫ρSᵀg dV for ANCF and
// NCF alike.
//
// Rayleigh damping: D = α_M M + β_K K_0, K_0 the tangent stiffness at the reference.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/body/ncf_body.hpp"
#include "core/model/system_model.hpp"

namespace spinflate::model {

/// A thruster: a force of magnitude F(t) (N) at a body point, along a direction fixed in the body.
struct Thruster {
  int body = 0;                              ///< index into SystemModel::bodies()
  Eigen::Vector3d point_coefficients;        ///< c of the point (ncf_body.hpp)
  Eigen::Vector3d direction_coefficients;    ///< α: d = α1 (r_j − r_i) + α2 u + α3 v, unit in the reference
  std::function<double(double t)> magnitude; ///< N
};

/// A load fixed in space on a body: a force at a body point and a torque, both with constant
/// inertial components (N, N·m), scaled by `scale(t)`. In a frame turning by θ about Z its
/// components on the frame's axes are turned by −θ (as gravity's). Q = Cᵀ f + Q_τ(e) (Eq. N7, N8);
/// only the torque's depends on e (Eq. N9).
struct SpaceLoad {
  int body = 0;                                                  ///< index into SystemModel::bodies()
  Eigen::Vector3d force = Eigen::Vector3d::Zero();               ///< N, inertial axes
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();              ///< N·m, inertial axes
  Eigen::Vector3d point_coefficients = Eigen::Vector3d::Zero();  ///< c of the force's point (ncf_body.hpp)
  std::function<double(double t)> scale;                         ///< dimensionless
};

/// Q of a space load on its body's coordinates e (12), at `scale`, seen in a frame turned by θ.
body::NcfVector space_load(const SpaceLoad& load, const body::NcfVector& e, double scale, double theta);
/// −∂Q/∂e of it (12×12; the torque's part, zero for a force alone).
body::NcfMatrix space_load_stiffness(const SpaceLoad& load, const body::NcfVector& e, double scale, double theta);

/// α of a body-fixed direction given by its reference components `direction` (global axes):
/// the solution of [r_j − r_i, u, v]_ref α = direction.
Eigen::Vector3d body_direction_coefficients(const body::NcfBodyFrame& reference, const Eigen::Vector3d& direction);

/// D(α) (3×12): the body direction α1 (r_j − r_i) + α2 u + α3 v as a map of e.
body::NcfPointMap body_direction_map(const Eigen::Vector3d& alpha);

/// Q_t of one thruster at magnitude `force` on its body's coordinates e (12).
body::NcfVector thruster_load(const Thruster& thruster, const body::NcfVector& e, double force);
/// −∂Q_t/∂e of one thruster at magnitude `force` (12×12, constant in e).
body::NcfMatrix thruster_load_stiffness(const Thruster& thruster, double force);

/// T (n×3): the coordinates of a unit uniform field along X, Y, Z.
Eigen::MatrixXd uniform_field_coordinates(const SystemModel& system);

/// g as seen in a frame turned by θ about Z (its components on the frame's axes).
Eigen::Vector3d field_in_rotated_frame(const Eigen::Vector3d& g, double theta);

/// D = α_M M + β_K K_0 (exact zeros pruned).
SparseMatrix rayleigh_damping(const SystemModel& system, double alpha_mass, double beta_stiffness);

}  // namespace spinflate::model
