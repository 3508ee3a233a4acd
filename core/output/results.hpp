// Plain result containers handed from the analyses to the writers (HDF5, XDMF).
// SI units throughout; see docs/output_format.md for the file layout these map onto.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace spinflate::output {

/// The shell mesh as the writers see it.
struct MeshData {
  Eigen::MatrixX3d nodes;   ///< [nodes, 3] reference node positions (m)
  Eigen::MatrixX4i quads;   ///< [elements, 4] node indices, 0-based, element node order 1..4
  int coords_per_node = 9;  ///< generalized coordinates per node: r, r_x, r_y (3 each)
  /// Optional smooth surface for viewing: each element sampled on a (k+1)x(k+1) grid.
  Eigen::MatrixX3d vis_points;  ///< [vis points, 3] reference positions (m); empty if not produced
  Eigen::MatrixX4i vis_quads;   ///< [vis cells, 4] indices into vis_points
  /// The first tube_vis_points rows of vis_points sample the tube; any after them are the
  /// surfaces of rigid bodies. −1: all of them are the tube.
  int tube_vis_points = -1;
  /// Rigid bodies, for reports: name and the first vis point of each body's surface.
  std::vector<std::string> body_names;
  std::vector<int> body_vis_offsets;
  int circumferential = 0;  ///< tube elements around; 0: unknown
  int columns = 0;          ///< tube nodes per ring (node i·columns + j): circumferential, + 1 on an open section
};

/// A modal analysis result. Elastic modes are numbered 1..n in ascending frequency;
/// rigid-body (zero-frequency) modes are kept apart.
struct ModalData {
  Eigen::VectorXd frequency_hz;      ///< [modes] elastic natural frequencies (Hz)
  Eigen::MatrixX2d eigenvalue;       ///< [modes, 2] (re, im) of r = beta +- i omega (1/s)
  std::vector<std::string> label;    ///< [modes] e.g. "bending", "ovalization", may be empty strings
  Eigen::VectorXd label_fraction;    ///< [modes] share of the kinetic-energy estimate behind each label; may be empty
  Eigen::MatrixXd shape;             ///< [modes, coordinates] mass-normalized mode shapes (the real part of a complex mode, phased to carry most of its motion)
  Eigen::MatrixXd shape_imag;        ///< [modes, coordinates] imaginary part of complex (gyroscopic) modes; empty for real modes: motion Re((shape + i shape_imag) e^{iωt})
  Eigen::MatrixXd vis_displacement;  ///< [modes, vis points * 3] displacement of vis_points (m per unit modal amplitude); may be empty
  Eigen::VectorXd rigid_frequency_hz;  ///< [rigid modes] numerically found |f| of the rigid-body modes (Hz)
  Eigen::MatrixXd rigid_shape;         ///< [rigid modes, coordinates]
  std::string solver;                  ///< "krylov" or "dense"
  std::string solver_settings;         ///< every tolerance and option of the solves (study/solver_settings.hpp)
};

/// A sweep (Campbell diagram), all lines concatenated point by point (docs/output_format.md).
struct SweepData {
  std::string parameter;      ///< "spin_rad_s" or "pressure_pa": the swept one
  std::string linearization;  ///< "correct" or "seed"
  std::string solver_settings;  ///< every tolerance and option of the point solves
  int lines = 0, modes = 0;
  Eigen::VectorXd spin_rad_s, pressure_pa;  ///< [points]
  Eigen::VectorXi line;                     ///< [points] line index
  Eigen::MatrixXd frequency_hz, real_part, mac;  ///< [points, modes], tracked
  std::vector<std::string> label;           ///< [modes] at the first point of line 0
  std::vector<std::string> point_label;     ///< [points · modes], row-major
  Eigen::VectorXi newton_iterations;        ///< [points]
  Eigen::VectorXd residual;                 ///< [points]
  Eigen::MatrixXd node_displacement;        ///< [points · modes, 3 · nodes] (may be empty)
  std::vector<std::string> line_message;    ///< [lines] why a line stopped early ("" if complete)
  struct Event {
    std::string kind;
    int mode_a = 0, mode_b = 0, line = 0;
    double parameter = 0.0, frequency_hz = 0.0, gap_hz = 0.0;
  };
  std::vector<Event> events;
  struct Critical {
    std::string kind, label, description;
    int mode = 0, line = 0;
    double parameter = 0.0, spin_rad_s = 0.0, pressure_pa = 0.0, bracket = 0.0;
  };
  std::vector<Critical> critical;
};

/// Provenance stored as root attributes.
struct RunInfo {
  std::string scenario_yaml;  ///< full effective input text (after --set overrides)
  std::string version;        ///< spinflate version string
  std::string command;        ///< the command line that produced the file
  std::string git_revision;   ///< source commit of the build (study/provenance.hpp)
  std::string build;          ///< build type, compiler and flags
  std::string dependencies;   ///< versions of the libraries it was built with
  std::string linear_algebra; ///< the BLAS the run loaded and the scenario's sparse factorization choices
  std::string started_utc;    ///< when the run began, ISO 8601 UTC
};

}  // namespace spinflate::output
