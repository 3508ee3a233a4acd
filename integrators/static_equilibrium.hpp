// Relative equilibrium in the frame spinning about Z at Ω, inflated to P (seed Eq. 26, THEORY §3.2):
//   R(q, λ) = F(q) − Q(q; P) − Ω² Pc q + Φ_qᵀ λ = 0,   Φ(q) = 0,
// solved by Newton on the scaled KKT system (THEORY §3.4)
//   [K_T  sΦ_qᵀ; sΦ_q  0] [Δq; Δλ̂] = −[R; sΦ],   λ = s λ̂,   K_T = F_q − Q_q − Ω² Pc + Σ λ_k ∇²Φ_k,
// with continuation along the straight path in (Ω², P) from a start state (the reference, or a
// converged neighbour: warm start) to the target, with adaptive steps. KLU factors the KKT matrix;
// its symbolic analysis is done once and reused while the pattern stays. If the structure may turn freely about Z
// (Φ_q t = 0 for the rigid rotation t = E q), the equilibrium is only defined up to that rotation:
// one gauge row tᵀM Δq = 0 pins it. A tangent that cannot be factored is reported as a singular
// (limit or bifurcation) point, not passed over.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/model/system_model.hpp"

namespace spinflate::integrators {

struct StaticOptions {
  double spin = 0.0;             ///< Ω (rad/s) of the rotating frame
  double pressure = 0.0;         ///< P (Pa)
  /// Warm start: a converged state at (start_spin, start_pressure). Empty: the unloaded reference.
  Eigen::VectorXd start_q, start_lambda;
  double start_spin = 0.0, start_pressure = 0.0;
  int initial_steps = 4;         ///< continuation steps in Ω² to start with
  int max_halvings = 10;         ///< step halvings before giving up
  int max_iterations = 25;       ///< Newton iterations per step
  double tolerance = 1e-10;      ///< on ‖[R; sΦ]‖ relative to the force scale
};

struct StaticResult {
  Eigen::VectorXd q, lambda;
  bool converged = false;
  int steps = 0;                 ///< continuation steps taken
  int newton_iterations = 0;     ///< in total
  double residual = 0.0;         ///< final relative residual
  double reached_spin = 0.0;     ///< Ω of the last converged step
  double reached_pressure = 0.0; ///< P of the last converged step
  bool gauge = false;            ///< a gauge row fixed the free rotation about Z
  bool singular = false;         ///< stopped because the KKT matrix became singular (limit/bifurcation)
  double rcond = 0.0;            ///< KLU's reciprocal condition estimate of the last KKT factorization
  std::string message;           ///< why it stopped, when not converged
};

StaticResult static_equilibrium(const model::SystemModel& system, const StaticOptions& options);

}  // namespace spinflate::integrators
