// The one whole-file reader for every input (configs, robot descriptions, path CSVs, sweep
// files, results). Read errors are detected and named: `text << in.rdbuf()` does not set bad()
// when read() fails (a directory, /proc/self/mem, an I/O error), so a failed read would look
// like a short or empty file. Reads with read(2) until end of file, so pipes, process
// substitutions (/dev/fd/N), FIFOs and standard input ("-") work, and each file is read exactly
// once: a caller that needs the bytes twice (validation, then the run's copy) keeps them.
// Every read is bounded: a regular file larger than the bound is refused from its size, before
// a byte is read; an endless source (/dev/zero, a runaway pipe) is refused once the bound is
// passed. Directories and block devices are refused.
#pragma once

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>

namespace fdcmac {

// Thrown with a message "PATH: cannot open WHAT: <errno text>" or "PATH: cannot read WHAT: ...".
class FileReadError : public std::runtime_error {
 public:
  explicit FileReadError(const std::string& message) : std::runtime_error(message) {}
};

// The bound of a read that names none: 1 GiB (docs/reliability.md "Limits"). Inputs that should
// be small name a smaller one (configs and path files: 16 MiB).
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{1} << 30;

// The whole file as bytes; "-" is standard input. `what` names the file's role in the message
// ("config file", "file"). More than `max_bytes` is a read error.
std::string read_file(const std::string& path, const std::string& what = "file",
                      std::size_t max_bytes = kMaxInputFileBytes);

// read_file for an input a command may need more than once (a description or path file named by
// every run of a sweep): a source that cannot be read twice — a FIFO, a pipe (/dev/fd/N), a
// character device, standard input — is read once per process and its bytes returned again to
// every later call with the same path (so a FIFO does not hang the second read). A regular file
// is read once per ReadOnceScope (a command's planning), else at each call.
std::string read_file_once(const std::string& path, const std::string& what = "file",
                           std::size_t max_bytes = kMaxInputFileBytes);

// A base of the scope guards (ReadOnceScope, InterruptGuard), whose copies would undo their
// scope twice.
struct NonCopyable {
  NonCopyable() = default;
  NonCopyable(const NonCopyable&) = delete;
  NonCopyable& operator=(const NonCopyable&) = delete;
};

// While one lives (plan_jobs, load_config: the validation of every config and run of a command),
// read_file_once reads each regular file once too, and every run of a sweep gets the same bytes
// for its validation, its run, its copy in the run directory and its config hash, even if the
// file changes meanwhile. The bytes are dropped when the outermost scope ends. Scopes nest.
class ReadOnceScope : NonCopyable {
 public:
  ReadOnceScope();
  ~ReadOnceScope();
};

// The file in pieces, for inputs that need not be held (a trace's line count): `chunk` gets
// each piece as read and returns false to stop reading. The same checks and messages as
// read_file; returns the bytes read.
std::size_t read_file_chunks(const std::string& path, const std::string& what, std::size_t max_bytes,
                             const std::function<bool(const char*, std::size_t)>& chunk);

}  // namespace fdcmac
