// Whole-file writes that never leave a half-written file behind: the content goes to a
// temporary file in the same directory, which is flushed, closed (checked) and renamed over
// the target (rename is atomic within one file system).
#pragma once

#include <cstddef>
#include <string>

namespace fdcmac {

// Throws std::runtime_error naming the path on any failure; the temporary is removed.
void write_file_atomically(const std::string& path, const std::string& content);

// The temporary of `target` written by process `pid`: <dir>/.<name>.tmp-<pid>.
std::string atomic_temp_path(const std::string& target, long pid);

// Removes the temporaries in `dir` (not below it) left by processes that no longer run — a
// kill -9 between create and rename — and returns how many. A temporary of a live process
// (this one included) stays: it is being written. A missing directory holds none.
std::size_t remove_stale_temp_files(const std::string& dir);

}  // namespace fdcmac
