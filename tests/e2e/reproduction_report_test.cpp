// The generated reports — docs/REPRODUCTION.md (scripts/claims.py, from results/thesis) and
// docs/BEYOND.md (scripts/beyond_report.py, from results/beyond) — against the stored results:
// a test fails when a report and its results have drifted apart (rerun scripts/reproduce or
// scripts/beyond and commit both).
#include <cstdlib>
#include <string>

#include <catch2/catch.hpp>

#include "test_util.hpp"
#include "test_paths.hpp"

namespace {

// Runs `script RESULTS --check DOC` (paths relative to the source tree); returns its exit status.
int check_report(const std::string& script, const std::string& results, const std::string& doc) {
  fdcmac::test::TempDir dir("report");
  const std::string root = fdcmac::test::source_path();
  const std::string log = dir.file("report.txt");
  const std::string cmd = "\"" + root + "/scripts/python\" \"" + root + "/" + script + "\" \"" + root + "/" + results +
                          "\" --check \"" + root + "/" + doc + "\" >\"" + log + "\" 2>&1";
  const int status = std::system(cmd.c_str());
  INFO(fdcmac::test::read_text(log));
  CHECK(status == 0);
  return status;
}

}  // namespace

TEST_CASE("reproduction report matches the stored results", "[regression][claims]") {
  check_report("scripts/claims.py", "results/thesis", "docs/REPRODUCTION.md");
}

TEST_CASE("beyond-the-thesis report matches the stored results", "[regression][beyond]") {
  check_report("scripts/beyond_report.py", "results/beyond", "docs/BEYOND.md");
}
