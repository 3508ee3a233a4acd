// What a transient run observes in a state, besides the state itself: the main satellite's spin
// and the wrinkle indicator of the tube's cross-sections (docs/theory/wrinkling_criteria.md §1.3).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/model/system_model.hpp"

namespace spinflate::model {

/// ω_z of a body relative to the frame of q, from its u vector (perpendicular to Z for the seed's
/// hub): d/dt atan2(u_y, u_x) = (u_x u̇_y − u_y u̇_x)/(u_x² + u_y²).
double body_spin_rate(const model::BodyModel& body, const Eigen::VectorXd& q, const Eigen::VectorXd& v);
/// Its time derivative from q, v and v̇ (rad/s²).
double body_spin_acceleration(const model::BodyModel& body, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                              const Eigen::VectorXd& a);

/// Wrinkle indicator of a state (docs/theory/wrinkling_criteria.md §1.3): the largest n ≥ 2 Fourier amplitude of a
/// ring's radius about its centroid, over the rings, divided by the ring radius and by `threshold`
/// (≥ 1: wrinkled / ovalized beyond the threshold). 0 without a tube (rigid bodies alone).
double wrinkle_indicator(const model::SystemModel& system, const Eigen::VectorXd& q, double threshold);

/// Centroids (m) of the tube's rings i = 0 … axial: the mean of each ring's node positions in q.
std::vector<Eigen::Vector3d> ring_centroids(const mesh::ShellMesh& mesh, const Eigen::VectorXd& q);

/// How far the tube's axis has moved sideways: the largest distance (m) of a ring centroid from
/// the reference axis line (origin + s·axis), in the frame q is written in. A bowed imperfection
/// starts at its amplitude; a column buckling or a shaft whirling grows it. 0 without a tube.
double axis_deflection(const model::SystemModel& system, const Eigen::VectorXd& q);

/// The tip ring's centroid (the ring at the tube's far end) less its projection on the reference
/// axis line: how far, and which way, the tube's free end has moved sideways (m, in the frame of q).
Eigen::Vector3d tip_lateral_displacement(const model::SystemModel& system, const Eigen::VectorXd& q);

/// E q: every 3-vector of q turned by +90° about Z with its z part dropped (E = skew(e_z)). A
/// frame turning at Ω sees the inertial velocity v + Ω E q (docs/theory/rotating_frame_and_linearization.md §1.1).
Eigen::VectorXd spin_direction(const Eigen::VectorXd& q);

}  // namespace spinflate::model
