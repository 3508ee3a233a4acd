#include "core/scenario/scenario_error.hpp"

#include <utility>

namespace spinflate::scenario {
namespace {

// What the input gave, as it may be shown on one line of a terminal: control characters as
// \xNN (a raw ESC or BEL would act on the terminal, a newline would break the line) and at most
// `shown` bytes of it, with the length said (a 100 kB key is not echoed).
std::string printable(const std::string& text, std::size_t shown) {
  std::string s;
  for (std::size_t k = 0; k < text.size() && k < shown; ++k) {
    const unsigned char c = static_cast<unsigned char>(text[k]);
    if (c < 0x20 || c == 0x7f) {
      static const char* hex = "0123456789abcdef";
      s += "\\x";
      s += hex[c >> 4];
      s += hex[c & 15];
    } else {
      s += static_cast<char>(c);
    }
  }
  if (text.size() > shown) s += "... (" + std::to_string(text.size()) + " bytes)";
  return s;
}

std::string compose(const std::string& location, const std::string& key_path, const std::string& problem,
                    const std::optional<std::string>& value, const std::string& allowed) {
  std::string s = printable(location, 4096);  // a file path and line: long paths are legitimate
  if (!key_path.empty()) s += (s.empty() ? "" : ": ") + printable(key_path, 200);
  s += (s.empty() ? "" : ": ") + problem;
  if (value) s += "; got '" + printable(*value, 80) + "'";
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
