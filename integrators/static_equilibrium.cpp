#include "integrators/static_equilibrium.hpp"

#include <Eigen/SparseLU>
#include <cmath>
#include <sstream>

#include "core/model/rotating_frame.hpp"

namespace spinflate::integrators {

namespace {

using Sparse = Eigen::SparseMatrix<double>;

// t = E q: every 3-vector turned by 90° about Z (the infinitesimal rigid rotation about Z).
Eigen::VectorXd rotation_about_z(const Eigen::VectorXd& q) {
  Eigen::VectorXd t(q.size());
  for (Eigen::Index b = 0; b < q.size() / 3; ++b) t.segment<3>(3 * b) << -q(3 * b + 1), q(3 * b), 0.0;
  return t;
}

struct Newton {
  const model::SystemModel& sys;
  const Sparse& M;
  const Sparse& Pc;
  double s;           // constraint scaling
  double force_scale; // for the relative residual
  bool gauge;
  Eigen::VectorXd g;  // gauge row (M t0), when used

  // Residual [R; sΦ] (and the gauge row's residual, zero by construction of Δq).
  Eigen::VectorXd residual(const Eigen::VectorXd& q, const Eigen::VectorXd& lambda, double w2) const {
    const int n = sys.n_coordinates(), m = sys.constraints().n_equations();
    Eigen::VectorXd F = Eigen::VectorXd::Zero(n), Ft;
    assemble_elastic_force(sys.tube(), q.head(sys.n_tube_coordinates()), Ft);
    F.head(Ft.size()) = Ft;
    Eigen::VectorXd r(n + m);
    r.head(n) = F - w2 * (Pc * q) + sys.constraint_jacobian(q).transpose() * lambda;
    r.tail(m) = s * sys.constraints().residual(q);
    return r;
  }

  // One step of Newton iterations at Ω² = w2 from (q, λ). Returns false with `why` on failure.
  bool solve(Eigen::VectorXd& q, Eigen::VectorXd& lambda, double w2, const StaticOptions& opt, int& iterations,
             double& rel, std::string& why) const {
    const int n = sys.n_coordinates(), m = sys.constraints().n_equations(), extra = gauge ? 1 : 0;
    for (int it = 0; it < opt.max_iterations; ++it) {
      const Eigen::VectorXd r = residual(q, lambda, w2);
      rel = r.norm() / force_scale;
      if (rel < opt.tolerance) return true;
      ++iterations;
      const Sparse K = sys.tangent_stiffness(q, lambda);
      const Sparse J = sys.constraint_jacobian(q);
      std::vector<Eigen::Triplet<double>> t;
      t.reserve(static_cast<size_t>(K.nonZeros() + Pc.nonZeros() + 2 * J.nonZeros() + 2 * n));
      for (int c = 0; c < K.outerSize(); ++c)
        for (Sparse::InnerIterator e(K, c); e; ++e) t.emplace_back(e.row(), e.col(), e.value());
      for (int c = 0; c < Pc.outerSize(); ++c)
        for (Sparse::InnerIterator e(Pc, c); e; ++e) t.emplace_back(e.row(), e.col(), -w2 * e.value());
      for (int c = 0; c < J.outerSize(); ++c)
        for (Sparse::InnerIterator e(J, c); e; ++e) {
          t.emplace_back(n + e.row(), e.col(), s * e.value());
          t.emplace_back(e.col(), n + e.row(), s * e.value());
        }
      if (gauge)
        for (int i = 0; i < n; ++i)
          if (g(i) != 0.0) {
            t.emplace_back(n + m, i, g(i));
            t.emplace_back(i, n + m, g(i));
          }
      Sparse A(n + m + extra, n + m + extra);
      A.setFromTriplets(t.begin(), t.end());
      Eigen::SparseLU<Sparse> lu;
      lu.compute(A);
      if (lu.info() != Eigen::Success) {
        why = "the tangent of the equilibrium equations is singular (a limit or bifurcation point): " + lu.lastErrorMessage();
        return false;
      }
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + m + extra);
      rhs.head(n + m) = -r;
      const Eigen::VectorXd dx = lu.solve(rhs);
      if (!dx.allFinite()) {
        why = "the Newton step is not finite (singular tangent)";
        return false;
      }
      q += dx.head(n);
      lambda += s * dx.segment(n, m);
    }
    std::ostringstream w;
    w << "Newton did not converge in " << opt.max_iterations << " iterations (relative residual " << rel << ")";
    why = w.str();
    return false;
  }
};

}  // namespace

StaticResult static_equilibrium(const model::SystemModel& sys, const StaticOptions& opt) {
  StaticResult res;
  res.q = sys.reference_coordinates();
  res.lambda = Eigen::VectorXd::Zero(sys.constraints().n_equations());
  const Sparse M = sys.mass_matrix();
  const Sparse Pc = model::rotating_frame_matrices(M).Pc;
  const Sparse K0 = sys.tangent_stiffness(res.q, Eigen::VectorXd());
  const double kd = K0.diagonal().cwiseAbs().mean();
  // Force scale: the centrifugal load at the target speed, or the stiffness times a length.
  const double w2_target = opt.spin * opt.spin;
  const double force_scale = std::max((Pc * res.q).norm() * std::max(w2_target, 1e-12), 1e-12 * kd);
  const Eigen::VectorXd t0 = rotation_about_z(res.q);
  const bool free_rotation = (sys.constraint_jacobian(res.q) * t0).norm() < 1e-9 * t0.norm() * std::sqrt(kd);
  Newton newton{sys, M, Pc, kd, force_scale, free_rotation, free_rotation ? Eigen::VectorXd(M * t0) : Eigen::VectorXd()};
  if (free_rotation) newton.g /= newton.g.norm() / std::sqrt(kd);  // row of the size of the others
  res.gauge = free_rotation;

  double done = 0.0;  // Ω² reached
  double step = w2_target / std::max(opt.initial_steps, 1);
  int halvings = 0;
  std::string why;
  while (done < w2_target || res.steps == 0) {
    const double next = w2_target > 0.0 ? std::min(w2_target, done + step) : 0.0;
    Eigen::VectorXd q = res.q, lambda = res.lambda;
    double rel = 0.0;
    if (newton.solve(q, lambda, next, opt, res.newton_iterations, rel, why)) {
      res.q = q;
      res.lambda = lambda;
      res.residual = rel;
      done = next;
      res.reached_spin = std::sqrt(done);
      ++res.steps;
      if (w2_target == 0.0) break;
      step *= 1.5;  // it went well: larger steps
    } else {
      if (++halvings > opt.max_halvings || w2_target == 0.0) {
        std::ostringstream m;
        m << why << "; stopped at Omega = " << res.reached_spin << " rad/s of " << opt.spin;
        res.message = m.str();
        return res;
      }
      step *= 0.5;
    }
  }
  res.converged = true;
  return res;
}

}  // namespace spinflate::integrators
