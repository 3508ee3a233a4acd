#include "core/output/atomic_file.hpp"

#include <fstream>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace spinflate::output {

void write_atomically(const std::string& path, const std::function<void(const std::string& partial)>& write) {
  // Checked up front because the libraries' own messages for this case are obscure.
  const std::filesystem::path directory = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!directory.empty() && !std::filesystem::is_directory(directory, ec)) {
    throw std::runtime_error("cannot write '" + path + "': directory '" + directory.string() + "' does not exist");
  }
  const std::string partial = path + ".partial";
  try {
    write(partial);
    if (std::rename(partial.c_str(), path.c_str()) != 0) {
      throw std::runtime_error("cannot rename '" + partial + "' to '" + path + "': " + std::strerror(errno));
    }
  } catch (...) {
    std::remove(partial.c_str());
    throw;
  }
}

void write_text_atomically(const std::string& path, const std::string& text) {
  write_atomically(path, [&](const std::string& partial) {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot create '" + partial + "'");
    out << text;
    out.close();
    if (!out) throw std::runtime_error("cannot write '" + partial + "'");
  });
}

}  // namespace spinflate::output
