#include "core/mesh/imperfection.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace spinflate::mesh {

void apply_imperfection(ShellMesh& m, const Imperfection& imp) {
  if (!std::isfinite(imp.amplitude) || !std::isfinite(imp.angle))
    throw std::invalid_argument("apply_imperfection: amplitude and angle must be finite");
  if (imp.mode > 0) throw std::invalid_argument("apply_imperfection: a mode imperfection is study::build_system's");
  if (imp.harmonic < 0) throw std::invalid_argument("apply_imperfection: the ring harmonic must be >= 0");
  if (imp.axial_half_waves < 1) throw std::invalid_argument("apply_imperfection: at least one axial half-wave");
  const bool bump = imp.width > 0.0;
  if (bump && !(imp.center - 0.5 * imp.width >= 0.0 && imp.center + 0.5 * imp.width <= m.length))
    throw std::invalid_argument("apply_imperfection: the bump does not lie inside the tube");
  if (imp.amplitude == 0.0) return;
  const double pi = std::acos(-1.0);
  const double k = imp.axial_half_waves * pi / m.length;  // axial wavenumber (1/m)
  // s(x) and s'(x): the half-waves, or the bump cos²(π u), u = (x − x₀)/w, |u| < 1/2.
  auto profile = [&](double x, double& s, double& s_x) {
    if (!bump) {
      s = std::sin(k * x);
      s_x = k * std::cos(k * x);
      return;
    }
    const double u = (x - imp.center) / imp.width;
    const bool inside = std::abs(u) < 0.5;
    s = inside ? std::cos(pi * u) * std::cos(pi * u) : 0.0;
    s_x = inside ? -(pi / imp.width) * std::sin(2.0 * pi * u) : 0.0;
  };
  const int n = imp.harmonic;
  const Eigen::Vector3d e0 = std::cos(imp.angle) * m.radial1 + std::sin(imp.angle) * m.radial2;
  for (int i = 0; i <= m.axial; ++i)
    for (int j = 0; j < m.columns(); ++j) {
      Eigen::Matrix<double, 9, 1>& q = m.node_coords[static_cast<size_t>(m.node(i, j))];
      const Eigen::Vector3d d = q.segment<3>(0) - m.origin;
      const double x = d.dot(m.axis);
      double s = 0.0, s_x = 0.0;
      profile(x, s, s_x);
      if (n == 1) {  // rigid shift of the ring: r_y unchanged
        q.segment<3>(0) += imp.amplitude * s * e0;
        q.segment<3>(3) += imp.amplitude * s_x * e0;
        continue;
      }
      // Normal offset w er. The node's r_y is c·∂r/∂σ with σ the arc length along increasing j
      // (θ decreasing, ∂/∂σ = −(1/R) ∂/∂θ) and c the mesh's tangent scaling, read back as |r_y|.
      const Eigen::Vector3d radial = d - x * m.axis;
      const double theta = std::atan2(radial.dot(m.radial2), radial.dot(m.radial1));
      const Eigen::Vector3d er = radial.normalized();
      const Eigen::Vector3d et = m.axis.cross(er);  // ∂er/∂θ
      const double c = q.segment<3>(6).norm();
      const double w = imp.amplitude * s * std::cos(n * (theta - imp.angle));
      const double w_theta = -imp.amplitude * s * n * std::sin(n * (theta - imp.angle));
      const double w_x = imp.amplitude * s_x * std::cos(n * (theta - imp.angle));
      q.segment<3>(0) += w * er;
      q.segment<3>(3) += w_x * er;
      q.segment<3>(6) += -(c / m.radius) * (w_theta * er + w * et);
    }
}

}  // namespace spinflate::mesh
