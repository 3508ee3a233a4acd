// Small typed readers shared by the section readers: each states its allowed range once, in
// the words the error message shows.
#pragma once

#include <optional>
#include <sstream>
#include <string>

#include "core/scenario/yaml_reader.hpp"

namespace spinflate::scenario {

inline std::string number_text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

inline double read_positive(MapReader& map, const std::string& key, const std::string& unit) {
  const ValueReader v = map.required(key);
  const double x = v.as_double();
  if (!(x > 0.0)) v.fail("must be positive", "a number > 0 (" + unit + ")");
  return x;
}

/// A required number in [lowest, highest] (unit for the message). The bounds are the physical
/// scope of the program, checked before anything is built (issue #13: a length or a modulus of
/// 1e300 failed later with solver text, a 1e-12 m tube "worked" at 3e18 Hz).
inline double read_in_scope(MapReader& map, const std::string& key, const std::string& unit, double lowest,
                            double highest) {
  const ValueReader v = map.required(key);
  const double x = v.as_double();
  if (!(x >= lowest && x <= highest))
    v.fail(x > 0.0 ? "outside the range this program is built for" : "must be positive",
           "a number in [" + number_text(lowest) + ", " + number_text(highest) + "] (" + unit + ")");
  return x;
}

inline int read_int_at_least(MapReader& map, const std::string& key, int lowest, std::optional<int> fallback) {
  const std::optional<ValueReader> v = fallback ? map.optional(key) : std::optional<ValueReader>(map.required(key));
  if (!v) return *fallback;
  const int n = v->as_int();
  if (n < lowest) v->fail("must be at least " + std::to_string(lowest), "an integer >= " + std::to_string(lowest));
  return n;
}

inline int read_int_in(MapReader& map, const std::string& key, int lowest, int highest, int fallback) {
  const std::optional<ValueReader> v = map.optional(key);
  if (!v) return fallback;
  const int n = v->as_int();
  if (n < lowest || n > highest) {
    v->fail("out of range", "an integer in [" + std::to_string(lowest) + ", " + std::to_string(highest) + "]");
  }
  return n;
}

}  // namespace spinflate::scenario
