// Write-then-rename, so that a reader never sees a half-written result file under its final
// name, and a failed run leaves nothing behind.
#pragma once

#include <functional>
#include <string>

namespace spinflate::output {

/// Calls `write(partial)` with partial = path + ".partial", then renames the partial file to
/// `path` (replacing an existing file). If `write` or the rename throws or fails, the partial
/// file is removed and the exception propagates. Throws std::runtime_error, before calling
/// `write`, when the directory of `path` does not exist.
void write_atomically(const std::string& path, const std::function<void(const std::string& partial)>& write);

/// `text` into `path` through write_atomically (the XDMF writers' output).
void write_text_atomically(const std::string& path, const std::string& text);

}  // namespace spinflate::output
