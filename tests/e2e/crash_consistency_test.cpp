// Crash consistency (issue 12): a sweep killed with SIGKILL at any moment — while planning,
// mid-run, between a temporary's create and its rename, while writing sweep.csv — and then
// rerun with --resume ends with the tree of an uninterrupted run, byte for byte (summary.json's
// wall_time_s aside), and no temporary file. The moments are drawn from a seeded generator over
// the length of an uninterrupted run, so a failure reproduces from its printed seed and delay.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <random>
#include <thread>

#include <catch2/catch.hpp>
#include <sys/wait.h>

#include "test_util.hpp"

namespace fs = std::filesystem;

namespace {

// 8 one-lap computed-torque runs; a trace row every 20 steps makes each run's files ~0.3 MB,
// so a kill often lands inside a write.
const char* const kSweep =
    "name: crash\niterations: 1\ncontroller: {type: computed_torque}\noutput: {trace_stride: 20}\n"
    "sweep:\n  arm.payload: [0, 0.5, 1, 1.5]\n  controller.gain: [0.5, 2]\n";


std::vector<std::string> temporaries(const fs::path& root) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.path().filename().string().find(".tmp-") != std::string::npos) out.push_back(e.path().string());
  }
  return out;
}

}  // namespace

TEST_CASE("reliability: a sweep killed at 20 or more random moments, 10 of them mid-run, and resumed ends byte-identical, without temporaries",
          "[reliability][crash][slow]") {
  fdcmac::test::TempDir dir("crash");
  const std::string config = dir.file("crash.yaml");
  fdcmac::test::write_text(config, kSweep);
  // The uninterrupted run's duration: the shortest of three, so that a reference slowed by other
  // load (CI builds beside the tests) does not put most kill moments after the killed runs' end.
  double full_s = 0.0;
  for (int i = 0; i < 3; ++i) {
    fs::remove_all(dir.path() / "ref");
    const auto start = std::chrono::steady_clock::now();
    const auto ref = fdcmac::test::run_cli("run \"" + config + "\" --out \"" + dir.file("ref") + "\" -q -j 2", dir);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    REQUIRE(ref.status == 0);
    full_s = i == 0 ? seconds : std::min(full_s, seconds);
  }
  const auto expected = fdcmac::test::tree(dir.path() / "ref" / "crash");
  REQUIRE(expected.count("sweep.csv") == 1);

  constexpr unsigned kSeed = 20261215;
  // At least kKills kills at seeded random moments, and more until kMidway of them landed inside
  // a run (at most kMaxKills): how many land after the end depends on the machine's load (CI
  // builds beside the tests), not on the code.
  constexpr int kKills = 20;
  constexpr int kMidway = 10;
  constexpr int kMaxKills = 60;
  std::mt19937 rng(kSeed);
  // Moments over the whole uninterrupted run and a little beyond (a kill after the end is a
  // complete run: --resume must then change nothing).
  std::uniform_real_distribution<double> moment(0.0, 1.1 * full_s);
  int killed_midway = 0;
  int k = 0;
  for (; (k < kKills || killed_midway < kMidway) && k < kMaxKills; ++k) {
    const double delay = moment(rng);
    const std::string jobs = k % 2 == 0 ? "1" : "2";
    CAPTURE(kSeed, k, delay, jobs, full_s);
    const fs::path out = dir.path() / ("out" + std::to_string(k));
    const pid_t pid = fdcmac::test::spawn_cli({"run", config, "--out", out.string(), "-q", "-j", jobs},
                                              dir.file("kill.log"));
    REQUIRE(pid > 0);
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    ::kill(pid, SIGKILL);
    int raw = 0;
    REQUIRE(::waitpid(pid, &raw, 0) == pid);
    if (WIFSIGNALED(raw)) ++killed_midway;

    const auto resumed = fdcmac::test::run_cli("run \"" + config + "\" --out \"" + out.string() + "\" -q --resume -j 2", dir);
    INFO(resumed.output);
    REQUIRE(resumed.status == 0);
    const fs::path sweep_dir = out / "crash";
    CHECK(temporaries(sweep_dir).empty());
    const auto actual = fdcmac::test::tree(sweep_dir);
    CHECK(actual.size() == expected.size());
    for (const auto& [path, text] : expected) {
      CAPTURE(path);
      REQUIRE(actual.count(path) == 1);
      CHECK(actual.at(path) == text);
    }
    fs::remove_all(out);
  }
  // Most moments fall inside the run; a seed whose kills all came too late would test little.
  CAPTURE(k);
  CHECK(killed_midway >= kMidway);
}

TEST_CASE("reliability: --resume removes the temporaries a killed process left, and keeps a live one's", "[reliability][crash]") {
  fdcmac::test::TempDir dir("crash-temps");
  const std::string config = dir.file("crash.yaml");
  fdcmac::test::write_text(config, kSweep);
  const std::string run = "run \"" + config + "\" --out \"" + dir.file("out") + "\" -q -j 2";
  REQUIRE(fdcmac::test::run_cli(run, dir).status == 0);
  const fs::path sd = dir.path() / "out" / "crash";
  const fs::path complete = sd / "payload=0,gain=0.5";
  const fs::path killed = sd / "payload=1,gain=2";
  fs::remove(killed / "summary.json");  // as a kill -9 while rewriting it would leave it
  const long dead = fdcmac::test::dead_pid();
  const std::vector<fs::path> stale{killed / (".trace.csv.tmp-" + std::to_string(dead)),
                                    complete / (".iterations.csv.tmp-" + std::to_string(dead)),
                                    sd / (".sweep.csv.tmp-" + std::to_string(dead))};
  const fs::path live = complete / (".trace.csv.tmp-" + std::to_string(::getpid()));  // this test is alive
  for (const auto& f : stale) fdcmac::test::write_text(f.string(), std::string(4096, 'x'));
  fdcmac::test::write_text(live.string(), "being written");
  const auto r = fdcmac::test::run_cli(run + " --resume", dir);
  INFO(r.output);
  REQUIRE(r.status == 0);
  for (const auto& f : stale) {
    CAPTURE(f.string());
    CHECK_FALSE(fs::exists(f));
  }
  CHECK(fs::exists(live));
  CHECK(fs::exists(killed / "summary.json"));
}
