// Status `failed` (experiment/tracking_failure): the rule on synthetic laps; a vertical two-link
// arm that collapses under an unmodelled payload ends `failed` with its error in summary.json,
// counts as complete for --resume, as failed in sweep.csv and sweep-summary.csv, and the line the
// program prints says so; sim.fail_error given is used and written back, a bad one is refused
// with its place, exit 2, nothing written.
#include "fdcmac/experiment/tracking_failure.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include <catch2/catch.hpp>

#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/experiment/run_directory.hpp"
#include "fdcmac/experiment/sweep_summary.hpp"
#include "fdcmac/io/json.hpp"
#include "fdcmac/io/csv.hpp"
#include "test_util.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

SimulationResult laps_with_errors(const std::vector<double>& rms) {
  SimulationResult s;
  s.iterations.columns = {"iteration", "rms_pos_err_m"};
  for (std::size_t k = 0; k < rms.size(); ++k) {
    s.iterations.values.push_back(static_cast<double>(k + 1));
    s.iterations.values.push_back(rms[k]);
  }
  return s;
}

// A vertical thesis arm with 0.5 kg it does not know of and a soft computed torque (gain 0.5):
// study d_gravity's worst case, which hangs 3.2 m off the square after 50 laps. One lap.
const char* const kCollapse = "name: collapse\niterations: 1\narm: {payload: 0.5}\nplant: {gravity: 9.81}\n"
                              "controller: {type: computed_torque, gain: 0.5, model: nominal}\noutput: {trace_stride: 1000}\n";

}  // namespace

TEST_CASE("tracking failure: the last lap's RMS position error against the bound", "[tracking_failure]") {
  CHECK(fail_error_bound(0.0, 2.0) == 1.0);   // default: half the reach
  CHECK(fail_error_bound(0.25, 2.0) == 0.25);  // given
  CHECK_FALSE(tracking_failure(laps_with_errors({3.0, 0.5}), 1.0));  // the last lap is judged
  CHECK_FALSE(tracking_failure(laps_with_errors({1.0}), 1.0));       // at the bound: not above it
  const auto f = tracking_failure(laps_with_errors({0.1, 0.2, 1.5}), 1.0);
  REQUIRE(f);
  CHECK(f->iteration == 3);
  CHECK(f->rms_pos_err == 1.5);
  CHECK(f->bound == 1.0);
  CHECK(tracking_failure(laps_with_errors({std::numeric_limits<double>::quiet_NaN()}), 1.0));
  SimulationResult diverged = laps_with_errors({5.0});
  diverged.status.stop(1, 0.5, "speed");
  CHECK_FALSE(tracking_failure(diverged, 1.0));  // diverged stays diverged
  CHECK(status_name(diverged.status, std::nullopt) == "diverged");
  CHECK(status_name(RunStatus{}, f) == "failed");
  CHECK(status_name(RunStatus{}, std::nullopt) == "ok");
  CHECK_FALSE(tracking_failure(laps_with_errors({}), 1.0));
}

TEST_CASE("tracking failure: a collapsing vertical arm ends failed, complete, and counted", "[tracking_failure][batch]") {
  test::TempDir dir("failed-run");
  test::write_text(dir.file("collapse.yaml"), kCollapse);
  const auto r = test::run_cli("run \"" + dir.file("collapse.yaml") + "\" --out \"" + dir.file("out") + "\"", dir);
  INFO(r.output);
  REQUIRE(r.status == 0);  // a failed run is a result
  CHECK_THAT(r.output, Contains("collapse: FAILED: lap 1 rms pos err ") && Contains(" m > sim.fail_error 1 m"));
  const std::string run = dir.file("out/collapse");
  const Json summary = parse_json(test::read_text(run + "/summary.json"), "summary.json");
  CHECK(summary["status"] == "failed");
  CHECK(summary["divergence"].is_null());
  CHECK(summary["failure"]["iteration"] == 1);
  CHECK(summary["failure"]["fail_error_m"] == 1.0);
  CHECK(summary["failure"]["rms_pos_err_m"].get<double>() > 1.0);
  CHECK(summary["failure"]["rms_pos_err_m"] == summary["final_iteration"]["rms_pos_err_m"]);
  // Complete for --resume, which skips it.
  const ExperimentConfig config = load_experiment(dir.file("collapse.yaml"));
  const RunCheck check = check_run(run, config_hash(config));
  REQUIRE(check.state == RunState::complete);
  CHECK(check.status == "failed");
  const auto again = test::run_cli("run \"" + dir.file("collapse.yaml") + "\" --out \"" + dir.file("out") + "\" --resume", dir);
  CHECK_THAT(again.output, Contains("collapse: complete, skipped (--resume)"));
  // sim.fail_error given: used and written back (a 10 m bound: the same run is ok).
  const auto lenient = test::run_cli("run \"" + dir.file("collapse.yaml") + "\" --out \"" + dir.file("lenient") +
                                         "\" --set sim.fail_error=10",
                                     dir);
  CHECK_THAT(lenient.output, Contains("collapse: ok, 1 laps"));
  CHECK_THAT(test::read_text(dir.file("lenient/collapse/config.yaml")), Contains("  fail_error: 10\n"));
  // Not given, it is not written: the resolved configs of earlier runs are unchanged.
  CHECK_THAT(test::read_text(run + "/config.yaml"), !Contains("fail_error"));
}

TEST_CASE("tracking failure: a sweep counts failed runs in sweep.csv, sweep-summary.csv and its line", "[tracking_failure][batch]") {
  test::TempDir dir("failed-sweep");
  test::write_text(dir.file("s.yaml"), std::string(kCollapse) + "sweep: {plant.gravity: [0, 9.81], seed: {count: 2}}\n");
  const auto r = test::run_cli("run \"" + dir.file("s.yaml") + "\" --out \"" + dir.file("out") + "\" -j 2", dir);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains("sweep of 4 runs: 2 ok, 0 diverged, 2 failed"));
  const CsvRows sweep = parse_csv_rows(test::read_text(dir.file("out/collapse/sweep.csv")));
  const std::size_t status = sweep.column("status");
  std::size_t failed = 0;
  for (const auto& row : sweep.rows) failed += row[status] == "failed";
  CHECK(failed == 2);
  const CsvRows summary = parse_csv_rows(test::read_text(dir.file("out/collapse/sweep-summary.csv")));
  const auto col = [&](const char* name) { return summary.column(name); };
  REQUIRE(summary.rows.size() == 2);
  CHECK(summary.rows[1][col("plant.gravity")] == "9.81");
  CHECK(summary.rows[1][col("ok")] == "0");
  CHECK(summary.rows[1][col("failed")] == "2");
  CHECK(summary.rows[1][col("mean_rms_pos_err_m")].empty());  // counted, not averaged
  CHECK(summary.rows[0][col("failed")] == "0");
  CHECK_FALSE(summary.rows[0][col("mean_rms_pos_err_m")].empty());
}

TEST_CASE("tracking failure: a bad sim.fail_error is refused at its place, exit 2, nothing written", "[tracking_failure][cli]") {
  test::TempDir dir("failed-bad");
  for (const char* value : {"0", "-1", "far"}) {
    CAPTURE(value);
    test::write_text(dir.file("bad.yaml"), std::string("iterations: 1\nsim:\n  fail_error: ") + value + "\n");
    const auto r = test::run_cli("run \"" + dir.file("bad.yaml") + "\" --out \"" + dir.file("out") + "\"", dir);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Contains("bad.yaml:3:15: sim.fail_error: expected a number > 0"));
    CHECK_FALSE(fs::exists(dir.file("out")));
  }
}
