// Whole-file writes that never leave a half-written file behind: the content goes to a
// temporary file in the same directory, which is flushed, closed (checked) and renamed over
// the target (rename is atomic within one file system).
#pragma once

#include <string>

namespace fdcmac {

// Throws std::runtime_error naming the path on any failure; the temporary is removed.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace fdcmac
