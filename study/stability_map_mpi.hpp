// The points of a stability map as an MPI task farm (built with SPINFLATE_HAVE_MPI). Points are
// dealt out round-robin — point j to rank j mod size, since their cost varies smoothly along the
// held axis — and each rank runs its share on its own threads (run_points_on_threads). Each point
// writes its own files, so the ranks share no file; the few numbers and names a point keeps
// (study::MapPoint) go to rank 0, which returns the whole map in order.
#pragma once

#include <mpi.h>

#include "study/run_stability_map.hpp"

namespace spinflate::study {

/// Collective over `comm`: every rank must call it with the same `n` and `threads`. Rank 0
/// returns every point; the other ranks return theirs, the rest marked "on another rank".
std::vector<MapPoint> run_points_mpi(size_t n, int threads, const MapPointFunction& point, MPI_Comm comm);

}  // namespace spinflate::study
