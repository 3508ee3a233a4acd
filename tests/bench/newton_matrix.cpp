#include "bench/newton_matrix.hpp"

#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include "core/scenario/scenario_loader.hpp"
#include "integrators/dae/multibody_dae.hpp"
#include "study/build_model.hpp"

namespace spinflate::bench {

namespace in = spinflate::integrators;

// The Newton matrix of the spin-up at `axial` × `circ`, spinning at 10 rad/s, inflated, thrusting.
const NewtonMatrix& newton_matrix(int axial, int circ, bool index3) {
  static std::map<std::tuple<int, int, bool>, NewtonMatrix> cache;
  const auto key = std::make_tuple(axial, circ, index3);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  const auto sys = spinflate::study::build_system(spinflate::scenario::load_scenario_file(
      SPINFLATE_SOURCE_DIR "/scenarios/spinup.yaml",
      {"tube.mesh.axial=" + std::to_string(axial), "tube.mesh.circumferential=" + std::to_string(circ)}));
  in::MultibodyDaeOptions o;
  o.formulation = index3 ? in::MultibodyDaeOptions::Formulation::Index3 : in::MultibodyDaeOptions::Formulation::Index2;
  o.spin = 10.0;
  o.pressure = [](double) { return 2000.0; };
  in::MultibodyDae dae(sys, o);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(dae.size()), yp = Eigen::VectorXd::Zero(dae.size());
  y.head(dae.n()) = sys.reference_coordinates();
  for (int i = 0; i < dae.n(); ++i) y(i) += 1e-4 * std::sin(0.3 * i);
  NewtonMatrix m;
  m.A = dae.jacobian_pattern();
  dae.jacobian(0.0, 10.0, y, yp, m.A);
  m.b = Eigen::VectorXd::Ones(dae.size());
  if (index3) {
    const int n = dae.n(), k = dae.m();
    const in::SparseMatrix A21 = m.A.block(n, 0, n, n), A22 = m.A.block(n, n, n, n), A23 = m.A.block(n, 2 * n, n, k),
                           A31 = m.A.block(2 * n, 0, k, n);
    const in::SparseMatrix top = A21 + 10.0 * A22;
    std::vector<Eigen::Triplet<double>> t;
    auto put = [&](const in::SparseMatrix& B, int r0, int c0) {
      for (int c = 0; c < B.outerSize(); ++c)
        for (in::SparseMatrix::InnerIterator e(B, c); e; ++e) t.emplace_back(r0 + e.row(), c0 + e.col(), e.value());
    };
    put(top, 0, 0);
    put(A23, 0, n);
    put(A31, n, 0);
    m.reduced.resize(n + k, n + k);
    m.reduced.setFromTriplets(t.begin(), t.end());
    m.reduced.makeCompressed();
  }
  return cache.emplace(key, std::move(m)).first->second;
}

}  // namespace spinflate::bench
