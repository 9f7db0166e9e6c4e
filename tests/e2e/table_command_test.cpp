// `fdcmac table` (app/table_command): a hand-made results tree (summary.json and config.yaml
// written here, not by the program) gives exactly the table written out by hand; a sweep run by
// the program gives its swept keys as the changed columns; bad input is refused, exit 2.
#include <algorithm>
#include <filesystem>

#include <catch2/catch.hpp>

#include "fdcmac/io/csv.hpp"
#include "test_util.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// Three runs: a and b differ in controller.gain, and b diverged; sweep/c is another controller,
// with a key the others lack (controller.model: one value, so not a changed key) and without
// cells_touched. logs/ is no run.
struct HandTree {
  test::TempDir dir{"run-table"};
  fs::path root = dir.path() / "tree";
  void run(const std::string& rel, const std::string& summary, const std::string& config) {
    fs::create_directories(root / rel);
    test::write_text((root / rel / "summary.json").string(), summary);
    test::write_text((root / rel / "config.yaml").string(), config);
  }
  HandTree() {
    run("a", R"({"status": "ok", "final_iteration": {"rms_pos_err_m": 0.25, "max_pos_err_m": 0.5, "cells_touched": 834}})",
        "name: a\niterations: 2\ncontroller:\n  type: pd\n  gain: 1\ntask:\n  center: [0, 1.2]\n");
    run("b", R"({"status": "diverged", "final_iteration": {"rms_pos_err_m": 1e-3, "max_pos_err_m": null, "cells_touched": 7}})",
        "name: b\niterations: 2\ncontroller:\n  type: pd\n  gain: 5\ntask:\n  center: [0, 1.2]\n");
    run("sweep/c", R"({"status": "ok", "final_iteration": {"rms_pos_err_m": 2.5e-05, "max_pos_err_m": 3}})",
        "name: c\niterations: 2\ncontroller:\n  type: computed_torque\n  gain: 1\n  model: nominal\ntask:\n  center: [0, 1.2]\n");
    fs::create_directories(root / "logs");
    test::write_text((root / "logs" / "x.log").string(), "not a run\n");
  }
  std::string tree() const { return root.string(); }
};

}  // namespace

TEST_CASE("table: one row per run, the changed keys and the chosen metrics, as CSV and Markdown", "[table][cli]") {
  HandTree t;
  const auto table = [&](const std::string& tree, const std::string& args) {
    const auto r = test::run_cli("table \"" + tree + "\" " + args, t.dir);
    INFO(r.output);
    CHECK(r.status == 0);
    return r.output;
  };
  CHECK(table(t.tree(), "--changed --keys controller.model --metrics rms_pos_err_m,cells_touched") ==
        "run,status,controller.type,controller.gain,controller.model,rms_pos_err_m,cells_touched\n"
        "a,ok,pd,1,,0.25,834\n"
        "b,diverged,pd,5,,0.001,7\n"
        "sweep/c,ok,computed_torque,1,nominal,2.5e-05,\n");
  CHECK(table(t.tree(), "--changed --keys controller.model --metrics rms_pos_err_m,cells_touched --format markdown") ==
        "| run | status | controller.type | controller.gain | controller.model | rms_pos_err_m | cells_touched |\n"
        "| --- | --- | --- | --- | --- | --- | --- |\n"
        "| a | ok | pd | 1 |  | 0.25 | 834 |\n"
        "| b | diverged | pd | 5 |  | 0.001 | 7 |\n"
        "| sweep/c | ok | computed_torque | 1 | nominal | 2.5e-05 |  |\n");
  // Without --changed: the keys asked for only (a list in flow form, quoted in CSV), default metrics (null: empty).
  CHECK(table(t.tree(), "--keys task.center") ==
        "run,status,task.center,rms_pos_err_m,max_pos_err_m\n"
        "a,ok,\"[0, 1.2]\",0.25,0.5\n"
        "b,diverged,\"[0, 1.2]\",0.001,\n"
        "sweep/c,ok,\"[0, 1.2]\",2.5e-05,3\n");
  // A run directory as the tree: one row, ".". A | in a Markdown cell is escaped.
  CHECK(table((t.root / "a").string(), "") == "run,status,rms_pos_err_m,max_pos_err_m\n.,ok,0.25,0.5\n");
  test::write_text((t.root / "a" / "config.yaml").string(), "name: a\ndescription: \"x | y\"\n");
  CHECK(table((t.root / "a").string(), "--keys description --metrics cells_touched --format markdown") ==
        "| run | status | description | cells_touched |\n| --- | --- | --- | --- |\n| . | ok | x \\| y | 834 |\n");
  // --out writes the same table to a file.
  CHECK(table(t.tree(), "--out \"" + t.dir.file("t.csv") + "\"").empty());
  CHECK(test::read_text(t.dir.file("t.csv")) == table(t.tree(), ""));
}

TEST_CASE("table: the command prints the table, and refuses bad input with exit 2, naming what exists", "[table][cli]") {
  HandTree t;
  const auto md = test::run_cli("table \"" + t.tree() + "\" --changed --metrics max_pos_err_m --format markdown", t.dir);
  INFO(md.output);
  CHECK(md.status == 0);
  CHECK(md.output ==
        "| run | status | controller.type | controller.gain | max_pos_err_m |\n"
        "| --- | --- | --- | --- | --- |\n"
        "| a | ok | pd | 1 | 0.5 |\n"
        "| b | diverged | pd | 5 |  |\n"
        "| sweep/c | ok | computed_torque | 1 | 3 |\n");
  const auto refused = [&](const std::string& args, const std::string& message) {
    const auto r = test::run_cli("table " + args + " --out \"" + t.dir.file("t.csv") + "\"", t.dir);
    INFO(args << "\n" << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Contains(message));
    CHECK_FALSE(fs::exists(t.dir.file("t.csv")));
  };
  refused("\"" + t.tree() + "\" --metrics rms_pos_err_m,rms_tau_1_Nm",
          "--metrics rms_tau_1_Nm: no run under " + t.tree() + " has this final metric (metrics: rms_pos_err_m, max_pos_err_m, "
          "cells_touched)");
  refused("\"" + t.tree() + "\" --keys controller.gian",
          "--keys controller.gian: no run under " + t.tree() + " has this config key (keys: name, iterations, controller.type, "
          "controller.gain, task.center, controller.model)");
  refused("\"" + t.tree() + "\" --format html", "--format");
  refused("\"" + (t.root / "logs").string() + "\"", (t.root / "logs").string() + ": no run directory (one holding summary.json)");
  refused("\"" + t.dir.file("nowhere") + "\"", t.dir.file("nowhere") + ": not a directory");
  test::write_text((t.root / "b" / "summary.json").string(), "{\"status\": ");
  refused("\"" + t.tree() + "\"", (t.root / "b" / "summary.json").string());
  test::write_text((t.root / "b" / "summary.json").string(), "{}");
  test::write_text((t.root / "b" / "config.yaml").string(), "a: 1\na: 2\n");
  refused("\"" + t.tree() + "\"", (t.root / "b" / "config.yaml").string() + ":2:1");
}

TEST_CASE("table: --changed over a sweep the program ran gives its swept keys and sweep.csv's values", "[table][cli]") {
  test::TempDir dir("run-table-sweep");
  test::write_text(dir.file("s.yaml"), "name: s\niterations: 1\ntask: {section_time: 0.1, side: 0.02}\nsim: {dt: 0.001}\n"
                                       "controller: {type: computed_torque}\n"
                                       "sweep:\n  controller.gain: [1, 5]\n  arm.payload: [0, 0.5]\n");
  REQUIRE(test::run_cli("run \"" + dir.file("s.yaml") + "\" -q -j 2 --out \"" + dir.file("out") + "\"", dir).status == 0);
  const auto r = test::run_cli("table \"" + dir.file("out") + "\" --changed --metrics rms_q_err_1_rad", dir);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const CsvRows table = parse_csv_rows(r.output);
  CHECK(table.header == std::vector<std::string>{"run", "status", "arm.payload", "controller.gain", "rms_q_err_1_rad"});
  // Each row's values are sweep.csv's for the same run, as text.
  const CsvRows sweep = parse_csv_rows(test::read_text(dir.file("out/s/sweep.csv")));
  const auto column = [](const CsvRows& csv, const std::string& name) { return csv.column(name); };
  REQUIRE(table.rows.size() == 4);
  REQUIRE(sweep.rows.size() == 4);
  std::size_t matched = 0;
  for (const auto& row : sweep.rows) {
    for (const auto& t : table.rows) {
      if (t[0] != "s/" + row[column(sweep, "run_dir")]) continue;
      ++matched;
      CHECK(t[2] == row[column(sweep, "arm.payload")]);
      CHECK(t[3] == row[column(sweep, "controller.gain")]);
      CHECK(t[4] == row[column(sweep, "rms_q_err_1_rad")]);
    }
  }
  CHECK(matched == 4);
}
