// A fill-reducing ordering for matrices whose coordinates come in equal blocks per node (the
// shell's 9 per node: r, r_x, r_y), for Eigen's sparse Cholesky (the `Ordering` template argument
// of SimplicialLDLT). Eigen's AMDOrdering works on the scalar graph: at 60×24 it spends 0.18 s
// of a 1.0 s free-tube eigensolve forming A + Aᵀ over 1.05 M entries and ordering 13 176
// vertices, although every node's 9 coordinates share one pattern. This orders the node graph
// (81× fewer edges, 9× fewer vertices) with the same AMD and expands each node into its block, so
// a node's coordinates stay consecutive; the fill differs from scalar AMD's only by AMD's own tie
// breaks (docs/performance.md "Free-tube modal solve").
//
// Where the size is not a multiple of the block, the scalar AMD is used.
#pragma once

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>
#include <algorithm>
#include <vector>

namespace spinflate::linalg {

template <typename StorageIndex, int Block>
class NodeAmdOrdering {
 public:
  using PermutationType = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, StorageIndex>;

  /// `mat`: the full symmetric pattern (what Eigen's simplicial Cholesky passes), column-major.
  template <typename MatrixType>
  void operator()(const MatrixType& mat, PermutationType& perm) {
    const Eigen::Index n = mat.rows();
    if (n % Block != 0 || n == 0) {
      Eigen::AMDOrdering<StorageIndex>()(mat, perm);
      return;
    }
    const Eigen::Index nodes = n / Block;
    // Node pattern: node b is a neighbour of node a where any entry of a's columns lies in b's
    // rows. One pass over the entries, a marker per node.
    std::vector<StorageIndex> outer(static_cast<size_t>(nodes) + 1, 0), inner;
    std::vector<Eigen::Index> mark(static_cast<size_t>(nodes), -1);
    inner.reserve(static_cast<size_t>(mat.nonZeros() / (Block * Block) + nodes));
    for (Eigen::Index a = 0; a < nodes; ++a) {
      for (Eigen::Index c = a * Block; c < (a + 1) * Block; ++c)
        for (typename MatrixType::InnerIterator e(mat, c); e; ++e) {
          const Eigen::Index b = e.row() / Block;
          if (mark[static_cast<size_t>(b)] == a) continue;
          mark[static_cast<size_t>(b)] = a;
          inner.push_back(static_cast<StorageIndex>(b));
        }
      outer[static_cast<size_t>(a) + 1] = static_cast<StorageIndex>(inner.size());
    }
    Eigen::SparseMatrix<double, Eigen::ColMajor, StorageIndex> graph(nodes, nodes);
    graph.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
    std::copy(outer.begin(), outer.end(), graph.outerIndexPtr());
    std::copy(inner.begin(), inner.end(), graph.innerIndexPtr());
    std::fill(graph.valuePtr(), graph.valuePtr() + inner.size(), 1.0);
    PermutationType node_perm;
    Eigen::AMDOrdering<StorageIndex>()(graph, node_perm);
    perm.resize(n);
    for (Eigen::Index a = 0; a < nodes; ++a)
      for (int k = 0; k < Block; ++k)
        perm.indices()(a * Block + k) = static_cast<StorageIndex>(node_perm.indices()(a) * Block + k);
  }
};

}  // namespace spinflate::linalg
