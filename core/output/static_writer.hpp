// The /static group of a load-path analysis (`type: static`; docs/output_format.md, "Static load
// path"). P points along the path, B loaded bodies, K frequencies per linearized point.
//
// | path                               | shape  | type | unit   | meaning |
// |------------------------------------|--------|------|--------|---------|
// | `/static/spin`, `/static/pressure` | []     | f64  | rad/s, Pa | held loads |
// | `/static/load_factor`              | [P]    | f64  | –      | μ at each path point (the loads are μ × their reference) |
// | `/static/arc_length`               | [P]    | f64  | –      | Σ‖Δq‖ along the path (m and gradients) |
// | `/static/iterations`               | [P]    | i32  | –      | corrector iterations of each step |
// | `/static/body_rotation`            | [P, B] | f64  | rad    | each loaded body's rotation about its torque's axis (about its force's axis without a torque) |
// | `/static/body_displacement`        | [P, B, 3] | f64 | m    | displacement of each loaded body's load point |
// | `/static/coordinates`              | [P, n] | f64  | m, –   | the whole state q at each point |
// | `/static/lowest_frequency_hz`      | [P, K] | f64  | Hz     | about each point (NaN where not computed; negative: a real root, see /modal) |
// | `/static/min_membrane_stress`      | [P]    | f64  | Pa     | the wall's most compressive principal membrane stress (docs/theory/wrinkling_criteria.md) |
// | `/static/buckling_ratio`           | [P]    | f64  | –      | −σ_min / classical local buckling stress (≥ 1: buckled) |
// | `/static/wrinkle_factor`           | []     | f64  | –      | first μ on the rising path where σ_min ≤ 0 (a membrane wrinkles; NaN: never) |
// | `/static/buckling_factor`          | []     | f64  | –      | first μ where the ratio reaches 1 (NaN: never) |
// | `/static/span_min_membrane_stress` | [P]    | f64  | Pa     | σ_min over the middle half of the span (element rows axial/4 … axial − axial/4) |
// | `/static/span_wrinkle_factor`      | []     | f64  | –      | first μ where that is ≤ 0 (the long tube's wrinkle, Comer–Levy; NaN: never) |
// | `/static/limit_factor`             | []     | f64  | –      | first limit point of the path (NaN: none) |
// | `/static/modal_limit_factor`       | []     | f64  | –      | μ where the lowest frequency passes through zero (NaN: it does not) |
// | `/static/limit_arc_length`, `/static/modal_limit_arc_length` | [] | f64 | – | where along the path each lies (NaN: none) |
// | `/static/reference`                | []     | f64  | –      | the scenario's closed-form limit factor (only when given) |
// | `/static/load_torque`, `/static/load_force` | [B, 3] | f64 | N m, N | the reference loads |
// | `/static/load_body`                | [B]    | string | –    | their bodies |
// | `/static/node_displacement`        | [P, L, 3] | f64 | m    | displacement of each loaded tube node (L node loads; only with node loads) |
// | `/static/node_load_force`          | [L, 3] | f64  | N      | the node loads' reference forces (only with node loads) |
// | `/static/node_load_node`           | [L]    | i32  | –      | their nodes (mesh node index: ring × columns + j) |
// | `/static/gravity`                  | [3]    | f64  | m/s²   | the own weight's acceleration at μ = 1 (only with `gravity`) |
// | `/static/probe_displacement`       | [P, W, 3] | f64 | m    | displacement of each probed tube node (W `probes`; only with probes) |
// | `/static/probe_node`               | [W]    | i32  | –      | their nodes (ring × columns + j) |
// | `/static/support_reaction`         | [P, S, 3] | f64 | N    | the force each moved support exerts on the structure (S rings with a prescribed displacement; only with them) |
// | `/static/support_ring`             | [S]    | i32  | –      | their rings |
// | `/static@status`                   | –      | string | –    | `complete`, `limit point`, `linear` (`linear: true`: one linear solve) or why the path stopped |
// The body datasets (`body_rotation`, `body_displacement`, `load_torque`, `load_force`,
// `load_body`) are written only when the path has body loads.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/output/results.hpp"

namespace spinflate::output {

struct StaticData {
  double spin = 0.0, pressure = 0.0;
  std::vector<double> load_factor, arc_length;
  std::vector<int> iterations;
  int bodies = 0, coordinates = 0, modes = 0;
  std::vector<double> body_rotation;      ///< [P × B] row-major
  std::vector<double> body_displacement;  ///< [P × B × 3]
  std::vector<double> q;                  ///< [P × n]
  std::vector<double> lowest_frequency_hz;  ///< [P × K]
  std::vector<double> min_membrane_stress, buckling_ratio;  ///< [P]: the wall's most compressive σ_min (Pa), −σ_min/σ_cl
  double wrinkle_factor = 0.0, buckling_factor = 0.0;        ///< first μ of σ_min ≤ 0 and of ratio ≥ 1 (NaN: none)
  std::vector<double> span_min_membrane_stress;              ///< [P]: σ_min over the middle half of the span (Pa)
  double span_wrinkle_factor = 0.0;                          ///< first μ where that is ≤ 0 (NaN: never)
  double limit_factor = 0.0, modal_limit_factor = 0.0;  ///< NaN: none
  double limit_arc_length = 0.0, modal_limit_arc_length = 0.0;  ///< where along the path (NaN: none)
  std::optional<double> reference;
  std::vector<double> load_torque, load_force;  ///< [B × 3]
  std::vector<std::string> load_body;
  int nodes = 0;                           ///< L: node loads
  std::vector<double> node_displacement;   ///< [P × L × 3]
  std::vector<double> node_load_force;     ///< [L × 3]
  std::vector<int> node_load_node;         ///< [L]
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< m/s² at μ = 1 (zero: none)
  std::vector<int> probe_node;             ///< [W] watched tube nodes
  std::vector<double> probe_displacement;  ///< [P × W × 3]
  std::vector<int> support_ring;           ///< [S] rings whose support moves (tube.supports displacement)
  std::vector<double> support_reaction;    ///< [P × S × 3] the force each exerts on the structure (N)
  std::string status;
};

/// Writes `path` atomically: root attributes, /mesh and /static.
void write_static_h5(const std::string& path, const RunInfo& run, const MeshData& mesh, const StaticData& data);

}  // namespace spinflate::output
