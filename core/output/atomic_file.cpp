#include "core/output/atomic_file.hpp"

#include <unistd.h>

#include <atomic>
#include <fstream>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace spinflate::output {

std::string partial_name(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  return path + ".partial." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

void check_replaceable(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (ec || !fs::exists(st) || fs::is_regular_file(st)) return;
  const char* what = fs::is_symlink(st)     ? "a symbolic link"
                     : fs::is_directory(st) ? "a directory"
                     : fs::is_fifo(st)      ? "a FIFO"
                     : fs::is_character_file(st) || fs::is_block_file(st) ? "a device"
                                                                          : "not a regular file";
  throw std::runtime_error("will not write '" + path + "': it exists and is " + what +
                           " (results replace regular files only)");
}


void write_atomically(const std::string& path, const std::function<void(const std::string& partial)>& write) {
  // Checked up front because the libraries' own messages for this case are obscure.
  const std::filesystem::path directory = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!directory.empty() && !std::filesystem::is_directory(directory, ec)) {
    throw std::runtime_error("cannot write '" + path + "': directory '" + directory.string() + "' does not exist");
  }
  check_replaceable(path);
  const std::string partial = partial_name(path);
  try {
    write(partial);
    if (std::rename(partial.c_str(), path.c_str()) != 0)
      throw std::runtime_error("cannot rename '" + partial + "' to '" + path + "': " + std::strerror(errno));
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
