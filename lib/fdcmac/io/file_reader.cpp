#include "fdcmac/io/file_reader.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

namespace fdcmac {
namespace {

// Closes the descriptor on every path out of read_file (standard input stays open).
struct FileDescriptor {
  int fd;
  bool owned;
  ~FileDescriptor() {
    if (owned && fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string read_file(const std::string& path, const std::string& what, std::size_t max_bytes) {
  const bool standard_input = path == "-";
  FileDescriptor file{standard_input ? STDIN_FILENO : ::open(path.c_str(), O_RDONLY | O_CLOEXEC), !standard_input};
  if (file.fd < 0) throw FileReadError(fmt::format("{}: cannot open {}: {}", path, what, std::strerror(errno)));
  auto fail = [&](const std::string& why) { throw FileReadError(fmt::format("{}: cannot read {}: {}", path, what, why)); };
  struct stat st {};
  if (::fstat(file.fd, &st) == 0 && S_ISDIR(st.st_mode)) fail(std::strerror(EISDIR));
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
    if (n == 0) break;  // end of file
    if (n < 0) {
      if (errno == EINTR) continue;  // a signal arrived before any byte: read again
      fail(std::strerror(errno));
    }
    text.append(buffer, static_cast<std::size_t>(n));
    if (text.size() > max_bytes) fail(fmt::format("more than {} bytes", max_bytes));
  }
  return text;
}

}  // namespace fdcmac
