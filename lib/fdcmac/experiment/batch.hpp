// Running many experiments: a fixed pool of worker threads, resumable, interruptible, and
// partitioned into shards for clusters (docs/sweeps.md, docs/cluster.md).
//
// - Workers take jobs in job order from a shared counter, but the jobs of one realisation of a
//   random disturbance (else of the sensor noise) one after another from where the first of them
//   is (so that its shared evaluations or normals, model/disturbance_tape.hpp, are used while
//   kept); each job writes only its own directory
//   (write_run: summary.json last), so the files of a run depend on its config alone and are
//   byte-identical for any thread count (summary.json's wall_time_s aside).
// - Stopping (a signal, or a failed job): no job starts after the stop is seen; jobs in flight
//   finish and write their files. A job never started leaves its directory as it was.
// - Resume: a job whose directory holds a complete run of its config (check_run, in
//   experiment/run_directory.hpp: the files parse and agree with summary.json; with its trace.csv
//   unless the batch records no trace) is skipped, not run again.
// - Leftovers: before a job is taken, the temporaries in its directory of processes no longer
//   alive (a kill -9 between create and rename) are removed (remove_stale_temp_files).
// - Same simulation, run once: jobs whose resolved configs differ only in name, seed and
//   replicate, with every random source's seed the same (a random disturbance of zero deviation
//   adds nothing, so its seed does not count), run the same simulation; the first of them in job
//   order runs it and writes it into each one's directory with each one's config (the replicates
//   of a sweep point without a random element). The files are those each would have written.
//   This holds only while every random source's seed is in the resolved config: a new source
//   must join for_each_random_source (experiment_config.cpp), or its replicates would be merged.
// - Shards: job i (0-based, in command-line order) belongs to shard K of N (1-based) when
//   i mod N = K − 1 — round-robin, so every shard gets a mix of the sweep's axes and the shard
//   sizes differ by at most one.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/experiment/run_directory.hpp"
#include "fdcmac/io/file_reader.hpp"

namespace fdcmac {

struct BatchJob {
  ExperimentConfig config;
  std::string dir;  // the run directory: <out>/<name>, or <out>/<name>/<id> for a sweep run
};

enum class JobState { not_started, skipped, done, failed };

// What the caller learns about a job (the trace is written, then dropped, to bound memory).
struct JobOutcome {
  JobState state = JobState::not_started;
  RunStatus status;
  std::optional<TrackingFailure> failure;  // done jobs: completed but not tracking (status failed)
  Table iterations;                // done jobs only
  std::int64_t plant_steps = 0;    // done jobs only
  std::int64_t control_steps = 0;  // done jobs only
  double wall_time_s = 0.0;        // done jobs only
  std::string error;               // failed jobs: what went wrong
};

struct BatchOptions {
  unsigned threads = 1;
  bool resume = false;
  bool trace = true;      // false: no run records or writes a trace (fdcmac run --no-trace)
  Invocation invocation;  // recorded in each run's provenance.json
  // Polled before each job is taken; typically interrupt_flag() (set by SIGINT/SIGTERM).
  const std::atomic<int>* stop = nullptr;
  // Called just before a job's results are written into its directory (not for skipped jobs),
  // from a worker thread, one call at a time.
  std::function<void(std::size_t job)> before_write;
  // Called once per skipped, done or failed job, from a worker thread, one call at a time.
  std::function<void(std::size_t job, const JobOutcome& outcome)> on_finished;
};

struct BatchReport {
  std::vector<JobOutcome> outcomes;  // one per job, in job order
  std::size_t done = 0, skipped = 0, failed = 0, not_started = 0;
  bool stopped = false;  // the stop flag was seen while jobs remained
  // Per job, the first job in job order with the same simulation (itself when none comes before
  // it): "Same simulation, run once" above. A sweep's run whose lead is another of its runs
  // repeats that run's results (no random source draws from its seed or replicate).
  std::vector<std::size_t> simulation_lead;
};

// Runs `jobs` on min(threads, jobs.size()) worker threads. Never throws for a job's failure:
// that is recorded in its outcome and stops the batch as a stop request would.
BatchReport run_batch(const std::vector<BatchJob>& jobs, const BatchOptions& options);


struct Shard {
  std::size_t index = 1;  // K, 1-based
  std::size_t count = 1;  // N
  bool contains(std::size_t job) const { return job % count == index - 1; }
};
// Parses "K/N" with 1 <= K <= N; throws ConfigError.
Shard parse_shard(const std::string& text);

// SIGINT/SIGTERM handling for the life of the guard: the first signal stores its number in
// interrupt_flag() and restores the default action, so a second Ctrl-C ends the process at once.
class InterruptGuard : NonCopyable {
 public:
  InterruptGuard();
  ~InterruptGuard();
};
// 0, or the number of the signal that asked the batch to stop.
std::atomic<int>& interrupt_flag();

}  // namespace fdcmac
