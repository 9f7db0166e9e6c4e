#include "run_command.hpp"

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <new>
#include <optional>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <sched.h>
#include <unistd.h>

#include "exit_codes.hpp"
#include "standard_output.hpp"
#include "fdcmac/io/atomic_file.hpp"
#include "fdcmac/experiment/batch.hpp"
#include "fdcmac/experiment/run_warnings.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/experiment/job_plan.hpp"
#include "fdcmac/experiment/sweep_summary.hpp"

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
      print_err("\r{:{}}\r", "", width_);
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
    print_err("\r{}{:{}}", line, "", pad);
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
  // Every joint's last-lap RMS error: all of them on two joints, the worst and the count beyond.
  std::vector<double> joint_errors;
  for (int j = 1; it.column(fmt::format("rms_q_err_{}_rad", j)) < it.columns.size(); ++j) {
    joint_errors.push_back(it.at(last, it.column(fmt::format("rms_q_err_{}_rad", j))));
  }
  std::string joints;
  if (joint_errors.size() <= 2) {
    joints = fmt::format("[{:.4g}] rad", fmt::join(joint_errors, ", "));
  } else {
    // The first worst joint; a NaN error is the worst.
    std::size_t worst = 0;
    for (std::size_t j = 1; j < joint_errors.size(); ++j) {
      if (!(joint_errors[j] <= joint_errors[worst]) && !std::isnan(joint_errors[worst])) worst = j;
    }
    joints = fmt::format("worst {:.4g} rad (joint {} of {})", joint_errors[worst], worst + 1, joint_errors.size());
  }
  std::string status = "ok";
  if (st.diverged) {
    status = fmt::format("DIVERGED in lap {} at t = {} s ({})", st.iteration, st.t, st.reason);
  } else if (o.failure) {
    status = fmt::format("FAILED: lap {} rms pos err {:.4g} m > sim.fail_error {:.4g} m", o.failure->iteration,
                         o.failure->rms_pos_err, o.failure->bound);
  }
  print_out("{}: {}, {} laps, last lap rms q err {}, max pos err {:.4g} m, {:.3f} s -> {}\n", config.name, status,
             it.rows(), joints, it.at(last, it.column("max_pos_err_m")), o.wall_time_s, dir);
  for (const std::string& warning : run_warnings(config.name, it)) print_err("{}\n", warning);
}

// "planning <path>: k/N runs validated" on stderr while a large sweep is expanded, at most a
// few times a second; wiped when planning ends.
class PlanningProgress {
 public:
  explicit PlanningProgress(bool enabled) : enabled_(enabled) {}
  ~PlanningProgress() { clear(); }
  PlanProgress callback() {
    if (!enabled_) return nullptr;
    return [this](const std::string& path, std::size_t done, std::size_t total) {
      const auto now = Clock::now();
      if (done < total && now - last_ < std::chrono::milliseconds(250)) return;
      last_ = now;
      const std::string line = fmt::format("fdcmac: planning {}: {}/{} runs validated", path, done, total);
      print_err("\r{}{:{}}", line, "", width_ > line.size() ? width_ - line.size() : 0);
      width_ = line.size();
    };
  }
  void clear() {
    if (width_ == 0) return;
    print_err("\r{:{}}\r", "", width_);
    width_ = 0;
  }

 private:
  using Clock = std::chrono::steady_clock;
  const bool enabled_;
  Clock::time_point last_ = Clock::now();
  std::size_t width_ = 0;
};

}  // namespace

void add_run_command(CLI::App& app, RunOptions& options) {
  options.jobs = default_jobs();
  CLI::App* run = app.add_subcommand("run", "Run experiments and sweeps from YAML config files");
  run->add_option("configs", options.configs,
                  "Experiment config files (YAML; - for standard input; pipes work); a `sweep:` block makes one a sweep")
      ->required();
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
  run->add_flag("--no-trace", options.no_trace,
                "Record and write no trace.csv (the time trace of the traced laps); every other file is the same, "
                "and provenance.json says the run has no trace. --resume counts such a run complete only with --no-trace");
  CLI::Option* quiet = run->add_flag("-q,--quiet", options.quiet, "Print nothing but errors (no progress either)");
  run->add_flag("--progress", options.progress, "Show progress on stderr even when it is not a terminal")->excludes(quiet);
}

int run_command(const RunOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const Invocation invocation{options.command_line, options.overrides, options.started_utc};
  const bool show_progress = options.progress || (!options.quiet && ::isatty(STDERR_FILENO) == 1);
  // Validate every config and every sweep run before running any, so bad input leaves nothing behind.
  std::optional<Shard> shard;
  JobPlan plan;
  try {
    if (!options.shard.empty()) shard = parse_shard(options.shard);
    PlanningProgress planning(show_progress);
    plan = plan_jobs(options.configs, options.overrides, options.out, shard, planning.callback());
  } catch (const ConfigError& e) {
    print_err("fdcmac: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    print_err("fdcmac: error: out of memory while validating the configs (nothing written)\n");
    return kExitBadInput;
  } catch (const std::exception& e) {  // a loader's own exception type: still bad input, nothing written
    print_err("fdcmac: error: {}\n", e.what());
    return kExitBadInput;
  }
  const std::vector<BatchJob>& jobs = plan.jobs;

  try {
    prepare_sweep_dirs(plan, shard);
  } catch (const std::exception& e) {
    print_err("fdcmac: error: {}\n", e.what());
    return kExitFailure;
  }

  std::mutex out_mutex;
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
    batch.trace = !options.no_trace;
    batch.invocation = invocation;
    batch.stop = &interrupt_flag();
    std::vector<bool> csv_discarded(plan.configs.size(), false);  // guarded by the batch's lock
    batch.before_write = [&](std::size_t j) {
      const std::size_t c = plan.owner[j];
      if (!plan.configs[c].is_sweep || csv_discarded[c]) return;
      discard_sweep_csv(plan.configs[c], shard);
      csv_discarded[c] = true;
    };
    batch.on_finished = [&](std::size_t j, const JobOutcome& outcome) {
      progress.finished(outcome.state == JobState::done);
      std::lock_guard<std::mutex> lock(out_mutex);
      finished[j] = true;
      outcomes[j] = outcome;
      if (outcome.state == JobState::failed) {
        progress.clear_locked();
        print_err("fdcmac: error: {}: {}\n", jobs[j].config.name, outcome.error);
      }
      while (next_line < jobs.size() && finished[next_line]) {
        const std::size_t k = next_line++;
        if (options.quiet || plan.configs[plan.owner[k]].is_sweep || outcomes[k].state == JobState::failed) continue;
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
      print_err("fdcmac: stopped after the failure above: {} of {} runs not started\n", report.not_started, jobs.size());
    }
    return kExitFailure;
  }
  if (const int signo = interrupt_flag().load(); signo != 0) {
    print_err("fdcmac: interrupted: {} of {} runs complete ({} not started); rerun the same command with --resume "
               "to finish\n", report.done + report.skipped, jobs.size(), report.not_started);
    return kExitInterruptedBase + signo;
  }

  try {
    for (const PlannedConfig& p : plan.configs) {
      if (!p.is_sweep) continue;
      std::vector<std::size_t> indices;
      std::vector<std::string> ran, skipped;  // run ids, for provenance.json
      for (std::size_t j = p.first_job; j < p.first_job + p.job_count; ++j) {
        indices.push_back(plan.sweep_index[j]);
        const std::string& id = p.plan.runs[plan.sweep_index[j]].id;
        if (report.outcomes[j].state == JobState::done) ran.push_back(id);
        if (report.outcomes[j].state == JobState::skipped) skipped.push_back(id);
      }
      const SweepTable table = build_sweep_table(p.dir, p.plan, indices);
      if (!table.missing.empty() || !table.stale.empty()) {
        throw std::runtime_error(fmt::format("{}: {} runs have no completed summary after running", p.dir,
                                             table.missing.size() + table.stale.size()));
      }
      const fs::path csv = fs::path(p.dir) / sweep_csv_name(shard);
      write_file_atomically(csv.string(), table.csv);
      if (!shard) write_sweep_summary(p.dir, p.plan, table.csv);
      // A --resume that ran nothing keeps the provenance of the command that did the work.
      const fs::path provenance = fs::path(p.dir) / sweep_provenance_name(shard);
      std::error_code ec;
      if (!ran.empty() || !fs::is_regular_file(provenance, ec)) {
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        write_file_atomically(provenance.string(), sweep_provenance_json(invocation, wall, ran, skipped));
      }
      if (!options.quiet) {
        print_out("{}: {}{} runs: {} ok, {} diverged, {} failed ({} run now, {} skipped as complete) -> {}\n", p.name,
                   shard ? fmt::format("shard {}/{}, {} of ", shard->index, shard->count, indices.size()) : "sweep of ",
                   p.run_count, table.ok, table.diverged, table.failed, ran.size(), skipped.size(), csv.string());
        for (const std::string& warning : sweep_warnings(p.name, table.csv)) print_err("{}\n", warning);
        // Replicates (or swept seeds) that no random source draws from are the same run: say so,
        // since their spread (std 0) would otherwise look like a measured one.
        std::size_t repeats = 0;
        for (std::size_t j = p.first_job; j < p.first_job + p.job_count; ++j) {
          const std::size_t lead = report.simulation_lead[j];
          repeats += lead != j && plan.owner[lead] == plan.owner[j];
        }
        if (repeats > 0) {
          print_out("{}: note: {} of {} runs repeat an earlier run of the sweep: they differ from it only in seed or "
                    "replicate, and no random source draws from those (each is off, of zero size, or pins its own "
                    "seed), so their results are its results (docs/seeds.md)\n", p.name, repeats, indices.size());
        }
      }
    }
  } catch (const std::exception& e) {
    print_err("fdcmac: error: {}\n", e.what());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace fdcmac::cli
