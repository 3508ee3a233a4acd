#include "core/model/observables.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace spinflate::model {

namespace {
constexpr double kPi = 3.141592653589793;

// Centroid of ring i: the mean of its node positions in q.
Eigen::Vector3d ring_centroid(const mesh::ShellMesh& mesh, const Eigen::VectorXd& q, int i) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int j = 0; j < mesh.circumferential; ++j) c += q.segment<3>(9 * mesh.node(i, j));
  return c / mesh.circumferential;
}

// A point's offset from the reference axis line origin + s·axis, perpendicular to it.
Eigen::Vector3d off_axis(const mesh::ShellMesh& mesh, const Eigen::Vector3d& c) {
  const Eigen::Vector3d d = c - mesh.origin;
  return d - d.dot(mesh.axis) * mesh.axis;
}

}

double body_spin_rate(const model::BodyModel& b, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  const int o = b.offset + 6;  // u = coordinates 6..8 of the body
  const double ux = q(o), uy = q(o + 1), dux = v(o), duy = v(o + 1);
  const double r2 = ux * ux + uy * uy;
  return r2 > 1e-12 ? (ux * duy - uy * dux) / r2 : 0.0;
}

double body_spin_acceleration(const model::BodyModel& b, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                              const Eigen::VectorXd& a) {
  const int o = b.offset + 6;
  const double ux = q(o), uy = q(o + 1), dux = v(o), duy = v(o + 1), aux = a(o), auy = a(o + 1);
  const double r2 = ux * ux + uy * uy;
  if (r2 <= 1e-12) return 0.0;
  const double w = (ux * duy - uy * dux) / r2;
  return (ux * auy - uy * aux) / r2 - 2.0 * w * (ux * dux + uy * duy) / r2;
}

Eigen::VectorXd spin_direction(const Eigen::VectorXd& q) {
  Eigen::VectorXd e = Eigen::VectorXd::Zero(q.size());
  for (Eigen::Index i = 0; i + 2 < q.size(); i += 3) {
    e(i) = -q(i + 1);
    e(i + 1) = q(i);
  }
  return e;
}

std::vector<Eigen::Vector3d> ring_centroids(const mesh::ShellMesh& mesh, const Eigen::VectorXd& q) {
  std::vector<Eigen::Vector3d> centre;
  centre.reserve(static_cast<size_t>(mesh.axial + 1));
  for (int i = 0; i <= mesh.axial; ++i) centre.push_back(ring_centroid(mesh, q, i));
  return centre;
}

double axis_deflection(const model::SystemModel& sys, const Eigen::VectorXd& q) {
  if (!sys.has_tube()) return 0.0;  // rigid bodies alone: no axis to leave
  const auto& mesh = sys.tube().mesh();
  double worst = 0.0;
  for (const Eigen::Vector3d& c : ring_centroids(mesh, q)) worst = std::max(worst, off_axis(mesh, c).norm());
  return worst;
}

Eigen::Vector3d tip_lateral_displacement(const model::SystemModel& sys, const Eigen::VectorXd& q) {
  const auto& mesh = sys.tube().mesh();
  return off_axis(mesh, ring_centroid(mesh, q, mesh.axial));
}

double wrinkle_indicator(const model::SystemModel& sys, const Eigen::VectorXd& q, double threshold) {
  if (!sys.has_tube()) return 0.0;  // rigid bodies alone: no wall to wrinkle
  const auto& mesh = sys.tube().mesh();
  const int na = mesh.axial, nc = mesh.circumferential;
  const std::vector<Eigen::Vector3d> centre = ring_centroids(mesh, q);
  double worst = 0.0;
  std::vector<double> rho(static_cast<size_t>(nc));
  for (int i = 0; i <= na; ++i) {
    const Eigen::Vector3d a = (centre[static_cast<size_t>(std::min(i + 1, na))] - centre[static_cast<size_t>(std::max(i - 1, 0))]).normalized();
    double mean = 0.0;
    for (int j = 0; j < nc; ++j) {
      Eigen::Vector3d d = q.segment<3>(9 * mesh.node(i, j)) - centre[static_cast<size_t>(i)];
      d -= d.dot(a) * a;
      rho[static_cast<size_t>(j)] = d.norm();
      mean += d.norm() / nc;
    }
    // r(θ_j) = a0 + Σ a_n cos nθ + b_n sin nθ, θ_j = 2πj/nc (equally spaced nodes), n = 2 … nc/2.
    for (int n = 2; 2 * n <= nc; ++n) {
      double an = 0.0, bn = 0.0;
      for (int j = 0; j < nc; ++j) {
        const double th = 2.0 * kPi * j / nc;
        an += rho[static_cast<size_t>(j)] * std::cos(n * th);
        bn += rho[static_cast<size_t>(j)] * std::sin(n * th);
      }
      const double amp = (2 * n == nc ? 1.0 : 2.0) / nc * std::hypot(an, bn);
      worst = std::max(worst, amp / std::max(mean, 1e-300));
    }
  }
  return worst / threshold;
}

}  // namespace spinflate::model
