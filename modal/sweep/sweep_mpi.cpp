#include "modal/sweep/sweep_mpi.hpp"

#include <stdexcept>
#include <string>

#include "modal/sweep/sweep_serialize.hpp"

namespace spinflate::modal {

SweepResult run_sweep_mpi(const model::SystemModel& sys, const SweepOptions& opt, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const int n = static_cast<int>(opt.lines.size());
  // Contiguous blocks: rank r gets lines [first(r), first(r + 1)).
  auto first = [&](int r) { return static_cast<int>((static_cast<long long>(n) * r) / size); };
  const int lo = first(rank), hi = first(rank + 1);

  SweepResult mine;
  std::string error;
  if (hi > lo) {
    SweepOptions o = opt;
    o.lines.assign(opt.lines.begin() + lo, opt.lines.begin() + hi);
    try {
      mine = run_sweep(sys, o);
    } catch (const std::exception& e) {
      error = "rank " + std::to_string(rank) + ": " + e.what();
    }
  } else {
    mine.parameter = opt.parameter;
    mine.linearization = opt.point.linearization;
  }
  for (auto& c : mine.critical) c.line += lo;  // global line index

  // Everyone learns whether someone failed before anything else is exchanged.
  int failed = error.empty() ? 0 : 1, any = 0;
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, comm);
  if (any) throw std::runtime_error(error.empty() ? "another rank of the sweep failed" : error);

  double seconds = mine.seconds, slowest = 0.0;
  MPI_Reduce(&seconds, &slowest, 1, MPI_DOUBLE, MPI_MAX, 0, comm);
  if (rank != 0) {
    std::vector<char> buffer;
    pack_lines(mine.lines, mine.critical, buffer);
    const long long bytes = static_cast<long long>(buffer.size());
    MPI_Send(&bytes, 1, MPI_LONG_LONG, 0, 1, comm);
    MPI_Send(buffer.data(), static_cast<int>(buffer.size()), MPI_CHAR, 0, 2, comm);
    return mine;
  }
  SweepResult all;
  all.parameter = opt.parameter;
  all.linearization = opt.point.linearization;
  all.lines = std::move(mine.lines);
  all.critical = std::move(mine.critical);
  for (int r = 1; r < size; ++r) {
    long long bytes = 0;
    MPI_Recv(&bytes, 1, MPI_LONG_LONG, r, 1, comm, MPI_STATUS_IGNORE);
    std::vector<char> buffer(static_cast<size_t>(bytes));
    MPI_Recv(buffer.data(), static_cast<int>(bytes), MPI_CHAR, r, 2, comm, MPI_STATUS_IGNORE);
    unpack_lines(buffer, all.lines, all.critical);
  }
  all.seconds = slowest;
  return all;
}

}  // namespace spinflate::modal
