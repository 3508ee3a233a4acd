// The dynamic check of the modal critical point (issue #5 item 9, seed §3.1): the same structure
// swept over spin (a thruster spin-up) or pressure (a pressure ramp) with both linearizations
// (docs/theory/model_facts.md §4), and the first critical point of each beside the onset seen in the time domain.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "core/model/system_model.hpp"
#include "core/scenario/scenario_spec.hpp"

namespace spinflate::study {

struct CrossCheckMethod {
  std::string linearization;  ///< "correct" or "seed"
  bool found = false;         ///< a critical point in the range
  double value = 0.0;         ///< its parameter (rad/s or Pa)
  std::string kind, label, description;
  std::string message;        ///< why the sweep stopped early ("" if it reached the end)
  std::vector<std::string> at_start;  ///< roots already unstable at the first value (labels)
  std::vector<std::string> others;    ///< later critical points, "kind at value (label)"
};

struct CrossCheck {
  bool over_spin = true;      ///< false: over pressure
  double fixed = 0.0;         ///< the other parameter (Pa or rad/s)
  double from = 0.0, to = 0.0;
  std::vector<CrossCheckMethod> methods;
  double seconds = 0.0;
};

/// The sweeps: over spin 0 … `to` at the run's initial pressure when the run spins up (thrusters
/// or a spin profile), else over pressure 0 … `to` at its initial spin; `points` values.
CrossCheck modal_cross_check(const model::SystemModel& system, const scenario::TransientAnalysisSpec& t, double to,
                             int points, std::ostream& log);

/// Lines for people: each method's first critical point (or "none up to …") beside the onset
/// (`onset` < 0: none observed up to `reached`), and their relative difference.
std::vector<std::string> cross_check_lines(const CrossCheck& c, double onset, double reached);

}  // namespace spinflate::study
