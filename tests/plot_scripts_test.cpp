// Smoke test of the figure scripts (scripts/figures, scripts/plot/*.py): they run headless on a
// small result tree made here with the fdcmac program, and write every thesis figure as a
// non-empty PNG and PDF. Needs python3-matplotlib and python3-numpy (scripts/setup installs them).
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace {

namespace fs = std::filesystem;
using fdcmac::test::read_text;
using fdcmac::test::run_shell;
using fdcmac::test::TempDir;

const std::string kSourceDir = FDCMAC_SOURCE_DIR;

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

// The thesis results layout (method1..3, ch6_compare, ch6_payload) at 2 laps per run, with the
// payload sweep cut to 2 payloads x 2 gains x 2 controllers: about a second.
void make_small_results(const TempDir& scratch, const std::string& out) {
  const std::string thesis = kSourceDir + "/configs/thesis/";
  std::string configs;
  for (const char* name : {"method1", "method2", "method3", "ch6_compare"})
    configs += quoted(thesis + name + ".yaml") + " ";
  auto r = fdcmac::test::run_cli(
      "run " + configs + "--out " + quoted(out) + " --set iterations=2 --quiet", scratch);
  INFO(r.output);
  REQUIRE(r.status == 0);
  r = fdcmac::test::run_cli("run " + quoted(thesis + "ch6_payload.yaml") + " --out " + quoted(out) +
                                " --set iterations=2 --quiet --set 'sweep={arm.payload: [0, 1], "
                                "controller.gain: [0.5, 5], controller.type: [forward_cmac, "
                                "computed_torque]}'",
                            scratch);
  INFO(r.output);
  REQUIRE(r.status == 0);
}

bool non_empty_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && fs::file_size(p, ec) > 0;
}

}  // namespace

TEST_CASE("plot scripts make every thesis figure from a small result tree", "[plots]") {
  TempDir scratch("plots");
  const std::string python = kSourceDir + "/scripts/python";

  // The interpreter finder: fails with its message (which packages to install) when no python3
  // with matplotlib and numpy is there.
  const auto found = run_shell(quoted(python) + " -c 'import matplotlib, numpy'", scratch);
  INFO("scripts/python: " << found.output);
  REQUIRE(found.status == 0);

  const std::string results = scratch.file("results");
  make_small_results(scratch, results);

  const std::string figures = scratch.file("figures");
  const auto made = run_shell("env MPLBACKEND=Agg " + quoted(kSourceDir + "/scripts/figures") + " " +
                                  quoted(results) + " --out " + quoted(figures),
                              scratch);
  INFO("scripts/figures output:\n" << made.output);
  CHECK(made.status == 0);
  std::vector<std::string> names;
  for (int k = 1; k <= 10; ++k) names.push_back("fig5_" + std::to_string(k));
  for (int k = 1; k <= 5; ++k) names.push_back("fig6_" + std::to_string(k));
  for (const auto& name : names) {
    for (const char* ext : {".png", ".pdf"}) {
      const fs::path file = fs::path(figures) / (name + ext);
      INFO(file.string());
      CHECK(non_empty_file(file));
      CHECK(made.output.find(file.string()) != std::string::npos);  // the path is printed
    }
  }

  // (No SECTIONs: Catch would make the figures again for each.)
  {  // a figure script on a user's own run directory
    const std::string script = quoted(kSourceDir + "/scripts/plot/weight_terms.py");
    const auto r = run_shell(quoted(python) + " " + script + " " + quoted(results + "/method3") +
                                 " --laps -1 --out " + quoted(scratch.file("own/terms.png")),
                             scratch);
    INFO(r.output);
    CHECK(r.status == 0);
    CHECK(non_empty_file(scratch.file("own/terms.png")));
    CHECK(non_empty_file(scratch.file("own/terms.pdf")));
  }

  {  // a results tree without the runs is reported, not a traceback
    const auto r = run_shell(quoted(kSourceDir + "/scripts/figures") + " " +
                                 quoted(scratch.file("empty")) + " --only fig5_2 --out " +
                                 quoted(scratch.file("none")),
                             scratch);
    INFO(r.output);
    CHECK(r.status == 1);
    CHECK(r.output.find("fig5_2:") != std::string::npos);
    CHECK(r.output.find("not a run directory") != std::string::npos);
    CHECK(r.output.find("Traceback") == std::string::npos);
  }
}

TEST_CASE("beyond-the-thesis figures and report are made from a small result tree", "[plots][beyond]") {
  TempDir scratch("beyond-plots");
  const std::string results = scratch.file("beyond");
  // Every configs/beyond study at one lap per run: about two seconds.
  auto r = fdcmac::test::run_cli("run " + quoted(kSourceDir) + "/configs/beyond/*.yaml --out " + quoted(results) +
                                     " --set iterations=1 --quiet",
                                 scratch);
  INFO(r.output);
  REQUIRE(r.status == 0);

  const std::string python = quoted(kSourceDir + "/scripts/python");
  const std::string figures = scratch.file("figures");
  const auto made = run_shell("env MPLBACKEND=Agg " + python + " " + quoted(kSourceDir + "/scripts/plot/beyond.py") + " " +
                                  quoted(results) + " --out " + quoted(figures),
                              scratch);
  INFO("beyond.py output:\n" << made.output);
  CHECK(made.status == 0);
  for (const char* study : {"a1_friction", "a2_disturbance", "b_torque_limit", "c_pick_place", "d_gravity", "d2_gravity_exact_model", "d3_gravity_model_prior", "e_sensor_noise"}) {
    for (const char* suffix : {"", "_laps"}) {
      const fs::path file = fs::path(figures) / (std::string(study) + suffix + ".png");
      INFO(file.string());
      CHECK(non_empty_file(file));
    }
  }

  const std::string report = scratch.file("BEYOND.md");
  const auto written = run_shell(python + " " + quoted(kSourceDir + "/scripts/beyond_report.py") + " " + quoted(results) +
                                     " --write " + quoted(report),
                                 scratch);
  INFO(written.output);
  CHECK(written.status == 0);
  const std::string text = read_text(report);
  for (const char* section : {"## (a1)", "## (a2)", "## (b)", "## (c)", "## (d)", "## (d2)", "## (d3)", "## (e)", "Slotine–Li"}) {
    CHECK(text.find(section) != std::string::npos);
  }
  // A stale report is detected.
  fdcmac::test::write_text(report, text + "tampered\n");
  const auto stale = run_shell(python + " " + quoted(kSourceDir + "/scripts/beyond_report.py") + " " + quoted(results) +
                                   " --check " + quoted(report),
                               scratch);
  CHECK(stale.status == 1);
}
