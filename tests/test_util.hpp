// Shared helpers for tests that touch the file system or run the fdcmac program.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <fcntl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "fdcmac/io/config_error.hpp"
#include "fdcmac/io/file_reader.hpp"
#include "test_paths.hpp"

namespace fdcmac::test {

// The message of the ConfigError that f() throws, or "<no error>".
template <class F>
std::string config_error_of(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no error>";
}

// The pid of a process that has ended (a child, reaped): no process has it until it is reused.
inline long dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

// A fresh directory under the system temp dir, removed when the object goes out of scope.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    static int counter = 0;
    path_ = std::filesystem::temp_directory_path() /
            ("fdcmac-test-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

inline std::string read_text(const std::string& path) { return read_file(path); }

struct CommandResult {
  int status = -1;
  std::string output;  // stdout and stderr together
};

// Runs a shell command (sh syntax), capturing its output.
inline CommandResult run_shell(const std::string& command, const TempDir& scratch) {
  const std::string log = scratch.file("cli-output.txt");
  const std::string cmd = command + " >\"" + log + "\" 2>&1";
  const int raw = std::system(cmd.c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.output = read_text(log);
  return r;
}

// Runs the fdcmac program with `args` (shell syntax), capturing its output.
inline CommandResult run_cli(const std::string& args, const TempDir& scratch) {
  return run_shell(std::string("\"") + fdcmac::test::cli_path() + "\" " + args, scratch);
}

// Every file under `root` by relative path, summary.json without its wall_time_s line and
// without the provenance*.json files (what differs between two runs of the same config: times,
// command line); with strip_wall_time false, every file as it is.
inline std::map<std::string, std::string> tree(const std::filesystem::path& root, bool strip_wall_time = true) {
  namespace fs = std::filesystem;
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    if (strip_wall_time && name.rfind("provenance", 0) == 0 && e.path().extension() == ".json") continue;
    std::string text = read_text(e.path().string());
    if (strip_wall_time && e.path().filename() == "summary.json") {
      const auto at = text.find("\"wall_time_s\"");
      REQUIRE(at != std::string::npos);
      text.erase(at, text.find('\n', at) - at);
    }
    out[fs::relative(e.path(), root).string()] = text;
  }
  return out;
}

// Runs the fdcmac program in the background, output to `log`; returns its pid.
inline pid_t spawn_cli(const std::vector<std::string>& args, const std::string& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(fdcmac::test::cli_path().c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(fdcmac::test::cli_path().c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

}  // namespace fdcmac::test
