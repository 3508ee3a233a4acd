// Sweep lines and critical points to a flat byte buffer and back, so that the ranks of an MPI task
// farm (sweep_mpi.hpp) can send their lines to rank 0. Doubles travel bit for bit: the merged
// result is identical to a run that computed every line in one process.
#pragma once

#include <string>
#include <vector>

#include "modal/sweep/sweep.hpp"

namespace spinflate::modal {

/// Appends `lines` and `critical` to `buffer`.
void pack_lines(const std::vector<SweepLine>& lines, const std::vector<CriticalPoint>& critical,
                std::vector<char>& buffer);

/// Reads what pack_lines wrote. Throws std::runtime_error on a truncated or malformed buffer.
void unpack_lines(const std::vector<char>& buffer, std::vector<SweepLine>& lines, std::vector<CriticalPoint>& critical);

}  // namespace spinflate::modal
