#include "run_command.hpp"

#include <cstdio>
#include <filesystem>
#include <set>

#include <fmt/format.h>

#include "exit_codes.hpp"
#include "fdcmac/config_error.hpp"
#include "fdcmac/experiment.hpp"

namespace fdcmac::cli {

void add_run_command(CLI::App& app, RunOptions& options) {
  CLI::App* run = app.add_subcommand("run", "Run experiments from YAML config files");
  run->add_option("configs", options.configs, "Experiment config files (YAML)")->required()->check(CLI::ExistingFile);
  run->add_option("-o,--out", options.out, "Output directory; each run writes <out>/<name>/")->capture_default_str();
  run->add_option("-s,--set", options.overrides,
                  "Override a config key, e.g. --set controller.gain=5 (repeatable; validated like the file)")
      ->type_name("KEY=VALUE");
  run->add_flag("-q,--quiet", options.quiet, "Print nothing but errors");
}

int run_command(const RunOptions& options) {
  // Validate every config before running any, so bad input leaves nothing behind.
  std::vector<ExperimentConfig> configs;
  std::set<std::string> names;
  try {
    for (const auto& path : options.configs) {
      configs.push_back(load_experiment(path, options.overrides));
      if (!names.insert(configs.back().name).second) {
        throw ConfigError(fmt::format("{}: name: '{}' is used by another config of this command; names must differ",
                                      path, configs.back().name));
      }
    }
  } catch (const ConfigError& e) {
    fmt::print(stderr, "fdcmac: error: {}\n", e.what());
    return kExitBadInput;
  }

  for (const auto& config : configs) {
    const std::string dir = (std::filesystem::path(options.out) / config.name).string();
    try {
      const ExperimentResult result = run_experiment(config);
      write_run(dir, config, result);
      if (!options.quiet) {
        const Table& it = result.simulation.iterations;
        const RunStatus& st = result.simulation.status;
        const std::size_t last = it.rows() - 1;
        fmt::print("{}: {}, {} laps, last lap rms q err [{:.4g}, {:.4g}] rad, max pos err {:.4g} m, {:.3f} s -> {}\n",
                   config.name,
                   st.diverged ? fmt::format("DIVERGED in lap {} at t = {} s ({})", st.iteration, st.t, st.reason) : "ok",
                   it.rows(), it.at(last, it.column("rms_q_err_1_rad")), it.at(last, it.column("rms_q_err_2_rad")),
                   it.at(last, it.column("max_pos_err_m")), result.wall_time_s, dir);
      }
    } catch (const std::exception& e) {
      fmt::print(stderr, "fdcmac: error: {}: {}\n", config.name, e.what());
      return kExitFailure;
    }
  }
  return kExitOk;
}

}  // namespace fdcmac::cli
