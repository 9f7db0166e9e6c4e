#include "fdcmac/experiment/batch.hpp"

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <thread>
#include <unordered_map>

#include <fmt/format.h>

#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/io/atomic_file.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/model/disturbance_tape.hpp"
#include "fdcmac/model/plant_options.hpp"

namespace fdcmac {
namespace {

std::atomic<int> g_interrupt{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free atomic");

extern "C" void on_interrupt(int signo) {
  g_interrupt.store(signo);
  // SA_RESETHAND has restored the default action: a second signal ends the process.
}

struct sigaction g_previous_int, g_previous_term;

// What a job's simulation depends on: its resolved config and the bytes of the files it references,
// but not its name, and its seed and replicate only through the seeds of its random sources, which
// the resolved config holds; a random disturbance of zero deviation adds nothing (DisturbanceT), so
// its seed does not count either. Equal keys, equal simulations (a run depends on its config alone).
std::string simulation_key(const ExperimentConfig& config) {
  ExperimentConfig k = config;
  k.name.clear();
  k.seed = ExperimentConfig{}.seed;
  k.replicate = 0;
  auto& d = k.plant_config.options.disturbance;
  if (d.type == DisturbanceType::random && d.std_dev.isZero(0.0)) d.seed = 0;
  std::string key = to_yaml(k);
  for (const ReferencedFile& f : referenced_files(k)) key += '\0' + f.copy + '\0' + f.bytes;
  return key;
}

// For each job, the first job in job order with the same simulation (itself when none comes
// before it).
std::vector<std::size_t> simulation_leads(const std::vector<BatchJob>& jobs) {
  std::vector<std::size_t> leads(jobs.size());
  std::unordered_map<std::string, std::size_t> first;
  for (std::size_t i = 0; i < jobs.size(); ++i) leads[i] = first.emplace(simulation_key(jobs[i].config), i).first->second;
  return leads;
}

// For each job, the jobs that share its simulation (itself first) if it is the first of them in
// job order, else nothing: the first runs it and writes it for each.
std::vector<std::vector<std::size_t>> simulation_groups(const std::vector<std::size_t>& leads) {
  std::vector<std::vector<std::size_t>> groups(leads.size());
  for (std::size_t i = 0; i < leads.size(); ++i) groups[leads[i]].push_back(i);
  return groups;
}

// The order the jobs are taken in: job order, but the jobs of one realisation (of a random
// disturbance, else of the sensor noise) one after another, from where the first of them is (its
// tape, shared while kept: model/disturbance_tape.hpp).
std::vector<std::size_t> execution_order(const std::vector<BatchJob>& jobs) {
  std::vector<std::size_t> rank(jobs.size());
  std::unordered_map<std::string, std::size_t> first;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const auto& o = jobs[i].config.plant_config.options;
    const auto& d = o.disturbance;
    rank[i] = i;
    if (d.type == DisturbanceType::random && !d.std_dev.isZero(0.0)) {
      const int joints = static_cast<int>(d.std_dev.size());
      rank[i] = first.emplace(disturbance_tape_key(d.seed, d.bandwidth, d.components, joints), i).first->second;
    } else if (o.sensor_noise.enabled()) {
      rank[i] = first.emplace(normals_tape_key(o.sensor_noise.seed), i).first->second;
    }
  }
  std::vector<std::size_t> order(jobs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&rank](std::size_t a, std::size_t b) { return rank[a] < rank[b]; });
  return order;
}

}  // namespace

std::atomic<int>& interrupt_flag() { return g_interrupt; }

InterruptGuard::InterruptGuard() {
  g_interrupt.store(0);
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  auto whole = [](const std::string& s, std::size_t& out) {
    if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) return false;
    out = static_cast<std::size_t>(std::stoul(s));
    return true;
  };
  Shard shard;
  if (slash == std::string::npos || !whole(text.substr(0, slash), shard.index) ||
      !whole(text.substr(slash + 1), shard.count) || shard.count == 0 || shard.index == 0 || shard.index > shard.count) {
    throw ConfigError(fmt::format("--shard {}: expected K/N with 1 <= K <= N, e.g. 1/4", text));
  }
  return shard;
}

BatchReport run_batch(const std::vector<BatchJob>& jobs, const BatchOptions& options) {
  BatchReport report;
  report.outcomes.resize(jobs.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;  // guards the report counters and serialises on_finished

  auto stop_requested = [&] { return failed.load() || (options.stop != nullptr && options.stop->load() != 0); };
  auto finish = [&](std::size_t i, JobOutcome&& outcome) {
    std::lock_guard<std::mutex> lock(mutex);
    JobOutcome& slot = report.outcomes[i];
    slot = std::move(outcome);
    if (slot.state == JobState::done) ++report.done;
    if (slot.state == JobState::skipped) ++report.skipped;
    if (slot.state == JobState::failed) ++report.failed;
    if (options.on_finished) options.on_finished(i, slot);
  };
  auto fail = [&](std::size_t i, const std::string& error) {
    JobOutcome outcome;
    outcome.state = JobState::failed;
    outcome.error = error;
    failed.store(true);
    finish(i, std::move(outcome));
  };

  report.simulation_lead = simulation_leads(jobs);
  const std::vector<std::vector<std::size_t>> groups = simulation_groups(report.simulation_lead);
  const std::vector<std::size_t> order = execution_order(jobs);
  auto worker = [&] {
    while (!stop_requested()) {
      const std::size_t taken = next.fetch_add(1);
      if (taken >= jobs.size()) return;
      const std::size_t lead = order[taken];
      const std::vector<std::size_t>& group = groups[lead];  // empty: another job runs it
      std::vector<std::size_t> to_run;
      std::size_t current = lead;  // the job a failure is recorded for (not finished yet)
      try {
        for (const std::size_t i : group) {
          current = i;
          remove_stale_temp_files(jobs[i].dir);  // a kill -9 before a rename left them
          const TraceRule trace = options.trace ? TraceRule::required : TraceRule::as_written;
          if (options.resume && check_run(jobs[i].dir, config_hash(jobs[i].config), trace).state == RunState::complete) {
            JobOutcome skipped;
            skipped.state = JobState::skipped;
            finish(i, std::move(skipped));
          } else {
            to_run.push_back(i);
          }
        }
        if (to_run.empty()) continue;
        current = to_run.front();
        ExperimentResult result = run_experiment(jobs[to_run.front()].config, options.trace);
        for (std::size_t m = 0; m < to_run.size(); ++m) {
          const std::size_t i = current = to_run[m];
          if (options.before_write) {
            std::lock_guard<std::mutex> lock(mutex);
            options.before_write(i);
          }
          write_run(jobs[i].dir, jobs[i].config, result, options.invocation);
          JobOutcome outcome;
          outcome.state = JobState::done;
          outcome.status = result.simulation.status;
          outcome.failure = result.failure;
          outcome.iterations = m + 1 < to_run.size() ? result.simulation.iterations : std::move(result.simulation.iterations);
          outcome.plant_steps = result.simulation.plant_steps;
          outcome.control_steps = result.simulation.control_steps;
          outcome.wall_time_s = result.wall_time_s;
          finish(i, std::move(outcome));
        }
      } catch (const std::exception& e) {
        fail(current, e.what());
      } catch (...) {
        fail(current, "unknown internal error");
      }
    }
  };

  const std::size_t threads = std::max<std::size_t>(1, std::min<std::size_t>(options.threads, jobs.size()));
  if (threads == 1) {
    worker();  // no thread for the common one-run case
  } else {
    std::vector<std::thread> pool;
    pool.reserve(threads);
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);
    for (auto& th : pool) th.join();
  }
  for (const auto& o : report.outcomes) {
    if (o.state == JobState::not_started) ++report.not_started;
  }
  report.stopped = report.not_started > 0;
  return report;
}

}  // namespace fdcmac
