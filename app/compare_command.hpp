// `fdcmac compare EXPECTED ACTUAL [--rtol R] [--atol A] [--ignore GLOB]... [--max-rows N] [-v]`
//
// Compares two result trees (or two files) file by file, column by column (fdcmac/result_compare.hpp,
// docs/regression.md) and prints each differing file with its differences, worst first: file,
// column, row, expected, actual, |diff|, tolerance. Exit status: 0 no file differs; 1 some file
// differs (a missing file, column, key or row, a value beyond tolerance); 2 bad command line
// (EXPECTED or ACTUAL missing, a directory against a file, a bad option value).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "fdcmac/io/result_compare.hpp"

namespace fdcmac::cli {

struct CompareCommandOptions {
  std::string expected;
  std::string actual;
  double rtol = kDefaultCompareRtol;
  double atol = kDefaultCompareAtol;
  std::vector<std::string> ignore;
  std::size_t max_rows = 10;
  bool verbose = false;
  bool strict = false;
};

void add_compare_command(CLI::App& app, CompareCommandOptions& options);
int compare_command(const CompareCommandOptions& options);

}  // namespace fdcmac::cli
