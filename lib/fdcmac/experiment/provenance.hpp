// provenance.json (issue 14, docs/outputs.md): what made a result. One in every run directory,
// written atomically before summary.json (so a complete run has one), and one in every sweep
// directory, written with sweep.csv (provenance-shard-K-of-N.json beside a shard's CSV):
//   fdcmac_version
//   build      revision, dirty (git at build time, "unknown" without git), compiler, build_type, flags
//   machine    cpu (/proc/cpuinfo model name), cores (hardware threads), os (uname), host
//   invocation command_line (argv), overrides (--set), started_utc (the process's start)
//   scheduler  only inside a Slurm job: name "slurm", job_id (SLURM_JOB_ID), and for an array
//              task array_job_id and array_task_id (SLURM_ARRAY_JOB_ID, SLURM_ARRAY_TASK_ID)
//   run dir:   started_utc, wall_time_s of the run, trace_recorded (false: run with --no-trace, so
//              the directory has no trace.csv; older runs lack the key and have one)
//   sweep dir: wall_time_s of the command, runs_run and runs_resumed (ids skipped by --resume as
//              complete: their directories keep the provenance of the run that made them)
// It is the one file that differs between identical runs: `fdcmac compare` never compares it
// (docs/regression.md), and no other file depends on anything here.
#pragma once

#include <string>
#include <vector>

namespace fdcmac {

struct Invocation {
  std::vector<std::string> command_line;  // argv, as given
  std::vector<std::string> overrides;     // the --set values
  std::string started_utc;                // utc_now_text() at the start of the process
};

// The current time as ISO 8601 UTC with milliseconds, e.g. "2026-12-15T21:04:12.345Z".
std::string utc_now_text();

std::string run_provenance_json(const Invocation& invocation, const std::string& started_utc, double wall_time_s,
                                bool trace_recorded);
std::string sweep_provenance_json(const Invocation& invocation, double wall_time_s, const std::vector<std::string>& runs_run,
                                  const std::vector<std::string>& runs_resumed);

}  // namespace fdcmac
