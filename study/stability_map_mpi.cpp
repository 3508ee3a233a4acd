#include "study/stability_map_mpi.hpp"

#include <cstring>
#include <string>

namespace spinflate::study {

namespace {

// A point as bytes: the five numbers, then file and status, each a length and its characters.
void pack(const MapPoint& p, std::vector<char>& out) {
  const double x[5] = {p.dynamic_onset, p.modal_critical, p.modal_critical_seed, p.peak_quasi_static, p.seconds};
  const char* b = reinterpret_cast<const char*>(x);
  out.insert(out.end(), b, b + sizeof x);
  for (const std::string* s : {&p.file, &p.status}) {
    const unsigned long long n = s->size();
    const char* nb = reinterpret_cast<const char*>(&n);
    out.insert(out.end(), nb, nb + sizeof n);
    out.insert(out.end(), s->begin(), s->end());
  }
}

MapPoint unpack(const std::vector<char>& in, size_t& at) {
  MapPoint p;
  double x[5];
  std::memcpy(x, in.data() + at, sizeof x);
  at += sizeof x;
  p.dynamic_onset = x[0];
  p.modal_critical = x[1];
  p.modal_critical_seed = x[2];
  p.peak_quasi_static = x[3];
  p.seconds = x[4];
  for (std::string* s : {&p.file, &p.status}) {
    unsigned long long n = 0;
    std::memcpy(&n, in.data() + at, sizeof n);
    at += sizeof n;
    s->assign(in.data() + at, static_cast<size_t>(n));
    at += static_cast<size_t>(n);
  }
  return p;
}

}  // namespace

std::vector<MapPoint> run_points_mpi(size_t n, int threads, const MapPointFunction& point, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const size_t r = static_cast<size_t>(rank), s = static_cast<size_t>(size);
  std::vector<size_t> mine;
  for (size_t j = r; j < n; j += s) mine.push_back(j);
  const std::vector<MapPoint> done =
      run_points_on_threads(mine.size(), threads, [&](size_t k) { return point(mine[k]); });

  std::vector<MapPoint> all(n);
  for (MapPoint& p : all) p.status = "on another rank";
  for (size_t k = 0; k < mine.size(); ++k) all[mine[k]] = done[k];
  if (rank != 0) {
    std::vector<char> buffer;
    for (const MapPoint& p : done) pack(p, buffer);
    const long long bytes = static_cast<long long>(buffer.size());
    MPI_Send(&bytes, 1, MPI_LONG_LONG, 0, 11, comm);
    MPI_Send(buffer.data(), static_cast<int>(buffer.size()), MPI_CHAR, 0, 12, comm);
    return all;
  }
  for (int from = 1; from < size; ++from) {
    long long bytes = 0;
    MPI_Recv(&bytes, 1, MPI_LONG_LONG, from, 11, comm, MPI_STATUS_IGNORE);
    std::vector<char> buffer(static_cast<size_t>(bytes));
    MPI_Recv(buffer.data(), static_cast<int>(bytes), MPI_CHAR, from, 12, comm, MPI_STATUS_IGNORE);
    size_t at = 0;
    for (size_t j = static_cast<size_t>(from); j < n; j += s) all[j] = unpack(buffer, at);
  }
  return all;
}

}  // namespace spinflate::study
