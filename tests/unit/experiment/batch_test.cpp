// Running sweeps (lib/fdcmac/batch, sweep_results; `fdcmac run` with a sweep, `fdcmac merge`):
// determinism at any -j, resume without redoing work, interruption by a real signal, shards
// that partition the runs, and merging shards (also through GNU parallel) into the same
// sweep.csv as one process. Runs are 1–2 laps of computed torque to stay fast under ASan.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <map>
#include <set>
#include <thread>

#include <catch2/catch.hpp>
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/wait.h>

#include "fdcmac/experiment/batch.hpp"
#include "fdcmac/experiment/sweep.hpp"
#include "fdcmac/experiment/sweep_results.hpp"
#include "fdcmac/io/json.hpp"
#include "test_util.hpp"
#include "test_paths.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// 4 payloads × 3 gains = 12 runs of 2 laps.
const char* const kSweepYaml =
    "name: sw\n"
    "iterations: 2\n"
    "controller: {type: computed_torque, model: nominal}\n"
    "output: {trace_stride: 200}\n"
    "sweep:\n"
    "  arm.payload: {from: 0, to: 1.5, step: 0.5}\n"
    "  controller.gain: [0.5, 1, 5]\n";
constexpr std::size_t kRuns = 12;

std::string shell_quoted(const fs::path& p) { return "\"" + p.string() + "\""; }

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const auto nl = text.find('\n', start);
    out.push_back(text.substr(start, nl - start));
    start = nl == std::string::npos ? text.size() : nl + 1;
  }
  return out;
}

// Splits one CSV line (RFC 4180 quotes), independently of the program's writer.
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted_field = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted_field) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (ch == '"') {
        quoted_field = false;
      } else {
        out.back() += ch;
      }
    } else if (ch == '"') {
      quoted_field = true;
    } else if (ch == ',') {
      out.emplace_back();
    } else {
      out.back() += ch;
    }
  }
  return out;
}

std::size_t count_summaries(const fs::path& sweep_dir) {
  std::size_t n = 0;
  if (!fs::exists(sweep_dir)) return 0;
  for (const auto& e : fs::directory_iterator(sweep_dir)) {
    if (e.is_directory() && fs::exists(e.path() / "summary.json")) ++n;
  }
  return n;
}

struct Fixture {
  test::TempDir dir{"batch"};
  std::string config = dir.file("sw.yaml");
  Fixture(const char* yaml = kSweepYaml) { test::write_text(config, yaml); }
  test::CommandResult run(const std::string& out, const std::string& extra) {
    return test::run_cli("run " + shell_quoted(config) + " --out " + shell_quoted(dir.path() / out) + " " + extra, dir);
  }
  fs::path sweep_dir(const std::string& out) const { return dir.path() / out / "sw"; }
};

}  // namespace

TEST_CASE("batch: shards partition the runs: disjoint, covering, balanced", "[batch]") {
  for (std::size_t n = 1; n <= 7; ++n) {
    for (std::size_t total : {0u, 1u, 5u, 12u, 54u}) {
      CAPTURE(n, total);
      std::vector<int> owners(total, 0);
      std::vector<std::size_t> sizes;
      for (std::size_t k = 1; k <= n; ++k) {
        const Shard s{k, n};
        std::size_t size = 0;
        for (std::size_t i = 0; i < total; ++i) {
          if (s.contains(i)) {
            ++owners[i];
            ++size;
          }
        }
        sizes.push_back(size);
      }
      CHECK(std::all_of(owners.begin(), owners.end(), [](int o) { return o == 1; }));
      CHECK(*std::max_element(sizes.begin(), sizes.end()) - *std::min_element(sizes.begin(), sizes.end()) <= 1);
    }
  }
  CHECK(parse_shard("2/3").index == 2);
  CHECK(parse_shard("2/3").count == 3);
  for (const char* bad : {"0/2", "3/2", "1/0", "1", "a/b", "/2", "1/", "-1/2", "1/2/3", " 1/2"}) {
    CAPTURE(bad);
    CHECK_THROWS_WITH(parse_shard(bad), Contains("expected K/N with 1 <= K <= N"));
  }
}

TEST_CASE("batch: a stop request starts no new run, started runs complete, others leave nothing", "[batch]") {
  test::TempDir dir("batch-stop");
  const std::optional<Sweep> sweep = load_sweep_from_string(kSweepYaml, "sw.yaml", "sw");
  REQUIRE(sweep);
  std::vector<BatchJob> jobs;
  for (const auto& r : sweep->runs) jobs.push_back({r.config, (dir.path() / r.id).string()});
  for (unsigned threads : {1u, 2u}) {
    CAPTURE(threads);
    fs::remove_all(dir.path());
    std::atomic<int> stop{0};
    std::size_t calls = 0;
    BatchOptions options;
    options.threads = threads;
    options.stop = &stop;
    options.on_finished = [&](std::size_t, const JobOutcome&) {
      if (++calls == 3) stop.store(SIGINT);
    };
    const BatchReport report = run_batch(jobs, options);
    CHECK(report.stopped);
    CHECK(report.done >= 3);
    CHECK(report.done <= 3 + threads - 1);  // at most the runs already in flight finish
    CHECK(report.done + report.not_started == jobs.size());
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      CAPTURE(i);
      const bool done = report.outcomes[i].state == JobState::done;
      CHECK(fs::exists(fs::path(jobs[i].dir) / "summary.json") == done);
      if (!done) CHECK_FALSE(fs::exists(jobs[i].dir));
    }
  }
}

TEST_CASE("batch: -j 1 and -j 2 give byte-identical outputs, and a run depends only on its config", "[batch]") {
  Fixture f;
  const auto one = f.run("j1", "-j 1");
  INFO(one.output);
  REQUIRE(one.status == 0);
  CHECK_THAT(one.output, Contains("sw: sweep of 12 runs: 12 ok, 0 diverged, 0 failed (12 run now, 0 skipped as complete)"));
  const auto two = f.run("j2", "-j 2");
  INFO(two.output);
  REQUIRE(two.status == 0);
  const auto a = test::tree(f.sweep_dir("j1"));
  const auto b = test::tree(f.sweep_dir("j2"));
  CHECK(a.size() == 2 + 4 * kRuns);  // sweep-plan.yaml, sweep.csv, four files per run
  REQUIRE(a.size() == b.size());
  for (const auto& [path, text] : a) {
    CAPTURE(path);
    REQUIRE(b.count(path) == 1);
    CHECK(text == b.at(path));
  }
  // wall_time_s is there and differs (it is the field the comparison strips).
  const std::string id = "payload=1,gain=5";
  CHECK_THAT(test::read_text((f.sweep_dir("j1") / id / "summary.json").string()), Contains("\"wall_time_s\": "));

  // A run's resolved config, run on its own, reproduces the run's files.
  const fs::path run_dir = f.sweep_dir("j1") / id;
  const auto alone = test::run_cli("run " + shell_quoted(run_dir / "config.yaml") + " --out " + shell_quoted(f.dir.path() / "alone"), f.dir);
  INFO(alone.output);
  REQUIRE(alone.status == 0);
  const fs::path alone_dir = f.dir.path() / "alone" / "sw_payload-1_gain-5";
  for (const char* file : {"config.yaml", "iterations.csv", "trace.csv"}) {
    CAPTURE(file);
    CHECK(test::read_text((alone_dir / file).string()) == test::read_text((run_dir / file).string()));
  }
}

TEST_CASE("batch: the learning controller is deterministic across threads too", "[batch]") {
  // forward_cmac keeps per-run CMAC tables: two of them learning at once must not interact.
  Fixture f(
      "name: sw\niterations: 1\ncontroller: {method: 3, model: nominal}\noutput: {trace_stride: 200}\n"
      "sweep:\n  arm.payload: [0, 1]\n  controller.type: [forward_cmac, computed_torque]\n");
  REQUIRE(f.run("j1", "-q -j 1").status == 0);
  REQUIRE(f.run("j2", "-q -j 2").status == 0);
  const auto a = test::tree(f.sweep_dir("j1"));
  const auto b = test::tree(f.sweep_dir("j2"));
  CHECK(a.size() == 2 + 4 * 4);
  CHECK(a == b);
  // The CMAC runs have columns computed torque lacks: the union, empty cells where absent.
  const auto lines = lines_of(a.at("sweep.csv"));
  REQUIRE(lines.size() == 5);
  const auto header = csv_fields(lines[0]);
  const auto cmac_col = static_cast<std::size_t>(std::find(header.begin(), header.end(), "rms_cmac_m_err") - header.begin());
  REQUIRE(cmac_col < header.size());
  CHECK_FALSE(csv_fields(lines[1])[cmac_col].empty());  // payload=0,type=forward_cmac
  CHECK(csv_fields(lines[2])[cmac_col].empty());        // payload=0,type=computed_torque
}

TEST_CASE("batch: replicates without a random element run once, and each run writes what it would alone", "[batch]") {
  // A random disturbance of std 0 adds nothing: its three replicates are one simulation, written
  // three times (their summaries share one wall_time_s); at std 0.01 the three realisations are
  // three runs. Every run's files are those of its resolved config run alone.
  Fixture f(
      "name: sw\niterations: 1\ncontroller: {type: computed_torque, model: nominal}\noutput: {trace_stride: 400}\n"
      "plant: {friction: {viscous: 0.05}, disturbance: {type: random, std: 0}}\n"
      "sweep:\n  plant.disturbance.std: [0, 0.01]\n  seed: {count: 3}\n");
  const auto batch = f.run("out", "-q -j 2");
  INFO(batch.output);
  REQUIRE(batch.status == 0);
  auto file = [&](const std::string& id, const char* name) { return test::read_text((f.sweep_dir("out") / id / name).string()); };
  auto wall_time = [&](const std::string& id) {
    const std::string path = (f.sweep_dir("out") / id / "summary.json").string();
    return parse_json(test::read_text(path), path)["wall_time_s"].get<double>();
  };
  for (const char* std_dev : {"0", "0.01"}) {
    const std::string id0 = fmt::format("std={},replicate=0", std_dev);
    for (int r = 0; r < 3; ++r) {
      const std::string id = fmt::format("std={},replicate={}", std_dev, r);
      CAPTURE(id);
      const auto alone = test::run_cli("run " + shell_quoted(f.sweep_dir("out") / id / "config.yaml") + " -q --out " +
                                           shell_quoted(f.dir.path() / "alone"), f.dir);
      REQUIRE(alone.status == 0);
      const fs::path alone_dir = f.dir.path() / "alone" / fmt::format("sw_std-{}_replicate-{}", std_dev, r);
      for (const char* name : {"config.yaml", "iterations.csv", "trace.csv"}) {
        CAPTURE(name);
        CHECK(test::read_text((alone_dir / name).string()) == file(id, name));
      }
      if (r == 0) continue;
      CHECK(file(id, "config.yaml") != file(id0, "config.yaml"));  // its replicate and disturbance seed
      const bool same = std::string(std_dev) == "0";
      CHECK((file(id, "iterations.csv") == file(id0, "iterations.csv")) == same);
      CHECK((wall_time(id) == wall_time(id0)) == same);
    }
  }
  // The run says so (but under -q): the std-0 point's replicates 1 and 2 repeat its replicate 0;
  // the std-0.01 point's draw their own realisations and are not counted.
  CHECK_THAT(batch.output, !Contains("note:"));
  const auto again = f.run("out", "--resume -j 2");
  CHECK(again.status == 0);
  CHECK_THAT(again.output, Contains("sw: note: 2 of 6 runs repeat an earlier run of the sweep: they differ from it only in seed or "
                                    "replicate, and no random source draws from those"));
}

TEST_CASE("batch: the runs of one realisation (a random disturbance, the sensor noise) run one after another and replay it bit for bit", "[batch]") {
  // Two deviations × two replicates: job order std-major, run order replicate-major (the runs of
  // one realisation share its tape, model/disturbance_tape.hpp). Every run's files are those of
  // its config run alone in a process of its own (which computes every sum and normal itself).
  const char* const disturbed =
      "plant: {disturbance: {type: random, std: 0.01}}\nsweep:\n  plant.disturbance.std: [0.01, 0.02]\n  seed: {count: 2}\n";
  const char* const noisy =
      "plant: {sensor_noise: {q_std: 1.0e-4, dq_std: 1.0e-3}}\nsweep:\n  plant.sensor_noise.dq_std: [0.001, 0.01]\n  seed: {count: 2}\n";
  for (const char* const source : {disturbed, noisy}) {
    CAPTURE(source);
    const std::string yaml =
        std::string("name: sw\niterations: 2\ncontroller: {type: computed_torque, model: nominal}\noutput: {trace_stride: 400}\n") + source;
    Fixture f(yaml.c_str());
    const std::optional<Sweep> sweep = load_sweep_from_string(yaml, "sw.yaml", "sw");
    REQUIRE(sweep);
    std::vector<BatchJob> jobs;
    for (const auto& r : sweep->runs) jobs.push_back({r.config, (f.dir.path() / "order" / r.id).string()});
    REQUIRE(jobs.size() == 4);
    std::vector<std::size_t> finished;
    BatchOptions options;
    options.on_finished = [&](std::size_t i, const JobOutcome&) { finished.push_back(i); };
    REQUIRE(run_batch(jobs, options).done == 4);
    CHECK(finished == std::vector<std::size_t>{0, 2, 1, 3});
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      CAPTURE(i);
      const std::string& dir = jobs[i].dir;
      const auto alone = test::run_cli("run " + shell_quoted(fs::path(dir) / "config.yaml") + " -q --out " + shell_quoted(f.dir.path() / "alone"), f.dir);
      REQUIRE(alone.status == 0);
      fs::path alone_dir;
      for (const auto& e : fs::directory_iterator(f.dir.path() / "alone")) alone_dir = e.path();
      for (const char* name : {"iterations.csv", "trace.csv"}) {
        CAPTURE(name);
        CHECK(test::read_text((alone_dir / name).string()) == test::read_text((fs::path(dir) / name).string()));
      }
      if (i % 2 == 1) CHECK(test::read_text((fs::path(dir) / "iterations.csv").string()) != test::read_text((fs::path(jobs[i - 1].dir) / "iterations.csv").string()));
      fs::remove_all(f.dir.path() / "alone");
    }
  }
}

TEST_CASE("batch: sweep.csv has one row per run in sweep order with values, status, metrics, run dir", "[batch]") {
  Fixture f;
  const auto r = f.run("out", "-j 2");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const auto lines = lines_of(test::read_text((f.sweep_dir("out") / "sweep.csv").string()));
  REQUIRE(lines.size() == 1 + kRuns);
  const auto header = csv_fields(lines[0]);
  REQUIRE(header.size() >= 6);
  CHECK(header[0] == "arm.payload");
  CHECK(header[1] == "controller.gain");
  CHECK(header[2] == "status");
  CHECK(header.back() == "run_dir");
  const std::size_t pos_col = static_cast<std::size_t>(std::find(header.begin(), header.end(), "max_pos_err_m") - header.begin());
  REQUIRE(pos_col < header.size());
  const double payloads[] = {0.0, 0.5, 1.0, 1.5};
  const double gains[] = {0.5, 1.0, 5.0};
  for (std::size_t i = 0; i < kRuns; ++i) {
    CAPTURE(i, lines[i + 1]);
    const auto row = csv_fields(lines[i + 1]);
    REQUIRE(row.size() == header.size());
    CHECK(std::stod(row[0]) == payloads[i / 3]);
    CHECK(std::stod(row[1]) == gains[i % 3]);
    CHECK(row[2] == "ok");
    const std::string id = fmt::format("payload={},gain={}", payloads[i / 3], gains[i % 3]);
    CHECK(row.back() == id);
    // The metric equals the run's own summary.json.
    const std::string summary_path = (f.sweep_dir("out") / id / "summary.json").string();
    const Json summary = parse_json(test::read_text(summary_path), summary_path);
    CHECK(std::stod(row[pos_col]) == summary["final_iteration"]["max_pos_err_m"].get<double>());
    CHECK(summary["config_hash"].get<std::string>().size() == 16);
  }
  // The run's resolved config carries the swept values and the documented name.
  const std::string config = test::read_text((f.sweep_dir("out") / "payload=0.5,gain=1" / "config.yaml").string());
  CHECK_THAT(config, Contains("name: \"sw_payload-0.5_gain-1\"\n"));
  CHECK_THAT(config, Contains("  payload: 0.5\n"));
  CHECK_THAT(config, Contains("  gain: 1\n"));
}

TEST_CASE("batch: --resume after a simulated interruption reruns only the incomplete runs", "[batch]") {
  Fixture f;
  REQUIRE(f.run("ref", "-j 2 -q").status == 0);
  REQUIRE(f.run("out", "-j 2 -q").status == 0);
  const fs::path sd = f.sweep_dir("out");
  // Three incomplete runs: two without summary (killed while writing), one never started.
  fs::remove(sd / "payload=0,gain=1" / "summary.json");
  fs::remove(sd / "payload=1.5,gain=5" / "summary.json");
  fs::remove_all(sd / "payload=0.5,gain=0.5");
  fs::remove(sd / "sweep.csv");
  const auto before = test::tree(sd, false);  // with wall_time_s: a rerun would change it
  const auto r = f.run("out", "-j 2 --resume");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains("12 ok, 0 diverged, 0 failed (3 run now, 9 skipped as complete)"));
  const auto after = test::tree(sd, false);
  for (const auto& [path, text] : before) {
    if (fs::path(path).filename() != "summary.json") continue;
    CAPTURE(path);
    CHECK(after.at(path) == text);  // not run again
  }
  CHECK(fs::exists(sd / "payload=0.5,gain=0.5" / "summary.json"));
  CHECK(test::read_text((sd / "sweep.csv").string()) == test::read_text((f.sweep_dir("ref") / "sweep.csv").string()));

  // A changed config is not complete: its runs are redone.
  const auto changed = test::run_cli("run " + shell_quoted(f.config) + " --out " + shell_quoted(f.dir.path() / "out") +
                                         " --resume -q --set controller.model=real", f.dir);
  INFO(changed.output);
  REQUIRE(changed.status == 0);
  CHECK(test::read_text((sd / "sweep.csv").string()) != test::read_text((f.sweep_dir("ref") / "sweep.csv").string()));
  // …and going back resumes nothing: every run is redone once more.
  const auto back = f.run("out", "--resume");
  CHECK_THAT(back.output, Contains("(12 run now, 0 skipped as complete)"));
}

TEST_CASE("batch: a shard, then --resume of the whole sweep, completes it without redoing the shard", "[batch]") {
  Fixture f;
  REQUIRE(f.run("ref", "-q").status == 0);
  const auto s = f.run("out", "--shard 2/3");
  INFO(s.output);
  REQUIRE(s.status == 0);
  CHECK_THAT(s.output, Contains("sw: shard 2/3, 4 of 12 runs: 4 ok"));
  const fs::path sd = f.sweep_dir("out");
  CHECK(count_summaries(sd) == 4);
  CHECK_FALSE(fs::exists(sd / "sweep.csv"));
  CHECK(fs::exists(sd / "sweep-shard-2-of-3.csv"));
  const auto before = test::tree(sd, false);
  const auto r = f.run("out", "--resume");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains("(8 run now, 4 skipped as complete)"));
  const auto after = test::tree(sd, false);
  for (const auto& [path, text] : before) {
    if (fs::path(path).filename() != "summary.json") continue;
    CAPTURE(path);
    CHECK(after.at(path) == text);
  }
  CHECK(test::read_text((sd / "sweep.csv").string()) == test::read_text((f.sweep_dir("ref") / "sweep.csv").string()));
}

TEST_CASE("batch: shards run separately are disjoint and covering, and merge rebuilds the same sweep.csv", "[batch]") {
  Fixture f;
  REQUIRE(f.run("ref", "-q").status == 0);
  const fs::path sd = f.sweep_dir("out");
  std::set<std::string> seen;
  std::size_t rows = 0;
  for (int k = 1; k <= 3; ++k) {
    CAPTURE(k);
    const auto r = f.run("out", fmt::format("-q -j 1 --shard {}/3", k));
    INFO(r.output);
    REQUIRE(r.status == 0);
    const auto lines = lines_of(test::read_text((sd / fmt::format("sweep-shard-{}-of-3.csv", k)).string()));
    REQUIRE(lines.size() == 1 + 4);
    for (std::size_t i = 1; i < lines.size(); ++i) {
      ++rows;
      seen.insert(csv_fields(lines[i]).back());
    }
  }
  CHECK(rows == kRuns);
  CHECK(seen.size() == kRuns);  // disjoint (no id twice) and covering (all 12)
  CHECK(count_summaries(sd) == kRuns);
  const auto m = test::run_cli("merge " + shell_quoted(sd), f.dir);
  INFO(m.output);
  REQUIRE(m.status == 0);
  CHECK_THAT(m.output, Contains("sw: 12 runs: 12 ok, 0 diverged, 0 failed, 0 missing, 0 stale"));
  CHECK(test::read_text((sd / "sweep.csv").string()) == test::read_text((f.sweep_dir("ref") / "sweep.csv").string()));
  // The merge also equals the single process's when run on the single process's directory.
  const std::string ref_csv = test::read_text((f.sweep_dir("ref") / "sweep.csv").string());
  REQUIRE(test::run_cli("merge " + shell_quoted(f.sweep_dir("ref")), f.dir).status == 0);
  CHECK(test::read_text((f.sweep_dir("ref") / "sweep.csv").string()) == ref_csv);
}

TEST_CASE("batch: two shards through GNU parallel merge into the single-process sweep.csv", "[batch]") {
  if (std::system("command -v parallel >/dev/null 2>&1") != 0) {
    WARN("SKIPPED: GNU parallel is not on PATH (Debian package `parallel`, installed by scripts/setup)");
    return;
  }
  Fixture f;
  REQUIRE(f.run("ref", "-q").status == 0);
  const std::string cmd = fmt::format("parallel --will-cite --halt now,fail=1 \"{}\" run {} --out {} -q -j 1 --shard {{}}/2 ::: 1 2",
                                      fdcmac::test::cli_path(), shell_quoted(f.config), shell_quoted(f.dir.path() / "par"));
  const std::string log = f.dir.file("parallel.log");
  const int raw = std::system((cmd + " >" + shell_quoted(log) + " 2>&1").c_str());
  INFO(cmd << "\n" << test::read_text(log));
  REQUIRE(WIFEXITED(raw));
  REQUIRE(WEXITSTATUS(raw) == 0);
  const fs::path sd = f.sweep_dir("par");
  CHECK(fs::exists(sd / "sweep-shard-1-of-2.csv"));
  CHECK(fs::exists(sd / "sweep-shard-2-of-2.csv"));
  CHECK_FALSE(fs::exists(sd / "sweep.csv"));
  const auto m = test::run_cli("merge " + shell_quoted(sd), f.dir);
  INFO(m.output);
  REQUIRE(m.status == 0);
  CHECK(test::read_text((sd / "sweep.csv").string()) == test::read_text((f.sweep_dir("ref") / "sweep.csv").string()));
}

TEST_CASE("batch: merge refuses an incomplete sweep unless asked, and names what is missing", "[batch]") {
  Fixture f;
  REQUIRE(f.run("out", "-q --shard 1/2").status == 0);
  const fs::path sd = f.sweep_dir("out");
  const auto m = test::run_cli("merge " + shell_quoted(sd), f.dir);
  CHECK(m.status == 1);
  CHECK_THAT(m.output, Contains("6 of 12 runs have no completed summary: payload=0,gain=1 "));
  CHECK_FALSE(fs::exists(sd / "sweep.csv"));
  const auto partial = test::run_cli("merge --allow-missing " + shell_quoted(sd), f.dir);
  CHECK(partial.status == 0);
  const auto lines = lines_of(test::read_text((sd / "sweep.csv").string()));
  REQUIRE(lines.size() == 1 + kRuns);
  CHECK_THAT(lines[2], Contains(",missing,"));
  CHECK_THAT(lines[1], Contains(",ok,"));
  // A directory that is not a sweep: bad input.
  const auto bad = test::run_cli("merge " + shell_quoted(f.dir.path()), f.dir);
  CHECK(bad.status == 2);
  CHECK_THAT(bad.output, Contains("no sweep-plan.yaml here"));
}

TEST_CASE("batch: Ctrl-C stops the sweep cleanly with status 130 and --resume finishes it", "[batch]") {
  // 60 one-lap runs on one thread: long enough to be interrupted after the first has finished.
  const std::string yaml =
      "name: sw\niterations: 1\ncontroller: {type: computed_torque}\noutput: {trace_stride: 200}\n"
      "sweep:\n  arm.payload: {from: 0, to: 1.475, step: 0.025}\n";
  Fixture f(yaml.c_str());
  REQUIRE(f.run("ref", "-q").status == 0);
  const fs::path sd = f.sweep_dir("out");
  const pid_t pid = test::spawn_cli({"run", f.config, "--out", (f.dir.path() / "out").string(), "-j", "1"}, f.dir.file("int.log"));
  REQUIRE(pid > 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (count_summaries(sd) == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::kill(pid, SIGINT);
  int raw = 0;
  REQUIRE(::waitpid(pid, &raw, 0) == pid);
  const std::string log = test::read_text(f.dir.file("int.log"));
  INFO(log);
  REQUIRE(WIFEXITED(raw));
  REQUIRE(WEXITSTATUS(raw) == 130);
  CHECK_THAT(log, Contains("fdcmac: interrupted: "));
  CHECK_THAT(log, Contains("--resume"));
  const std::size_t complete = count_summaries(sd);
  CHECK(complete >= 1);
  CHECK(complete < 60);
  CHECK_FALSE(fs::exists(sd / "sweep.csv"));
  // Every run directory is complete (all four files) or has no summary; no temporary files.
  for (const auto& e : fs::recursive_directory_iterator(sd)) {
    CAPTURE(e.path().string());
    CHECK(e.path().filename().string()[0] != '.');
    if (e.is_directory() && fs::exists(e.path() / "summary.json")) {
      for (const char* file : {"config.yaml", "iterations.csv", "trace.csv"}) CHECK(fs::exists(e.path() / file));
    }
  }
  const auto before = test::tree(sd, false);
  const auto r = f.run("out", "-j 2 --resume");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains(fmt::format("({} run now, {} skipped as complete)", 60 - complete, complete)));
  const auto after = test::tree(sd, false);
  for (const auto& [path, text] : before) {
    if (fs::path(path).filename() != "summary.json") continue;
    CAPTURE(path);
    CHECK(after.at(path) == text);
  }
  CHECK(test::read_text((sd / "sweep.csv").string()) == test::read_text((f.sweep_dir("ref") / "sweep.csv").string()));
}

TEST_CASE("batch: bad sweep input or options exit 2 and write nothing", "[batch]") {
  struct Case {
    const char* what;
    const char* yaml;
    const char* extra;
    const char* message;
  };
  const Case cases[] = {
      {"bad swept value", "iterations: 1\nsweep:\n  controller.gain: [1, -2]\n", "",
       "bad.yaml:3:24 controller.gain=-2: controller.gain: expected a number > 0, got '-2'"},
      {"unknown swept key", "iterations: 1\nsweep:\n  controller.gian: [1, 2]\n", "", "bad.yaml:3:21 controller.gian=1: controller.gian: unknown key; did you mean 'gain'?"},
      {"shard 0", "iterations: 1\n", "--shard 0/2", "expected K/N with 1 <= K <= N"},
      {"shard beyond", "iterations: 1\n", "--shard 3/2", "expected K/N"},
      {"-j 0", "iterations: 1\n", "-j 0", "jobs"},
      {"quiet and progress", "iterations: 1\n", "--quiet --progress", "excludes"},
  };
  test::TempDir dir("batch-bad");
  for (const Case& c : cases) {
    CAPTURE(c.what);
    const std::string config = dir.file("bad.yaml");
    test::write_text(config, c.yaml);
    const std::string out = dir.file("out");
    const auto r = test::run_cli("run " + shell_quoted(config) + " --out " + shell_quoted(out) + " " + c.extra, dir);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Contains(c.message));
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("batch: a run that cannot be written exits 1", "[batch]") {
  Fixture f;
  test::write_text(f.dir.file("blocker"), "a file where the output directory should be\n");
  const auto r = test::run_cli("run " + shell_quoted(f.config) + " --out " + shell_quoted(f.dir.path() / "blocker"), f.dir);
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Contains("fdcmac: error: "));
}

TEST_CASE("batch: progress goes to stderr only when forced or on a terminal, single runs print as before", "[batch]") {
  Fixture f;
  const auto quiet = f.run("a", "-j 2");  // the test's stderr is a file, not a terminal
  REQUIRE(quiet.status == 0);
  CHECK_FALSE(quiet.output.find("runs/s") != std::string::npos);
  const auto forced = f.run("b", "-j 2 --progress");
  REQUIRE(forced.status == 0);
  CHECK_THAT(forced.output, Contains("/12 runs, "));
  CHECK_THAT(forced.output, Contains(" runs/s, ETA "));

  // Configs without a sweep block: one line each, in command-line order, at any -j; --resume skips.
  test::write_text(f.dir.file("a.yaml"), "name: first\niterations: 1\n");
  test::write_text(f.dir.file("b.yaml"), "name: second\niterations: 2\n");
  const std::string both = "run " + shell_quoted(f.dir.file("a.yaml")) + " " + shell_quoted(f.dir.file("b.yaml")) + " --out " +
                           shell_quoted(f.dir.path() / "single") + " -j 2";
  const auto r = test::run_cli(both, f.dir);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const auto lines = lines_of(r.output);
  REQUIRE(lines.size() == 2);
  CHECK_THAT(lines[0], Contains("first: ok, 1 laps"));
  CHECK_THAT(lines[1], Contains("second: ok, 2 laps"));
  const auto again = test::run_cli(both + " --resume", f.dir);
  CHECK_THAT(again.output, Contains("first: complete, skipped (--resume)"));
  CHECK_THAT(again.output, Contains("second: complete, skipped (--resume)"));
}
