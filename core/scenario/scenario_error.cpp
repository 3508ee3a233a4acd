#include "core/scenario/scenario_error.hpp"

#include <utility>

namespace spinflate::scenario {
namespace {

std::string compose(const std::string& location, const std::string& key_path, const std::string& problem,
                    const std::optional<std::string>& value, const std::string& allowed) {
  std::string s = location;
  if (!key_path.empty()) s += (s.empty() ? "" : ": ") + key_path;
  s += (s.empty() ? "" : ": ") + problem;
  if (value) s += "; got '" + *value + "'";
  if (!allowed.empty()) s += "; allowed: " + allowed;
  return s;
}

}  // namespace

ScenarioError::ScenarioError(std::string location, std::string key_path, std::string problem,
                             std::optional<std::string> value, std::string allowed)
    : std::runtime_error(compose(location, key_path, problem, value, allowed)),
      location_(std::move(location)),
      key_path_(std::move(key_path)),
      problem_(std::move(problem)),
      value_(std::move(value)),
      allowed_(std::move(allowed)) {}

}  // namespace spinflate::scenario
