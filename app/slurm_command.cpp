#include "slurm_command.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "exit_codes.hpp"
#include "standard_output.hpp"
#include "fdcmac/experiment/job_plan.hpp"
#include "fdcmac/io/atomic_file.hpp"
#include "fdcmac/io/config_error.hpp"

extern char** environ;

namespace fdcmac::cli {
namespace slurm_launcher {

namespace fs = std::filesystem;

// One word for bash: as it is when it holds only characters that are never special, else
// single-quoted, a ' as '\''.
std::string shell_word(const std::string& text) {
  if (!text.empty() && text.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./=:,+@%") ==
                           std::string::npos) {
    return text;
  }
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string shell_words(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + shell_word(w);
  return out;
}

// Slurm's array list syntax, restricted to what names shards: "3", "2,5-7"; each in 1..n.
void check_task_list(const std::string& list, std::size_t n) {
  const auto bad = [&](const std::string& why) {
    return ConfigError(fmt::format("--tasks {}: {} (expected a list of shards in 1..{}, e.g. 3 or 2,5-7)", list, why, n));
  };
  if (list.empty()) throw bad("empty");
  std::size_t at = 0;
  while (at <= list.size()) {
    const std::size_t comma = std::min(list.find(',', at), list.size());
    const std::string item = list.substr(at, comma - at);
    const std::size_t dash = item.find('-');
    const auto number = [&](const std::string& text) {
      if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 9) {
        throw bad(fmt::format("'{}' is not a shard number", item));
      }
      const std::size_t k = std::stoul(text);
      if (k < 1 || k > n) throw bad(fmt::format("shard {} is outside 1..{}", k, n));
      return k;
    };
    const std::size_t first = number(item.substr(0, dash));
    if (dash != std::string::npos && number(item.substr(dash + 1)) < first) throw bad(fmt::format("'{}' is a descending range", item));
    at = comma + 1;
  }
}

struct Submission {
  int status = -1;  // the exit status of sbatch, -1 when it could not run
  std::string output;
  std::string error;  // why it could not run
};

// Runs argv (a program on PATH or a path) with stdout captured; stderr goes to ours.
Submission run_captured(const std::vector<std::string>& argv) {
  Submission s;
  int fds[2];
  if (::pipe(fds) != 0) {
    s.error = std::strerror(errno);
    return s;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = ::posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (spawned != 0) {
    ::close(fds[0]);
    s.error = std::strerror(spawned);
    return s;
  }
  char buffer[4096];
  for (ssize_t got; (got = ::read(fds[0], buffer, sizeof buffer)) != 0;) {
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) break;
    s.output.append(buffer, static_cast<std::size_t>(got));
  }
  ::close(fds[0]);
  int raw = 0;
  while (::waitpid(pid, &raw, 0) < 0 && errno == EINTR) {
  }
  s.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  return s;
}

// The job id of `sbatch --parsable`'s "id" or "id;cluster" line, or empty.
std::string parsable_job_id(const std::string& output) {
  std::string id = output.substr(0, output.find_first_of(";\n"));
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) return "";
  return id;
}

// Runs one sbatch `command`; returns the job id it printed, or throws std::runtime_error with its failure.
std::string submit(const std::vector<std::string>& command) {
  const Submission s = run_captured(command);
  if (s.status < 0) throw std::runtime_error(fmt::format("cannot run {}: {}", command[0], s.error));
  const std::string id = parsable_job_id(s.output);
  if (s.status != 0 || id.empty()) {
    throw std::runtime_error(fmt::format("`{}` failed (exit {}){}", shell_words(command), s.status,
                                         id.empty() && s.status == 0 ? fmt::format(", printed no job id: '{}'", s.output) : ""));
  }
  return id;
}

std::string this_program() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error(fmt::format("cannot find this program's path (/proc/self/exe): {}", ec.message()));
  return self.string();
}

struct Scripts {
  std::string dir;  // <out>/<name>.slurm
  std::string array, merge;
};

Scripts make_scripts(const SlurmOptions& o, const PlannedConfig& sweep, const std::string& program) {
  Scripts s;
  const std::string sweep_dir = fs::absolute(sweep.dir).lexically_normal().string();
  s.dir = sweep_dir + ".slurm";
  std::vector<std::string> run{program, "run", fs::absolute(o.config).lexically_normal().string(), "--out",
                               fs::absolute(o.out).lexically_normal().string()};
  for (const auto& set : o.overrides) run.insert(run.end(), {"--set", set});
  if (o.no_trace) run.push_back("--no-trace");
  s.array = fmt::format(
      "#!/bin/bash\n"
      "# Sweep {name} ({runs} runs of {config}) as a Slurm job array of {n} shards, written by `fdcmac slurm`\n"
      "# (docs/cluster.md). Task K runs shard K of {n}: the {n} is written here, not read from the array's size,\n"
      "# so `sbatch --array=3 {self}` reruns shard 3 of {n}; --resume skips the runs already complete.\n"
      "#SBATCH --job-name={name}\n"
      "#SBATCH --array=1-{n}\n"
      "#SBATCH --cpus-per-task={cpus}\n"
      "#SBATCH --output={dir}/shard-%a.log\n"
      "# -j: the CPUs Slurm gave the task (with TaskPlugin=task/none the process would see every core).\n"
      "exec {run} --resume \\\n"
      "  -j \"${{SLURM_CPUS_PER_TASK:-1}}\" --shard \"${{SLURM_ARRAY_TASK_ID:?submit this script with sbatch}}/{n}\"\n",
      fmt::arg("name", sweep.name), fmt::arg("runs", sweep.run_count), fmt::arg("config", o.config),
      fmt::arg("n", o.shards), fmt::arg("self", s.dir + "/array.sbatch"), fmt::arg("cpus", o.cpus_per_task),
      fmt::arg("dir", s.dir), fmt::arg("run", shell_words(run)));
  s.merge = fmt::format(
      "#!/bin/bash\n"
      "# Merges the {n} shards of sweep {name} into sweep.csv after the array job, written by `fdcmac slurm`\n"
      "# (docs/cluster.md). It refuses (exit 1, naming the missing runs) while any run is missing.\n"
      "#SBATCH --job-name={name}-merge\n"
      "#SBATCH --cpus-per-task=1\n"
      "#SBATCH --output={dir}/merge-%j.log\n"
      "exec {merge}\n",
      fmt::arg("n", o.shards), fmt::arg("name", sweep.name), fmt::arg("dir", s.dir),
      fmt::arg("merge", shell_words({program, "merge", sweep_dir})));
  return s;
}

}  // namespace slurm_launcher

void add_slurm_command(CLI::App& app, SlurmOptions& options) {
  CLI::App* cmd = app.add_subcommand("slurm", "Submit a sweep to Slurm: a job array of N shards and a merge job after it");
  cmd->footer(
      "Writes <out>/<name>.slurm/array.sbatch and merge.sbatch, submits them (the merge with\n"
      "--dependency=afterany on the array) and prints the job ids. Options after -- go to sbatch, e.g.\n"
      "  fdcmac slurm sweep.yaml --shards 8 -c 4 -- --time=00:30:00 --partition=short\n"
      "Rerun shard 3 of the same 8 (and merge again): fdcmac slurm sweep.yaml --shards 8 -c 4 --tasks 3");
  cmd->add_option("config", options.config, "The sweep's config file (YAML with a `sweep:` block; the tasks read it again)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--shards", options.shards, "Number of shards N, one array task each (run i goes to shard i mod N + 1)")
      ->required()
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
  cmd->add_option("-o,--out", options.out, "Output directory, as for `fdcmac run`")->capture_default_str();
  // One value per --set, so that `--set k=v -- --time=…` ends the option at `--`.
  cmd->add_option("-s,--set", options.overrides, "Override a config key, as for `fdcmac run` (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  cmd->add_flag("--no-trace", options.no_trace, "The tasks record and write no trace.csv, as `fdcmac run --no-trace`");
  cmd->add_option("-c,--cpus-per-task", options.cpus_per_task, "CPUs of each array task; the task runs -j that many")
      ->check(CLI::Range(1u, 4096u))
      ->capture_default_str();
  cmd->add_option("--tasks", options.tasks, "Submit only these shards (e.g. 3 or 2,5-7) and a new merge job after them")
      ->type_name("LIST");
  cmd->add_flag("--dry-run", options.dry_run, "Print the scripts and the sbatch commands; write and submit nothing");
  cmd->add_option("--sbatch", options.sbatch, "The sbatch program")->capture_default_str();
  cmd->add_option("sbatch_options", options.sbatch_options, "Options for sbatch, after --")->type_name("-- OPTION");
}

int slurm_command(const SlurmOptions& options) {
  using namespace slurm_launcher;
  PlannedConfig sweep;
  try {
    // A second CONFIG lands here too: the options must start with one (a value may follow it).
    if (!options.sbatch_options.empty() && options.sbatch_options[0].rfind('-', 0) != 0) {
      throw ConfigError(fmt::format("'{}' is not an sbatch option (fdcmac slurm takes one CONFIG; sbatch options come "
                                    "after --)", options.sbatch_options[0]));
    }
    for (const std::string& o : options.sbatch_options) {
      for (const char* ours : {"--array", "-a", "--dependency", "-d", "--wrap", "--parsable"}) {
        const std::string flag = ours;
        if (o == flag || (flag.size() > 2 && o.rfind(flag + "=", 0) == 0) || (flag.size() == 2 && o.rfind(flag, 0) == 0)) {
          throw ConfigError(fmt::format("sbatch option {}: fdcmac slurm sets {} itself{}", o, flag,
                                        flag == "--array" || flag == "-a" ? " (use --tasks to submit some shards)" : ""));
        }
      }
    }
    if (!std::filesystem::is_regular_file(options.config)) {
      throw ConfigError(fmt::format("{}: not a regular file (every array task reads the config again)", options.config));
    }
    JobPlan plan = plan_jobs({options.config}, options.overrides, options.out, std::nullopt);
    sweep = std::move(plan.configs.at(0));
    if (!sweep.is_sweep) {
      throw ConfigError(fmt::format("{}: a single experiment, not a sweep (no `sweep:` block); submit `fdcmac run` with "
                                    "sbatch --wrap", options.config));
    }
    if (options.shards > sweep.run_count) {
      throw ConfigError(fmt::format("--shards {}: more shards than the {} runs of sweep {} (a shard would have no run)",
                                    options.shards, sweep.run_count, sweep.name));
    }
    if (!options.tasks.empty()) check_task_list(options.tasks, options.shards);
  } catch (const ConfigError& e) {
    print_err("fdcmac: error: {}\n", e.what());
    return kExitBadInput;
  }

  try {
    const Scripts scripts = make_scripts(options, sweep, this_program());
    const std::string array_path = scripts.dir + "/array.sbatch", merge_path = scripts.dir + "/merge.sbatch";
    std::vector<std::string> array_cmd{options.sbatch, "--parsable"};
    if (!options.tasks.empty()) array_cmd.push_back("--array=" + options.tasks);
    array_cmd.insert(array_cmd.end(), options.sbatch_options.begin(), options.sbatch_options.end());
    array_cmd.push_back(array_path);
    const auto merge_cmd = [&](const std::string& array_job) {
      std::vector<std::string> cmd{options.sbatch, "--parsable", "--dependency=afterany:" + array_job};
      cmd.insert(cmd.end(), options.sbatch_options.begin(), options.sbatch_options.end());
      cmd.push_back(merge_path);
      return cmd;
    };
    const std::string shards = options.tasks.empty() ? fmt::format("1-{}", options.shards) : options.tasks;
    if (options.dry_run) {
      print_out("# {}\n{}\n# {}\n{}\n# submit (dry run: nothing written or submitted):\n{}\n{}\n", array_path, scripts.array,
                merge_path, scripts.merge, shell_words(array_cmd), shell_words(merge_cmd("ARRAY_JOB_ID")));
      return kExitOk;
    }
    // Slurm does not create the directory of a job's --output: without it the job fails unseen.
    std::filesystem::create_directories(scripts.dir);
    write_file_atomically(array_path, scripts.array);
    write_file_atomically(merge_path, scripts.merge);
    const std::string array_job = submit(array_cmd);
    const bool one = shards.find_first_not_of("0123456789") == std::string::npos;
    print_out("{}: array job {}: shard{} {} of {} ({} runs), logs {}/shard-<K>.log\n", sweep.name, array_job, one ? "" : "s",
              shards, options.shards, sweep.run_count, scripts.dir);
    flush_out();
    std::string merge_job;
    try {
      merge_job = submit(merge_cmd(array_job));
    } catch (const std::exception& e) {
      throw std::runtime_error(fmt::format("{}; the array job {} is submitted: merge after it with `{}`", e.what(), array_job,
                                           shell_words(merge_cmd(array_job))));
    }
    print_out("{}: merge job {}: after job {} ends (afterany) -> {}/sweep.csv, log {}/merge-{}.log\n", sweep.name, merge_job,
              array_job, std::filesystem::absolute(sweep.dir).lexically_normal().string(), scripts.dir, merge_job);
  } catch (const std::exception& e) {
    print_err("fdcmac: error: {}\n", e.what());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace fdcmac::cli
