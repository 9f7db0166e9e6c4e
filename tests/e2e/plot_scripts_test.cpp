// The figure scripts (scripts/figures, scripts/plot/*.py) on small result trees made here with the
// fdcmac program: they write every thesis and beyond figure as a non-empty PNG and PDF, and each
// plot script draws an n-joint arm, all under the figure check (FDCMAC_FIGURE_CHECK=1: a text
// leaving the figure or overlapping another panel, a panel without data, an axis without a label
// and unit, or any matplotlib warning fails the script). The check draws each figure once more:
// the five cases took 62 CPU s (121 s wall at load 20; the six-joint case 19 s of it, the
// contact sheet 6 s). Needs python3-matplotlib, -numpy, -pandas, -scipy (scripts/setup installs them).
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "test_util.hpp"
#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using fdcmac::test::read_text;
using fdcmac::test::run_shell;
using fdcmac::test::TempDir;

const std::string kSourceDir = fdcmac::test::source_path();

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
  const auto made = run_shell("env MPLBACKEND=Agg FDCMAC_FIGURE_CHECK=1 " + quoted(kSourceDir + "/scripts/figures") + " " +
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
  // Every configs/beyond study at one lap per run, the replicated ones (a2, e) with 2 replicates,
  // tracing that one lap (the generalization study traces lap -10 of its 60): about two seconds.
  std::string single, replicated;
  for (const auto& e : fs::directory_iterator(kSourceDir + "/configs/beyond")) {
    if (e.path().extension() != ".yaml") continue;
    const bool has_seeds = read_text(e.path().string()).find("seed: {count:") != std::string::npos;
    (has_seeds ? replicated : single) += " " + quoted(e.path().string());
  }
  for (const auto& [files, extra] : {std::pair{single, ""}, std::pair{replicated, " --set sweep.seed.count=2"}}) {
    if (files.empty()) continue;
    const auto r = fdcmac::test::run_cli("run" + files + " --out " + quoted(results) + " --set iterations=1 --set 'output.trace_iterations=[1]' --quiet" + extra,
                                         scratch);
    INFO(r.output);
    REQUIRE(r.status == 0);
  }

  const std::string python = quoted(kSourceDir + "/scripts/python");
  const std::string figures = scratch.file("figures");
  const auto made = run_shell("env MPLBACKEND=Agg FDCMAC_FIGURE_CHECK=1 " + python + " " + quoted(kSourceDir + "/scripts/plot/beyond.py") + " " +
                                  quoted(results) + " --out " + quoted(figures),
                              scratch);
  INFO("beyond.py output:\n" << made.output);
  CHECK(made.status == 0);
  for (const char* study : {"a1_friction", "a2_disturbance", "b_torque_limit", "c_pick_place", "d_gravity", "d2_gravity_exact_model", "d3_gravity_model_prior", "e_sensor_noise", "f_generalization", "h_ilc", "k_model_perturbation",
                            "i_ur5_descriptions", "j_panda_cartesian"}) {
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
  for (const char* section : {"## (a1)", "## (a2)", "## (b)", "## (c)", "## (d)", "## (d2)", "## (d3)", "## (e)", "## (f)", "## (h)", "## (k)", "## (i)", "## (j)",
                              "Slotine–Li"}) {
    CHECK(text.find(section) != std::string::npos);
  }
  if (!replicated.empty()) {  // the studies with replicates: mean ± CI and paired tests
    CHECK_THAT(text, Catch::Matchers::Contains("mean ± 95 % CI half-width over the replicates"));
    CHECK_THAT(text, Catch::Matchers::Contains("paired t test over the 2 replicates"));
  }
  // A stale report is detected.
  fdcmac::test::write_text(report, text + "tampered\n");
  const auto stale = run_shell(python + " " + quoted(kSourceDir + "/scripts/beyond_report.py") + " " + quoted(results) +
                                   " --check " + quoted(report),
                               scratch);
  CHECK(stale.status == 1);
}

TEST_CASE("the path plot draws desired and actual end-effector paths of any run", "[plots][paths]") {
  TempDir scratch("path-plot");
  const std::string config = scratch.file("fig8.yaml");
  fdcmac::test::write_text(config, "name: fig8\niterations: 2\ntask: {path: figure_eight, period: 6}\n"
                                   "controller: {type: computed_torque}\noutput: {trace_iterations: [1, 2]}\n");
  auto r = fdcmac::test::run_cli("run " + quoted(config) + " --out " + quoted(scratch.file("out")) + " --quiet", scratch);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const std::string figure = scratch.file("path.png");
  const auto made = run_shell("env MPLBACKEND=Agg FDCMAC_FIGURE_CHECK=1 " + quoted(kSourceDir + "/scripts/python") + " " +
                                  quoted(kSourceDir + "/scripts/plot/path.py") + " " + quoted(scratch.file("out/fig8")) +
                                  " --out " + quoted(figure),
                              scratch);
  INFO(made.output);
  CHECK(made.status == 0);
  CHECK(non_empty_file(figure));
  CHECK(non_empty_file(scratch.file("path.pdf")));
}

TEST_CASE("each plot script draws a six-joint arm in space and passes the figure check", "[plots][paths]") {
  // The UR5 square (a horizontal square in space, the payload at the tool), one lap: about a second.
  TempDir scratch("ur5-plots");
  auto r = fdcmac::test::run_cli("run " + quoted(kSourceDir + "/configs/examples/ur5_square.yaml") + " --out " +
                                     quoted(scratch.file("out")) + " --set iterations=1 --quiet",
                                 scratch);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const std::string run = quoted(scratch.file("out/ur5_square"));
  const std::string python = "env MPLBACKEND=Agg FDCMAC_FIGURE_CHECK=1 " + quoted(kSourceDir + "/scripts/python") + " ";
  const std::vector<std::pair<std::string, std::string>> scripts = {
      {"path.py " + run + " --laps -1", "path"},
      {"per_iteration.py " + run, "errors"},                                      // all six joints
      {"per_iteration.py " + run + " --quantity torque --worst-joint", "worst"},  // the worst joint
      {"lap_traces.py " + run + " --column tau_2_Nm --laps -1", "tau2"},
  };
  for (const auto& [args, name] : scripts) {
    const std::string out = scratch.file("fig/" + name + ".png");
    const auto made = run_shell(python + quoted(kSourceDir + "/scripts/plot/") + args + " --out " + quoted(out), scratch);
    INFO(args << "\n" << made.output);
    CHECK(made.status == 0);
    CHECK(non_empty_file(out));
  }
  {  // a figure the check refuses is not written, and the script says why
    const std::string out = scratch.file("fig/bad.png");
    const auto bad = run_shell(python + quoted(kSourceDir + "/scripts/plot/per_iteration.py") + " " + run +
                                   " --title " + std::string(300, 'W') + " --out " + quoted(out),
                               scratch);
    INFO(bad.output);
    CHECK(bad.status == 1);
    CHECK_THAT(bad.output, Catch::Matchers::Contains("figure check: figure title of the figure leaves the figure"));
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("docs/figures.md is the contact sheet of the stored figures", "[plots]") {
  // Generated by scripts/figure_sheet.py (scripts/beyond writes it); stale or missing a figure fails.
  TempDir scratch("figure-sheet");
  const std::string python = quoted(kSourceDir + "/scripts/python") + " " + quoted(kSourceDir + "/scripts/figure_sheet.py") + " " +
                             quoted(kSourceDir);
  const auto r = run_shell(python + " --check " + quoted(kSourceDir + "/docs/figures.md"), scratch);
  INFO(r.output);
  CHECK(r.status == 0);
  const std::string text = read_text(kSourceDir + "/docs/figures.md");
  fdcmac::test::write_text(scratch.file("figures.md"), text + "tampered\n");
  CHECK(run_shell(python + " --check " + quoted(scratch.file("figures.md")), scratch).status == 1);
}
