// Partial files (core/output/atomic_file.hpp: "<path>.partial.<pid>.<k>") left in a folder: a
// finished or failed run must leave none.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace spinflate::testing {

inline std::vector<std::string> partial_files(const std::filesystem::path& dir) {
  std::vector<std::string> left;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().find(".partial") != std::string::npos) left.push_back(e.path().filename().string());
  return left;
}

}  // namespace spinflate::testing
