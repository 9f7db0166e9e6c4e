// The promises of issue 12 about reading configs and planning a command (lib/fdcmac/experiment/
// job_plan, io/yaml_reader's read_config_text): each config read once, from any kind of file;
// bad input refused before anything is written; a complete sweep directory left alone by a
// failing command; planning linear in the number of runs.
#include "fdcmac/control/computed_torque_config.hpp"
#include "fdcmac/experiment/job_plan.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <sys/stat.h>

#include "test_util.hpp"
#include "test_paths.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

std::string quote_path(const fs::path& p) { return "\"" + p.string() + "\""; }

// Runs `script` with bash (process substitution is not POSIX sh), output to a log.
test::CommandResult run_bash(const std::string& script, const test::TempDir& dir) {
  const std::string file = dir.file("script.sh");
  test::write_text(file, "set -u\nF=\"" + fdcmac::test::cli_path() + "\"\ncd " + quote_path(dir.path()) + "\n" + script + "\n");
  return test::run_shell("bash " + quote_path(file), dir);
}

// The fdcmac program run with `args` from inside `dir`, so relative paths name its files.
test::CommandResult in_dir(const test::TempDir& dir, const std::string& args) {
  return test::run_shell("cd " + quote_path(dir.path()) + " && \"" + fdcmac::test::cli_path() + "\" " + args, dir);
}

const char* const kTwoRunSweep =
    "name: sw\niterations: 1\ncontroller: {type: computed_torque}\noutput: {trace_stride: 500}\n"
    "sweep:\n  controller.gain: [1, 2]\n";

}  // namespace

TEST_CASE("reliability: a config is read once from a pipe, process substitution, a FIFO or -", "[reliability][cli]") {
  test::TempDir dir("plan-pipes");
  const auto r = run_bash(
      "printf 'name: piped\\niterations: 1\\noutput: {trace_stride: 500}\\n' | \"$F\" run - --out out -q || exit 11\n"
      "printf 'iterations: 1\\noutput: {trace_stride: 500}\\n' | \"$F\" run /dev/stdin --out out -q || exit 12\n"
      "\"$F\" run <(printf 'iterations: 1\\noutput: {trace_stride: 500}\\n') --out out -q || exit 13\n"
      "\"$F\" run <(printf 'name: ps\\niterations: 1\\noutput: {trace_stride: 500}\\n') --out out -q || exit 14\n"
      "mkfifo fifo.yaml\n"
      "printf 'iterations: 1\\noutput: {trace_stride: 500}\\n' > fifo.yaml &\n"
      "\"$F\" run fifo.yaml --out out -q || exit 15\n"
      "wait\n"
      // A value the validator refuses must be refused when it arrives through a pipe too.
      "printf 'iterations: -5\\n' | \"$F\" run /dev/stdin --out bad -q; echo \"status $?\"\n",
      dir);
  INFO(r.output);
  REQUIRE(r.status == 0);
  // Each ran as written (1 lap), under its own name or the default for its kind of file.
  for (const char* name : {"piped", "stdin", "pipe", "ps", "fifo"}) {
    CAPTURE(name);
    const fs::path run = dir.path() / "out" / name;
    REQUIRE(fs::exists(run / "summary.json"));
    CHECK_THAT(test::read_text((run / "config.yaml").string()), Contains("iterations: 1\n"));
  }
  CHECK_THAT(r.output, Contains("/dev/stdin:1:13: iterations: expected a whole number"));
  CHECK_THAT(r.output, Contains("status 2"));
  CHECK_FALSE(fs::exists(dir.path() / "bad"));
}

TEST_CASE("reliability: an unreadable config exits 2 naming the file and the errno text, writing nothing", "[reliability][cli]") {
  test::TempDir dir("plan-unreadable");
  fs::create_directories(dir.path() / "a_dir");
  struct Case {
    std::string path;
    std::string message;
  };
  const Case cases[] = {
      {"/proc/self/mem", "/proc/self/mem: cannot read config file: Input/output error"},
      {dir.file("a_dir"), "a_dir: cannot read config file: Is a directory"},
      {dir.file("missing.yaml"), "missing.yaml: cannot open config file: No such file or directory"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.path);
    const auto r = test::run_cli("run " + quote_path(c.path) + " --out " + quote_path(dir.path() / "out"), dir);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Contains(c.message));
    CHECK_FALSE(fs::exists(dir.path() / "out"));
  }
  if (::geteuid() != 0) {  // root reads any file
    const std::string locked = dir.file("locked.yaml");
    test::write_text(locked, "iterations: 1\n");
    ::chmod(locked.c_str(), 0);
    CHECK_THAT(test::config_error_of([&] { read_config_text(locked); }), Contains("locked.yaml: cannot open config file: Permission denied"));
  }
  // An endless input is cut at the documented bound, not read until memory runs out.
  CHECK_THAT(test::config_error_of([] { read_config_text("/dev/zero"); }), Contains("/dev/zero: cannot read config file: more than"));
}

TEST_CASE("reliability: default names of configs without a name key", "[reliability]") {
  CHECK(default_config_name("configs/thesis/ct_real.yaml") == "ct_real");
  CHECK(default_config_name("-") == "stdin");
  CHECK(default_config_name("/dev/stdin") == "stdin");
  CHECK(default_config_name("/dev/fd/0") == "stdin");
  CHECK(default_config_name("/dev/fd/63") == "pipe");
  CHECK(default_config_name("/proc/self/fd/12") == "pipe");
  CHECK(default_config_name("/proc/4711/fd/12") == "pipe");
  CHECK(default_config_name("runs/63.yaml") == "63");  // a file the user named so
}

TEST_CASE("reliability: every config of a command is validated before any run starts", "[reliability][cli]") {
  test::TempDir dir("plan-all-first");
  test::write_text(dir.file("good.yaml"), "iterations: 1\noutput: {trace_stride: 500}\n");
  test::write_text(dir.file("bad.yaml"), "iterations: 1\ncontroller: {gain: -1}\n");
  test::write_text(dir.file("sw.yaml"), kTwoRunSweep);
  test::write_text(dir.file("badsweep.yaml"), "name: bs\niterations: 1\nsweep:\n  controller.gain: [1, 0]\n");
  const auto r = in_dir(dir, "run good.yaml sw.yaml bad.yaml --out out");
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Contains("bad.yaml:2:20: controller.gain: expected a number > 0"));
  CHECK_FALSE(fs::exists(dir.path() / "out"));
  // The last run of a sweep is as much a part of the command as its first.
  const auto s = in_dir(dir, "run good.yaml badsweep.yaml --out out");
  CHECK(s.status == 2);
  CHECK_THAT(s.output, Contains("badsweep.yaml:4:24 controller.gain=0: controller.gain: expected a number > 0"));
  CHECK_FALSE(fs::exists(dir.path() / "out"));
}

TEST_CASE("reliability: a failing command over a complete sweep directory keeps sweep.csv and sweep-plan.yaml", "[reliability][cli]") {
  test::TempDir dir("plan-keep");
  test::write_text(dir.file("sw.yaml"), kTwoRunSweep);
  REQUIRE(in_dir(dir, "run sw.yaml --out out -q").status == 0);
  const fs::path sd = dir.path() / "out" / "sw";
  const std::string csv = test::read_text((sd / "sweep.csv").string());
  const std::string plan = test::read_text((sd / "sweep-plan.yaml").string());
  REQUIRE_FALSE(csv.empty());

  const auto bad = in_dir(dir, "run sw.yaml --out out -q --set controller.lambda=-1");
  CHECK(bad.status == 2);
  CHECK(test::read_text((sd / "sweep.csv").string()) == csv);
  CHECK(test::read_text((sd / "sweep-plan.yaml").string()) == plan);

  // --resume over the complete directory rewrites nothing but an identical sweep.csv.
  const auto again = in_dir(dir, "run sw.yaml --out out --resume");
  INFO(again.output);
  CHECK(again.status == 0);
  CHECK_THAT(again.output, Contains("(0 run now, 2 skipped as complete)"));
  CHECK(test::read_text((sd / "sweep.csv").string()) == csv);
  CHECK(test::read_text((sd / "sweep-plan.yaml").string()) == plan);

  // A different plan replaces the old one, whose sweep.csv no longer vouches for the directory.
  test::write_text(dir.file("sw.yaml"), std::string(kTwoRunSweep) + "  arm.payload: [0, 1]\n");
  const fs::path blocker = sd / "gain=1,payload=0";
  test::write_text(blocker.string(), "a file where a run directory should be\n");  // makes the run fail
  const auto changed = in_dir(dir, "run sw.yaml --out out -q");
  CHECK(changed.status == 1);
  CHECK_FALSE(fs::exists(sd / "sweep.csv"));
  CHECK(test::read_text((sd / "sweep-plan.yaml").string()) != plan);
}

TEST_CASE("reliability: the job plan holds each run once, in command-line order, cut to its shard", "[reliability]") {
  test::TempDir dir("plan-jobs");
  test::write_text(dir.file("one.yaml"), "iterations: 1\n");
  test::write_text(dir.file("sw.yaml"), kTwoRunSweep);
  const JobPlan all = plan_jobs({dir.file("one.yaml"), dir.file("sw.yaml")}, {}, "o", std::nullopt);
  REQUIRE(all.jobs.size() == 3);
  CHECK(all.jobs[0].dir == "o/one");
  CHECK(all.jobs[1].dir == "o/sw/gain=1");
  CHECK(all.jobs[2].dir == "o/sw/gain=2");
  CHECK(all.jobs[2].config.controller.get<ComputedTorqueConfig>().gain == 2.0);
  CHECK(all.owner == std::vector<std::size_t>{0, 1, 1});
  CHECK(all.sweep_index == std::vector<std::size_t>{0, 0, 1});
  REQUIRE(all.configs.size() == 2);
  CHECK(all.configs[1].run_count == 2);
  CHECK(all.configs[1].plan.runs.size() == 2);
  // Shard 2/2 takes command-line run 1 (the sweep's first): i mod N = K − 1.
  const JobPlan second = plan_jobs({dir.file("one.yaml"), dir.file("sw.yaml")}, {}, "o", Shard{2, 2});
  REQUIRE(second.jobs.size() == 1);
  CHECK(second.jobs[0].dir == "o/sw/gain=1");
  CHECK(second.configs[1].plan.runs.size() == 2);  // the plan lists every run, whatever the shard
  CHECK_THAT(test::config_error_of([&] { plan_jobs({dir.file("one.yaml"), dir.file("one.yaml")}, {}, "o", std::nullopt); }),
             Contains("name: 'one' is used by another config of this command"));
  CHECK_THAT(test::config_error_of([&] { plan_jobs({"-", "/dev/stdin"}, {}, "o", std::nullopt); }),
             Contains("/dev/stdin: standard input is read once; give it once per command"));
}

TEST_CASE("reliability: planning a sweep takes time linear in its runs and reports progress", "[reliability][sweep]") {
  test::TempDir dir("plan-linear");
  auto plan_seconds = [&](int runs, std::size_t& reports) {
    const std::string path = dir.file(fmt::format("big{}.yaml", runs));
    test::write_text(path, fmt::format("name: big\nsweep:\n  arm.payload: {{from: 0, to: 1, count: {}}}\n", runs));
    reports = 0;
    const auto start = std::chrono::steady_clock::now();
    const JobPlan plan = plan_jobs({path}, {}, "o", std::nullopt, [&](const std::string&, std::size_t done, std::size_t total) {
      ++reports;
      CHECK(done <= total);
    });
    CHECK(plan.jobs.size() == static_cast<std::size_t>(runs));
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  // Best of two of each, so a burst of load from other processes does not decide the ratio;
  // sizes small enough for an ASan build (~6 ms a run there, ~0.2 ms in Release).
  std::size_t small_reports = 0, large_reports = 0;
  double small = 1e9, large = 1e9;
  for (int repeat = 0; repeat < 2; ++repeat) {
    small = std::min(small, plan_seconds(200, small_reports));
    large = std::min(large, plan_seconds(800, large_reports));
  }
  CAPTURE(small, large);
  // 4× the runs: linear gives 4×, quadratic 16×. Bound 8×: twice linear, for a machine shared
  // with other builds.
  CHECK(large < 8.0 * small + 0.05);
  CHECK(small_reports >= 1);
  CHECK(large_reports > small_reports);
}

TEST_CASE("reliability: planning shows its progress with --progress and says nothing otherwise off a terminal", "[reliability][cli]") {
  test::TempDir dir("plan-progress");
  test::write_text(dir.file("sw.yaml"), kTwoRunSweep);
  const auto shown = in_dir(dir, "run sw.yaml --out out --progress");
  CHECK(shown.status == 0);
  CHECK_THAT(shown.output, Contains("fdcmac: planning sw.yaml: 2/2 runs validated"));
  const auto plain = in_dir(dir, "run sw.yaml --out out2");  // stderr is a file here
  CHECK(plain.status == 0);
  CHECK(plain.output.find("planning") == std::string::npos);
}
