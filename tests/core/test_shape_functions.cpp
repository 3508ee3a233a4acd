#include <gtest/gtest.h>

#include "core/shell/shape_functions.hpp"

using spinflate::shell::shape_functions;
using spinflate::shell::ShapeSet;
namespace sh = spinflate::shell;

namespace {
constexpr double kA = 0.7, kB = 0.3;
const double kNodeXi[4] = {0, 1, 1, 0};
const double kNodeEta[4] = {0, 0, 1, 1};
}  // namespace

// At node k: S_{3k} = 1 (position), (1/a)∂S_{3k+1}/∂ξ = 1 (r_x), (1/b)∂S_{3k+2}/∂η = 1 (r_y),
// and every other function / derivative pairing vanishes.
TEST(ShapeFunctions, KroneckerAtNodes) {
  for (int node = 0; node < 4; ++node) {
    const ShapeSet s = shape_functions(kNodeXi[node], kNodeEta[node], kA, kB);
    for (int j = 0; j < 12; ++j) {
      const double value = s(j, sh::kS);
      const double dx = s(j, sh::kSxi) / kA;
      const double dy = s(j, sh::kSeta) / kB;
      EXPECT_NEAR(value, j == 3 * node ? 1.0 : 0.0, 1e-14) << "node " << node << " S" << j + 1;
      EXPECT_NEAR(dx, j == 3 * node + 1 ? 1.0 : 0.0, 1e-14) << "node " << node << " dS" << j + 1 << "/dx";
      EXPECT_NEAR(dy, j == 3 * node + 2 ? 1.0 : 0.0, 1e-14) << "node " << node << " dS" << j + 1 << "/dy";
    }
  }
}

TEST(ShapeFunctions, PartitionOfUnity) {
  for (double xi : {0.0, 0.13, 0.5, 0.91})
    for (double eta : {0.0, 0.37, 0.77, 1.0}) {
      const ShapeSet s = shape_functions(xi, eta, kA, kB);
      EXPECT_NEAR(s(0, 0) + s(3, 0) + s(6, 0) + s(9, 0), 1.0, 1e-14);
    }
}

// Every monomial x^p y^q of the complete cubic is reproduced exactly from its nodal values and
// physical-gradient values.
TEST(ShapeFunctions, ReproducesCompleteCubic) {
  const int powers[10][2] = {{0, 0}, {1, 0}, {0, 1}, {2, 0}, {1, 1}, {0, 2}, {3, 0}, {2, 1}, {1, 2}, {0, 3}};
  auto f = [](int p, int q, double x, double y) { return std::pow(x, p) * std::pow(y, q); };
  auto fx = [](int p, int q, double x, double y) { return p == 0 ? 0.0 : p * std::pow(x, p - 1) * std::pow(y, q); };
  auto fy = [](int p, int q, double x, double y) { return q == 0 ? 0.0 : q * std::pow(x, p) * std::pow(y, q - 1); };
  for (const auto& pq : powers) {
    Eigen::Matrix<double, 12, 1> nodal;
    for (int k = 0; k < 4; ++k) {
      const double x = kA * kNodeXi[k], y = kB * kNodeEta[k];
      nodal(3 * k) = f(pq[0], pq[1], x, y);
      nodal(3 * k + 1) = fx(pq[0], pq[1], x, y);
      nodal(3 * k + 2) = fy(pq[0], pq[1], x, y);
    }
    for (double xi : {0.1, 0.45, 0.8})
      for (double eta : {0.2, 0.6, 0.95}) {
        const ShapeSet s = shape_functions(xi, eta, kA, kB);
        EXPECT_NEAR(s.col(sh::kS).dot(nodal), f(pq[0], pq[1], kA * xi, kB * eta), 1e-13)
            << "x^" << pq[0] << " y^" << pq[1];
      }
  }
}

// The analytic ξ,η-derivatives agree with central differences of the lower-order columns.
TEST(ShapeFunctions, DerivativesMatchFiniteDifferences) {
  const double h = 1e-6, xi = 0.31, eta = 0.64;
  const ShapeSet s = shape_functions(xi, eta, kA, kB);
  const ShapeSet px = shape_functions(xi + h, eta, kA, kB), mx = shape_functions(xi - h, eta, kA, kB);
  const ShapeSet py = shape_functions(xi, eta + h, kA, kB), my = shape_functions(xi, eta - h, kA, kB);
  for (int j = 0; j < 12; ++j) {
    EXPECT_NEAR(s(j, sh::kSxi), (px(j, sh::kS) - mx(j, sh::kS)) / (2 * h), 1e-8);
    EXPECT_NEAR(s(j, sh::kSeta), (py(j, sh::kS) - my(j, sh::kS)) / (2 * h), 1e-8);
    EXPECT_NEAR(s(j, sh::kSxixi), (px(j, sh::kSxi) - mx(j, sh::kSxi)) / (2 * h), 1e-7);
    EXPECT_NEAR(s(j, sh::kSetaeta), (py(j, sh::kSeta) - my(j, sh::kSeta)) / (2 * h), 1e-7);
    EXPECT_NEAR(s(j, sh::kSxieta), (py(j, sh::kSxi) - my(j, sh::kSxi)) / (2 * h), 1e-7);
  }
}
