// Walks a parsed YAML tree while keeping, for every node, its key path and source mark, so
// that each error can say where it is ("free_tube.yaml:7:14: tube.thickness: ...").
//
// Three pieces:
//  - ReadContext: per load; knows the source name, which paths came from --set overrides,
//    and records where every value that was read came from.
//  - ValueReader: one node; typed conversions that reject anything but the exact type
//    (a quoted "3" is not a number, 6.5 is not an integer, .nan is not finite).
//  - MapReader: one map; declares its allowed keys (unknown keys are errors, with a
//    did-you-mean), hands out children and records which keys were consumed.
#pragma once

#include "core/scenario/scenario_error.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace spinflate::scenario {

/// State shared by all readers of one load. Not copyable: readers hold a reference.
class ReadContext {
 public:
  /// `override_locations`: key path -> "--set key.path=value" for every applied override.
  ReadContext(std::string source_name, std::map<std::string, std::string> override_locations);
  ReadContext(const ReadContext&) = delete;
  ReadContext& operator=(const ReadContext&) = delete;

  /// "file:line:column" for a node at `path` with `mark`; the override text when `path`
  /// lies at or below an overridden path; the bare source name when the mark is unknown.
  std::string location(const std::string& path, const YAML::Mark& mark) const;

  /// Notes that the value at `path` was read (for ScenarioSpec::origin).
  void record_origin(const std::string& path, const YAML::Mark& mark);
  const std::map<std::string, std::string>& origins() const { return origins_; }

  [[noreturn]] void fail(const std::string& path, const YAML::Mark& mark, const std::string& problem,
                         std::optional<std::string> value = std::nullopt,
                         const std::string& allowed = {}) const;

 private:
  const std::string* override_for(const std::string& path) const;

  std::string source_name_;
  std::map<std::string, std::string> override_locations_;
  std::map<std::string, std::string> origins_;
};

class MapReader;

/// One node of the tree with its key path. Cheap to copy (YAML::Node is a handle).
class ValueReader {
 public:
  /// `key_mark`: where the key that holds this value is written; it locates errors about
  /// what is absent (a missing value, a key missing from this map). Null for sequence items.
  ValueReader(ReadContext& ctx, YAML::Node node, std::string path, YAML::Mark key_mark = YAML::Mark::null_mark());

  const std::string& path() const { return path_; }
  YAML::Mark mark() const { return node_.Mark(); }
  bool is_null() const { return node_.IsNull(); }
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }

  /// A finite real number written as a plain (unquoted) scalar.
  double as_double() const;
  /// A plain base-10 integer that fits in `int`.
  int as_int() const;
  /// true / false (also True, TRUE, False, FALSE).
  bool as_bool() const;
  /// Any scalar, plain or quoted.
  std::string as_string() const;
  /// A sequence of exactly three finite numbers.
  Eigen::Vector3d as_vector3() const;
  /// The value that `choices` pairs with this string; any other string fails with `problem`
  /// and the `allowed` text.
  template <class E>
  E as_choice(std::initializer_list<std::pair<const char*, E>> choices, const std::string& problem,
              const std::string& allowed) const {
    const std::string s = as_string();
    for (const auto& c : choices)
      if (s == c.first) return c.second;
    fail(problem, allowed);
  }
  MapReader as_map() const;
  /// The items of a sequence, with paths "<path>[i]".
  std::vector<ValueReader> as_sequence() const;

  /// The number in a plain scalar, or nullopt if it is not one; NaN and inf are returned
  /// as such (YAML .nan, .inf, -.inf) so callers decide how to reject them.
  std::optional<double> parse_number() const;
  /// True when the node is the plain scalar `word`.
  bool is_plain_scalar(const std::string& word) const;

  /// The node as it would be quoted in an error message (one line, shortened).
  std::string text() const;

  /// Throws a ScenarioError at this node, quoting its value.
  [[noreturn]] void fail(const std::string& problem, const std::string& allowed = {}) const;

 private:
  void require_scalar(const std::string& expected) const;
  void record() const { ctx_->record_origin(path_, node_.Mark()); }
  YAML::Mark absent_mark() const { return key_mark_.is_null() ? node_.Mark() : key_mark_; }

  ReadContext* ctx_;
  YAML::Node node_;
  std::string path_;
  YAML::Mark key_mark_;
};

/// One map of the tree. `key_mark` is the mark of the key that introduced the map (or the
/// map's own mark for the root); it locates "missing key" errors.
class MapReader {
 public:
  MapReader(ReadContext& ctx, const YAML::Node& node, std::string path, YAML::Mark key_mark);

  /// Rejects every key not in `allowed` (naming the allowed ones and the nearest one).
  void expect_keys(const std::vector<std::string>& allowed);

  bool has(const std::string& key) const;
  ValueReader required(const std::string& key);
  std::optional<ValueReader> optional(const std::string& key);

  /// Guards against loader bugs: every key that expect_keys allowed and that is present
  /// must have been read. Throws std::logic_error otherwise.
  void finish() const;

  const std::string& path() const { return path_; }

 private:
  struct Entry {
    std::string key;
    YAML::Node value;
    YAML::Mark key_mark;
  };
  const Entry* find(const std::string& key) const;
  std::string child_path(const std::string& key) const;

  ReadContext* ctx_;
  std::string path_;
  YAML::Mark key_mark_;
  std::vector<Entry> entries_;              ///< in the file's order (messages name the first offender)
  std::map<std::string, std::size_t> index_;  ///< key → its entry: lookups and the duplicate check in log time
  std::set<std::string> consumed_;
};

/// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);

/// "a.b" + "c" -> "a.b.c"; "" + "c" -> "c".
std::string join_path(const std::string& parent, const std::string& key);

}  // namespace spinflate::scenario
