// Readers for the rigid-body parts of a scenario: the `bodies:` list and `tube.ends`.
#pragma once

#include <vector>

#include "core/scenario/scenario_spec.hpp"
#include "core/scenario/yaml_reader.hpp"

namespace spinflate::scenario {

/// `bodies:` — a sequence of body maps; names must be unique.
std::vector<BodySpec> read_bodies(const ValueReader& list);

/// `joints:` — a sequence of {type: spherical, bodies: [A, B], point: [x, y, z]}, A and B two
/// different names of `bodies`.
std::vector<JointSpec> read_joints(const ValueReader& list, const std::vector<BodySpec>& bodies);

/// `tube.ends:` — {root: NAME, tip: NAME}, each naming one of `bodies` (or `free`).
TubeEndsSpec read_tube_ends(const ValueReader& value, const std::vector<BodySpec>& bodies);

}  // namespace spinflate::scenario
