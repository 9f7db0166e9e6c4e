#include "compare_command.hpp"

#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "exit_codes.hpp"
#include "standard_output.hpp"
#include "fdcmac/io/config_error.hpp"

namespace fdcmac::cli {
namespace {

// "expected a finite number >= 0" (CLI11's NonNegativeNumber names DBL_MAX in full instead).
std::string non_negative(const std::string& text) {
  double v = 0;
  if (!parse_number(text, v) || !(v >= 0.0) || !std::isfinite(v)) return fmt::format("expected a finite number >= 0, got '{}'", text);
  return {};
}

}  // namespace

void add_compare_command(CLI::App& app, CompareCommandOptions& options) {
  CLI::App* compare = app.add_subcommand(
      "compare",
      "Compare two result trees (or two files) file by file, column by column; exit 1 if they differ");
  compare->footer(fmt::format(
      "Every file under EXPECTED must be in ACTUAL at the same path (missing: a difference; a file only in\n"
      "ACTUAL is listed in a note, not a difference).\n"
      "  *.csv        same columns (a missing one is named), same number of rows, then each number with\n"
      "               |actual - expected| <= atol + rtol*|expected| (nan equals nan), text exactly\n"
      "  *.json       values by key path, numbers with the same tolerance, strings exactly; wall_time_s is\n"
      "               never compared (the only field that differs between identical runs)\n"
      "  provenance*.json  never compared (build, machine, command line, times: docs/regression.md)\n"
      "A column or key added in ACTUAL is a schema change: listed in a note and accepted (--strict: a\n"
      "difference). Comparing nothing (no CSV, JSON or YAML file in EXPECTED) fails.\n"
      "  *.yaml       text, exactly (except the source: line of sweep-plan.yaml: the path the sweep was\n"
      "               started with)\n"
      "  other files  (figures, ...) skipped, listed in a note\n"
      "Differences are printed worst first (by |diff|/tolerance), at most --max-rows per file.\n"
      "Defaults rtol {} and atol {}: see docs/regression.md (measured across compilers and flags).\n"
      "Exit status: 0 no difference, 1 a file differs, 2 bad command line.",
      kDefaultCompareRtol, kDefaultCompareAtol));
  compare->add_option("expected", options.expected, "The reference: a result tree (e.g. results/thesis) or a file")
      ->required()
      ->check(CLI::ExistingPath);
  compare->add_option("actual", options.actual, "The tree (or file) to check against it, e.g. a rerun's --out directory")
      ->required()
      ->check(CLI::ExistingPath);
  compare->add_option("--rtol", options.rtol, "Relative tolerance")
      ->check(CLI::Validator(non_negative, "NONNEGATIVE"))
      ->capture_default_str();
  compare->add_option("--atol", options.atol, "Absolute tolerance")
      ->check(CLI::Validator(non_negative, "NONNEGATIVE"))
      ->capture_default_str();
  compare->add_option("--ignore", options.ignore,
                      "Skip files matching GLOB (repeatable): without '/' it matches any path component "
                      "(trace.csv, figures), with '/' the whole relative path (ch6_payload/*/trace.csv)")
      ->type_name("GLOB");
  compare->add_option("--max-rows", options.max_rows, "Differences shown per file (the rest are counted)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{1000000}))
      ->capture_default_str();
  compare->add_flag("--strict", options.strict, "Columns and keys added in ACTUAL are differences too (default: accepted, listed)");
  compare->add_flag("-v,--verbose", options.verbose,
                    "Also a line per matching file: values compared, how many not bit-identical, largest deviation");
}

int compare_command(const CompareCommandOptions& options) {
  CompareOptions compare;
  compare.rtol = options.rtol;
  compare.atol = options.atol;
  compare.ignore = options.ignore;
  compare.strict = options.strict;
  CompareReport report;
  try {
    report = compare_results(options.expected, options.actual, compare);
  } catch (const ConfigError& e) {
    print_err("fdcmac: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    print_err("fdcmac: error: {}\n", e.what());
    return kExitBadInput;
  }
  print_out("{}", format_report(report, options.max_rows, options.verbose));
  flush_out();
  return report.ok() ? kExitOk : kExitFailure;
}

}  // namespace fdcmac::cli
