// fdcmac-bench: performance figures for fdcmac, one subcommand per benchmark case.
//   fdcmac-bench cmac [--machine] …   the two thesis CMAC networks (bench_cmac.cpp)
//   fdcmac-bench run [CONFIG…]         whole experiments on either arm kind, ns per control step (bench_run.cpp)
//   fdcmac-bench sweep [-j 1 2] …      sweep throughput through the batch runner (bench_sweep.cpp)
//   fdcmac-bench forward-cmac [--joints 3 6]  the forward CMAC's control step on n joints (bench_forward_cmac.cpp)
// A new case is one bench_<name>.{hpp,cpp} pair plus its two lines below.
// Exit codes: 0 success, 2 bad command line (CLI11's own message is printed).
#include <CLI/CLI.hpp>

#include "bench_cmac.hpp"
#include "bench_forward_cmac.hpp"
#include "bench_run.hpp"
#include "bench_sweep.hpp"

int main(int argc, char** argv) {
  using namespace fdcmac::bench;
  CLI::App app{"fdcmac-bench: timing of fdcmac's hot paths (figures, never assertions)"};
  app.require_subcommand(1);

  CmacBenchOptions cmac;
  add_cmac_bench(app, cmac);
  RunBenchOptions run;
  add_run_bench(app, run);
  SweepBenchOptions sweep;
  add_sweep_bench(app, sweep);
  ForwardCmacBenchOptions forward_cmac;
  add_forward_cmac_bench(app, forward_cmac);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }

  if (app.got_subcommand("cmac")) return run_cmac_bench(cmac);
  if (app.got_subcommand("run")) return run_run_bench(run);
  if (app.got_subcommand("sweep")) return run_sweep_bench(sweep);
  if (app.got_subcommand("forward-cmac")) return run_forward_cmac_bench(forward_cmac);
  return 2;
}
