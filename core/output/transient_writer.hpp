// Transient (time-integration) results, written frame by frame while the integrator runs, into
// the /transient group of docs/output_format.md. Unlike the modal and sweep writers this file is NOT
// written atomically: it is the run's journal. It is created at the start with
// /transient@status = "running", every `flush_every` frames it is flushed (H5Fflush), and
// finish() sets the final status. A run that is killed leaves a readable file holding every
// frame up to the last flush, with status "running" (a crash is visible as such); a restart
// (reopen_transient) truncates it to a chosen time and goes on appending.
//
// Layout (S = frames ("steps"), C = coordinates, N = tube nodes, E = events). Every dataset
// carries a string attribute `units`; arrays are row-major; per-frame datasets are chunked and
// extendible along their first dimension (maxshape None in h5py).
//
// | object                                    | shape     | type   | units | content |
// | ---                                       | ---       | ---    | ---   | --- |
// | `/` attributes `scenario_yaml`, `version`, `command`, `git_revision`, `build`, `dependencies`, `started_utc` | – | string | – | as for every result file; `finished_utc` set by finish() |
// | `/mesh/...`                               |           |        |       | as for every result file (write_mesh) |
// | `/transient` attribute `status`           | –         | string | –     | `running` (also after a crash), `complete`, `stopped: <reason>` or `interrupted: <signal> at t = …` |
// | `/transient` attributes `n_coordinates`, `nodes`, `coords_per_node` | – | int | – | C, N, and 9 ([r, r_x, r_y]) |
// | `/transient` attribute `restarts`         | –         | int    | –     | how often the file was reopened for a restart (0 if never) |
// | `/transient` other attributes             | –         | string | –     | whatever the integrator records (set_attribute: formulation, tolerances, ...) |
// | `/transient/time`                         | [S]       | f64    | s     | output times, strictly increasing |
// | `/transient/q`                            | [S, C]    | f64    | m, 1  | generalized coordinates: 9 per tube node [r (m), r_x, r_y (1)], then 12 per rigid body |
// | `/transient/v`                            | [S, C]    | f64    | m/s, 1/s | their time derivatives |
// | `/transient/node_position`                | [S, N, 3] | f64    | m     | the r part of q per tube node, in the frame q is written in |
// | `/transient/spin_rate_rad_s`              | [S]       | f64    | rad/s | spin rate of the main satellite about Z |
// | `/transient/pressure_pa`                  | [S]       | f64    | Pa    | applied pressure |
// | `/transient/energy/kinetic`               | [S]       | f64    | J     | kinetic energy |
// | `/transient/energy/strain`                | [S]       | f64    | J     | strain energy |
// | `/transient/energy/pressure_work`         | [S]       | f64    | J     | work done by the pressure since the start |
// | `/transient/energy/external_work`         | [S]       | f64    | J     | work of external loads / drive torques since the start |
// | `/transient/energy/dissipated`            | [S]       | f64    | J     | energy dissipated (damping, numerical) since the start |
// | `/transient/energy/balance_error`         | [S]       | f64    | J     | energy balance residual |
// | `/transient/constraint_norm`              | [S]       | f64    | m     | \|Φ(q)\| |
// | `/transient/velocity_constraint_norm`     | [S]       | f64    | m/s   | \|Φ_q v\| |
// | `/transient/wrinkle_indicator`            | [S]       | f64    | 1     | ≥ 1 means wrinkled |
// | `/transient/axis_deflection`             | [S]       | f64    | m     | largest distance of a ring centroid from the reference axis line |
// | `/transient/step_size`                    | [S]       | f64    | s     | integrator step size at the frame |
// | `/transient/order`                        | [S]       | i32    | 1     | integrator order at the frame |
// | `/transient/frame_rate_rad_s`             | [S]       | f64    | rad/s | rate of the frame q is written in (0: inertial) |
// | `/transient/frame_angle_rad`              | [S]       | f64    | rad   | its angle about Z (inertial = q rotated by it) |
// | `/transient/min_membrane_stress_pa`       | [S]       | f64    | Pa    | most compressive principal membrane stress of the wall |
// | `/transient/buckling_ratio`               | [S]       | f64    | 1     | −that / local buckling stress of the wall (≥ 1: buckled) |
// | `/transient/angular_momentum_z`          | [S]       | f64    | kg m²/s | inertial angular momentum about Z |
// | `/transient/angular_momentum_error`      | [S]       | f64    | kg m²/s | H_z − H_z(0) − ∫ thruster torque dt (exact: 0 for a hub free about Z) |
// | `/transient/surface/position_<k>`          | [P, 3]    | f32    | m     | frame k's viewing points (/mesh/vis_points: tube surface, then the bodies' faces) in the inertial frame; [N, 3] node positions when the run gave no surface |
// | `/transient/surface/displacement_<k>`      | [P, 3]    | f32    | m     | their displacement relative to the main satellite (TransientFrame::surface_displacement); only with the surface |
// | `/transient/modes/time`, `spin_rate_rad_s` | [K]      | f64    | s, rad/s | modal snapshots about the computed states (K of them) |
// | `/transient/modes/frequency_hz`, `growth_rate` | [K, m] | f64  | Hz, 1/s | per mode: frequency (real pair: −|r|/2π), Re of the root |
// | `/transient/events/name`                  | [E]       | string | 1     | event name (e.g. `wrinkle_onset`; `restart` is written by reopen_transient) |
// | `/transient/events/time`                  | [E]       | f64    | s     | when it happened |
// | `/transient/events/value`                 | [E]       | f64    | 1     | a value the event carries (unit depends on the event; for `restart`: frames kept) |
//
// Chunks: one chunk holds up to 256 rows and about 512 KiB (q of 15 000 coordinates: 4 rows
// per chunk). The writer opens the file without HDF5 file locking, so a file that is still
// being written can be read at any time (h5py with default settings); a reader sees the frames
// up to the last flush. A second writer on one file (another run with the same -o, or a --resume of a running file) is refused before it touches the file: each writer holds an exclusive lock on it (writer_lock.hpp), which readers do not take.
//
// Python:
//   import h5py
//   with h5py.File("spinup.h5") as f:
//       t = f["transient/time"][()]; omega = f["transient/spin_rate_rad_s"][()]
//       x = f["transient/node_position"][-1]            # last frame, [nodes, 3]
//       print(f["transient"].attrs["status"])
#pragma once

#include "core/output/results.hpp"
#include "core/output/writer_lock.hpp"

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace spinflate::output {

/// One output time of a transient run.
struct TransientFrame {
  double time = 0.0;       ///< s
  Eigen::VectorXd q, v;    ///< [coordinates] positions and velocities (tube nodes first, 9 per node [r, r_x, r_y], then 12 per body)
  double spin_rate = 0.0;  ///< rad/s, of the main satellite about Z
  double kinetic = 0.0, strain = 0.0, pressure_work = 0.0, external_work = 0.0, dissipated = 0.0,
         balance_error = 0.0;                                ///< J
  double constraint_norm = 0.0, velocity_constraint_norm = 0.0;  ///< |Φ| (m), |Φ_q v| (m/s)
  double wrinkle_indicator = 0.0;  ///< dimensionless, ≥ 1 means wrinkled
  double axis_deflection = 0.0;    ///< m, largest ring-centroid distance from the reference axis line
  double pressure = 0.0;           ///< Pa, the applied pressure at this time
  double step_size = 0.0;          ///< s
  int order = 0;                   ///< integrator order
  double frame_rate = 0.0;         ///< rad/s, rate about Z of the frame q and v are written in (0: inertial)
  double frame_angle = 0.0;        ///< rad, its angle: inertial positions are q rotated by frame_angle about Z
  double min_membrane_stress = 0.0;  ///< Pa, most compressive principal membrane stress of the wall
  double buckling_ratio = 0.0;     ///< 1, −(that stress) / local buckling stress (≥ 1: buckled)
  double angular_momentum = 0.0;   ///< kg m²/s, inertial H_z about the origin
  double angular_momentum_error = 0.0;  ///< kg m²/s, H_z − H_z(0) − ∫ thruster torque dt
  /// For viewing (optional): the positions of the mesh's viewing points (/mesh/vis_points, 3 per
  /// point) in the inertial frame (m), and their displacement relative to the main satellite
  /// (m): R_hᵀ(x − r_h) − (X − r_h,0), the motion once the hub's rigid rotation and translation
  /// are taken out. Both or neither; when empty the writer keeps the tube nodes' inertial
  /// positions instead (q's r parts turned by frame_angle about Z).
  Eigen::VectorXd surface_position, surface_displacement;
};

/// Appends frames to the /transient group of a result file (layout above). Move-only; not
/// thread-safe (one writer per file, called from the integrator's thread).
class TransientWriter {
 public:
  /// Creates `path` (truncating) with the root attributes (RunInfo), /mesh (write_mesh) and an
  /// empty /transient with extendible chunked datasets; /transient@status = "running"; flushed.
  /// `n_coordinates`: size of q and v, at least mesh.coords_per_node · nodes. `flush_every` ≥ 1:
  /// H5Fflush after that many frames. Throws std::invalid_argument for bad sizes (before
  /// touching the disk) and std::runtime_error naming the HDF5 function and path on I/O failure.
  /// `claim`: the caller's WriterLock on `path` when it took one earlier (a run refused before
  /// its initial statics); else the constructor takes it, refusing a file another writer holds.
  TransientWriter(const std::string& path, const RunInfo& run, const MeshData& mesh, int n_coordinates,
                  int flush_every = 10, WriterLock claim = {});
  ~TransientWriter();
  TransientWriter(TransientWriter&&) noexcept;
  TransientWriter& operator=(TransientWriter&&) noexcept;
  TransientWriter(const TransientWriter&) = delete;
  TransientWriter& operator=(const TransientWriter&) = delete;

  /// Extends every per-frame dataset by one row (also /transient/node_position, the r part of
  /// q). Throws std::invalid_argument if q or v has the wrong size, or frame.time is not finite
  /// or not later than the previous frame's; std::logic_error after finish().
  void append(const TransientFrame& frame);
  /// A string attribute on /transient (replaced if it exists). `status` is reserved (finish).
  void set_attribute(const std::string& name, const std::string& value);
  /// Records an event (e.g. wrinkle onset) in /transient/events/{name,time,value}.
  void add_event(const std::string& name, double time, double value);
  /// A modal analysis about the computed state at `time` (/transient/modes, created on the first
  /// call): the hub's spin rate, and per mode the frequency (Hz; a real pair as −|r|/2π as in
  /// /sweep) and the real part of the root (1/s, > 0: growing). All calls give the same count.
  void add_modal_snapshot(double time, double spin_rate, const Eigen::VectorXd& frequency_hz,
                          const Eigen::VectorXd& growth_rate);
  /// Flushes now (also done after the first frame, every flush_every frames and by finish()).
  void flush();
  /// From now on every frame also gets its surface datasets (/transient/surface) and flushes
  /// rewrite the XDMF file `xmf_path` (which refers to the .h5 by its bare name: keep both in one
  /// folder) for the frames flushed so far: written at once, after the first frame, at every
  /// flush for the first 100 frames, then once the file holds 10 % more frames than the .xmf
  /// lists, and at finish(). transient_xdmf.hpp.
  void write_xdmf_on_flush(const std::string& xmf_path);
  /// Ends the run: /transient@status = `status` ("complete", or "stopped: <reason>"), flush,
  /// close. The destructor closes too, leaving status "running" unless finish() was called.
  void finish(const std::string& status);

  /// Bytes the file can still grow by: the free space of its file system (for this user) and the
  /// process's file-size limit (RLIMIT_FSIZE) less the file's size, the smaller.
  double room_left() const;
  /// The room the journal keeps in hand: two chunks of every per-frame dataset (a frame that
  /// starts new chunks allocates them whole) and 1 MiB of metadata (about 4 MiB for any mesh:
  /// chunks hold at most 512 KiB). A run stops, every frame kept, before room_left() falls below
  /// it: an HDF5 flush that fails for lack of space leaves the file unreadable.
  double room_needed() const;

  int frames() const;
  /// The file's path.
  const std::string& path() const;

  struct Impl;

 private:
  explicit TransientWriter(std::unique_ptr<Impl> impl);
  friend std::unique_ptr<TransientWriter> reopen_transient(const std::string& path, double t_restart,
                                                           int flush_every, WriterLock claim);
  std::unique_ptr<Impl> impl_;
};

/// The last saved frame of a transient file (for restart).
struct TransientState {
  double time = 0.0;       ///< s, of the last frame
  Eigen::VectorXd q, v;    ///< [coordinates] of the last frame
  int frames = 0;          ///< frames in the file
  std::string status;      ///< /transient@status
  std::string scenario_yaml;  ///< root attribute scenario_yaml ("" if absent)
  std::string model_fingerprint;  ///< /transient@model_fingerprint ("" if absent: an older file)
  TransientFrame last;     ///< the last frame's scalars (time, q, v too)
  std::vector<double> times;  ///< every frame's time
  /// The checksum of the last chunk of time, q or v did not match, and its frames were read
  /// without it: the run was killed while it rewrote that chunk (its frames up to the last flush
  /// are the bytes they were; transient_writer.cpp, Series::read_rows). A checksum failure in any
  /// earlier chunk is an error.
  bool unchecked_last_chunk = false;
};

/// Reads the last frame of the transient file `path` (opened read-only, without file locking,
/// so it also works on a file that a running process writes: it sees the last flush). Throws
/// std::runtime_error naming the path if the file is unreadable, has no /transient or no frames.
TransientState read_last_frame(const std::string& path);

/// Restart into an existing transient file: opens it read-write, keeps the frames with
/// time <= t_restart (the extendible datasets are shrunk to them) and the events with
/// time <= t_restart, adds an event "restart" (time = last kept frame's time, or t_restart if
/// none is kept; value = frames kept), increments /transient@restarts, sets status "running"
/// and flushes. Returns a writer that appends after the kept frames (the next frame must be
/// later than the last kept one). Throws std::runtime_error naming the path on failure, and when
/// another writer holds the file. `claim`: as for the constructor (a --resume takes it before it
/// reads the last frame, so that it never reads, reports and then refuses).
std::unique_ptr<TransientWriter> reopen_transient(const std::string& path, double t_restart, int flush_every,
                                                  WriterLock claim = {});
/// The same with flush_every = 10.
std::unique_ptr<TransientWriter> reopen_transient(const std::string& path, double t_restart);

}  // namespace spinflate::output
