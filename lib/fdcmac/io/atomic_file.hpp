// Whole-file writes that never leave a half-written file behind: the content goes to a
// temporary file in the same directory, which is flushed, closed (checked) and renamed over
// the target (rename is atomic within one file system).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace fdcmac {

// Throws std::runtime_error naming the path on any failure; the temporary is removed. A target
// that exists and is not a regular file — a device (/dev/null, /dev/full), a FIFO, a
// directory, a symbolic link — is refused before anything is written (check_output_target):
// the rename would replace it with a regular file.
void write_file_atomically(const std::string& path, const std::string& content);

// Throws OutputTargetError "PATH: refusing to replace a <kind> with a regular file ..." when
// `path` exists and is not a regular file (lstat: a symbolic link is not followed). A missing
// target is fine. Commands call it on a user-named output before reading any input, so the
// refusal is bad input (exit 2), with nothing written.
class OutputTargetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
void check_output_target(const std::string& path);

// Whether `a` and `b` name the same existing file (device and inode, links followed): an output
// that is one of the command's inputs.
bool same_file(const std::string& a, const std::string& b);

// The temporary of `target` written by process `pid`: <dir>/.<name>.tmp-<pid>.
std::string atomic_temp_path(const std::string& target, long pid);

// Removes the temporaries in `dir` (not below it) left by processes that no longer run — a
// kill -9 between create and rename — and returns how many. A temporary of a live process
// (this one included) stays: it is being written. A missing directory holds none.
std::size_t remove_stale_temp_files(const std::string& dir);

}  // namespace fdcmac
