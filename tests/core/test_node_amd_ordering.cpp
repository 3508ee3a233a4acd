// linalg::NodeAmdOrdering: a permutation of 0 … n−1 that keeps each node's block of coordinates
// consecutive and in order, equal to the AMD ordering of the node graph expanded; the scalar AMD
// where n is not a multiple of the block.
#include <gtest/gtest.h>

#include <Eigen/SparseCore>
#include <vector>

#include "core/linalg/node_amd_ordering.hpp"

namespace {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Permutation = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>;

// A ring of `nodes` nodes, each coupled to its two neighbours, with `block` coordinates per node
// and every coordinate of a node coupled to every coordinate of its neighbours.
SparseMatrix ring(int nodes, int block) {
  std::vector<Eigen::Triplet<double>> t;
  for (int a = 0; a < nodes; ++a)
    for (int b : {a, (a + 1) % nodes, (a + nodes - 1) % nodes})
      for (int i = 0; i < block; ++i)
        for (int j = 0; j < block; ++j) t.emplace_back(a * block + i, b * block + j, 1.0);
  SparseMatrix A(nodes * block, nodes * block);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

TEST(NodeAmdOrdering, KeepsEachNodesBlockTogether) {
  const SparseMatrix A = ring(17, 9);
  Permutation p;
  spinflate::linalg::NodeAmdOrdering<int, 9>()(A, p);
  ASSERT_EQ(p.size(), A.rows());
  std::vector<int> seen(A.rows(), 0);
  for (int k = 0; k < p.size(); ++k) ++seen[p.indices()(k)];
  for (int c : seen) EXPECT_EQ(c, 1);
  for (int a = 0; a < 17; ++a) {
    EXPECT_EQ(p.indices()(a * 9) % 9, 0) << "node " << a;
    for (int k = 1; k < 9; ++k) EXPECT_EQ(p.indices()(a * 9 + k), p.indices()(a * 9) + k) << "node " << a;
  }
  // The node part is AMD's ordering of the node graph.
  const SparseMatrix G = ring(17, 1);
  Permutation pg;
  Eigen::AMDOrdering<int>()(G, pg);
  for (int a = 0; a < 17; ++a) EXPECT_EQ(p.indices()(a * 9) / 9, pg.indices()(a)) << "node " << a;
}

TEST(NodeAmdOrdering, FallsBackToScalarAmd) {
  const SparseMatrix A = ring(10, 4);  // 40 coordinates: not a multiple of 9
  Permutation p, q;
  spinflate::linalg::NodeAmdOrdering<int, 9>()(A, p);
  Eigen::AMDOrdering<int>()(A, q);
  EXPECT_EQ(p.indices(), q.indices());
}

}  // namespace
