// `fdcmac slurm` (app/slurm_command) without a Slurm: a stand-in sbatch records its arguments
// and prints job ids, and the written batch scripts are run by bash with the variables Slurm
// would set, shard by shard, then the merge script: the merged sweep.csv equals one process's,
// and a task resubmitted alone (SLURM_ARRAY_TASK_COUNT=1) still runs shard K of the same N.
// Refusals: exit 2, nothing written, sbatch never called. tests/slurm/run_test.sh runs the same
// launcher on a real single-node Slurm.
#include <filesystem>

#include <catch2/catch.hpp>

#include "test_util.hpp"
#include "test_paths.hpp"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// 2 gains × 3 payloads = 6 runs of 1 lap.
const char* const kSlurmSweep =
    "name: sl\niterations: 1\ntask: {section_time: 0.1, side: 0.02}\nsim: {dt: 0.001}\n"
    "controller: {type: computed_torque, model: nominal}\n"
    "sweep:\n  controller.gain: [1, 5]\n  arm.payload: [0, 0.5, 1]\n";

// An sbatch that appends its arguments (one line per call) to calls.txt and prints job ids
// 100, 101, … as `sbatch --parsable` does ("id;cluster").
const char* const kFakeSbatch =
    "#!/bin/sh\n"
    "dir=$(dirname \"$0\")\n"
    "n=$(cat \"$dir/next\" 2>/dev/null || echo 100)\n"
    "echo \"$@\" >>\"$dir/calls.txt\"\n"
    "echo $((n + 1)) >\"$dir/next\"\n"
    "echo \"$n;cluster\"\n";

struct SlurmFixture {
  fdcmac::test::TempDir dir{"slurm-command"};
  std::string config = dir.file("sl.yaml");
  std::string sbatch = dir.file("fake/sbatch");
  SlurmFixture() {
    fdcmac::test::write_text(config, kSlurmSweep);
    fs::create_directories(dir.path() / "fake");
    fdcmac::test::write_text(sbatch, kFakeSbatch);
    fs::permissions(sbatch, fs::perms::owner_all);
  }
  fdcmac::test::CommandResult slurm(const std::string& args) {
    return fdcmac::test::run_cli("slurm \"" + config + "\" --out \"" + dir.file("out") + "\" --sbatch \"" + sbatch + "\" " +
                                     args,
                                 dir);
  }
  std::string calls() const {
    const std::string path = dir.file("fake/calls.txt");
    return fs::exists(path) ? fdcmac::test::read_text(path) : "";
  }
  fs::path scripts() const { return dir.path() / "out" / "sl.slurm"; }
  // Runs a written script as Slurm would start it (bash, with these variables).
  int run_script(const std::string& name, const std::string& variables) {
    return fdcmac::test::run_shell(
               "env -u SLURM_JOB_ID " + variables + " bash \"" + (scripts() / name).string() + "\"", dir)
        .status;
  }
};

}  // namespace

TEST_CASE("slurm: --dry-run prints both scripts and the sbatch commands, and writes and submits nothing", "[slurm]") {
  SlurmFixture f;
  const auto r = f.slurm("--shards 4 -c 2 --dry-run --set \"task.center=[0, 1.2]\" -- --time=00:10:00");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const std::string s = (f.dir.path() / "out" / "sl.slurm").string();
  CHECK_THAT(r.output, Contains("#SBATCH --array=1-4\n"));
  CHECK_THAT(r.output, Contains("#SBATCH --cpus-per-task=2\n"));
  CHECK_THAT(r.output, Contains("#SBATCH --output=" + s + "/shard-%a.log\n"));
  // The shard count is the literal 4, not the array's size: a lone resubmitted task is shard K of 4.
  CHECK_THAT(r.output, Contains("--resume \\\n  -j \"${SLURM_CPUS_PER_TASK:-1}\" --shard "
                                "\"${SLURM_ARRAY_TASK_ID:?submit this script with sbatch}/4\"\n"));
  CHECK_THAT(r.output, Contains("exec " + fdcmac::test::cli_path() + " run " + f.config + " --out " + f.dir.file("out") +
                                " --set 'task.center=[0, 1.2]' --resume \\\n"));
  CHECK_THAT(r.output, Contains("exec " + fdcmac::test::cli_path() + " merge " + (f.dir.path() / "out" / "sl").string() + "\n"));
  CHECK_THAT(r.output, Contains(f.sbatch + " --parsable --time=00:10:00 " + s + "/array.sbatch\n"));
  CHECK_THAT(r.output, Contains(f.sbatch + " --parsable --dependency=afterany:ARRAY_JOB_ID --time=00:10:00 " + s + "/merge.sbatch\n"));
  CHECK_FALSE(fs::exists(f.dir.path() / "out"));
  CHECK(f.calls().empty());
}

TEST_CASE("slurm: submits the array, then the merge after it (afterany), and prints both job ids", "[slurm]") {
  SlurmFixture f;
  const auto r = f.slurm("--shards 3 -- --partition short");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const std::string s = f.scripts().string();
  CHECK_THAT(r.output, Contains("sl: array job 100: shards 1-3 of 3 (6 runs)"));
  CHECK_THAT(r.output, Contains("sl: merge job 101: after job 100 ends (afterany)"));
  CHECK(f.calls() == "--parsable --partition short " + s + "/array.sbatch\n" +
                         "--parsable --dependency=afterany:100 --partition short " + s + "/merge.sbatch\n");
  // The scripts written are the ones --dry-run prints.
  const auto dry = f.slurm("--shards 3 --dry-run -- --partition short");
  CHECK_THAT(dry.output, Contains(fdcmac::test::read_text((f.scripts() / "array.sbatch").string())));
  CHECK_THAT(dry.output, Contains(fdcmac::test::read_text((f.scripts() / "merge.sbatch").string())));

  // Resubmitting shard 2 alone: the same script, --array=2, and a new merge after the new job.
  const auto again = f.slurm("--shards 3 --tasks 2");
  INFO(again.output);
  REQUIRE(again.status == 0);
  CHECK_THAT(again.output, Contains("sl: array job 102: shard 2 of 3 (6 runs)"));
  CHECK_THAT(f.calls(), Contains("--parsable --array=2 " + s + "/array.sbatch\n--parsable --dependency=afterany:102 " + s +
                                 "/merge.sbatch\n"));
}

TEST_CASE("slurm: the array script's tasks and the merge script give one process's sweep.csv, and a lone task is shard K of N",
          "[slurm]") {
  SlurmFixture f;
  REQUIRE(f.slurm("--shards 3").status == 0);
  REQUIRE(fdcmac::test::run_cli("run \"" + f.config + "\" -q -j 1 --out \"" + f.dir.file("one") + "\"", f.dir).status == 0);
  // Task 2 as a resubmission sees an array of one task (SLURM_ARRAY_TASK_COUNT=1): still shard 2 of 3.
  CHECK(f.run_script("array.sbatch", "SLURM_ARRAY_TASK_ID=2 SLURM_ARRAY_TASK_COUNT=1 SLURM_CPUS_PER_TASK=1") == 0);
  CHECK(fs::is_regular_file(f.dir.path() / "out" / "sl" / "sweep-shard-2-of-3.csv"));
  // Merge before the other shards ran: refused, no sweep.csv.
  CHECK(f.run_script("merge.sbatch", "") == 1);
  CHECK_FALSE(fs::exists(f.dir.path() / "out" / "sl" / "sweep.csv"));
  for (const char* k : {"1", "3"}) {
    CHECK(f.run_script("array.sbatch", std::string("SLURM_ARRAY_TASK_ID=") + k + " SLURM_ARRAY_TASK_COUNT=3 SLURM_CPUS_PER_TASK=2") ==
          0);
  }
  REQUIRE(f.run_script("merge.sbatch", "") == 0);
  CHECK(fdcmac::test::read_text(f.dir.file("out/sl/sweep.csv")) == fdcmac::test::read_text(f.dir.file("one/sl/sweep.csv")));
  // Outside a job array the script refuses rather than guess a shard.
  CHECK(f.run_script("array.sbatch", "-u SLURM_ARRAY_TASK_ID") != 0);
}

TEST_CASE("slurm: --no-trace reaches the tasks, and the merge takes their runs without a trace as complete", "[slurm]") {
  SlurmFixture f;
  REQUIRE(f.slurm("--shards 2 --no-trace").status == 0);
  CHECK_THAT(fdcmac::test::read_text((f.scripts() / "array.sbatch").string()),
             Contains(" run " + f.config + " --out " + f.dir.file("out") + " --no-trace --resume \\\n"));
  REQUIRE(fdcmac::test::run_cli("run \"" + f.config + "\" -q -j 1 --out \"" + f.dir.file("one") + "\"", f.dir).status == 0);
  for (const char* k : {"1", "2"}) {
    CHECK(f.run_script("array.sbatch", std::string("SLURM_ARRAY_TASK_ID=") + k + " SLURM_CPUS_PER_TASK=1") == 0);
  }
  REQUIRE(f.run_script("merge.sbatch", "") == 0);
  CHECK(fdcmac::test::read_text(f.dir.file("out/sl/sweep.csv")) == fdcmac::test::read_text(f.dir.file("one/sl/sweep.csv")));
  for (const auto& e : fs::recursive_directory_iterator(f.dir.path() / "out")) CHECK(e.path().filename() != "trace.csv");
}

TEST_CASE("slurm: bad input is refused with exit 2, nothing written and nothing submitted", "[slurm]") {
  SlurmFixture f;
  const auto refused = [&](const std::string& args, const std::string& message) {
    const auto r = f.slurm(args);
    INFO(args << "\n" << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Contains(message));
    CHECK_FALSE(fs::exists(f.dir.path() / "out"));
    CHECK(f.calls().empty());
  };
  refused("--shards 7", "--shards 7: more shards than the 6 runs of sweep sl");
  refused("--shards 4 --tasks 5", "--tasks 5: shard 5 is outside 1..4");
  refused("--shards 4 --tasks 2,0", "--tasks 2,0: shard 0 is outside 1..4");
  refused("--shards 4 --tasks 3-2", "--tasks 3-2: '3-2' is a descending range");
  refused("--shards 4 --tasks x", "--tasks x: 'x' is not a shard number");
  refused("--shards 4 -- --array=3", "sbatch option --array=3: fdcmac slurm sets --array itself (use --tasks");
  refused("--shards 4 -- --dependency=afterok:1", "fdcmac slurm sets --dependency itself");
  refused("--shards 4 -- other.yaml", "'other.yaml' is not an sbatch option");
  refused("--shards 0", "--shards");
  refused("--shards 2 --set controller.gian=3", "controller.gian");
  fdcmac::test::write_text(f.config, "name: one\niterations: 1\n");
  refused("--shards 1", "a single experiment, not a sweep");
}

TEST_CASE("slurm: an sbatch that fails is reported with exit 1", "[slurm]") {
  SlurmFixture f;
  fdcmac::test::write_text(f.sbatch, "#!/bin/sh\necho 'sbatch: error: invalid partition' >&2\nexit 1\n");
  const auto r = f.slurm("--shards 2");
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Contains("sbatch: error: invalid partition"));
  CHECK_THAT(r.output, Contains("--parsable"));
  CHECK_THAT(r.output, Contains("failed (exit 1)"));
  const auto missing = fdcmac::test::run_cli("slurm \"" + f.config + "\" --out \"" + f.dir.file("out2") +
                                                 "\" --shards 2 --sbatch /nonexistent/sbatch",
                                             f.dir);
  CHECK(missing.status == 1);
  CHECK_THAT(missing.output, Contains("cannot run /nonexistent/sbatch: No such file or directory"));
}

TEST_CASE("slurm: the real-Slurm test says plainly when it cannot run, and fails unless told to skip", "[slurm]") {
  fdcmac::test::TempDir dir("slurm-cannot-run");
  // Debian's daemons are in /usr/sbin: without it on PATH munged is not found, as on a machine
  // without the packages (a non-root user is refused the same way, before the daemons).
  const std::string script = fdcmac::test::source_path() + "/tests/slurm/run_test.sh";
  const std::string run = "env PATH=/usr/bin:/bin bash \"" + script + "\" \"" + fdcmac::test::cli_path() + "\"";
  const auto refused = fdcmac::test::run_shell("env -u FDCMAC_SKIP_SLURM_TEST " + run, dir);
  CHECK(refused.status == 1);
  CHECK_THAT(refused.output, Contains("slurm test: cannot run: "));
  CHECK_THAT(refused.output, Contains("(set FDCMAC_SKIP_SLURM_TEST=1 to skip it explicitly)"));
  const auto skipped = fdcmac::test::run_shell("env FDCMAC_SKIP_SLURM_TEST=1 " + run, dir);
  CHECK(skipped.status == 0);
  CHECK_THAT(skipped.output, Contains("slurm test: SKIPPED (FDCMAC_SKIP_SLURM_TEST=1): "));
}
