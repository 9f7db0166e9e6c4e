// provenance.json (experiment/provenance) and the determinism of a replicated random sweep
// (issue 14): every file but provenance*.json byte-identical at -j 1 and -j 2, as shards merged,
// and interrupted then resumed; provenance in every run and sweep directory, written before
// summary.json, with the resumed runs listed; compare passes over it.
#include "fdcmac/experiment/provenance.hpp"
#include "fdcmac/experiment/experiment.hpp"

#include <filesystem>
#include <regex>

#include <catch2/catch.hpp>

#include "fdcmac/io/build_info.hpp"
#include "fdcmac/io/json.hpp"
#include "fdcmac/io/result_compare.hpp"
#include "test_util.hpp"
#include "test_paths.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// A small sweep with every random source: 2 gains × 3 replicates of a noisy, disturbed,
// perturbed computed-torque run (0.4 s laps).
const char* kSweep =
    "name: rs\niterations: 3\ntask: {section_time: 0.1, side: 0.02}\nsim: {dt: 0.001}\n"
    "controller: {type: computed_torque, model: nominal}\n"
    "perturbation: {fraction: 0.1}\n"
    "plant:\n  disturbance: {type: random, std: 0.01}\n  sensor_noise: {q_std: 1e-4, dq_std: 1e-3}\n"
    "sweep:\n  controller.gain: [1, 5]\n  seed: {count: 3}\n";

struct ProvenanceFixture {
  test::TempDir dir{"provenance"};
  std::string config = dir.file("rs.yaml");
  ProvenanceFixture() { test::write_text(config, kSweep); }
  test::CommandResult run(const std::string& out, const std::string& args) {
    return test::run_cli("run \"" + config + "\" --out \"" + dir.file(out) + "\" " + args, dir);
  }
  fs::path sweep(const std::string& out) const { return dir.path() / out / "rs"; }
};

}  // namespace

TEST_CASE("provenance: the build is described, and times are ISO 8601 UTC", "[provenance]") {
  const BuildInfo& b = build_info();
  const std::string revision = b.revision;
  CHECK((revision == "unknown" || std::regex_match(revision, std::regex("[0-9a-f]{40}"))));
  const std::string dirty = b.dirty;
  CHECK((dirty == "true" || dirty == "false" || dirty == "unknown"));
  CHECK(std::string(b.compiler).size() > 0);
  CHECK(std::regex_match(utc_now_text(), std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z)")));
  const Json j = parse_json(run_provenance_json({{"fdcmac", "run", "x.yaml"}, {"a.b=1"}, "t0"}, "t1", 0.5, true), "p");
  CHECK(j["invocation"]["command_line"] == Json::array({"fdcmac", "run", "x.yaml"}));
  CHECK(j["invocation"]["overrides"] == Json::array({"a.b=1"}));
  CHECK(j["run"]["started_utc"] == "t1");
  CHECK(j["run"]["wall_time_s"] == 0.5);
  CHECK(j["run"]["trace_recorded"] == true);
  CHECK(parse_json(run_provenance_json({}, "t1", 0.5, false), "p")["run"]["trace_recorded"] == false);
  CHECK(j["machine"]["cores"].get<int>() >= 1);
  for (const char* key : {"cpu", "os", "host"}) CHECK_FALSE(j["machine"][key].get<std::string>().empty());
  CHECK(j["build"]["revision"] == revision);
}

TEST_CASE("provenance: a replicated random sweep is byte-identical at -j 1, -j 2, as merged shards and resumed",
          "[provenance][seeds]") {
  ProvenanceFixture f;
  REQUIRE(f.run("j1", "-j 1 -q --set controller.feedforward=true").status == 0);
  REQUIRE(f.run("j2", "-j 2 -q --set controller.feedforward=true").status == 0);
  const auto j1 = test::tree(f.sweep("j1"));
  CHECK(j1.size() == 6 * 4 + 3);  // per run: config, iterations, trace, summary; sweep-plan, sweep.csv, sweep-summary.csv
  CHECK(j1 == test::tree(f.sweep("j2")));
  // Replicates differ, and the gains of one replicate share its disturbance (common random numbers).
  CHECK(j1.at("gain=1,replicate=0/iterations.csv") != j1.at("gain=1,replicate=1/iterations.csv"));
  const std::string c10 = j1.at("gain=1,replicate=0/config.yaml"), c50 = j1.at("gain=5,replicate=0/config.yaml");
  const auto seed_line = [](const std::string& text, const std::string& section) {
    const auto at = text.find("  seed: ", text.find(section));
    return text.substr(at, text.find('\n', at) - at);
  };
  CHECK(seed_line(c10, "disturbance:") == seed_line(c50, "disturbance:"));
  CHECK(seed_line(c10, "perturbation:") == seed_line(c50, "perturbation:"));

  // Provenance in every run directory and the sweep's, never in the compared trees above.
  for (const auto& e : fs::directory_iterator(f.sweep("j1"))) {
    if (e.is_directory()) CHECK(fs::is_regular_file(e.path() / "provenance.json"));
  }
  const Json root = parse_json(test::read_text((f.sweep("j1") / "provenance.json").string()), "p");
  CHECK(root["sweep"]["runs_run"].size() == 6);
  CHECK(root["sweep"]["runs_resumed"].empty());
  CHECK(root["invocation"]["overrides"] == Json::array({"controller.feedforward=true"}));
  CompareOptions exact;
  exact.rtol = exact.atol = 0.0;
  const CompareReport report = compare_results(f.sweep("j1"), f.sweep("j2"), exact);
  CHECK(report.ok());
  CHECK(report.provenance.size() == 7);
  CHECK_THAT(format_report(report), Contains("7 provenance files of EXPECTED not compared"));

  // Shards, merged.
  REQUIRE(f.run("sh", "-q --shard 1/2 --set controller.feedforward=true").status == 0);
  REQUIRE(f.run("sh", "-q --shard 2/2 --set controller.feedforward=true").status == 0);
  CHECK(fs::is_regular_file(f.sweep("sh") / "provenance-shard-2-of-2.json"));
  REQUIRE(test::run_cli("merge -q \"" + f.sweep("sh").string() + "\"", f.dir).status == 0);
  auto merged = test::tree(f.sweep("sh"));
  for (const char* shard_csv : {"sweep-shard-1-of-2.csv", "sweep-shard-2-of-2.csv"}) merged.erase(shard_csv);
  CHECK(merged == j1);

  // Interrupted (two runs lost), then resumed: the same files, and the resumed runs recorded.
  fs::remove(f.sweep("j2") / "gain=5,replicate=1" / "summary.json");
  fs::remove_all(f.sweep("j2") / "gain=1,replicate=2");
  const auto resumed = f.run("j2", "-j 2 -q --resume --set controller.feedforward=true");
  INFO(resumed.output);
  REQUIRE(resumed.status == 0);
  CHECK(test::tree(f.sweep("j2")) == j1);
  const Json again = parse_json(test::read_text((f.sweep("j2") / "provenance.json").string()), "p");
  CHECK(again["sweep"]["runs_run"] == Json::array({"gain=1,replicate=2", "gain=5,replicate=1"}));
  CHECK(again["sweep"]["runs_resumed"].size() == 4);
}

TEST_CASE("provenance: written before summary.json, so a run whose provenance fails has no summary", "[provenance]") {
  test::TempDir dir("provenance-order");
  const ExperimentConfig config = parse_experiment(
      YamlDocument::from_string("iterations: 1\ntask: {section_time: 0.1, side: 0.02}\n", "p.yaml"), "p");
  const ExperimentResult result = run_experiment(config);
  const fs::path run = dir.path() / "p";
  write_run(run.string(), config, result, Invocation{{"fdcmac"}, {}, "t0"});
  CHECK(fs::is_regular_file(run / "provenance.json"));
  CHECK(fs::is_regular_file(run / "summary.json"));
  // A directory in the way of provenance.json: its write fails, and summary.json (written after
  // it, and removed first) is not there to vouch for the run.
  fs::remove(run / "provenance.json");
  fs::create_directories(run / "provenance.json" / "in-the-way");
  CHECK_THROWS(write_run(run.string(), config, result));
  CHECK_FALSE(fs::exists(run / "summary.json"));
}


TEST_CASE("provenance: inside a Slurm job the job, array-job and array-task ids are recorded, outside none", "[provenance]") {
  ProvenanceFixture f;
  test::write_text(f.config, "name: rs\niterations: 1\ntask: {section_time: 0.1, side: 0.02}\nsim: {dt: 0.001}\n"
                             "controller: {type: computed_torque}\nsweep:\n  controller.gain: [1, 5]\n");
  const std::string run = "run \"" + f.config + "\" -q -j 1 --out ";
  // As a Slurm array task sees its variables (an array task's SLURM_JOB_ID is its own job id).
  const auto in_job = test::run_shell("env SLURM_JOB_ID=1042 SLURM_ARRAY_JOB_ID=1040 SLURM_ARRAY_TASK_ID=3 \"" +
                                      fdcmac::test::cli_path() + "\" " + run + "\"" + f.dir.file("in") + "\"",
                                      f.dir);
  INFO(in_job.output);
  REQUIRE(in_job.status == 0);
  const Json expected{{"name", "slurm"}, {"job_id", "1042"}, {"array_job_id", "1040"}, {"array_task_id", "3"}};
  const fs::path sweep = f.sweep("in");
  CHECK(parse_json(test::read_text((sweep / "provenance.json").string()), "p")["scheduler"] == expected);
  CHECK(parse_json(test::read_text((sweep / "gain=1" / "provenance.json").string()), "p")["scheduler"] ==
        expected);
  // A plain (non-array) job has no array ids; outside a job there is no scheduler key at all.
  const auto plain = test::run_shell("env -u SLURM_ARRAY_JOB_ID -u SLURM_ARRAY_TASK_ID SLURM_JOB_ID=7 \"" +
                                     fdcmac::test::cli_path() + "\" " + run + "\"" + f.dir.file("plain") + "\"",
                                     f.dir);
  REQUIRE(plain.status == 0);
  CHECK(parse_json(test::read_text((f.sweep("plain") / "provenance.json").string()), "p")["scheduler"] ==
        Json{{"name", "slurm"}, {"job_id", "7"}});
  const auto outside = test::run_shell("env -u SLURM_JOB_ID -u SLURM_ARRAY_JOB_ID -u SLURM_ARRAY_TASK_ID \"" +
                                       fdcmac::test::cli_path() + "\" " + run + "\"" + f.dir.file("out") + "\"",
                                       f.dir);
  REQUIRE(outside.status == 0);
  CHECK_FALSE(parse_json(test::read_text((f.sweep("out") / "provenance.json").string()), "p").contains("scheduler"));
  CHECK_FALSE(parse_json(test::read_text((f.sweep("out") / "gain=5" / "provenance.json").string()), "p")
                  .contains("scheduler"));
}
