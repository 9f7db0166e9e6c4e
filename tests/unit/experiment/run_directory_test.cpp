// What makes a run directory a complete run (experiment/run_directory): its files parse and agree
// with its summary, so `--resume` and `merge` never take a corrupt run for a done one (issue 12.7).
#include "fdcmac/experiment/run_directory.hpp"

#include <algorithm>
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/io/csv.hpp"
#include "test_util.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// Two laps of computed torque: fast, and a real run's four files.
const char* const kRunYaml = "name: one\niterations: 2\ncontroller: {type: computed_torque, model: nominal}\noutput: {trace_stride: 500}\n";

struct WrittenRun {
  test::TempDir dir{"run-dir"};
  ExperimentConfig config;
  std::string run;
  std::string hash;
  WrittenRun() {
    test::write_text(dir.file("one.yaml"), kRunYaml);
    config = load_experiment(dir.file("one.yaml"));
    run = dir.file("one");
    write_run(run, config, run_experiment(config));
    hash = config_hash(config);
  }
  std::string file(const char* name) const { return (fs::path(run) / name).string(); }
  void replace(const char* name, const std::string& from, const std::string& to) const {
    std::string text = test::read_text(file(name));
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    test::write_text(file(name), text);
  }
};

}  // namespace

TEST_CASE("run directory: config_hash is FNV-1a 64 of the config text", "[io][batch]") {
  // Published FNV-1a 64-bit test vectors.
  CHECK(config_text_hash("") == "cbf29ce484222325");
  CHECK(config_text_hash("a") == "af63dc4c8601ec8c");
  CHECK(config_text_hash("foobar") == "85944171f73967e8");
}

TEST_CASE("run directory: a run as written is complete, with its status and last row as written", "[batch]") {
  WrittenRun w;
  const RunCheck c = check_run(w.run, w.hash);
  INFO(c.problem);
  REQUIRE(c.state == RunState::complete);
  CHECK(c.status == "ok");
  const CsvRows rows = parse_csv_rows(test::read_text(w.file(kIterationsFile)));
  CHECK(rows.rows.size() == 2);
  CHECK(c.columns == rows.header);
  CHECK(c.final_row == rows.rows.back());
  CHECK(config_text_hash(test::read_text(w.file(kConfigFile))) == w.hash);
  CHECK(check_run(w.run, "0123456789abcdef").state == RunState::stale);
  CHECK(check_run(w.dir.file("never-run"), w.hash).state == RunState::missing);
  CHECK(check_run(w.dir.file("never-run"), w.hash).problem.empty());
}

TEST_CASE("run directory: a run is complete only if its files parse and match its summary", "[batch]") {
  WrittenRun w;
  std::string expected_problem;
  SECTION("iterations.csv replaced by x,y") {
    test::write_text(w.file(kIterationsFile), "x,y\n");
    expected_problem = "iterations.csv: 0 data rows, but summary.json says iterations_recorded 2";
  }
  SECTION("iterations.csv with an unclosed quote") {
    w.replace(kIterationsFile, "\n2,", "\n\"2,");
    expected_problem = "iterations.csv: line 3: a quoted cell is not closed";
  }
  SECTION("iterations.csv with a row of too few cells") {
    w.replace(kIterationsFile, "\n2,", "\n2\n");
    expected_problem = "iterations.csv: data row 2 has";
  }
  SECTION("iterations.csv whose last row is not the summary's final iteration") {
    w.replace(kIterationsFile, "\n2,", "\n3,");
    expected_problem = "iterations.csv: the last row is not the final_iteration of summary.json";
  }
  SECTION("iterations.csv missing") {
    fs::remove(w.file(kIterationsFile));
    expected_problem = "iterations.csv: cannot open file: No such file or directory";
  }
  SECTION("config.yaml edited") {
    test::write_text(w.file(kConfigFile), test::read_text(w.file(kConfigFile)) + "# edited\n");
    expected_problem = "config.yaml: not the config of config_hash";
  }
  SECTION("trace.csv missing or cut") {
    fs::remove(w.file(kTraceFile));
    expected_problem = "trace.csv: cannot open file";
  }
  SECTION("summary.json not JSON") {
    test::write_text(w.file(kSummaryFile), "{\"config_hash\": \"" + w.hash + "\", ");
    expected_problem = "summary.json: malformed JSON";
  }
  SECTION("summary.json with an unknown status") {
    w.replace(kSummaryFile, "\"status\": \"ok\"", "\"status\": \"fine\"");
    expected_problem = "summary.json: status is none of ok, diverged, failed";
  }
  const RunCheck c = check_run(w.run, w.hash);
  CHECK(c.state == RunState::missing);
  CHECK_THAT(c.problem, Contains(expected_problem));
  CHECK(c.final_row.empty());
}

TEST_CASE("run directory: --resume reruns a run whose iterations.csv is corrupt, merge refuses it, naming why", "[batch][cli]") {
  test::TempDir dir("run-dir-cli");
  test::write_text(dir.file("sw.yaml"),
                   "name: sw\niterations: 1\ncontroller: {type: computed_torque, model: nominal}\noutput: {trace_stride: 500}\n"
                   "sweep:\n  controller.gain: [0.5, 1]\n");
  const std::string run = "run \"" + dir.file("sw.yaml") + "\" --out \"" + dir.path().string() + "\"";
  REQUIRE(test::run_cli(run + " -q", dir).status == 0);
  const fs::path sweep = dir.path() / "sw";
  const std::string csv = (sweep / "gain=1" / kIterationsFile).string();
  const std::string good = test::read_text(csv);
  const std::string sweep_csv = test::read_text((sweep / "sweep.csv").string());
  for (const char* corrupt : {"x,y\n", "iteration,samples\n\"1,2\n"}) {
    CAPTURE(corrupt);
    test::write_text(csv, corrupt);
    const auto merged = test::run_cli("merge \"" + sweep.string() + "\"", dir);
    INFO(merged.output);
    CHECK(merged.status == 1);
    CHECK_THAT(merged.output, Contains("1 of 2 runs have no completed summary: gain=1") &&
                                  Contains("not complete: " + csv));
    CHECK(test::read_text((sweep / "sweep.csv").string()) == sweep_csv);  // not rewritten
    const auto resumed = test::run_cli(run + " --resume", dir);
    INFO(resumed.output);
    CHECK(resumed.status == 0);
    CHECK_THAT(resumed.output, Contains("(1 run now, 1 skipped as complete)"));
    CHECK(test::read_text(csv) == good);
    CHECK(test::read_text((sweep / "sweep.csv").string()) == sweep_csv);
  }
}

TEST_CASE("reliability: a run is complete only with the trace rows its config implies and a status its divergence agrees with",
          "[reliability][batch]") {
  WrittenRun w;
  std::string expected_problem;
  SECTION("trace.csv cut at a line break") {
    const std::string trace = test::read_text(w.file(kTraceFile));
    const std::size_t cut = trace.rfind('\n', trace.size() - 2) + 1;  // the last row removed, whole
    test::write_text(w.file(kTraceFile), trace.substr(0, cut));
    expected_problem = "trace.csv: ";
  }
  SECTION("trace.csv with a row added") {
    const std::string trace = test::read_text(w.file(kTraceFile));
    test::write_text(w.file(kTraceFile), trace + trace.substr(trace.rfind('\n', trace.size() - 2) + 1));
    expected_problem = "trace.csv: ";
  }
  SECTION("status ok with a divergence record") {
    w.replace(kSummaryFile, "\"divergence\": null", "\"divergence\": {\"iteration\": 1, \"t_s\": 1, \"reason\": \"x\"}");
    expected_problem = "summary.json: status ok, but a divergence is recorded";
  }
  SECTION("status diverged without a divergence record") {
    w.replace(kSummaryFile, "\"status\": \"ok\"", "\"status\": \"diverged\"");
    expected_problem = "summary.json: status diverged, but no divergence is recorded";
  }
  const RunCheck c = check_run(w.run, w.hash);
  CHECK(c.state == RunState::missing);
  CHECK_THAT(c.problem, Contains(expected_problem));
}

TEST_CASE("reliability: the trace row count a run must have is the recorder's, by hand", "[reliability][batch]") {
  WrittenRun w;
  // Default lap: 12 section times of 1 s at dt 1e-3 s (docs/config.md): 12 000 steps, every 500th
  // kept in each of the two traced laps (trace_iterations [1, -1]): 2 · 24 rows and a header.
  const std::string trace = test::read_text(w.file(kTraceFile));
  CHECK(std::count(trace.begin(), trace.end(), '\n') == 2 * 24 + 1);
  CHECK(check_run(w.run, w.hash).state == RunState::complete);
}

TEST_CASE("reliability: config_content_hash is the text's hash without files and covers each file's bytes", "[reliability][batch]") {
  CHECK(config_content_hash("a", {}) == config_text_hash("a"));
  // FNV-1a 64 of "a", NUL, "1", NUL, "b": the text and one file of one byte.
  CHECK(config_content_hash("a", {"b"}) == config_text_hash(std::string("a\0" "1\0" "b", 5)));
  CHECK(config_content_hash("a", {"b"}) != config_content_hash("a", {"c"}));
  CHECK(config_content_hash("a", {"b", ""}) != config_content_hash("a", {"b"}));
}

TEST_CASE("run directory: a run without a trace records no trace row, removes an old trace.csv, and is complete as written",
          "[batch]") {
  WrittenRun w;  // traced: its trace.csv is the stale one
  const ExperimentResult traced = run_experiment(w.config), plain = run_experiment(w.config, false);
  REQUIRE(traced.simulation.trace.rows() == 2 * 24);
  CHECK(plain.simulation.trace.rows() == 0);  // not collected, not merely left unwritten
  CHECK(plain.simulation.trace.columns == traced.simulation.trace.columns);
  CHECK(to_csv(plain.simulation.iterations) == to_csv(traced.simulation.iterations));
  write_run(w.run, w.config, plain);
  CHECK_FALSE(fs::exists(w.file(kTraceFile)));
  const RunCheck as_written = check_run(w.run, w.hash);
  INFO(as_written.problem);
  CHECK(as_written.state == RunState::complete);
  const RunCheck required = check_run(w.run, w.hash, TraceRule::required);
  CHECK(required.state == RunState::missing);
  CHECK_THAT(required.problem, Contains(w.file(kTraceFile) + ": none, as the run was written without a trace (--no-trace)"));
  // The provenance is what says so: a traced run whose trace.csv is lost stays incomplete.
  write_run(w.run, w.config, traced);
  fs::remove(w.file(kTraceFile));
  CHECK_THAT(check_run(w.run, w.hash).problem, Contains("trace.csv: cannot open file"));
}

TEST_CASE("run directory: a trace.csv that cannot be removed fails the write before summary.json", "[batch]") {
  WrittenRun w;
  fs::remove(w.file(kTraceFile));
  fs::create_directories(fs::path(w.file(kTraceFile)) / "inside");  // a non-empty directory: remove fails
  CHECK_THROWS_WITH(write_run(w.run, w.config, run_experiment(w.config, false)), Contains("cannot remove " + w.file(kTraceFile)));
  CHECK_FALSE(fs::exists(w.file(kSummaryFile)));
}
