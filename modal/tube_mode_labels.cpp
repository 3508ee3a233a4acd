#include "modal/tube_mode_labels.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace spinflate::modal {

Eigen::MatrixXd ring_harmonic_energy(const mesh::ShellMesh& m, const Eigen::VectorXd& shape) {
  if (!m.closed) throw std::invalid_argument("ring_harmonic_energy: an open section has no ring harmonics");
  const int nc = m.circumferential;
  const int nmax = nc / 2;
  // energy[n][c]: c = 0 axial, 1 radial, 2 tangential.
  Eigen::MatrixXd energy = Eigen::MatrixXd::Zero(nmax + 1, 3);
  const double pi = std::acos(-1.0);
  for (int i = 0; i <= m.axial; ++i) {
    // Each ring counts for its axial share on a graded mesh (1 on a uniform one: the ends, too,
    // count as a full row there, as they always have).
    const double below = m.row_length(std::max(i - 1, 0)), above = m.row_length(std::min(i, m.axial - 1));
    const double ring_weight = 0.5 * (below + above) * m.axial / m.length;
    Eigen::MatrixXd u(nc, 3);
    for (int j = 0; j < nc; ++j) {
      const int node = m.node(i, j);
      const Eigen::Vector3d p0 = m.node_coords[static_cast<size_t>(node)].head<3>();
      Eigen::Vector3d er = p0 - m.origin;
      er -= er.dot(m.axis) * m.axis;
      er.normalize();
      const Eigen::Vector3d et = m.axis.cross(er);
      const Eigen::Vector3d d = shape.segment<3>(9 * node);
      u(j, 0) = d.dot(m.axis);
      u(j, 1) = d.dot(er);
      u(j, 2) = d.dot(et);
    }
    for (int n = 0; n <= nmax; ++n) {
      for (int c = 0; c < 3; ++c) {
        double re = 0.0, im = 0.0;
        for (int j = 0; j < nc; ++j) {
          const double th = 2.0 * pi * n * j / nc;
          re += u(j, c) * std::cos(th);
          im += u(j, c) * std::sin(th);
        }
        energy(n, c) += ring_weight * (re * re + im * im);
      }
    }
  }
  return energy;
}

TubeModeLabel label_tube_mode(const mesh::ShellMesh& m, const Eigen::VectorXd& shape) {
  // An open section (a panel) has no ring harmonics to name its modes by: all are `shell`.
  if (!m.closed) return {"shell", 0, 1.0};
  const int nmax = m.circumferential / 2;
  const Eigen::MatrixXd energy = ring_harmonic_energy(m, shape);
  std::map<std::string, double> by_label;
  by_label["axial"] = energy(0, 0);
  by_label["breathing"] = energy(0, 1);
  by_label["torsion"] = energy(0, 2);
  if (nmax >= 1) by_label["bending"] = energy.row(1).sum();
  for (int n = 2; n <= nmax; ++n) by_label["shell_n" + std::to_string(n)] = energy.row(n).sum();
  const double total = energy.sum();
  TubeModeLabel out;
  double best = -1.0;
  for (const auto& [name, e] : by_label) {
    if (e > best) {
      best = e;
      out.label = name;
    }
  }
  out.fraction = total > 0.0 ? best / total : 0.0;
  if (out.label == "bending") out.wave_number = 1;
  else if (out.label.rfind("shell_n", 0) == 0) out.wave_number = std::stoi(out.label.substr(7));
  return out;
}

}  // namespace spinflate::modal
