// Atomic whole-file writes (lib/fdcmac/io/atomic_file) and the cleaning of temporaries that a
// kill -9 between create and rename leaves behind.
#include "fdcmac/io/atomic_file.hpp"

#include <filesystem>

#include <catch2/catch.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "test_util.hpp"

using namespace fdcmac;
namespace fs = std::filesystem;

TEST_CASE("reliability: temporaries of dead processes are removed, a live process's stay", "[reliability][io]") {
  test::TempDir dir("atomic-stale");
  const std::string target = dir.file("trace.csv");
  const long dead = test::dead_pid();
  const std::string stale = atomic_temp_path(target, dead);
  const std::string live = atomic_temp_path(target, ::getpid());
  const std::string parent_live = atomic_temp_path(dir.file("summary.json"), ::getppid());
  CHECK(fs::path(stale).filename() == ".trace.csv.tmp-" + std::to_string(dead));
  for (const auto& f : {stale, live, parent_live}) test::write_text(f, "partial");
  test::write_text(dir.file(".hidden.tmp-notapid"), "not a temporary");
  test::write_text(dir.file("kept.csv"), "a result");
  CHECK(remove_stale_temp_files(dir.path().string()) == 1);
  CHECK_FALSE(fs::exists(stale));
  CHECK(fs::exists(live));
  CHECK(fs::exists(parent_live));
  CHECK(fs::exists(dir.file(".hidden.tmp-notapid")));
  CHECK(fs::exists(dir.file("kept.csv")));
  CHECK(remove_stale_temp_files(dir.file("no-such-dir")) == 0);
}

TEST_CASE("reliability: an atomic write leaves the target or its old content, never a temporary", "[reliability][io]") {
  test::TempDir dir("atomic-write");
  const std::string target = dir.file("a.csv");
  write_file_atomically(target, "one\n");
  write_file_atomically(target, "two\n");
  CHECK(test::read_text(target) == "two\n");
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) files += e.path().filename() == "a.csv" ? 1 : 100;
  CHECK(files == 1);
  CHECK_THROWS_WITH(write_file_atomically(dir.file("missing/a.csv"), "x"), Catch::Matchers::Contains("cannot create"));
}
