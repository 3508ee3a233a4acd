// How much memory a scenario will take, estimated from the scenario alone before anything is
// built, so that a run the machine cannot hold is refused at load time with the estimate in the
// message (exit 2, like every input error) instead of dying of std::bad_alloc or the kernel's OOM
// killer an hour in (issue #13, "bounds before work").
//
// The estimate is an upper estimate assembled from the parts that grow with the mesh; the
// per-part rules are in memory_estimate.cpp and docs/scenario_reference.md ("Memory"), and the
// measured peak resident sizes beside them in docs/performance.md.
#pragma once

#include <cstdint>
#include <string>

#include "core/scenario/scenario_spec.hpp"

namespace spinflate::study {

struct MemoryEstimate {
  double model = 0.0;          ///< bytes: the program itself, the mesh, sparse matrices and their patterns
  double factorization = 0.0;  ///< bytes: sparse LU factors (statics, shift-invert, the DAE Newton matrix), per thread
  double eigen = 0.0;          ///< bytes: Krylov bases, or the dense matrices of a dense eigensolver
  double results = 0.0;        ///< bytes: mode shapes, sweep tables and viewing surfaces held until written
  /// The analysis key that contributes most ("analyses[1]"), or "tube.mesh" when the model does.
  std::string dominant_key;
  double total() const { return model + factorization + eigen + results; }
};

/// The estimate for `spec` (every analysis; the largest of them counts, since they run in turn).
MemoryEstimate estimate_memory(const scenario::ScenarioSpec& spec);

/// The memory a run may use: SPINFLATE_MEMORY_BYTES when set (a positive number, e.g. 8e9), else
/// the machine's physical memory.
double memory_budget_bytes();

/// Throws scenario::ScenarioError naming dominant_key when estimate_memory(spec).total() exceeds
/// memory_budget_bytes(): "the scenario needs about 61.2 GB (model 0.3, factorization 1.2,
/// eigensolver 59.6, results 0.1) and this machine has 24.0 GB".
void check_memory(const scenario::ScenarioSpec& spec);

}  // namespace spinflate::study
