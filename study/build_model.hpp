// Scenario → model: builds only what the scenario names (docs/theory/model_facts.md §5.1): a lone tube becomes a
// ShellModel; bodies and tube ends make a SystemModel with the joints and rigidity conditions.
#pragma once

#include "core/model/shell_model.hpp"
#include "core/model/system_model.hpp"
#include "core/scenario/scenario_spec.hpp"

namespace spinflate::study {

/// The tube alone.
model::ShellModel build_tube(const scenario::ScenarioSpec& spec);

/// True when the scenario needs the rigid–flexible system (it has bodies or joined tube ends).
bool needs_system(const scenario::ScenarioSpec& spec);

/// Tube + bodies + constraints. For each body: `fixed` → its 12 coordinates held (no rigidity
/// rows, which would be redundant); otherwise the six rigidity conditions, plus for `revolute`
/// the five rows of a fixed axis. Each joined tube end: every ring node pinned to its body.
/// Throws std::invalid_argument naming the body when its NCF frame is degenerate.
model::SystemModel build_system(const scenario::ScenarioSpec& spec);

}  // namespace spinflate::study
