// docs/REPRODUCTION.md is generated from the stored results by scripts/claims.py; this test
// fails when the two have drifted apart (rerun scripts/reproduce and commit both).
#include <cstdlib>
#include <string>

#include <catch2/catch.hpp>

#include "test_util.hpp"

TEST_CASE("reproduction report matches the stored results", "[regression][claims]") {
  fdcmac::test::TempDir dir("claims");
  const std::string root = FDCMAC_SOURCE_DIR;
  const std::string log = dir.file("claims.txt");
  const std::string cmd = "\"" + root + "/scripts/python\" \"" + root + "/scripts/claims.py\" \"" + root +
                          "/results/thesis\" --check \"" + root + "/docs/REPRODUCTION.md\" >\"" + log + "\" 2>&1";
  const int status = std::system(cmd.c_str());
  INFO(fdcmac::test::read_text(log));
  CHECK(status == 0);
}
