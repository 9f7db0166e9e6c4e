// The one whole-file reader. Read errors are detected and named: `text << in.rdbuf()` does not
// set bad() when read() fails (a directory, /proc/self/mem, an I/O error), so a failed read would
// look like a short or empty file. Reads with read(2) until end of file, so pipes, process
// substitutions (/dev/fd/N) and /dev/stdin work; each file is read exactly once.
#pragma once

#include <stdexcept>
#include <string>

namespace fdcmac {

// Thrown with a message "PATH: cannot open WHAT: <errno text>" or "PATH: cannot read WHAT: ...".
class FileReadError : public std::runtime_error {
 public:
  explicit FileReadError(const std::string& message) : std::runtime_error(message) {}
};

// The whole file as bytes. `what` names the file's role in the message ("config file", "file").
std::string read_file(const std::string& path, const std::string& what = "file");

}  // namespace fdcmac
