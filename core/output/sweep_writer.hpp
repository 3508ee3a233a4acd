// /sweep of the result file (docs/output_format.md): a Campbell diagram with tracked modes,
// events between tracked curves and critical points.
#pragma once

#include "core/output/h5_file.hpp"
#include "core/output/results.hpp"

namespace spinflate::output {

/// Throws std::invalid_argument naming the first size mismatch between the arrays of `sweep`
/// (and the mesh, for node_displacement).
void check_consistent(const MeshData& mesh, const SweepData& sweep);

/// Writes the group /sweep into an open file.
void write_sweep(const h5::File& file, const SweepData& sweep);

}  // namespace spinflate::output
