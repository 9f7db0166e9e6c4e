#include "run_command.hpp"

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <sched.h>
#include <unistd.h>

#include "exit_codes.hpp"
#include "standard_output.hpp"
#include "fdcmac/io/atomic_file.hpp"
#include "fdcmac/experiment/batch.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/experiment/sweep.hpp"
#include "fdcmac/experiment/sweep_results.hpp"

namespace fdcmac::cli {
namespace {

namespace fs = std::filesystem;

// The cores this process may run on: its CPU affinity (taskset, a Slurm or cgroup cpuset), else
// every core of the machine.
unsigned default_jobs() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) return static_cast<unsigned>(CPU_COUNT(&set));
  const unsigned n = std::thread::hardware_concurrency();
  return n == 0 ? 1 : n;
}

// One config of the command line: a single experiment, or a sweep of many.
struct Planned {
  std::string path;
  std::optional<Sweep> sweep;
  ExperimentConfig config;  // single experiments only
  std::string dir;          // the run directory, or the sweep directory
  std::size_t first_job = 0;
  std::size_t job_count = 0;
};

std::string format_duration(double seconds) {
  if (!(seconds >= 0.0) || seconds > 1e7) return "--";
  const long long s = static_cast<long long>(seconds + 0.5);
  if (s >= 3600) return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
  if (s >= 60) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}s", s);
}

// "runs done/total, rate, ETA" on stderr, redrawn in place a few times a second.
class Progress {
 public:
  Progress(bool enabled, std::size_t total, std::mutex& out) : enabled_(enabled), total_(total), out_(out) {
    if (enabled_) thread_ = std::thread([this] { loop(); });
  }
  ~Progress() { stop(); }

  void finished(bool executed) {
    ++finished_;
    if (executed) ++executed_;
  }
  // With the output mutex held: wipes the progress line before other text is printed.
  void clear_locked() {
    if (enabled_ && width_ > 0) {
      fmt::print(stderr, "\r{:{}}\r", "", width_);
      std::fflush(stderr);
      width_ = 0;
    }
  }
  void stop() {
    if (!thread_.joinable()) return;
    {
      std::lock_guard<std::mutex> lock(wake_mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    thread_.join();
    std::lock_guard<std::mutex> lock(out_);
    clear_locked();
  }

 private:
  void loop() {
    std::unique_lock<std::mutex> lock(wake_mutex_);
    while (!stopping_) {
      {
        std::lock_guard<std::mutex> out_lock(out_);
        draw_locked();
      }
      wake_.wait_for(lock, std::chrono::milliseconds(250), [this] { return stopping_; });
    }
  }
  void draw_locked() {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const std::size_t finished = finished_.load(), executed = executed_.load();
    const double rate = elapsed > 0.0 ? static_cast<double>(executed) / elapsed : 0.0;
    const std::string eta = rate > 0.0 ? format_duration(static_cast<double>(total_ - finished) / rate) : "--";
    const std::string line = fmt::format("fdcmac: {}/{} runs, {:.2f} runs/s, ETA {}", finished, total_, rate, eta);
    const std::size_t pad = width_ > line.size() ? width_ - line.size() : 0;
    fmt::print(stderr, "\r{}{:{}}", line, "", pad);
    std::fflush(stderr);
    width_ = line.size();
  }

  using Clock = std::chrono::steady_clock;
  const bool enabled_;
  const std::size_t total_;
  std::mutex& out_;
  const Clock::time_point start_ = Clock::now();
  std::atomic<std::size_t> finished_{0}, executed_{0};
  std::size_t width_ = 0;
  std::mutex wake_mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::thread thread_;
};

void print_run_line(const ExperimentConfig& config, const std::string& dir, const JobOutcome& o) {
  if (o.state == JobState::skipped) {
    print_out("{}: complete, skipped (--resume) -> {}\n", config.name, dir);
    return;
  }
  const Table& it = o.iterations;
  const RunStatus& st = o.status;
  const std::size_t last = it.rows() - 1;
  print_out("{}: {}, {} laps, last lap rms q err [{:.4g}, {:.4g}] rad, max pos err {:.4g} m, {:.3f} s -> {}\n",
             config.name,
             st.diverged ? fmt::format("DIVERGED in lap {} at t = {} s ({})", st.iteration, st.t, st.reason) : "ok",
             it.rows(), it.at(last, it.column("rms_q_err_1_rad")), it.at(last, it.column("rms_q_err_2_rad")),
             it.at(last, it.column("max_pos_err_m")), o.wall_time_s, dir);
}

// Writes `content` to `path` unless the file already holds exactly that (several shards on a
// shared file system write the same plan).
void write_if_changed(const fs::path& path, const std::string& content) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f != nullptr) {
    std::string existing;
    char buf[65536];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) existing.append(buf, n);
    std::fclose(f);
    if (existing == content) return;
  }
  write_file_atomically(path.string(), content);
}

}  // namespace

void add_run_command(CLI::App& app, RunOptions& options) {
  options.jobs = default_jobs();
  CLI::App* run = app.add_subcommand("run", "Run experiments and sweeps from YAML config files");
  run->add_option("configs", options.configs, "Experiment config files (YAML); a `sweep:` block makes one a sweep")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("-o,--out", options.out, "Output directory; each run writes <out>/<name>/ (a sweep run <out>/<name>/<id>/)")
      ->capture_default_str();
  run->add_option("-s,--set", options.overrides,
                  "Override a config key, e.g. --set controller.gain=5 (repeatable; validated like the file)")
      ->type_name("KEY=VALUE");
  run->add_option("-j,--jobs", options.jobs, "Runs in parallel (worker threads); default: the cores this process may use")
      ->check(CLI::Range(1u, 4096u))
      ->capture_default_str();
  run->add_flag("--resume", options.resume,
                "Skip runs whose directory holds a completed summary of the same resolved config; run the rest");
  run->add_option("--shard", options.shard,
                  "Run only the K-th of N deterministic partitions of the runs (run i goes to shard i mod N + 1); "
                  "combine with `fdcmac merge`")
      ->type_name("K/N")
      ->check([](const std::string& text) {
        try {
          parse_shard(text);
          return std::string();
        } catch (const ConfigError& e) {
          return std::string(e.what());
        }
      });
  CLI::Option* quiet = run->add_flag("-q,--quiet", options.quiet, "Print nothing but errors (no progress either)");
  run->add_flag("--progress", options.progress, "Show progress on stderr even when it is not a terminal")->excludes(quiet);
}

int run_command(const RunOptions& options) {
  // Validate every config and every sweep run before running any, so bad input leaves nothing behind.
  std::vector<Planned> planned;
  std::optional<Shard> shard;
  try {
    if (!options.shard.empty()) shard = parse_shard(options.shard);
    std::set<std::string> names;
    for (const auto& path : options.configs) {
      Planned p;
      p.path = path;
      p.sweep = load_sweep(path, options.overrides);
      if (!p.sweep) p.config = load_experiment(path, options.overrides);
      const std::string& name = p.sweep ? p.sweep->name : p.config.name;
      if (!names.insert(name).second) {
        throw ConfigError(fmt::format("{}: name: '{}' is used by another config of this command; names must differ", path, name));
      }
      p.dir = (fs::path(options.out) / name).string();
      planned.push_back(std::move(p));
    }
  } catch (const ConfigError& e) {
    fmt::print(stderr, "fdcmac: error: {}\n", e.what());
    return kExitBadInput;
  }

  // All runs of the command in order; this process takes those of its shard.
  std::vector<BatchJob> jobs;
  std::vector<std::size_t> owner;         // batch job -> planned config
  std::vector<std::size_t> sweep_index;   // batch job -> run index within its sweep
  std::size_t global = 0;
  for (std::size_t c = 0; c < planned.size(); ++c) {
    Planned& p = planned[c];
    p.first_job = jobs.size();
    const std::size_t n = p.sweep ? p.sweep->runs.size() : 1;
    for (std::size_t r = 0; r < n; ++r, ++global) {
      if (shard && !shard->contains(global)) continue;
      if (p.sweep) {
        jobs.push_back({p.sweep->runs[r].config, (fs::path(p.dir) / p.sweep->runs[r].id).string()});
      } else {
        jobs.push_back({p.config, p.dir});
      }
      owner.push_back(c);
      sweep_index.push_back(r);
    }
    p.job_count = jobs.size() - p.first_job;
  }

  // A sweep directory's plan comes first; a sweep.csv from an earlier run no longer vouches for it.
  std::vector<SweepPlan> plans(planned.size());
  try {
    for (std::size_t c = 0; c < planned.size(); ++c) {
      const Planned& p = planned[c];
      if (!p.sweep) continue;
      plans[c] = make_plan(*p.sweep, options.overrides);
      std::error_code ec;
      fs::create_directories(p.dir, ec);
      if (ec) throw std::runtime_error(fmt::format("cannot create directory {}: {}", p.dir, ec.message()));
      write_if_changed(fs::path(p.dir) / kSweepPlanFile, plan_yaml(plans[c]));
      fs::remove(fs::path(p.dir) / kSweepCsvFile, ec);
      if (shard) fs::remove(fs::path(p.dir) / shard_csv_file(shard->index, shard->count), ec);
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "fdcmac: error: {}\n", e.what());
    return kExitFailure;
  }

  std::mutex out_mutex;
  const bool show_progress = options.progress || (!options.quiet && ::isatty(STDERR_FILENO) == 1);
  Progress progress(show_progress, jobs.size(), out_mutex);
  std::vector<bool> finished(jobs.size(), false);
  std::vector<JobOutcome> outcomes(jobs.size());  // as reported, for the in-order printing
  std::size_t next_line = 0;  // single-experiment lines are printed in command-line order
  BatchReport report;
  {
    InterruptGuard guard;
    BatchOptions batch;
    batch.threads = options.jobs;
    batch.resume = options.resume;
    batch.stop = &interrupt_flag();
    batch.on_finished = [&](std::size_t j, const JobOutcome& outcome) {
      progress.finished(outcome.state == JobState::done);
      std::lock_guard<std::mutex> lock(out_mutex);
      finished[j] = true;
      outcomes[j] = outcome;
      if (outcome.state == JobState::failed) {
        progress.clear_locked();
        fmt::print(stderr, "fdcmac: error: {}: {}\n", jobs[j].config.name, outcome.error);
      }
      while (next_line < jobs.size() && finished[next_line]) {
        const std::size_t k = next_line++;
        if (options.quiet || planned[owner[k]].sweep || outcomes[k].state == JobState::failed) continue;
        progress.clear_locked();
        print_run_line(jobs[k].config, jobs[k].dir, outcomes[k]);
        flush_out();
      }
    };
    report = run_batch(jobs, batch);
  }
  progress.stop();

  if (report.failed > 0) {
    if (report.not_started > 0) {
      fmt::print(stderr, "fdcmac: stopped after the failure above: {} of {} runs not started\n", report.not_started, jobs.size());
    }
    return kExitFailure;
  }
  if (const int signo = interrupt_flag().load(); signo != 0) {
    fmt::print(stderr, "fdcmac: interrupted: {} of {} runs complete ({} not started); rerun the same command with --resume "
               "to finish\n", report.done + report.skipped, jobs.size(), report.not_started);
    return kExitInterruptedBase + signo;
  }

  try {
    for (std::size_t c = 0; c < planned.size(); ++c) {
      const Planned& p = planned[c];
      if (!p.sweep) continue;
      std::vector<std::size_t> indices;
      std::size_t ran = 0, skipped = 0;
      for (std::size_t j = p.first_job; j < p.first_job + p.job_count; ++j) {
        indices.push_back(sweep_index[j]);
        if (report.outcomes[j].state == JobState::done) ++ran;
        if (report.outcomes[j].state == JobState::skipped) ++skipped;
      }
      const SweepTable table = build_sweep_table(p.dir, plans[c], indices);
      if (!table.missing.empty() || !table.stale.empty()) {
        throw std::runtime_error(fmt::format("{}: {} runs have no completed summary after running", p.dir,
                                             table.missing.size() + table.stale.size()));
      }
      const std::string file = shard ? shard_csv_file(shard->index, shard->count) : kSweepCsvFile;
      const fs::path csv = fs::path(p.dir) / file;
      write_file_atomically(csv.string(), table.csv);
      if (!options.quiet) {
        print_out("{}: {}{} runs: {} ok, {} diverged ({} run now, {} skipped as complete) -> {}\n", p.sweep->name,
                   shard ? fmt::format("shard {}/{}, {} of ", shard->index, shard->count, indices.size()) : "sweep of ",
                   p.sweep->runs.size(), table.ok, table.diverged, ran, skipped, csv.string());
      }
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "fdcmac: error: {}\n", e.what());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace fdcmac::cli
