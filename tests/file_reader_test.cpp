#include "fdcmac/io/file_reader.hpp"

#include <cstring>
#include <string>
#include <thread>

#include <catch2/catch.hpp>
#include <unistd.h>

#include "test_util.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

std::string read_error_of(const std::string& path, const std::string& what = "file") {
  try {
    read_file(path, what);
  } catch (const FileReadError& e) {
    return e.what();
  }
  return "<no error>";
}

}  // namespace

TEST_CASE("file reader: returns every byte, across buffer boundaries and with NUL bytes", "[io]") {
  test::TempDir dir("file-reader");
  // 200 000 bytes: three 64 KiB reads and a partial one; every byte value occurs.
  std::string bytes(200000, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>((i * 7 + 3) % 256);
  test::write_text(dir.file("data.bin"), bytes);
  CHECK(read_file(dir.file("data.bin")) == bytes);
  test::write_text(dir.file("empty"), "");
  CHECK(read_file(dir.file("empty")).empty());
}

TEST_CASE("file reader: a missing file names the path, the role and the errno text", "[io]") {
  test::TempDir dir("file-reader");
  const std::string path = dir.file("absent.yaml");
  CHECK(read_error_of(path, "config file") == path + ": cannot open config file: " + std::strerror(ENOENT));
}

TEST_CASE("file reader: a directory is a read error, not an empty file", "[io]") {
  test::TempDir dir("file-reader");
  CHECK(read_error_of(dir.path().string()) == dir.path().string() + ": cannot read file: " + std::strerror(EISDIR));
}

TEST_CASE("file reader: an unreadable pseudo-file is a read error, not an empty file", "[io]") {
  // Reading /proc/self/mem at offset 0 fails with EIO (the page is not mapped).
  CHECK_THAT(read_error_of("/proc/self/mem"), StartsWith("/proc/self/mem: cannot read file: "));
}

TEST_CASE("file reader: reads a pipe to its end (process substitution, /dev/stdin)", "[io]") {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  const std::string text = "name: piped\niterations: 1\n";
  std::thread writer([&] {
    // Two writes: the reader must not stop at the first.
    CHECK(::write(fds[1], text.data(), 10) == 10);
    CHECK(::write(fds[1], text.data() + 10, text.size() - 10) == static_cast<ssize_t>(text.size() - 10));
    ::close(fds[1]);
  });
  const std::string read_back = read_file("/dev/fd/" + std::to_string(fds[0]));
  writer.join();
  ::close(fds[0]);
  CHECK(read_back == text);
}
