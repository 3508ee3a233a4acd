// Write-then-rename, so that a reader never sees a half-written result file under its final
// name, and a failed run leaves nothing behind.
#pragma once

#include <functional>
#include <string>

namespace spinflate::output {

/// Calls `write(partial)` with partial = partial_name(path), then renames the partial file to
/// `path` (replacing an existing regular file). If `write` or the rename throws or fails, the
/// partial file is removed and the exception propagates. Throws std::runtime_error, before
/// calling `write`, when the directory of `path` does not exist or check_replaceable fails.
void write_atomically(const std::string& path, const std::function<void(const std::string& partial)>& write);

/// "<path>.partial.<pid>.<k>": a name no other process (and no other write of this one) uses, so
/// that two runs writing one file never share or delete each other's partial file.
std::string partial_name(const std::string& path);

/// Throws std::runtime_error when `path` exists and is not a regular file (a symbolic link, a
/// device, a FIFO, a directory): results never replace those.
void check_replaceable(const std::string& path);

/// `text` into `path` through write_atomically (the XDMF writers' output).
void write_text_atomically(const std::string& path, const std::string& text);

}  // namespace spinflate::output
