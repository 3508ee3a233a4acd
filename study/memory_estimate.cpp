#include "study/memory_estimate.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <type_traits>
#include <variant>

#include "core/scenario/scenario_error.hpp"
#include "modal/sweep/sweep.hpp"

namespace spinflate::study {
namespace {

// Sizes of the model, from the mesh counts (as doubles: no count can overflow here).
struct Sizes {
  double n = 0.0;         ///< coordinates: 9 per tube node, 12 per body
  double nodes = 0.0;     ///< tube nodes, (axial + 1) · columns
  double elements = 0.0;  ///< axial · circumferential
  double ring = 0.0;      ///< coordinates of one ring of nodes, 9 · columns
};

Sizes sizes_of(const scenario::ScenarioSpec& spec) {
  Sizes s;
  const double na = spec.tube.mesh.axial, nc = spec.tube.mesh.circumferential;
  const double columns = nc + (spec.tube.mesh.arc > 0.0 ? 1.0 : 0.0);  // an open section's extra edge column
  s.nodes = (na + 1.0) * columns;
  s.elements = na * nc;
  s.ring = 9.0 * columns;
  s.n = 9.0 * s.nodes + 12.0 * static_cast<double>(spec.bodies.size());
  return s;
}

// The rules below are calibrated against the peak resident size of runs on the shipped scenarios
// and finer meshes (docs/performance.md, "Memory"): the estimate lies 1.1 to 2.0 times above it.

// The program itself (code, libraries, HDF5's caches) before any model.
constexpr double kBaseBytes = 60e6;

// Per coordinate: the shell couples each node with its 8 neighbours, 9 · 9 = 81 stored entries
// per row of the stiffness (263 898 at 3 294 coordinates); each entry costs a value and an index
// (12 bytes). With the mass, the pressure and frame terms, the constraint blocks, the patterns,
// slot maps and per-element caches the model holds about six times that (calibrated: ~500
// entries per coordinate).
double model_bytes(const Sizes& s) { return s.n * 495.0 * 12.0; }

// A sparse LU of the tube's matrices: the fill-reducing ordering leaves about one ring of
// coordinates in each factor column (the band of a tube ordered ring by ring), L and U alike,
// 12 bytes per entry; bounded by the dense triangle for tiny models.
double factor_bytes(const Sizes& s) { return 2.0 * s.n * std::min(s.n, s.ring) * 12.0; }

// The linearization of a spinning structure is of first order in 2n unknowns and complex:
// shift-invert Arnoldi keeps 2·nev + 1 basis vectors (Spectra's ncv) of 2n complex values.
double krylov_bytes(const Sizes& s, int roots) { return (2.0 * roots + 1.0) * 2.0 * s.n * 16.0; }

// A dense eigensolver. The lone tube's free vibration is a symmetric n-by-n problem (measured:
// about 1.2 (2n)² doubles with its work arrays); a structure's constrained, gyroscopic pencil goes
// through QZ on 2n-by-2n matrices with their orthogonal factors, complex eigenvectors and the
// constraint projections (measured: 12 (2n)² doubles at n = 1 536).
double dense_bytes(const Sizes& s, bool structure) {
  return (structure ? 12.0 : 2.0) * (2.0 * s.n) * (2.0 * s.n) * 8.0;
}

// Mode shapes held until written: per mode the coordinates (complex), the node displacements
// and the viewing surface ((k + 1)² points per element, 3 components).
double shapes_bytes(const scenario::ScenarioSpec& spec, const Sizes& s, double modes) {
  const double k1 = spec.output.vis_subdivision + 1.0;
  return modes * (16.0 * s.n + 24.0 * s.nodes + 24.0 * s.elements * k1 * k1);
}

int hardware_threads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

int threads_for(int wanted, size_t tasks) {
  const int t = wanted > 0 ? wanted : hardware_threads();
  return std::max(1, std::min(t, static_cast<int>(std::max<size_t>(tasks, 1))));
}

std::string gigabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", bytes / 1e9);
  return text;
}

// One analysis: the parts beyond the model.
MemoryEstimate estimate_analysis(const scenario::ScenarioSpec& spec, const Sizes& s, const scenario::AnalysisSpec& a) {
  using Solver = scenario::ModalAnalysisSpec::Solver;
  MemoryEstimate e;
  const bool structure = !spec.bodies.empty();
  auto eigen = [&](Solver solver, int roots) {
    return solver == Solver::Krylov ? krylov_bytes(s, roots) : dense_bytes(s, structure);
  };
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, scenario::ModalAnalysisSpec>) {
          e.factorization = 2.0 * factor_bytes(s);  // complex values where the pencil is (spin)
          e.eigen = eigen(x.solver, x.modes);
          e.results = shapes_bytes(spec, s, x.modes);
        } else if constexpr (std::is_same_v<T, scenario::SweepAnalysisSpec>) {
          // The lines run in parallel, each with its own factorization and basis; every point's
          // tracked roots keep their eigenvectors (for tracking) and node displacements
          // (/sweep/node_displacement).
          const int roots = modal::tracked_roots(x.modes, x.track);
          const double threads = threads_for(x.threads, x.lines.size());
          e.factorization = threads * 2.0 * factor_bytes(s);
          e.eigen = threads * eigen(x.solver, roots);
          const double points = static_cast<double>(x.values.size() * x.lines.size());
          e.results = points * roots * (16.0 * s.n + 24.0 * s.nodes) + shapes_bytes(spec, s, roots);
        } else if constexpr (std::is_same_v<T, scenario::TransientAnalysisSpec>) {
          // Frames go to disk as they are computed. The DAE's Newton matrix has 2n + m rows (q, v,
          // multipliers) with the mass and stiffness blocks, twice the band: about eight times
          // the factor of the stiffness alone, and a few history vectors.
          e.factorization = 8.0 * factor_bytes(s);
          e.eigen = x.modal_every > 0 ? krylov_bytes(s, x.modal_modes) : 0.0;
          e.results = 40.0 * s.n * 8.0;
        } else if constexpr (std::is_same_v<T, scenario::OnsetAnalysisSpec>) {
          e.factorization = 8.0 * factor_bytes(s);
          e.eigen = krylov_bytes(s, 12);
          e.results = 40.0 * s.n * 8.0;
        } else if constexpr (std::is_same_v<T, scenario::StaticAnalysisSpec>) {
          // The KKT factor, the frequencies' Krylov basis, and q kept at every path point.
          e.factorization = 2.0 * factor_bytes(s);
          e.eigen = x.modal_every > 0 ? krylov_bytes(s, x.modes) : 0.0;
          e.results = static_cast<double>(x.max_steps + 1) * s.n * 8.0;
        } else if constexpr (std::is_same_v<T, scenario::StabilityMapSpec>) {
          // Each concurrent point is an onset study with a model of its own.
          const double threads = threads_for(x.threads, x.held.size());
          e.model = (threads - 1.0) * model_bytes(s);
          e.factorization = threads * 8.0 * factor_bytes(s);
          e.eigen = threads * krylov_bytes(s, 12);
          e.results = threads * 40.0 * s.n * 8.0;
        }
      },
      a);
  return e;
}

}  // namespace

MemoryEstimate estimate_memory(const scenario::ScenarioSpec& spec) {
  const Sizes s = sizes_of(spec);
  MemoryEstimate worst;
  worst.model = kBaseBytes + model_bytes(s);
  worst.dominant_key = "tube.mesh";
  double worst_extra = 0.0;
  for (size_t i = 0; i < spec.analyses.size(); ++i) {
    const MemoryEstimate e = estimate_analysis(spec, s, spec.analyses[i]);
    const double extra = e.total();
    if (extra <= worst_extra) continue;
    worst_extra = extra;
    worst.model = kBaseBytes + model_bytes(s) + e.model;
    worst.factorization = e.factorization;
    worst.eigen = e.eigen;
    worst.results = e.results;
    if (extra > model_bytes(s)) worst.dominant_key = "analyses[" + std::to_string(i) + "]";
  }
  return worst;
}

double memory_budget_bytes() {
  if (const char* text = std::getenv("SPINFLATE_MEMORY_BYTES")) {
    char* end = nullptr;
    const double v = std::strtod(text, &end);
    if (end != text && *end == '\0' && std::isfinite(v) && v > 0.0) return v;
  }
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return INFINITY;  // unknown: no check
  return static_cast<double>(pages) * static_cast<double>(page);
}

void check_memory(const scenario::ScenarioSpec& spec) {
  const MemoryEstimate e = estimate_memory(spec);
  const double budget = memory_budget_bytes();
  if (!(e.total() > budget)) return;
  const bool env = std::getenv("SPINFLATE_MEMORY_BYTES") != nullptr;
  throw scenario::ScenarioError(
      spec.source_path, e.dominant_key,
      "the scenario needs about " + gigabytes(e.total()) + " GB (model " + gigabytes(e.model) + ", factorization " +
          gigabytes(e.factorization) + ", eigensolver " + gigabytes(e.eigen) + ", results " + gigabytes(e.results) +
          ") and " + (env ? "SPINFLATE_MEMORY_BYTES allows " : "this machine has ") + gigabytes(budget) + " GB",
      std::nullopt,
      "at most " + gigabytes(budget) + " GB: a coarser mesh, fewer modes or threads, the krylov solver (or, where the "
      "estimate is too cautious, SPINFLATE_MEMORY_BYTES=<bytes>)");
}

}  // namespace spinflate::study
