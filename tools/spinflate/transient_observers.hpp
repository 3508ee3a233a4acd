// What a transient run observes in a state, besides the state itself: the main satellite's spin
// and the wrinkle indicator of the tube's cross-sections (THEORY §6, criterion 3), and the frame
// that follows the main satellite (co_rotating runs).
#pragma once

#include <Eigen/Core>

#include "core/model/system_model.hpp"

namespace spinflate::app {

/// ω_z of a body relative to the frame of q, from its u vector (perpendicular to Z for the seed's
/// hub): d/dt atan2(u_y, u_x) = (u_x u̇_y − u_y u̇_x)/(u_x² + u_y²).
double body_spin_rate(const model::BodyModel& body, const Eigen::VectorXd& q, const Eigen::VectorXd& v);
/// Its time derivative from q, v and v̇ (rad/s²).
double body_spin_acceleration(const model::BodyModel& body, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                              const Eigen::VectorXd& a);

/// Wrinkle indicator of a state (THEORY §6, criterion 3): the largest n ≥ 2 Fourier amplitude of a
/// ring's radius about its centroid, over the rings, divided by the ring radius and by `threshold`
/// (≥ 1: wrinkled / ovalized beyond the threshold).
double wrinkle_indicator(const model::SystemModel& system, const Eigen::VectorXd& q, double threshold);

/// E q: every 3-vector of q turned by +90° about Z with its z part dropped (E = skew(e_z)). A
/// frame turning at Ω sees the inertial velocity v + Ω E q (THEORY §3.1).
Eigen::VectorXd spin_direction(const Eigen::VectorXd& q);

/// The frame that follows the main satellite, re-based by the driver: its rate is linear in time
/// from the last re-base, Ω_f(t) = ω_k + α_k (t − t_k), so between re-bases it keeps up with a
/// steady spin-up (the Euler term α_k G q is in the equations, MultibodyDae).
struct CoRotatingFrame {
  double epoch = 0.0, rate0 = 0.0, acceleration = 0.0, angle0 = 0.0;
  double rate(double t) const { return rate0 + acceleration * (t - epoch); }
  double angle(double t) const { return angle0 + (rate0 + 0.5 * acceleration * (t - epoch)) * (t - epoch); }
};

}  // namespace spinflate::app
