// A sweep as an MPI task farm (OpenMPI, optional at build time: SPINFLATE_HAVE_MPI). The lines of
// the sweep (the fixed values of the other parameter) are dealt out to the ranks in contiguous
// blocks; each rank runs its block with run_sweep (threads inside as usual), packs it
// (sweep_serialize.hpp) and sends it to rank 0, which puts the lines back in their order. Each
// line is computed exactly as in a single process (its points warm-start each other, nothing
// crosses lines), so rank 0's result is identical to the threaded run's.
#pragma once

#include <mpi.h>

#include "modal/sweep/sweep.hpp"

namespace spinflate::modal {

/// Collective over `comm`. Rank 0 returns the whole result (lines in order, critical points with
/// global line indices, seconds = the slowest rank's wall time); the other ranks return their own
/// block only. A rank whose block throws makes every rank throw (no rank waits forever).
SweepResult run_sweep_mpi(const model::SystemModel& system, const SweepOptions& options, MPI_Comm comm);

}  // namespace spinflate::modal
