// `fdcmac-bench run` (app/bench/bench_run.hpp) on both arm kinds with a tiny lap, and its refusals
// (exit 2, the message, nothing written). The benchmark is built beside the program except in the
// sanitizer tree (FDCMAC_BUILD_BENCH off), where these tests have nothing to run. About 0.3 s.
#include <filesystem>
#include <set>
#include <string>

#include <catch2/catch.hpp>

#include "fdcmac/io/build_info.hpp"
#include "robot_files.hpp"
#include "test_util.hpp"
#include "test_paths.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// fdcmac-bench with `args`, run inside `dir`; false when this tree builds no benchmark.
bool run_bench(const std::string& args, const test::TempDir& dir, test::CommandResult& out) {
  const fs::path bench = fs::path(test::cli_path()).parent_path() / "fdcmac-bench";
  if (std::string(build_info().build_type) == "Sanitize") return false;
  REQUIRE(fs::exists(bench));
  out = test::run_shell("cd \"" + dir.path().string() + "\" && \"" + bench.string() + "\" " + args, dir);
  return true;
}

// The files in `dir`, besides the captured output.
std::set<std::string> bench_dir_files(const test::TempDir& dir) {
  std::set<std::string> files;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    if (e.path().filename() != "cli-output.txt") files.insert(e.path().filename().string());
  }
  return files;
}

}  // namespace

TEST_CASE("fdcmac-bench run: a two-link and a described arm, one lap of 600 control steps each", "[cli][bench]") {
  test::TempDir dir("bench");
  // Lap = 12 section times = 0.6 s, Tc = 1 ms: 600 control steps.
  test::write_text(dir.file("two.yaml"), "name: two\niterations: 1\ntask: {section_time: 0.05}\n"
                                         "controller: {type: computed_torque, gain: 0.5}\n");
  test::write_text(dir.file("chain.yaml"), "name: chain\niterations: 5\narm: {description: \"" + test::robot("three_link_planar.urdf") +
                                               "\"}\njoint_task: {from: [0, 0, 0], to: [0.3, -0.2, 0.1], dwell: 0.0}\n"
                                               "task: {section_time: 0.05}\ncontroller: {type: computed_torque, gain: 20}\n");
  test::CommandResult r;
  if (!run_bench("run --machine -r 1 --laps 1 two.yaml chain.yaml", dir, r)) return;
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains("case=run config=two steps=600 ns="));
  CHECK_THAT(r.output, Contains("case=plant config=two ns=") && Contains("case=controller config=two ns="));
  CHECK_THAT(r.output, Contains("case=n2_closed_form config=two ns="));
  CHECK_THAT(r.output, Contains("case=run config=chain steps=600 ns="));  // --laps 1 over the config's 5
  CHECK_THAT(r.output, Contains("case=plant config=chain ns=") && Contains("case=controller config=chain ns="));
  CHECK_THAT(r.output, !Contains("n2_closed_form config=chain"));  // the n2 figure is the closed form's only
  CHECK(bench_dir_files(dir) == std::set<std::string>{"chain.yaml", "two.yaml"});
}

TEST_CASE("fdcmac-bench run: refusals exit 2 with the message and write nothing", "[cli][bench]") {
  test::TempDir dir("bench");
  test::write_text(dir.file("bad.yaml"), "name: bad\ncontroller: {type: computed_torque, gain: -1}\n");
  test::CommandResult r;
  if (!run_bench("run -r 1 bad.yaml", dir, r)) return;
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Contains("fdcmac-bench: error: ") && Contains("bad.yaml:2:") && Contains("gain"));
  REQUIRE(run_bench("run -r 1 missing.yaml", dir, r));
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Contains("missing.yaml"));
  REQUIRE(run_bench("run -r 1 --laps 0 bad.yaml", dir, r));
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Contains("--laps"));
  CHECK(bench_dir_files(dir) == std::set<std::string>{"bad.yaml"});
}
