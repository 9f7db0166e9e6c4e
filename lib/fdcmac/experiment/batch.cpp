#include "fdcmac/experiment/batch.hpp"

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "fdcmac/io/atomic_file.hpp"
#include "fdcmac/io/config_error.hpp"

namespace fdcmac {
namespace {

std::atomic<int> g_interrupt{0};
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs a lock-free atomic");

extern "C" void on_interrupt(int signo) {
  g_interrupt.store(signo);
  // SA_RESETHAND has restored the default action: a second signal ends the process.
}

struct sigaction g_previous_int, g_previous_term;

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

  auto worker = [&] {
    while (!stop_requested()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= jobs.size()) return;
      const BatchJob& job = jobs[i];
      JobOutcome outcome;
      try {
        remove_stale_temp_files(job.dir);  // a kill -9 before a rename left them
        if (options.resume && run_state(job.dir, config_hash(job.config)) == RunState::complete) {
          outcome.state = JobState::skipped;
        } else {
          ExperimentResult result = run_experiment(job.config);
          if (options.before_write) {
            std::lock_guard<std::mutex> lock(mutex);
            options.before_write(i);
          }
          write_run(job.dir, job.config, result, options.invocation);
          outcome.state = JobState::done;
          outcome.status = result.simulation.status;
          outcome.failure = result.failure;
          outcome.iterations = std::move(result.simulation.iterations);
          outcome.plant_steps = result.simulation.plant_steps;
          outcome.control_steps = result.simulation.control_steps;
          outcome.wall_time_s = result.wall_time_s;
        }
      } catch (const std::exception& e) {
        outcome.state = JobState::failed;
        outcome.error = e.what();
        failed.store(true);
      } catch (...) {
        outcome.state = JobState::failed;
        outcome.error = "unknown internal error";
        failed.store(true);
      }
      finish(i, std::move(outcome));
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
