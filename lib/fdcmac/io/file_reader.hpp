// The one whole-file reader. Read errors are detected and named: `text << in.rdbuf()` does not
// set bad() when read() fails (a directory, /proc/self/mem, an I/O error), so a failed read would
// look like a short or empty file. Reads with read(2) until end of file, so pipes, process
// substitutions (/dev/fd/N), FIFOs and standard input ("-") work; each file is read exactly once.
#pragma once

#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

namespace fdcmac {

// Thrown with a message "PATH: cannot open WHAT: <errno text>" or "PATH: cannot read WHAT: ...".
class FileReadError : public std::runtime_error {
 public:
  explicit FileReadError(const std::string& message) : std::runtime_error(message) {}
};

// The whole file as bytes; "-" is standard input. `what` names the file's role in the message
// ("config file", "file"). More than `max_bytes` is a read error (a bound for inputs that
// should be small, read from a pipe that may never end).
std::string read_file(const std::string& path, const std::string& what = "file",
                      std::size_t max_bytes = std::numeric_limits<std::size_t>::max());

}  // namespace fdcmac
