#include "fdcmac/io/file_reader.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

namespace fdcmac {
namespace {

// Closes the descriptor on every path out of read_file.
struct FileDescriptor {
  int fd;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string read_file(const std::string& path, const std::string& what) {
  FileDescriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0) throw FileReadError(fmt::format("{}: cannot open {}: {}", path, what, std::strerror(errno)));
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
    if (n == 0) break;  // end of file
    if (n < 0) {
      if (errno == EINTR) continue;  // a signal arrived before any byte: read again
      throw FileReadError(fmt::format("{}: cannot read {}: {}", path, what, std::strerror(errno)));
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace fdcmac
