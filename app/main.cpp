// fdcmac: batch experiment runner for forward-dynamics CMAC control of a two-link arm.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "compare_command.hpp"
#include "exit_codes.hpp"
#include "merge_command.hpp"
#include "run_command.hpp"

int main(int argc, char** argv) {
  using namespace fdcmac::cli;
  CLI::App app{"fdcmac: direct neural-adaptive control of a two-link arm (forward dynamics, CMAC) — experiment runner"};
  app.set_version_flag("--version", std::string("fdcmac ") + FDCMAC_VERSION);
  app.require_subcommand(1);

  RunOptions run;
  add_run_command(app, run);
  MergeOptions merge;
  add_merge_command(app, merge);
  CompareCommandOptions compare;
  add_compare_command(app, compare);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message
    return kExitBadInput;
  }

  if (app.got_subcommand("run")) return run_command(run);
  if (app.got_subcommand("merge")) return merge_command(merge);
  if (app.got_subcommand("compare")) return compare_command(compare);
  return kExitBadInput;
}
