#include "core/scenario/yaml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace spinflate::scenario {
namespace {

// Error messages are one line; long flow maps are cut so the line stays readable.
constexpr std::size_t kMaxQuotedLength = 80;

std::string one_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  if (s.size() > kMaxQuotedLength) s = s.substr(0, kMaxQuotedLength - 3) + "...";
  return s;
}

// yaml-cpp gives the tag "!" to quoted scalars and "?" to plain ones; only plain scalars
// may be numbers or booleans, so `length: "3"` is reported rather than silently accepted.
bool is_plain(const YAML::Node& node) { return node.IsScalar() && node.Tag() != "!"; }

std::string type_name(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Null: return "no value";
    case YAML::NodeType::Scalar: return is_plain(node) ? "a scalar" : "a quoted string";
    default: return "nothing";
  }
}

std::string join_keys(const std::vector<std::string>& keys) {
  std::string s;
  for (const auto& k : keys) s += (s.empty() ? "" : ", ") + k;
  return s;
}

}  // namespace

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitute = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitute});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string join_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// ---------------------------------------------------------------------------------------------
ReadContext::ReadContext(std::string source_name, std::map<std::string, std::string> override_locations)
    : source_name_(std::move(source_name)), override_locations_(std::move(override_locations)) {}

const std::string* ReadContext::override_for(const std::string& path) const {
  // The longest overridden path that is `path` itself or one of its ancestors.
  const std::string* best = nullptr;
  std::size_t best_length = 0;
  for (const auto& [overridden, location] : override_locations_) {
    const bool same = path == overridden;
    const bool below = path.size() > overridden.size() && path.compare(0, overridden.size(), overridden) == 0 &&
                       (path[overridden.size()] == '.' || path[overridden.size()] == '[');
    if ((same || below) && overridden.size() >= best_length) {
      best = &location;
      best_length = overridden.size();
    }
  }
  return best;
}

std::string ReadContext::location(const std::string& path, const YAML::Mark& mark) const {
  if (const std::string* o = override_for(path)) return *o;
  if (mark.is_null()) return source_name_;
  return source_name_ + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

void ReadContext::record_origin(const std::string& path, const YAML::Mark& mark) {
  if (const std::string* o = override_for(path)) {
    origins_[path] = *o;
  } else if (mark.is_null()) {
    origins_[path] = source_name_;
  } else {
    origins_[path] = source_name_ + ":" + std::to_string(mark.line + 1);
  }
}

void ReadContext::fail(const std::string& path, const YAML::Mark& mark, const std::string& problem,
                       std::optional<std::string> value, const std::string& allowed) const {
  throw ScenarioError(location(path, mark), path, problem, std::move(value), allowed);
}

// ---------------------------------------------------------------------------------------------
ValueReader::ValueReader(ReadContext& ctx, YAML::Node node, std::string path, YAML::Mark key_mark)
    : ctx_(&ctx), node_(std::move(node)), path_(std::move(path)), key_mark_(key_mark) {}

std::string ValueReader::text() const {
  if (node_.IsScalar()) return one_line(node_.Scalar());
  if (node_.IsNull() || !node_.IsDefined()) return "";
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << node_;
  return one_line(out.c_str());
}

void ValueReader::fail(const std::string& problem, const std::string& allowed) const {
  ctx_->fail(path_, node_.Mark(), problem, text(), allowed);
}

void ValueReader::require_scalar(const std::string& expected) const {
  if (node_.IsNull()) ctx_->fail(path_, absent_mark(), "has no value", std::nullopt, expected);
  if (!node_.IsScalar()) fail("expected " + expected + ", found " + type_name(node_), expected);
}

bool ValueReader::is_plain_scalar(const std::string& word) const {
  return is_plain(node_) && node_.Scalar() == word;
}

std::optional<double> ValueReader::parse_number() const {
  if (!is_plain(node_)) return std::nullopt;
  std::string s = node_.Scalar();
  // YAML 1.2 core schema spellings of the special values.
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return std::numeric_limits<double>::quiet_NaN();
  bool negative = false;
  std::string body = s;
  if (!body.empty() && (body[0] == '+' || body[0] == '-')) {
    negative = body[0] == '-';
    body = body.substr(1);
  }
  if (body == ".inf" || body == ".Inf" || body == ".INF") {
    const double inf = std::numeric_limits<double>::infinity();
    return negative ? -inf : inf;
  }
  // from_chars is locale-independent, unlike strtod and iostreams. It also understands
  // "inf"/"nan", which we refuse as numbers: YAML spells them .inf/.nan.
  if (body.empty() || !(std::isdigit(static_cast<unsigned char>(body[0])) || body[0] == '.')) return std::nullopt;
  double value = 0.0;
  const char* first = body.data();
  const char* last = body.data() + body.size();
  const auto [end, ec] = std::from_chars(first, last, value, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) return negative ? -std::numeric_limits<double>::infinity()
                                                            : std::numeric_limits<double>::infinity();
  if (ec != std::errc() || end != last) return std::nullopt;
  return negative ? -value : value;
}

double ValueReader::as_double() const {
  require_scalar("a number");
  const std::optional<double> value = parse_number();
  if (!value) fail(is_plain(node_) ? "expected a number" : "expected a number, found a quoted string", "a number");
  if (!std::isfinite(*value)) fail("must be a finite number", "a finite number");
  record();
  return *value;
}

int ValueReader::as_int() const {
  require_scalar("an integer");
  // Parsed here rather than with yaml-cpp, whose conversion reads "010" as octal 8.
  const std::string& s = node_.Scalar();
  long long value = 0;
  bool ok = is_plain(node_) && !s.empty();
  if (ok) {
    const char* first = s.data() + (s[0] == '+' ? 1 : 0);
    const char* last = s.data() + s.size();
    const auto [end, ec] = std::from_chars(first, last, value, 10);
    ok = ec == std::errc() && end == last;
  }
  if (!ok || value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max()) {
    fail("expected an integer", "an integer");
  }
  record();
  return static_cast<int>(value);
}

bool ValueReader::as_bool() const {
  require_scalar("true or false");
  const std::string& s = node_.Scalar();
  if (is_plain(node_)) {
    if (s == "true" || s == "True" || s == "TRUE") {
      record();
      return true;
    }
    if (s == "false" || s == "False" || s == "FALSE") {
      record();
      return false;
    }
  }
  fail("expected a boolean", "true or false");
}

std::string ValueReader::as_string() const {
  require_scalar("a string");
  record();
  return node_.Scalar();
}

Eigen::Vector3d ValueReader::as_vector3() const {
  const std::string expected = "a sequence of 3 numbers, e.g. [0.0, 0.0, 1.0]";
  if (node_.IsNull()) ctx_->fail(path_, absent_mark(), "has no value", std::nullopt, expected);
  if (!node_.IsSequence()) fail("expected a sequence of 3 numbers, found " + type_name(node_), expected);
  if (node_.size() != 3) fail("expected 3 numbers, found " + std::to_string(node_.size()), expected);
  Eigen::Vector3d v;
  const std::vector<ValueReader> items = as_sequence();
  for (int i = 0; i < 3; ++i) v[i] = items[static_cast<std::size_t>(i)].as_double();
  record();
  return v;
}

MapReader ValueReader::as_map() const {
  if (node_.IsNull()) ctx_->fail(path_, absent_mark(), "has no value", std::nullopt, "a map of keys");
  if (!node_.IsMap()) fail("expected a map, found " + type_name(node_), "a map of keys");
  return MapReader(*ctx_, node_, path_, absent_mark());
}

std::vector<ValueReader> ValueReader::as_sequence() const {
  if (node_.IsNull()) ctx_->fail(path_, absent_mark(), "has no value", std::nullopt, "a sequence");
  if (!node_.IsSequence()) fail("expected a sequence, found " + type_name(node_), "a sequence");
  std::vector<ValueReader> items;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    items.emplace_back(*ctx_, node_[i], path_ + "[" + std::to_string(i) + "]");
  }
  return items;
}

// ---------------------------------------------------------------------------------------------
MapReader::MapReader(ReadContext& ctx, const YAML::Node& node, std::string path, YAML::Mark key_mark)
    : ctx_(&ctx), path_(std::move(path)), key_mark_(key_mark) {
  // Entries are copied out once: lookups on a const list never insert (yaml-cpp's
  // non-const operator[] would), and duplicate keys, which yaml-cpp accepts, are caught.
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) {
      ctx_->fail(path_, key.Mark(), "map keys must be plain names", ValueReader(ctx, key, path_).text());
    }
    const std::string name = key.Scalar();
    if (!index_.emplace(name, entries_.size()).second) {
      ctx_->fail(child_path(name), key.Mark(), "duplicate key", std::nullopt, "each key at most once per map");
    }
    entries_.push_back(Entry{name, it->second, key.Mark()});
  }
}

std::string MapReader::child_path(const std::string& key) const { return join_path(path_, key); }

const MapReader::Entry* MapReader::find(const std::string& key) const {
  const auto it = index_.find(key);
  return it == index_.end() ? nullptr : &entries_[it->second];
}

void MapReader::expect_keys(const std::vector<std::string>& allowed) {
  for (const Entry& e : entries_) {
    if (std::find(allowed.begin(), allowed.end(), e.key) != allowed.end()) continue;
    std::string problem = "unknown key";
    std::size_t best = 3;  // suggest only within edit distance 2
    for (const auto& a : allowed) {
      const std::size_t d = edit_distance(e.key, a);
      if (d < best) {
        best = d;
        problem = "unknown key (did you mean '" + a + "'?)";
      }
    }
    const std::string where = path_.empty() ? "at the top level" : "in '" + path_ + "'";
    ctx_->fail(child_path(e.key), e.key_mark, problem, e.key, join_keys(allowed) + " (" + where + ")");
  }
}

bool MapReader::has(const std::string& key) const { return find(key) != nullptr; }

ValueReader MapReader::required(const std::string& key) {
  const Entry* e = find(key);
  if (e == nullptr) ctx_->fail(child_path(key), key_mark_, "required key '" + key + "' is missing");
  consumed_.insert(key);
  return ValueReader(*ctx_, e->value, child_path(key), e->key_mark);
}

std::optional<ValueReader> MapReader::optional(const std::string& key) {
  const Entry* e = find(key);
  if (e == nullptr) return std::nullopt;
  consumed_.insert(key);
  return ValueReader(*ctx_, e->value, child_path(key), e->key_mark);
}

void MapReader::finish() const {
  for (const Entry& e : entries_) {
    if (consumed_.count(e.key) == 0) {
      throw std::logic_error("scenario loader: key '" + child_path(e.key) + "' was accepted but never read");
    }
  }
}

}  // namespace spinflate::scenario
