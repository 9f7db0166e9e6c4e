// `fdcmac-bench sweep`: see bench_sweep.hpp. Method: the sweep is expanded once; for each thread
// count the whole batch (simulate + write every run's four files) is timed by wall clock,
// `repeats` times into fresh temporary directories; rates and speedup use the median, the
// minimum is printed too (on a shared machine it is the figure least disturbed by other load). Control steps are
// summed from the runs' own counters; the mean wall time per run of each controller type (from
// the runs' summaries, measured inside each run) shows where the time goes.
#include "bench_sweep.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "bench_timing.hpp"
#include "fdcmac/experiment/batch.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/experiment/sweep.hpp"

namespace fdcmac::bench {

CLI::App* add_sweep_bench(CLI::App& app, SweepBenchOptions& o) {
  CLI::App* sub = app.add_subcommand("sweep", "runs/s and control steps/s of a sweep at several thread counts (-j)");
  sub->add_option("--config", o.config, "sweep config (YAML with a sweep: block)")->check(CLI::ExistingFile)->capture_default_str();
  sub->add_option("-j,--jobs", o.jobs, "thread counts to measure, the first being the baseline")
      ->check(CLI::Range(1u, 4096u))
      ->capture_default_str();
  sub->add_option("-s,--set", o.overrides, "override a config key for every run, e.g. --set iterations=10")->type_name("KEY=VALUE");
  sub->add_option("--repeats", o.repeats, "sweeps per thread count (median reported)")->check(CLI::Range(1, 100))->capture_default_str();
  sub->add_flag("--machine", o.machine, "one `case=sweep jobs=… runs_per_s=… control_steps_per_s=… speedup=…` line per count");
  return sub;
}

int run_sweep_bench(const SweepBenchOptions& o) {
  namespace fs = std::filesystem;
  std::optional<Sweep> sweep;
  try {
    sweep = load_sweep(o.config, o.overrides);
  } catch (const ConfigError& e) {
    fmt::print(stderr, "fdcmac-bench: error: {}\n", e.what());
    return 2;
  }
  if (!sweep) {
    fmt::print(stderr, "fdcmac-bench: error: {}: no sweep: block\n", o.config);
    return 2;
  }
  std::string scratch_template = (fs::temp_directory_path() / "fdcmac-bench-sweep-XXXXXX").string();
  if (::mkdtemp(scratch_template.data()) == nullptr) {
    fmt::print(stderr, "fdcmac-bench: error: cannot create a temporary directory\n");
    return 1;
  }
  const fs::path scratch(scratch_template);

  std::vector<BatchJob> jobs;
  for (const auto& r : sweep->runs) jobs.push_back({r.config, (scratch / r.id).string()});
  if (!o.machine) {
    fmt::print("sweep {} ({}): {} runs, {} laps each, hardware threads: {}\n", sweep->name, o.config, jobs.size(),
               jobs.empty() ? 0 : jobs.front().config.iterations, std::thread::hardware_concurrency());
    fmt::print("{:>4} {:>10} {:>10} {:>9} {:>16} {:>8}\n", "-j", "median s", "min s", "runs/s", "ctrl steps/s", "speedup");
  }
  double baseline = 0.0;
  std::map<std::string, std::pair<double, int>> per_type;  // controller type -> (sum of run wall time, runs)
  for (unsigned j : o.jobs) {
    std::vector<double> times;
    std::int64_t control_steps = 0;
    for (int rep = 0; rep < o.repeats; ++rep) {
      std::error_code ec;
      fs::remove_all(scratch, ec);
      fs::create_directories(scratch, ec);
      BatchOptions options;
      options.threads = j;
      const auto start = Clock::now();
      const BatchReport report = run_batch(jobs, options);
      times.push_back(elapsed_ns(start, Clock::now()) * 1e-9);
      if (report.failed > 0) {
        for (const auto& out : report.outcomes) {
          if (out.state == JobState::failed) fmt::print(stderr, "fdcmac-bench: error: {}\n", out.error);
        }
        fs::remove_all(scratch, ec);
        return 1;
      }
      control_steps = 0;
      for (std::size_t i = 0; i < jobs.size(); ++i) {
        control_steps += report.outcomes[i].control_steps;
        if (j == o.jobs.front() && rep == 0) {
          auto& slot = per_type[jobs[i].config.controller.type_name()];
          slot.first += report.outcomes[i].wall_time_s;
          slot.second += 1;
        }
      }
    }
    const double t = median(times);
    const double fastest = *std::min_element(times.begin(), times.end());
    if (baseline == 0.0) baseline = t;
    const double runs_per_s = static_cast<double>(jobs.size()) / t;
    const double steps_per_s = static_cast<double>(control_steps) / t;
    if (o.machine) {
      fmt::print("case=sweep jobs={} runs={} wall_s={:.4f} min_wall_s={:.4f} runs_per_s={:.4f} control_steps_per_s={:.6g} "
                 "speedup={:.3f}\n", j, jobs.size(), t, fastest, runs_per_s, steps_per_s, baseline / t);
    } else {
      fmt::print("{:>4} {:>10.3f} {:>10.3f} {:>9.3f} {:>16.4g} {:>7.2f}x\n", j, t, fastest, runs_per_s, steps_per_s, baseline / t);
    }
  }
  if (!o.machine) {
    for (const auto& [type, slot] : per_type) {
      fmt::print("mean wall time per run at -j {}: {} {:.3f} s ({} runs)\n", o.jobs.front(), type,
                 slot.first / std::max(1, slot.second), slot.second);
    }
  }
  std::error_code ec;
  fs::remove_all(scratch, ec);
  return 0;
}

}  // namespace fdcmac::bench
