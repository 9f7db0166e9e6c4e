// `fdcmac run --no-trace` (app/run_command.hpp): no run records or writes trace.csv; every other
// file is byte for byte what a traced run writes (summary.json's wall_time_s and provenance.json
// aside, as always); provenance.json says there is no trace; --resume takes such a run as complete
// only with --no-trace, and a --no-trace run removes an earlier run's trace.csv.
#include <filesystem>
#include <map>
#include <string>

#include <catch2/catch.hpp>

#include "fdcmac/io/json.hpp"
#include "test_util.hpp"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// Without trace.csv: what a traced tree should equal once its traces are gone.
std::map<std::string, std::string> without_traces(std::map<std::string, std::string> files) {
  for (auto it = files.begin(); it != files.end();) {
    it = fs::path(it->first).filename() == "trace.csv" ? files.erase(it) : std::next(it);
  }
  return files;
}

}  // namespace

TEST_CASE("cli: --no-trace writes every file but trace.csv as a traced run does, says so, and --resume honours it", "[cli]") {
  fdcmac::test::TempDir dir("no-trace");
  // A sweep of two runs of two laps (both traced by default: the first and the last).
  fdcmac::test::write_text(dir.file("s.yaml"), "iterations: 2\ntask: {section_time: 0.25}\nsim: {dt: 0.005}\n"
                                               "controller: {type: computed_torque}\nsweep:\n  controller.gain: [1, 5]\n");
  const auto run = [&](const std::string& out, const std::string& options) {
    const auto r = fdcmac::test::run_cli("run " + dir.file("s.yaml") + " --out " + dir.file(out) + " " + options, dir);
    INFO(r.output);
    REQUIRE(r.status == 0);
    return r.output;
  };
  run("traced", "-q");
  run("plain", "-q -j 2 --no-trace");
  const auto traced = fdcmac::test::tree(dir.path() / "traced");
  REQUIRE(traced.count("s/gain=1/trace.csv") == 1);  // the comparison below is not vacuous
  CHECK(fdcmac::test::tree(dir.path() / "plain") == without_traces(traced));
  for (const char* id : {"gain=1", "gain=5"}) {
    const fs::path provenance = dir.path() / "plain" / "s" / id / "provenance.json";
    CHECK(fdcmac::parse_json(fdcmac::test::read_text(provenance.string()), "p")["run"]["trace_recorded"] == false);
  }
  // --resume --no-trace: both complete. --resume alone: both redone, with their traces.
  CHECK_THAT(run("plain", "--no-trace --resume"), Contains("(0 run now, 2 skipped as complete)"));
  CHECK_THAT(run("plain", "--resume"), Contains("(2 run now, 0 skipped as complete)"));
  CHECK(fdcmac::test::tree(dir.path() / "plain") == traced);
  // --resume --no-trace over traced runs: complete as they are, traces kept.
  CHECK_THAT(run("plain", "--no-trace --resume"), Contains("(0 run now, 2 skipped as complete)"));
  CHECK(fdcmac::test::tree(dir.path() / "plain") == traced);
  // Rerun without a trace over them: the earlier traces do not survive.
  run("plain", "-q --no-trace");
  CHECK(fdcmac::test::tree(dir.path() / "plain") == without_traces(traced));
}
