#include "fdcmac/io/file_reader.hpp"

#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>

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

std::size_t read_file_chunks(const std::string& path, const std::string& what, std::size_t max_bytes,
                             const std::function<bool(const char*, std::size_t)>& chunk) {
  const bool standard_input = path == "-";
  FileDescriptor file{standard_input ? STDIN_FILENO : ::open(path.c_str(), O_RDONLY | O_CLOEXEC), !standard_input};
  if (file.fd < 0) throw FileReadError(fmt::format("{}: cannot open {}: {}", path, what, std::strerror(errno)));
  auto fail = [&](const std::string& why) { throw FileReadError(fmt::format("{}: cannot read {}: {}", path, what, why)); };
  auto too_large = [&] { fail(fmt::format("more than {} bytes (the limit of this input)", max_bytes)); };
  struct stat st {};
  if (::fstat(file.fd, &st) == 0) {
    if (S_ISDIR(st.st_mode)) fail(std::strerror(EISDIR));
    if (S_ISBLK(st.st_mode)) fail("a block device, not a file");
    if (S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > max_bytes) too_large();
  }
  std::size_t total = 0;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
    if (n == 0) break;  // end of file
    if (n < 0) {
      if (errno == EINTR) continue;  // a signal arrived before any byte: read again
      fail(std::strerror(errno));
    }
    total += static_cast<std::size_t>(n);
    if (total > max_bytes) too_large();
    if (!chunk(buffer, static_cast<std::size_t>(n))) break;
  }
  return total;
}

std::string read_file(const std::string& path, const std::string& what, std::size_t max_bytes) {
  std::string text;
  read_file_chunks(path, what, max_bytes, [&text](const char* data, std::size_t n) {
    text.append(data, n);
    return true;
  });
  return text;
}

namespace {

// The bytes read_file_once keeps: one-shot sources for the process, regular files while a
// ReadOnceScope lives.
struct ReadOnceCache {
  std::mutex mutex;
  std::map<std::string, std::string> one_shot, regular;  // by path
  int scopes = 0;
};

ReadOnceCache& read_once_cache() {
  static ReadOnceCache cache;
  return cache;
}

}  // namespace

ReadOnceScope::ReadOnceScope() {
  ReadOnceCache& c = read_once_cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  ++c.scopes;
}

ReadOnceScope::~ReadOnceScope() {
  ReadOnceCache& c = read_once_cache();
  std::lock_guard<std::mutex> lock(c.mutex);
  if (--c.scopes == 0) c.regular.clear();
}

std::string read_file_once(const std::string& path, const std::string& what, std::size_t max_bytes) {
  ReadOnceCache& c = read_once_cache();
  struct stat st {};
  const bool regular = path != "-" && ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
  std::lock_guard<std::mutex> lock(c.mutex);
  if (regular && c.scopes == 0) return read_file(path, what, max_bytes);
  std::map<std::string, std::string>& kept = regular ? c.regular : c.one_shot;
  const auto it = kept.find(path);
  if (it != kept.end()) return it->second;
  std::string text = read_file(path, what, max_bytes);
  kept.emplace(path, text);
  return text;
}

}  // namespace fdcmac
