#include "core/scenario/overrides.hpp"

#include "core/scenario/scenario_error.hpp"

#include <iterator>

namespace spinflate::scenario {
namespace {

// Looks a key up without inserting it (yaml-cpp's non-const operator[] inserts).
YAML::Node child_of(const YAML::Node& map, const std::string& key) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

}  // namespace

Override parse_override(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) {
    throw ScenarioError("--set " + text, "", "an override needs the form key.path=value", text,
                        "key.path=value, e.g. tube.mesh.axial=30");
  }
  Override o;
  o.path = text.substr(0, eq);
  o.value_text = text.substr(eq + 1);
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = o.path.find('.', start);
    const std::string key = o.path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (key.empty()) {
      throw ScenarioError(o.location(), o.path, "empty key in the override path", o.path,
                          "map keys joined by single dots, e.g. tube.material.density");
    }
    o.keys.push_back(key);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return o;
}

std::map<std::string, std::string> apply_overrides(YAML::Node& root, const std::vector<std::string>& overrides) {
  std::map<std::string, std::string> locations;
  for (const std::string& text : overrides) {
    const Override o = parse_override(text);
    YAML::Node value;
    try {
      value = YAML::Load(o.value_text);
    } catch (const YAML::ParserException& e) {
      throw ScenarioError(o.location(), o.path, "the value is not valid YAML (" + e.msg + ")", o.value_text);
    }
    // Walk with reset(): assigning one YAML::Node to another overwrites the referenced
    // node's content, which here would clobber the tree.
    YAML::Node parent;
    parent.reset(root);
    std::string walked;
    for (std::size_t i = 0; i + 1 < o.keys.size(); ++i) {
      if (parent.IsSequence()) {
        // A number picks an item of a list (analyses.0.linearization); the path is then written
        // the way the loader names it, analyses[0].linearization.
        const std::string& key = o.keys[i];
        const bool digits = !key.empty() && key.size() <= 9 && key.find_first_not_of("0123456789") == std::string::npos;
        if (!digits || std::stoul(key) >= parent.size())
          throw ScenarioError(o.location(), o.path,
                              "'" + walked + "' is a list of " + std::to_string(parent.size()) + " items; '" + key +
                                  "' is not an index into it",
                              std::nullopt, "0 to " + std::to_string(parent.size() - 1));
        YAML::Node item = parent[std::stoul(key)];
        walked += "[" + key + "]";
        if (!item.IsMap())
          throw ScenarioError(o.location(), o.path, "'" + walked + "' is not a map, so no key can be set in it");
        parent.reset(item);
        continue;
      }
      const std::string next_path = walked.empty() ? o.keys[i] : walked + "." + o.keys[i];
      YAML::Node next = child_of(parent, o.keys[i]);
      if (!next.IsDefined()) {
        throw ScenarioError(o.location(), o.path, "'" + next_path + "' does not exist",
                            std::nullopt, "--set may add a key only to a map that exists");
      }
      if (!next.IsMap() && !(next.IsSequence() && i + 2 < o.keys.size())) {
        throw ScenarioError(o.location(), o.path, "'" + next_path + "' is not a map, so no key can be set in it");
      }
      parent.reset(next);
      walked = next_path;
    }
    if (!parent.IsMap()) {
      throw ScenarioError(o.location(), o.path, "the scenario is not a map, so no key can be set in it");
    }
    parent[o.keys.back()] = value;
    const std::string path = walked.empty() ? o.keys.back() : walked + "." + o.keys.back();
    // Values below a replaced node now come from this override, not from earlier ones.
    for (auto it = locations.begin(); it != locations.end();) {
      const bool below = it->first.size() > path.size() && it->first.compare(0, path.size(), path) == 0 &&
                         (it->first[path.size()] == '.' || it->first[path.size()] == '[');
      it = below ? locations.erase(it) : std::next(it);
    }
    locations[path] = o.location();
  }
  return locations;
}

}  // namespace spinflate::scenario
