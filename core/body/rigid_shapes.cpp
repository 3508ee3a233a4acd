#include "core/body/rigid_shapes.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace spinflate::body {

namespace {

void require_positive(double value, const char* where, const char* name) {
  if (!(value > 0.0)) {
    throw std::invalid_argument(std::string(where) + ": " + name + " = " + std::to_string(value) + " must be > 0");
  }
}

void require_orthonormal(const Eigen::Matrix3d& axes, const char* where) {
  const double err = (axes.transpose() * axes - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(err <= 1e-9)) {
    std::ostringstream os;
    os << where << ": axes are not orthonormal (max |AᵀA − I| = " << err << ")";
    throw std::invalid_argument(os.str());
  }
}

RigidInertia from_principal(double mass, const Eigen::Vector3d& principal, const Eigen::Vector3d& centroid,
                            const Eigen::Matrix3d& axes) {
  RigidInertia r;
  r.mass = mass;
  r.centroid = centroid;
  r.inertia_about_centroid = axes * principal.asDiagonal() * axes.transpose();
  r.inertia_about_centroid = 0.5 * (r.inertia_about_centroid + r.inertia_about_centroid.transpose()).eval();
  return r;
}

}  // namespace

RigidInertia box_inertia(double mass, const Eigen::Vector3d& edges, const Eigen::Vector3d& centroid,
                         const Eigen::Matrix3d& axes) {
  require_positive(mass, "box_inertia", "mass");
  for (int k = 0; k < 3; ++k) require_positive(edges(k), "box_inertia", "edge");
  require_orthonormal(axes, "box_inertia");
  const Eigen::Vector3d sq = edges.cwiseProduct(edges);
  // (R1)
  const Eigen::Vector3d principal = (mass / 12.0) * Eigen::Vector3d(sq(1) + sq(2), sq(0) + sq(2), sq(0) + sq(1));
  return from_principal(mass, principal, centroid, axes);
}

RigidInertia hexagonal_prism_inertia(double mass, double side, double height, const Eigen::Vector3d& centroid,
                                     const Eigen::Matrix3d& axes) {
  require_positive(mass, "hexagonal_prism_inertia", "mass");
  require_positive(side, "hexagonal_prism_inertia", "side");
  require_positive(height, "hexagonal_prism_inertia", "height");
  require_orthonormal(axes, "hexagonal_prism_inertia");
  // (R2)
  const double s2 = side * side, h2 = height * height;
  const double ixx = mass * (5.0 * s2 / 24.0 + h2 / 12.0);
  const double izz = mass * 5.0 * s2 / 12.0;
  return from_principal(mass, Eigen::Vector3d(ixx, ixx, izz), centroid, axes);
}

RigidInertia explicit_inertia(double mass, const Eigen::Vector3d& centroid, const Eigen::Matrix3d& inertia) {
  require_positive(mass, "explicit_inertia", "mass");
  const double scale = inertia.cwiseAbs().maxCoeff();
  const double asym = (inertia - inertia.transpose()).cwiseAbs().maxCoeff();
  if (!(asym <= 1e-10 * scale)) {
    std::ostringstream os;
    os << "explicit_inertia: inertia tensor is not symmetric (max |I − Iᵀ| = " << asym << ", max |I| = " << scale
       << ")";
    throw std::invalid_argument(os.str());
  }
  RigidInertia r;
  r.mass = mass;
  r.centroid = centroid;
  r.inertia_about_centroid = 0.5 * (inertia + inertia.transpose());
  const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(r.inertia_about_centroid).eigenvalues();
  // Second moments ½tr(I) − I_k ≥ 0 (the triangle inequalities), and I_k ≥ 0.
  const double tol = 1e-10 * (scale > 0.0 ? scale : 1.0);
  const double half_trace = 0.5 * p.sum();
  for (int k = 0; k < 3; ++k) {
    if (p(k) < -tol || half_trace - p(k) < -tol) {
      std::ostringstream os;
      os << "explicit_inertia: principal moments (" << p(0) << ", " << p(1) << ", " << p(2)
         << ") kg·m² are not those of a body: each must be >= 0 and <= the sum of the other two";
      throw std::invalid_argument(os.str());
    }
  }
  return r;
}

}  // namespace spinflate::body
