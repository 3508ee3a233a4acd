// Names of the files a study writes beside its main result: the .xmf of an .h5, an onset run's
// own file, the bare name an .xmf refers to its .h5 by.
#pragma once

#include <string>

namespace spinflate::study {

/// `path` with its extension (after the last '.' of the last component) replaced by `ext`, or
/// with `ext` appended when it has none: replace_extension("out/run.h5", ".xmf") = "out/run.xmf".
inline std::string replace_extension(const std::string& path, const std::string& ext) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + ext;
  return path.substr(0, dot) + ext;
}

/// The last component of `path`.
inline std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace spinflate::study
