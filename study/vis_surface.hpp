// The smooth viewing surface written beside the results: each shell element sampled on a
// (k+1)×(k+1) grid (r = S e), followed by the faces of every rigid body (r = C(c) e).
#pragma once

#include <Eigen/Core>

#include "core/model/shell_model.hpp"
#include "core/model/system_model.hpp"
#include "core/output/results.hpp"

namespace spinflate::study {

int vis_point_count(const model::ShellModel& tube, int k);
int vis_point_count(const model::SystemModel& system, int k);

/// Positions (of q) or displacements (of a mode shape) at the viewing points, 3 per point.
Eigen::VectorXd vis_field(const model::ShellModel& tube, int k, const Eigen::VectorXd& q);
Eigen::VectorXd vis_field(const model::SystemModel& system, int k, const Eigen::VectorXd& q);

/// Mesh and viewing surface for the writers.
output::MeshData mesh_data(const model::ShellModel& tube, int k);
output::MeshData mesh_data(const model::SystemModel& system, int k);

}  // namespace spinflate::study
