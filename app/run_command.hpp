// `fdcmac run CONFIG... [--out DIR] [--set key.path=value ...]`
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace fdcmac::cli {

struct RunOptions {
  std::vector<std::string> configs;
  std::string out = "out";
  std::vector<std::string> overrides;
  bool quiet = false;
};

void add_run_command(CLI::App& app, RunOptions& options);
int run_command(const RunOptions& options);

}  // namespace fdcmac::cli
