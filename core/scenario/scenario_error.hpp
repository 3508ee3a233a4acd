// The one error type of scenario loading: a single line that names where, which key,
// what is wrong, the offending value and what would be accepted.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace spinflate::scenario {

/// what() = "<location>: <key.path>: <problem>; got '<value>'; allowed: <allowed>",
/// parts that do not apply left out. <location> is "file:line:column", just "file" when no
/// line applies, or "--set key.path=value" for a value that came from an override.
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string location, std::string key_path, std::string problem,
                std::optional<std::string> value = std::nullopt, std::string allowed = {});

  const std::string& location() const noexcept { return location_; }
  const std::string& key_path() const noexcept { return key_path_; }
  const std::string& problem() const noexcept { return problem_; }
  const std::optional<std::string>& value() const noexcept { return value_; }
  const std::string& allowed() const noexcept { return allowed_; }

 private:
  std::string location_;
  std::string key_path_;
  std::string problem_;
  std::optional<std::string> value_;
  std::string allowed_;
};

}  // namespace spinflate::scenario
