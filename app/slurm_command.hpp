// `fdcmac slurm CONFIG --shards N [--out DIR] [--set KEY=VALUE ...] [--no-trace] [-c CPUS] [--tasks LIST]
//                [--dry-run] [--sbatch PROGRAM] [-- SBATCH_OPTION ...]`
//
// Runs a sweep on a Slurm cluster (docs/cluster.md): validates CONFIG like `fdcmac run` (exit 2,
// nothing written or submitted), writes two batch scripts into <out>/<name>.slurm/ and submits
//   array.sbatch  a job array of N tasks; task K runs `fdcmac run CONFIG --shard K/N --resume
//                 -j $SLURM_CPUS_PER_TASK` (with --set and --no-trace as given). N is written into the script, not taken from the
//                 array's size, so resubmitting one task (`--tasks 3`, or `sbatch --array=3
//                 array.sbatch`) runs shard 3 of the same N;
//   merge.sbatch  `fdcmac merge <out>/<name>`, submitted with --dependency=afterany on the array:
//                 it runs however the tasks ended, and merge itself refuses to write sweep.csv
//                 while a run is missing (its log names them), so a failed task leaves no job
//                 pending forever (afterok would: DependencyNeverSatisfied) and no partial table.
// and prints the two job ids. The program, config and output paths in the scripts are absolute
// (the same build on every node). --tasks submits only those array tasks (Slurm's list syntax,
// each in 1..N) and a new merge job after them. SBATCH_OPTIONs (after `--`) go to both sbatch
// calls. --dry-run prints the scripts and the sbatch commands, and writes and submits nothing.
// Exit status: 0 submitted (or printed); 1 sbatch failed or a script could not be written;
// 2 bad command line or config.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace fdcmac::cli {

struct SlurmOptions {
  std::string config;
  std::size_t shards = 0;
  std::string out = "out";
  std::vector<std::string> overrides;
  bool no_trace = false;
  unsigned cpus_per_task = 1;
  std::string tasks;  // empty: every task 1-N
  bool dry_run = false;
  std::string sbatch = "sbatch";
  std::vector<std::string> sbatch_options;
};

void add_slurm_command(CLI::App& app, SlurmOptions& options);
int slurm_command(const SlurmOptions& options);

}  // namespace fdcmac::cli
