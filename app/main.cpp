// fdcmac: batch experiment runner for forward-dynamics CMAC control of a two-link arm.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "compare_command.hpp"
#include "describe_command.hpp"
#include "exit_codes.hpp"
#include "merge_command.hpp"
#include "run_command.hpp"
#include "slurm_command.hpp"
#include "standard_output.hpp"
#include "summarize_command.hpp"
#include "table_command.hpp"
#include "fdcmac/experiment/provenance.hpp"

#include <exception>
#include <new>

#include <fcntl.h>
#include <unistd.h>

namespace {

// A closed standard descriptor (`2>&-`, `>&-`, `<&-`) would be taken by the next file opened —
// a result file would receive the error messages. Each closed one is opened on /dev/null in
// the direction that cannot be used (stdin write-only, stdout and stderr read-only), so a read
// or write there still fails with EBADF, as on a closed descriptor, and no file lands on it.
void occupy_closed_standard_descriptors() {
  for (int fd = 0; fd <= 2; ++fd) {
    if (::fcntl(fd, F_GETFD) != -1) continue;
    const int opened = ::open("/dev/null", (fd == 0 ? O_WRONLY : O_RDONLY));
    if (opened >= 0 && opened != fd) {
      ::dup2(opened, fd);
      ::close(opened);
    }
  }
}

// An exception no command handled (a bug, or memory exhausted) is reported and exits 1, never
// std::terminate (exit 134).
template <typename Command>
int guarded(Command command) {
  try {
    return command();
  } catch (const std::bad_alloc&) {
    fdcmac::cli::print_err("fdcmac: error: out of memory\n");
  } catch (const std::exception& e) {
    fdcmac::cli::print_err("fdcmac: error: {}\n", e.what());
  } catch (...) {
    fdcmac::cli::print_err("fdcmac: error: unknown exception\n");
  }
  return fdcmac::cli::kExitFailure;
}

int run_main(int argc, char** argv) {
  using namespace fdcmac::cli;
  CLI::App app{"fdcmac: direct neural-adaptive control of a two-link arm (forward dynamics, CMAC) — experiment runner"};
  app.set_version_flag("--version", std::string("fdcmac ") + FDCMAC_VERSION);
  app.require_subcommand(1);

  RunOptions run;
  run.started_utc = fdcmac::utc_now_text();
  run.command_line.assign(argv, argv + argc);
  add_run_command(app, run);
  MergeOptions merge;
  add_merge_command(app, merge);
  CompareCommandOptions compare;
  add_compare_command(app, compare);
  SummarizeOptions summarize;
  add_summarize_command(app, summarize);
  SlurmOptions slurm;
  add_slurm_command(app, slurm);
  TableOptions table;
  add_table_command(app, table);
  DescribeOptions describe;
  add_describe_command(app, describe);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return check_standard_output(app.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    return check_standard_output(app.exit(e));
  } catch (const CLI::CallForVersion& e) {
    return check_standard_output(app.exit(e));
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message
    return kExitBadInput;
  }

  // Every command's report goes to stdout: a write error there fails the command (exit 1).
  if (app.got_subcommand("run")) return check_standard_output(guarded([&] { return run_command(run); }));
  if (app.got_subcommand("merge")) return check_standard_output(guarded([&] { return merge_command(merge); }));
  if (app.got_subcommand("compare")) return check_standard_output(guarded([&] { return compare_command(compare); }));
  if (app.got_subcommand("summarize")) return check_standard_output(guarded([&] { return summarize_command(summarize); }));
  if (app.got_subcommand("slurm")) return check_standard_output(guarded([&] { return slurm_command(slurm); }));
  if (app.got_subcommand("table")) return check_standard_output(guarded([&] { return table_command(table); }));
  if (app.got_subcommand("describe")) return check_standard_output(guarded([&] { return describe_command(describe); }));
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  occupy_closed_standard_descriptors();
  return guarded([&] { return run_main(argc, argv); });
}
