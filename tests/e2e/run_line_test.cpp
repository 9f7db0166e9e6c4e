// The line `fdcmac run` prints per run on an arm of more than two joints (issue 28 item 6):
// the last lap's worst joint and the joint count, against the run's own iterations.csv read
// back independently (the largest rms_q_err_<j>_rad of the last row).
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "test_paths.hpp"
#include "test_util.hpp"

using Catch::Matchers::Contains;

TEST_CASE("run: the one-line result names the worst joint and the joint count on a three-joint arm", "[cli][robots]") {
  fdcmac::test::TempDir dir("run_line");
  const auto r = fdcmac::test::run_cli("run \"" + fdcmac::test::source_path() +
                                           "/configs/examples/three_link_computed_torque.yaml\" --set iterations=1 "
                                           "--set task.section_time=0.25 --set joint_task.dwell=0.25 --out \"" + dir.file("out") + "\"",
                                       dir);
  CAPTURE(r.output);
  REQUIRE(r.status == 0);
  // The last row of iterations.csv: the joint with the largest RMS error.
  std::ifstream csv(dir.file("out") + "/three_link_computed_torque/iterations.csv");
  std::string header, row, last;
  std::getline(csv, header);
  while (std::getline(csv, row)) last = row;
  const auto split = [](const std::string& line) {
    std::vector<std::string> out;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) out.push_back(cell);
    return out;
  };
  const std::vector<std::string> names = split(header), values = split(last);
  int worst = 0;
  double worst_error = -1.0;
  for (int j = 1; j <= 3; ++j) {
    for (std::size_t c = 0; c < names.size(); ++c) {
      if (names[c] == fmt::format("rms_q_err_{}_rad", j) && std::stod(values[c]) > worst_error) {
        worst_error = std::stod(values[c]);
        worst = j;
      }
    }
  }
  REQUIRE(worst > 0);
  CHECK_THAT(r.output, Contains(fmt::format("last lap rms q err worst {:.4g} rad (joint {} of 3)", worst_error, worst)));
}
