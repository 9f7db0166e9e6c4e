// Comparison of two result trees, file by file, column by column (`fdcmac compare`,
// docs/regression.md): the regression check of stored results against a rerun.
//
// Every file under EXPECTED is looked up under ACTUAL at the same relative path:
//   *.csv          same columns (a column missing from ACTUAL is a difference, named; one added
//                  in ACTUAL is a schema change, listed and accepted unless strict), the columns
//                  both have in the same order, same number of data rows, then every cell by
//                  column name and row: numbers
//                  with |a − e| ≤ atol + rtol·|e| (NaN equals NaN; ±inf only equals itself),
//                  other cells (text, empty) exactly. RFC 4180 quoting ("a,b", "" for ").
//   *.json         values by key path (final_iteration.rms_q_err_1_rad, a[2]): numbers with the
//                  tolerance, strings, null and structure exactly; a key added in ACTUAL is a
//                  schema change like an added column. The key `wall_time_s` is never compared:
//                  it is the one field that differs between identical runs. Read with the JSON
//                  reader (io/json), never with the YAML parser.
//   *.yaml, *.yml  text, line by line, exactly (configs and plans are deterministic) — except the
//                  `source:` line of a sweep-plan.yaml, the config path as given on the command
//                  line, which depends on where the sweep was started, not on its results.
//   anything else  (figures, notes) skipped, not even looked up; listed in CompareReport::skipped.
// A file missing from ACTUAL is a difference; a file only in ACTUAL is listed, not a difference.
// Comparing nothing fails: a report without a single compared file is not ok (an empty EXPECTED,
// one of figures only, or everything ignored).
//
// The differences of a file are ordered worst first: structural ones (missing file, column,
// key; row count; unreadable), then values by |a − e| / tolerance, largest first (a text
// difference counts as infinitely far), ties in file order.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "fdcmac/io/csv.hpp"  // parse_number, parse_csv

namespace fdcmac {

// The default tolerance of `fdcmac compare` and the regression test, from measurement
// (docs/regression.md): g++ -O0, g++ -O3 and clang++ -O3 give bit-identical results; g++ -O3
// -march=native -ffp-contract=fast (FMA, AVX-512) changes about half of the numbers of the
// thesis runs, by at most 2.1e-10 relative in the small files (2.1e-16 absolute on a
// computed-torque RMS error of 1e-6 rad; the CMAC runs <= 4e-12): the closed loop is
// contracting, so rounding differences do not grow over the 600 000 steps. With these defaults the
// worst such cell uses 1/940 of its tolerance (trace.csv: 1/190), while a 1e-6 relative change
// of the gain still fails (4-16x the tolerance). atol matters only for cells near zero.
inline constexpr double kDefaultCompareRtol = 1e-7;
inline constexpr double kDefaultCompareAtol = 1e-13;

struct CompareOptions {
  double rtol = kDefaultCompareRtol;
  double atol = kDefaultCompareAtol;
  // Files not compared (nor looked up), by glob (`*`, `?`, `[...]`, `*` also matches `/`): a
  // pattern without `/` matches any component of the relative path (`trace.csv` every trace,
  // `figures` everything under a figures directory); one with `/` the whole relative path
  // (`ch6_payload/*/trace.csv`).
  std::vector<std::string> ignore;
  // Added CSV columns and JSON keys in ACTUAL are differences too (`--strict`), not accepted.
  bool strict = false;
};

enum class FileKind { csv, json, yaml, other };

struct Difference {
  enum class Kind {
    missing_file,    // in EXPECTED, not in ACTUAL
    unreadable,      // a file cannot be read or parsed; `detail` says which side and why
    missing_column,  // a CSV column of EXPECTED is not in ACTUAL (`column`)
    extra_column,    // a CSV column of ACTUAL is not in EXPECTED (`column`): added, see strict
    column_order,    // the same columns in another order (`expected`, `actual`: the headers)
    row_count,       // CSV data rows (`expected`, `actual`: the counts)
    line_count,      // YAML lines
    missing_key,     // a JSON key path of EXPECTED is not in ACTUAL (`column`)
    extra_key,       // a JSON key path of ACTUAL is not in EXPECTED (`column`): added, see strict
    type,            // JSON: another kind of value (null, number, string, object, array)
    value,           // a number beyond the tolerance
    text,            // a text cell, JSON string or YAML line that differs
  };
  Kind kind = Kind::value;
  std::string file;      // relative path, '/'-separated
  std::string column;    // CSV column or JSON key path; empty for whole-file differences
  std::size_t row = 0;   // CSV: 1-based data row; YAML: 1-based line; 0 when not applicable
  std::string expected;  // the text in EXPECTED (for counts: the count)
  std::string actual;    // the text in ACTUAL
  double deviation = 0;  // value: |a − e|; text: +inf; structural: 0
  double tolerance = 0;  // value: atol + rtol·|e|
  std::string detail;    // unreadable: the reason

  bool structural() const { return kind != Kind::value && kind != Kind::text; }
  // |a − e| / tolerance (+inf for text or a zero tolerance), the order of "worst first".
  double excess() const;
};

// One line naming everything needed to find and judge the difference, e.g.
//   method3/iterations.csv: column rms_q_err_1_rad, row 17: expected 0.001, actual 0.0011,
//   |diff| 0.0001 > tolerance 1.001e-09 (1e+05× tolerance)
// with_file = false leaves out the leading "file: ".
std::string describe(const Difference& d, bool with_file = true);

struct FileResult {
  std::string file;  // relative path, '/'-separated
  FileKind kind = FileKind::other;
  std::size_t values = 0;          // cells, JSON values or YAML lines compared
  std::size_t not_identical = 0;   // of those, not bit-identical (within tolerance or not)
  double max_abs_diff = 0;         // largest |a − e| of the numbers compared (NaN/inf excluded)
  double max_rel_diff = 0;         // largest |a − e| / |e| over numbers with e ≠ 0
  Difference closest;              // the number with the largest excess, within tolerance or not
  bool has_closest = false;        //   (valid when some number was not bit-identical)
  std::vector<Difference> differences;  // worst first; empty when the file matches
  std::vector<Difference> added;        // columns or keys only in ACTUAL, accepted (not strict)

  bool differs() const { return !differences.empty(); }
};

struct CompareReport {
  std::vector<FileResult> files;         // every CSV, JSON and YAML file of EXPECTED, by path
  std::vector<std::string> only_in_actual;  // files of ACTUAL not in EXPECTED (not compared)
  std::vector<std::string> skipped;      // files of EXPECTED of another kind (not compared)
  std::vector<std::string> ignored;      // files of either tree matching CompareOptions::ignore
  std::vector<std::string> provenance;   // provenance*.json of EXPECTED: never compared
  CompareOptions options;

  std::size_t differing() const;
  // No file differs, and at least one was compared: comparing nothing must not pass.
  bool ok() const { return differing() == 0 && !files.empty(); }
};

// Compares two trees (two directories) or two files. Throws ConfigError when EXPECTED or ACTUAL
// does not exist, when one is a directory and the other not, or for a negative or non-finite
// tolerance. Unreadable files are differences, not exceptions.
CompareReport compare_results(const std::filesystem::path& expected, const std::filesystem::path& actual,
                              const CompareOptions& options = {});

// The report as text: per differing file a heading and its differences, worst first, at most
// max_rows of them and a count of the rest; notes on files only in ACTUAL, skipped or ignored;
// and on the columns and keys added in ACTUAL (accepted); then `compare: N files, M differ`, and
// a line saying so when nothing was compared. verbose adds a line per matching file with its largest
// deviations. Numbers in shortest round-trip form (fmt "{}").
std::string format_report(const CompareReport& report, std::size_t max_rows = 10, bool verbose = false);

}  // namespace fdcmac
