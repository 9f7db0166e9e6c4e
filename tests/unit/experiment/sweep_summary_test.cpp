// The sweep summary (experiment/sweep_summary, sample_statistics): against numpy and scipy
// (tests/data/sweep_summary/expected.json, written by make_expected.py there from sweep.csv), by
// hand, and through `fdcmac summarize` and a replicated sweep.
#include "fdcmac/experiment/sweep_summary.hpp"
#include "fdcmac/experiment/sample_statistics.hpp"

#include <cmath>
#include <filesystem>

#include <catch2/catch.hpp>
#include <sys/stat.h>

#include "fdcmac/io/atomic_file.hpp"
#include "fdcmac/io/csv.hpp"
#include "fdcmac/io/json.hpp"
#include "test_util.hpp"
#include "test_paths.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

const std::string kData = fdcmac::test::data_path() + "/sweep_summary";

double cell_of(const CsvRows& csv, std::size_t row, const std::string& column) {
  const std::size_t c = csv.column(column);
  if (c == csv.header.size()) FAIL("no column " << column);
  double v = std::nan("");
  return parse_number(csv.rows[row][c], v) ? v : std::nan("");
}

SweepPlan plan_of(std::vector<std::string> keys) {
  SweepPlan p;
  p.name = "s";
  p.keys = std::move(keys);
  return p;
}

}  // namespace

TEST_CASE("sample statistics: by hand, and the Student t quantiles of scipy", "[summary]") {
  // 1, 2, 3, 4: mean 2.5, s² = (2.25 + 0.25 + 0.25 + 2.25)/3 = 5/3, half-width t(0.975, 3)·s/2.
  const SampleStats s = sample_stats({1.0, 2.0, 3.0, 4.0});
  CHECK(s.n == 4);
  CHECK(s.mean == 2.5);
  CHECK(s.std_dev == Approx(std::sqrt(5.0 / 3.0)).epsilon(1e-15));
  CHECK(s.min == 1.0);
  CHECK(s.max == 4.0);
  CHECK(s.ci95_hi - s.mean == Approx(3.182446305284263 * std::sqrt(5.0 / 3.0) / 2.0).epsilon(1e-12));
  // Equal values: exactly that mean, exactly zero spread (a plain Σx/n of 20 × 0.1 is not 0.1).
  const SampleStats equal = sample_stats(std::vector<double>(20, 0.1));
  CHECK(equal.mean == 0.1);
  CHECK(equal.std_dev == 0.0);
  CHECK(equal.ci95_lo == 0.1);
  const SampleStats one = sample_stats({7.0});
  CHECK(one.mean == 7.0);
  CHECK(std::isnan(one.std_dev));
  CHECK(std::isnan(one.ci95_lo));
  CHECK(std::isnan(sample_stats({}).mean));
  // Closed forms: t(p, 1) = tan(π(p − ½)); t(p, 2) = (2p − 1)·√(2 / (4p(1 − p))).
  const double pi = std::acos(-1.0);
  CHECK(student_t_975(1) == Approx(std::tan(pi * 0.475)).epsilon(1e-13));
  CHECK(student_t_975(2) == Approx(0.95 * std::sqrt(2.0 / (4.0 * 0.975 * 0.025))).epsilon(1e-13));
  // scipy (its own quantile is good to about 2e-11 relative: the closed forms above).
  const Json expected = parse_json(test::read_text(kData + "/expected.json"), "expected.json");
  for (const auto& [dof, t] : expected["t975"].items()) {
    CAPTURE(dof);
    CHECK(student_t_975(std::stoul(dof)) == Approx(t.get<double>()).epsilon(1e-9));
  }
}

TEST_CASE("sweep summary: a synthetic sweep's groups match numpy and scipy", "[summary]") {
  const SweepPlan plan = plan_of({"controller.gain", "replicate"});
  REQUIRE(has_replicates(plan));
  const std::vector<std::string> keys = summary_keys(plan, {});
  CHECK(keys == std::vector<std::string>{"controller.gain"});
  const CsvRows csv = parse_csv_rows(summarize_sweep(test::read_text(kData + "/sweep.csv"), keys));
  REQUIRE(csv.rows.size() == 2);
  CHECK(csv.header.front() == "controller.gain");
  const Json expected = parse_json(test::read_text(kData + "/expected.json"), "expected.json");
  for (std::size_t row = 0; row < 2; ++row) {
    const std::string gain = csv.rows[row][0];
    CAPTURE(gain);
    const Json& g = expected[gain];
    for (const char* count : {"runs", "ok", "diverged"}) CHECK(cell_of(csv, row, count) == g[count].get<double>());
    for (const char* metric : {"rms_q_err_1_rad", "max_tau_1_Nm", "rms_cmac_f_err"}) {
      CAPTURE(metric);
      if (!g.contains(metric)) {  // no ok run has it: empty cells
        CHECK(std::isnan(cell_of(csv, row, std::string("mean_") + metric)));
        continue;
      }
      for (const char* stat : {"mean", "std", "min", "max", "ci95_lo", "ci95_hi"}) {
        CAPTURE(stat);
        CHECK(cell_of(csv, row, fmt::format("{}_{}", stat, metric)) == Approx(g[metric][stat].get<double>()).epsilon(1e-12));
      }
    }
  }
  // iteration and samples are not metrics; run_dir is not either.
  for (const auto& h : csv.header) CHECK_THAT(h, !Contains("iteration") && !Contains("samples") && !Contains("run_dir"));
}

TEST_CASE("sweep summary: --by groups by the keys given, by path or label, and refuses others", "[summary]") {
  const SweepPlan plan = plan_of({"plant.disturbance.std", "controller.type", "replicate"});
  CHECK(summary_keys(plan, {"type"}) == std::vector<std::string>{"controller.type"});
  CHECK(summary_keys(plan, {"controller.type", "std"}) == std::vector<std::string>{"plant.disturbance.std", "controller.type"});
  CHECK_THAT(test::config_error_of([&] { summary_keys(plan, {"controller.gain"}); }),
             Contains("--by controller.gain: not a swept key of sweep 's' (swept: plant.disturbance.std, controller.type, replicate)"));
  CHECK_FALSE(has_replicates(plan_of({"controller.gain"})));
}

TEST_CASE("summarize: a replicated sweep writes sweep-summary.csv, and the command prints it", "[summary][cli]") {
  test::TempDir dir("summary");
  test::write_text(dir.file("s.yaml"),
                   "iterations: 2\ntask: {section_time: 0.25}\nsim: {dt: 0.005}\ncontroller: {type: computed_torque}\n"
                   "plant: {sensor_noise: {q_std: 1e-3}}\n"
                   "sweep:\n  controller.gain: [1, 5]\n  seed: {count: 3}\n");
  const auto run = test::run_cli("run " + dir.file("s.yaml") + " --out " + dir.file("out") + " -j 2 --quiet", dir);
  INFO(run.output);
  REQUIRE(run.status == 0);
  const std::string sweep_dir = dir.file("out/s");
  const std::string written = test::read_text(sweep_dir + "/sweep-summary.csv");
  const CsvRows csv = parse_csv_rows(written);
  REQUIRE(csv.rows.size() == 2);
  CHECK(cell_of(csv, 0, "runs") == 3);
  // The replicates differ (each its own noise), and the summary is of them.
  const CsvRows sweep = parse_csv_rows(test::read_text(sweep_dir + "/sweep.csv"));
  std::vector<double> first;
  for (std::size_t r = 0; r < 3; ++r) first.push_back(cell_of(sweep, r, "rms_q_err_1_rad"));
  CHECK(first[0] != first[1]);
  CHECK(cell_of(csv, 0, "mean_rms_q_err_1_rad") == Approx(sample_stats(first).mean).epsilon(1e-15));

  const auto printed = test::run_cli("summarize " + sweep_dir, dir);
  CHECK(printed.status == 0);
  CHECK(printed.output == written);
  const auto by = test::run_cli("summarize " + sweep_dir + " --by replicate --out " + dir.file("by.csv"), dir);
  CHECK(by.status == 0);
  CHECK(parse_csv_rows(test::read_text(dir.file("by.csv"))).rows.size() == 3);

  const auto bad = test::run_cli("summarize " + sweep_dir + " --by controller.kp --out " + dir.file("bad.csv"), dir);
  CHECK(bad.status == 2);
  CHECK_THAT(bad.output, Contains("--by controller.kp: not a swept key of sweep 's' (swept: controller.gain, replicate)"));
  CHECK_FALSE(fs::exists(dir.file("bad.csv")));
  const auto not_sweep = test::run_cli("summarize " + dir.path().string(), dir);
  CHECK(not_sweep.status == 2);

  // --metrics: those columns only (6 per metric), or exit 2 naming the unknown one, nothing written.
  const auto picked = test::run_cli("summarize " + sweep_dir + " --metrics max_pos_err_m", dir);
  CHECK(picked.status == 0);
  CHECK(parse_csv_rows(picked.output).header.size() == 1 + 4 + 6);  // the group key; runs, ok, diverged, failed; 6 per metric
  const auto unknown = test::run_cli("summarize " + sweep_dir + " --metrics max_pos_err --out " + dir.file("m.csv"), dir);
  CHECK(unknown.status == 2);
  CHECK_THAT(unknown.output, Contains("--metrics max_pos_err: not a final-lap metric of sweep.csv (metrics: rms_q_err_1_rad, "));
  CHECK_FALSE(fs::exists(dir.file("m.csv")));
}

TEST_CASE("sweep summary: --metrics keeps only the metrics named, in their order, and refuses others", "[summary]") {
  // Two groups (gain 1: 1 and 3; gain 5: 2 alone, its diverged run counted, not averaged).
  const std::string sweep_csv =
      "gain,replicate,status,iteration,a_m,b_rad\n"
      "1,0,ok,2,1,10\n"
      "1,1,ok,2,3,30\n"
      "5,0,ok,2,2,20\n"
      "5,1,diverged,1,9,90\n";
  // b_rad of gain 1: mean 20, s = sqrt(((10-20)² + (30-20)²)/1) = 14.142135623730951,
  // CI 20 ± t(0.975, 1) s / sqrt 2 = 20 ± 10 t(0.975, 1), where t with 1 degree of freedom is the
  // Cauchy distribution: t(0.975, 1) = tan(0.475 π) = 12.706204736174696.
  const std::string b_only = summarize_sweep(sweep_csv, {"gain"}, {"b_rad"});
  const CsvRows csv = parse_csv_rows(b_only);
  CHECK(csv.header == std::vector<std::string>{"gain", "runs", "ok", "diverged", "failed", "mean_b_rad", "std_b_rad", "min_b_rad",
                                               "max_b_rad", "ci95_lo_b_rad", "ci95_hi_b_rad"});
  REQUIRE(csv.rows.size() == 2);
  CHECK(csv.rows[1] == std::vector<std::string>{"5", "2", "1", "1", "0", "20", "", "20", "20", "", ""});
  CHECK(cell_of(csv, 0, "mean_b_rad") == 20.0);
  CHECK(cell_of(csv, 0, "std_b_rad") == Approx(std::sqrt(200.0)).epsilon(1e-15));
  CHECK(cell_of(csv, 0, "ci95_hi_b_rad") == Approx(20.0 + 127.06204736174696).epsilon(1e-12));
  // In the order given; every metric when none is named.
  const CsvRows both = parse_csv_rows(summarize_sweep(sweep_csv, {"gain"}, {"b_rad", "a_m"}));
  CHECK(both.header[5] == "mean_b_rad");
  CHECK(both.header[11] == "mean_a_m");
  CHECK(parse_csv_rows(summarize_sweep(sweep_csv, {"gain"})).header.size() == 5 + 12);
  CHECK_THAT(test::config_error_of([&] { summarize_sweep(sweep_csv, {"gain"}, {"a_m", "c_m"}); }),
             Contains("--metrics c_m: not a final-lap metric of sweep.csv (metrics: a_m, b_rad)"));
  CHECK_THAT(test::config_error_of([&] { summarize_sweep(sweep_csv, {"gain"}, {"iteration"}); }),
             Contains("--metrics iteration: not a final-lap metric"));
}

namespace {

// A small sweep of two runs, run once per test binary (2 laps of 3 s at dt 5 ms).
const std::string& small_sweep_dir() {
  static test::TempDir dir("summary-checks");
  static const std::string sweep = [] {
    test::write_text(dir.file("s.yaml"), "iterations: 2\ntask: {section_time: 0.25}\nsim: {dt: 0.005}\n"
                                         "controller: {type: computed_torque}\nsweep:\n  controller.gain: [1, 5]\n");
    const auto run = test::run_cli("run " + dir.file("s.yaml") + " --out " + dir.file("out") + " --quiet", dir);
    REQUIRE(run.status == 0);
    return dir.file("out/s");
  }();
  return sweep;
}

}  // namespace

TEST_CASE("reliability: summarize refuses a corrupt sweep.csv, naming file, row and column", "[reliability][summary][cli]") {
  const std::string sweep_dir = small_sweep_dir();
  const std::string csv_path = sweep_dir + "/sweep.csv";
  const std::string good = test::read_text(csv_path);
  const CsvRows rows = parse_csv_rows(good);
  const SweepPlan plan = read_plan(sweep_dir);
  REQUIRE_NOTHROW(check_sweep_csv(good, plan, csv_path));
  const std::size_t metric = rows.column("rms_q_err_1_rad");
  REQUIRE(metric > 0);
  REQUIRE(metric < rows.header.size());
  // Row 2 (line 3) with one cell replaced, or rows removed/added.
  auto with_cell = [&](std::size_t column, const std::string& value) {
    CsvRows changed = rows;
    changed.rows[1][column] = value;
    std::string text;
    for (const auto* r : {&changed.header, &changed.rows[0], &changed.rows[1]}) {
      for (std::size_t c = 0; c < r->size(); ++c) text += (c ? "," : "") + csv_cell((*r)[c]);
      text += "\n";
    }
    return text;
  };
  const std::size_t status = rows.column("status");
  REQUIRE(status < rows.header.size());
  const std::string at = csv_path + ": row 2 (line 3), column ";
  struct Case {
    std::string text, message;
  };
  const std::string first_two_lines = good.substr(0, good.find('\n', good.find('\n') + 1) + 1);
  const std::vector<Case> cases = {
      {with_cell(metric, "abc"), at + "rms_q_err_1_rad: expected a number, got 'abc'"},
      {with_cell(metric, "nan"), at + "rms_q_err_1_rad: expected a finite number in an ok run, got 'nan'"},
      {with_cell(metric, "inf"), at + "rms_q_err_1_rad: expected a finite number in an ok run, got 'inf'"},
      {with_cell(status, "fine"), at + "status: expected ok, diverged, failed, missing or stale, got 'fine'"},
      {with_cell(0, "7"), at + "controller.gain: expected the plan's value '5', got '7'"},
      {first_two_lines, csv_path + ": 1 rows, but the plan (sweep-plan.yaml) has 2 runs: run 'gain=5' has no row"},
      {good + good.substr(good.find('\n') + 1), csv_path + ": row 3 (line 4), column run_dir: a row beyond the plan's 2 runs"},
  };
  for (const Case& c : cases) {
    INFO(c.message);
    CHECK_THROWS_WITH(check_sweep_csv(c.text, plan, csv_path), Contains(c.message));
    // And through the command: exit 2, the message, nothing written.
    test::write_text(csv_path, c.text);
    test::TempDir scratch("summary-checks-cli");
    const auto r = test::run_cli("summarize " + sweep_dir + " --out " + scratch.file("o.csv"), scratch);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Contains(c.message));
    CHECK_FALSE(fs::exists(scratch.file("o.csv")));
  }
  // A diverged run's metrics may be inf or nan: counted as diverged, not averaged.
  CHECK_NOTHROW(check_sweep_csv(with_cell(status, "diverged"), plan, csv_path));
  CHECK_NOTHROW(check_sweep_csv(with_cell(metric, "inf").replace(with_cell(metric, "inf").rfind(",ok,"), 4, ",diverged,"), plan, csv_path));
  // A failed run (completed, off its path: experiment/tracking_failure.hpp) is summarized, counted
  // as failed and not averaged: through the command, exit 0 and the second group's counts.
  CHECK_NOTHROW(check_sweep_csv(with_cell(status, "failed"), plan, csv_path));
  test::write_text(csv_path, with_cell(status, "failed"));
  {
    test::TempDir scratch("summary-checks-failed");
    const auto r = test::run_cli("summarize " + sweep_dir + " --out " + scratch.file("o.csv"), scratch);
    REQUIRE(r.status == 0);
    const CsvRows summary = parse_csv_rows(test::read_text(scratch.file("o.csv")));
    REQUIRE(summary.rows.size() == 2);
    CHECK(cell_of(summary, 1, "runs") == 1.0);
    CHECK(cell_of(summary, 1, "ok") == 0.0);
    CHECK(cell_of(summary, 1, "failed") == 1.0);
    CHECK(std::isnan(cell_of(summary, 1, "mean_rms_q_err_1_rad")));
    CHECK(cell_of(summary, 0, "failed") == 0.0);
  }
  test::write_text(csv_path, good);
}

TEST_CASE("summarize: every stored sweep is summarized, and a stored sweep-summary.csv is what the command writes",
          "[summary][cli][regression]") {
  // `fdcmac run` writes sweep-summary.csv itself; `fdcmac summarize` checks sweep.csv against the
  // plan first (check_sweep_csv). Every stored sweep must pass that check, failed runs included
  // (results/beyond/d_gravity has some), and give back the stored summary's bytes.
  std::size_t sweeps = 0, with_summary = 0, failed_rows = 0;
  for (const auto& entry : fs::recursive_directory_iterator(fdcmac::test::source_path() + "/results")) {
    if (entry.path().filename() != "sweep-plan.yaml") continue;
    const std::string dir = entry.path().parent_path().string();
    CAPTURE(dir);
    const std::string csv = test::read_text(dir + "/sweep.csv");
    for (std::size_t at = csv.find(",failed,"); at != std::string::npos; at = csv.find(",failed,", at + 1)) ++failed_rows;
    test::TempDir scratch("summary-stored");
    const auto r = test::run_cli("summarize " + dir + " --out " + scratch.file("o.csv"), scratch);
    CHECK(r.status == 0);
    CHECK(r.output.find("error") == std::string::npos);
    if (fs::exists(dir + "/" + kSweepSummaryFile)) {
      CHECK(test::read_text(scratch.file("o.csv")) == test::read_text(dir + "/" + kSweepSummaryFile));
      ++with_summary;
    }
    ++sweeps;
  }
  CHECK(sweeps >= 19);       // 19 when written: 17 in results/beyond, 2 in results/thesis
  CHECK(with_summary >= 6);  // the replicated ones
  CHECK(failed_rows > 0);
}

TEST_CASE("reliability: summarize --out refuses a device, FIFO, directory, symlink or its own input", "[reliability][summary][cli]") {
  const std::string sweep_dir = small_sweep_dir();
  const std::string before = test::read_text(sweep_dir + "/sweep.csv");
  test::TempDir dir("summary-out");
  REQUIRE(::mkfifo(dir.file("fifo").c_str(), 0600) == 0);
  fs::create_directory(dir.file("dir"));
  test::write_text(dir.file("target.csv"), "keep\n");
  fs::create_symlink(dir.file("target.csv"), dir.file("link.csv"));
  struct Case {
    std::string out, kind;
  };
  for (const Case& c : {Case{dir.file("fifo"), "FIFO"}, Case{dir.file("dir"), "directory"},
                        Case{dir.file("link.csv"), "symbolic link"}}) {
    const auto r = test::run_cli("summarize " + sweep_dir + " --out " + c.out, dir);
    INFO(r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Contains(c.out + ": refusing to replace a " + c.kind + " with a regular file"));
  }
  CHECK(fs::is_fifo(dir.file("fifo")));
  CHECK(fs::is_symlink(dir.file("link.csv")));
  CHECK(test::read_text(dir.file("target.csv")) == "keep\n");
  // /dev/null is only checked, never written (the refusal comes before any write).
  const auto null = test::run_cli("summarize " + sweep_dir + " --out /dev/null", dir);
  CHECK(null.status == 2);
  CHECK_THAT(null.output, Contains("/dev/null: refusing to replace a character device"));
  CHECK(fs::is_character_file("/dev/null"));
  // The sweep's own files, by any name.
  for (const std::string& own : {sweep_dir + "/sweep.csv", sweep_dir + "/../s/sweep-plan.yaml"}) {
    const auto r = test::run_cli("summarize " + sweep_dir + " --out " + own, dir);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Contains("an input of this command"));
  }
  CHECK(test::read_text(sweep_dir + "/sweep.csv") == before);
  // The library's writer refuses the same targets (exit 1 where a command writes them).
  CHECK_THROWS_WITH(write_file_atomically(dir.file("fifo"), "x"), Contains("refusing to replace a FIFO"));
  CHECK_THROWS_WITH(write_file_atomically(dir.file("link.csv"), "x"), Contains("refusing to replace a symbolic link"));
}
