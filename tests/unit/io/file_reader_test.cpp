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

TEST_CASE("reliability: every read is bounded: /dev/zero and a file over the bound are refused at once", "[reliability][io]") {
  // An endless source: refused once the bound is passed (a 1 MiB bound here; the default 1 GiB
  // takes seconds of reading to reach, the same code path).
  CHECK_THROWS_WITH(read_file("/dev/zero", "file", std::size_t{1} << 20), Contains("/dev/zero: cannot read file: more than 1048576 bytes"));
  test::TempDir dir("bounded-read");
  // A sparse file of 1 GiB + 1 byte: refused from its size, before any byte is read.
  const std::string big = dir.file("big.csv");
  test::write_text(big, "");
  REQUIRE(::truncate(big.c_str(), (1LL << 30) + 1) == 0);
  CHECK_THAT(read_error_of(big), Contains("big.csv: cannot read file: more than 1073741824 bytes"));
  test::write_text(dir.file("small"), "0123456789");
  CHECK_THROWS_WITH(read_file(dir.file("small"), "path samples", 9), Contains("cannot read path samples: more than 9 bytes"));
  CHECK(read_file(dir.file("small"), "path samples", 10) == "0123456789");
}

TEST_CASE("reliability: read_file_chunks stops when asked and counts the bytes read", "[reliability][io]") {
  test::TempDir dir("chunks");
  test::write_text(dir.file("a"), std::string(200000, 'x'));
  std::size_t seen = 0;
  const std::size_t read = read_file_chunks(dir.file("a"), "file", 1 << 20, [&](const char*, std::size_t n) {
    seen += n;
    return false;
  });
  CHECK(read == seen);
  CHECK(seen < 200000);
}

TEST_CASE("reliability: within a command (ReadOnceScope) a regular file is read once and its bytes reused", "[reliability][io]") {
  test::TempDir dir("read-once-scope");
  const std::string path = dir.file("arm.urdf");
  test::write_text(path, "first");
  CHECK(read_file_once(path) == "first");
  test::write_text(path, "second");
  CHECK(read_file_once(path) == "second");  // no scope: each call reads the file
  {
    const ReadOnceScope command;
    CHECK(read_file_once(path) == "second");
    test::write_text(path, "third");
    {
      const ReadOnceScope nested;  // a config's load inside the command's planning
      CHECK(read_file_once(path) == "second");
    }
    CHECK(read_file_once(path) == "second");  // every later read of the command: the same bytes
  }
  CHECK(read_file_once(path) == "third");  // the next command reads the file again
}
