// Structured mesh of a closed circular cylinder in reduced ANCF shell elements (docs/theory/shell_element.md §1, §12.6).
//
// Node (i, j), i = 0..axial along the axis, j = 0..columns−1 around, has index i·columns + j.
// A closed tube has columns = circumferential: the seam is closed by sharing the j = 0 column (no
// duplicate nodes). An open section (`arc` < 2π: a cylindrical panel, the Scordelis–Lo roof's)
// has columns = circumferential + 1 and two free straight edges, j = 0 and j = circumferential.
// Element (i, j) joins nodes (i, j), (i+1, j), (i+1, j+1), (i, j+1) — the element's ξ runs along
// the axis (a = L/axial) and η around (b = 2πR/circumferential, arc length). The circumferential
// sense is chosen so that the element normal r_x × r_y points *outward* (the sign that the
// follower pressure load relies on). Nodal gradients are the same physical vectors in every
// element that shares the node: r_x = the unit axis, r_y = the unit tangent along increasing j.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace spinflate::mesh {

/// How long the nodal circumferential gradient r_y is (docs/theory/shell_element.md §12.4). ArcLength: the unit tangent,
/// so the reference metric is exact at the nodes; Tangent4: 4 tan(θ_e/4)/θ_e × the unit tangent,
/// which makes the cubic edge hug the circle (radial error 3.1e-3 R → 2.4e-5 R at 6 around).
enum class TangentScaling { ArcLength, Tangent4 };

/// Axial grading: element lengths in geometric progression, the shortest at the end(s) named,
/// `ratio` = longest / shortest (1: uniform). Wrinkles and local buckles start at the end rings,
/// where the bodies hold the wall: a graded mesh resolves them with fewer elements.
struct AxialGrading {
  enum class Toward { Both, Root, Tip };
  double ratio = 1.0;  ///< >= 1
  Toward toward = Toward::Both;
};

/// The axial element lengths (m) of a tube of `length` in `axial` elements with `grading`; they
/// sum to `length` (the last one takes the round-off).
std::vector<double> axial_element_lengths(double length, int axial, const AxialGrading& grading);

struct TubeGeometry {
  double length = 0.0;                             ///< L (m)
  double radius = 0.0;                             ///< R (m), of the mid-surface
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< centre of the ring i = 0 (m)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();   ///< unit axis direction (normalized here)
  int axial = 1;                                   ///< elements along the axis, >= 1
  int circumferential = 3;                         ///< elements around, >= 3
  TangentScaling tangent_scaling = TangentScaling::Tangent4;
  AxialGrading grading;
  /// The angle (rad) the wall spans: 0 for the closed tube, else an open section in (0, 2π) from
  /// θ = arc/2 down to −arc/2 about radial1 (the panel is symmetric about radial1).
  double arc = 0.0;
};

struct ShellMesh {
  int n_nodes = 0;
  std::vector<Eigen::Matrix<double, 9, 1>> node_coords;  ///< reference [r, r_x, r_y] per node
  std::vector<std::array<int, 4>> elements;               ///< node indices, element order 1..4
  std::vector<double> element_a, element_b;                ///< parameter lengths per element (m)
  // Tube topology, kept for constraints, labelling and post-processing.
  int axial = 0, circumferential = 0;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero(), axis = Eigen::Vector3d::UnitX();
  Eigen::Vector3d radial1 = Eigen::Vector3d::UnitZ(), radial2 = Eigen::Vector3d::UnitY();  ///< θ = 0 and 90°
  double radius = 0.0, length = 0.0;
  bool closed = true;  ///< false: an open section (TubeGeometry::arc)
  double arc = 0.0;    ///< the angle the wall spans (rad): 2π when closed
  /// Nodes per ring: circumferential when closed, circumferential + 1 on an open section.
  int columns() const { return closed ? circumferential : circumferential + 1; }
  /// Node (i, j); a closed ring wraps j, an open one takes 0 ≤ j ≤ circumferential as is.
  int node(int i, int j) const {
    return closed ? i * circumferential + ((j % circumferential) + circumferential) % circumferential
                  : i * (circumferential + 1) + j;
  }
  /// Axial length of the elements of row i (0 … axial−1).
  double row_length(int i) const { return element_a[static_cast<size_t>(i) * static_cast<size_t>(circumferential)]; }
  /// The axial length ring i (0 … axial) stands for: half of each adjacent row (the end rings half a row).
  double ring_length(int i) const {
    return 0.5 * ((i > 0 ? row_length(i - 1) : 0.0) + (i < axial ? row_length(i) : 0.0));
  }
};

/// Meshes the tube; throws std::invalid_argument for non-positive sizes, axial < 1,
/// circumferential < 3 (< 1 on an open section), a zero axis, a grading ratio below 1 or an arc
/// outside [0, 2π).
ShellMesh mesh_tube(const TubeGeometry& geometry);

}  // namespace spinflate::mesh

namespace spinflate::mesh {

/// Area (m²) enclosed by end ring `ring` (0 or mesh.axial) of a tube mesh as the elements draw it
/// (cubic Hermite arcs through the nodes): |½ ∮ (r − c) × r_η dη · axis|, Gauss-exact. This is the
/// flat cap that closes the wall exactly in the reference state (pressure_load.hpp, P3–P7).
/// Throws std::invalid_argument on an open section (no ring encloses anything).
double end_ring_area(const ShellMesh& mesh, int ring);

/// The polar angle θ (rad, in (−π, π]) of a node's reference position about the axis, from
/// radial1 toward radial2: the angle of tube.imperfection.angle and of a node load's `angle`.
double node_angle(const ShellMesh& mesh, int node);

}  // namespace spinflate::mesh
