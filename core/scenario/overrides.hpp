// `--set key.path=value` overrides, applied to the parsed tree before typed loading so that
// overridden values pass exactly the same validation as values written in the file.
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

namespace spinflate::scenario {

/// One parsed override.
struct Override {
  std::vector<std::string> keys;  ///< the path split at dots, each non-empty
  std::string path;               ///< "tube.mesh.axial"
  std::string value_text;         ///< the text after '=', parsed as a YAML scalar or flow node
  std::string location() const { return "--set " + path + "=" + value_text; }
};

/// Splits "key.path=value". Throws ScenarioError for a missing '=' or an empty key.
Override parse_override(const std::string& text);

/// Applies each override in order to `root` (a map). Every key on the path but the last must
/// already exist and be a map; the last may be new (validation later rejects unknown keys).
/// Returns key path -> "--set key.path=value", later overrides of a path replacing earlier ones.
/// Throws ScenarioError, located at the override, when a path cannot be applied.
std::map<std::string, std::string> apply_overrides(YAML::Node& root, const std::vector<std::string>& overrides);

}  // namespace spinflate::scenario
