// Comparing result trees (lib/fdcmac/result_compare, `fdcmac compare`): identical trees pass;
// every kind of difference fails with a message naming file, column, row, expected and actual;
// values within tolerance and wall_time_s pass; the worst difference comes first. Small
// hand-written trees in the format of docs/outputs.md and docs/sweeps.md, so it is fast under ASan.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include "fdcmac/io/config_error.hpp"
#include "fdcmac/io/result_compare.hpp"
#include "test_util.hpp"
#include "test_paths.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;
using Kind = Difference::Kind;
namespace fs = std::filesystem;

namespace {

const char* const kIterations =
    "iteration,samples,rms_q_err_1_rad,rms_q_err_2_rad,max_pos_err_m\n"
    "1,12000,0.0014387853470674953,0.004709348850558904,0.009598246813797659\n"
    "2,12000,0.25,0.006190301036507688,0.01347063114038575\n"
    "3,12000,0.0012,nan,0\n";

const char* const kSummary =
    "{\n"
    "  \"fdcmac_version\": \"0.1.0\",\n"
    "  \"name\": \"m3\",\n"
    "  \"config_hash\": \"1234567890123456\",\n"
    "  \"status\": \"ok\",\n"
    "  \"divergence\": null,\n"
    "  \"iterations_recorded\": 3,\n"
    "  \"final_iteration\": {\n"
    "    \"iteration\": 3,\n"
    "    \"rms_q_err_1_rad\": 0.0012,\n"
    "    \"rms_q_err_2_rad\": null\n"
    "  },\n"
    "  \"wall_time_s\": 0.41\n"
    "}\n";

const char* const kConfig = "# resolved\nname: \"m3\"\niterations: 3\ncontroller:\n  gain: 0.5\n";

const char* const kSweepCsv =
    "arm.payload,status,rms_q_err_1_rad,run_dir\n"
    "0,ok,0.001,\"payload=0,gain=0.5\"\n"
    "0.25,ok,0.002,\"payload=0.25,gain=0.5\"\n";

const char* const kPlan =
    "format: 1\nname: sw\nsource: configs/thesis/sw.yaml\nruns:\n  - {id: \"payload=0,gain=0.5\"}\n";

// A result tree: one run (m3/) and one sweep (sw/), plus a figure that is never compared.
void write_tree(const fs::path& root) {
  fs::create_directories(root / "m3");
  fs::create_directories(root / "sw");
  fs::create_directories(root / "figures");
  test::write_text((root / "m3/iterations.csv").string(), kIterations);
  test::write_text((root / "m3/summary.json").string(), kSummary);
  test::write_text((root / "m3/config.yaml").string(), kConfig);
  test::write_text((root / "sw/sweep.csv").string(), kSweepCsv);
  test::write_text((root / "sw/sweep-plan.yaml").string(), kPlan);
  test::write_text((root / "figures/fig5_1.png").string(), "\x89PNG not really");
}

// Replaces the first `from` in the file by `to`.
void edit(const fs::path& file, const std::string& from, const std::string& to) {
  std::string text = test::read_text(file.string());
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  test::write_text(file.string(), text);
}

struct Trees {
  test::TempDir dir{"compare"};
  fs::path expected = dir.path() / "expected";
  fs::path actual = dir.path() / "actual";
  Trees() {
    write_tree(expected);
    write_tree(actual);
  }
};

const FileResult& result_for(const CompareReport& report, const std::string& file) {
  const auto it = std::find_if(report.files.begin(), report.files.end(), [&](const FileResult& f) { return f.file == file; });
  REQUIRE(it != report.files.end());
  return *it;
}

// The single difference of the report (which must have exactly one differing file), by value:
// callers pass temporaries.
Difference only_difference(const CompareReport& report) {
  INFO(format_report(report));
  REQUIRE(report.differing() == 1);
  const auto it = std::find_if(report.files.begin(), report.files.end(), [](const FileResult& f) { return f.differs(); });
  REQUIRE(it->differences.size() == 1);
  return it->differences.front();
}

}  // namespace

TEST_CASE("compare: identical trees pass, figures are skipped, not compared", "[compare]") {
  Trees t;
  const CompareReport report = compare_results(t.expected, t.actual);
  INFO(format_report(report));
  CHECK(report.ok());
  CHECK(report.files.size() == 5);
  CHECK(report.skipped == std::vector<std::string>{"figures/fig5_1.png"});
  CHECK(report.only_in_actual.empty());
  for (const auto& f : report.files) {
    CAPTURE(f.file);
    CHECK(f.values > 0);
    CHECK(f.not_identical == 0);
  }
  CHECK(result_for(report, "m3/iterations.csv").values == 3 * 5);
  CHECK_THAT(format_report(report), Contains("compare: 5 files, 0 differ"));
}

TEST_CASE("compare: a value beyond tolerance fails, naming file, column, row, expected, actual, tolerance", "[compare]") {
  Trees t;
  edit(t.actual / "m3/iterations.csv", "0.25,", "0.2500003,");  // 1.2e-6 relative
  const CompareReport report = compare_results(t.expected, t.actual);
  const Difference d = only_difference(report);
  CHECK(d.kind == Kind::value);
  CHECK(d.file == "m3/iterations.csv");
  CHECK(d.column == "rms_q_err_1_rad");
  CHECK(d.row == 2);  // 1-based data row
  CHECK(d.expected == "0.25");
  CHECK(d.actual == "0.2500003");
  CHECK_THAT(d.deviation, Catch::Matchers::WithinRel(3e-7, 1e-6));
  CHECK_THAT(d.tolerance, Catch::Matchers::WithinRel(kDefaultCompareAtol + kDefaultCompareRtol * 0.25, 1e-12));
  const std::string message = describe(d);
  CAPTURE(message);
  CHECK_THAT(message, Contains("m3/iterations.csv") && Contains("column rms_q_err_1_rad") && Contains("row 2") &&
                          Contains("expected 0.25") && Contains("actual 0.2500003") &&
                          Contains(fmt::format("> tolerance {} ", kDefaultCompareAtol + kDefaultCompareRtol * 0.25)));
  CHECK_THAT(format_report(report), Contains("DIFF m3/iterations.csv") && Contains("compare: 5 files, 1 differ"));
}

TEST_CASE("compare: values within tolerance pass, and the tolerance is |a - e| <= atol + rtol |e|", "[compare]") {
  Trees t;
  edit(t.actual / "m3/iterations.csv", "0.25,", "0.2500002,");  // 8e-7 relative < 1e-6
  edit(t.actual / "m3/iterations.csv", "nan,0\n", "nan,1e-13\n");  // e = 0: within atol 1e-12
  CompareOptions options;
  options.rtol = 1e-6;
  options.atol = 1e-12;
  CompareReport report = compare_results(t.expected, t.actual, options);
  INFO(format_report(report, 10, true));
  CHECK(report.ok());
  const FileResult& f = result_for(report, "m3/iterations.csv");
  CHECK(f.not_identical == 2);
  CHECK_THAT(f.max_abs_diff, Catch::Matchers::WithinRel(2e-7, 1e-6));
  CHECK_THAT(f.max_rel_diff, Catch::Matchers::WithinRel(8e-7, 1e-6));
  REQUIRE(f.has_closest);
  CHECK(f.closest.column == "rms_q_err_1_rad");  // 0.8 of its tolerance, the zero cell 0.1 of its

  CompareOptions strict = options;
  strict.rtol = 7e-7;
  report = compare_results(t.expected, t.actual, strict);
  CHECK(only_difference(report).column == "rms_q_err_1_rad");
  strict.rtol = 0;
  strict.atol = 1e-6;  // absolute only: both within
  CHECK(compare_results(t.expected, t.actual, strict).ok());

  // The defaults: half the relative tolerance passes.
  Trees d;
  edit(d.actual / "m3/iterations.csv", "0.25,", fmt::format("{},", 0.25 * (1 + 0.5 * kDefaultCompareRtol)));
  report = compare_results(d.expected, d.actual);
  CHECK(report.ok());
  CHECK(result_for(report, "m3/iterations.csv").not_identical == 1);
}

TEST_CASE("compare: NaN equals NaN, while NaN or inf against a number and changed text cells differ", "[compare]") {
  Trees t;
  SECTION("nan vs number") {
    edit(t.actual / "m3/iterations.csv", "nan,0\n", "0.5,0\n");
    const Difference d = only_difference(compare_results(t.expected, t.actual));
    CHECK(d.kind == Kind::value);
    CHECK(d.column == "rms_q_err_2_rad");
    CHECK(d.row == 3);
    CHECK(std::isinf(d.deviation));
    CHECK_THAT(describe(d), Contains("expected nan, actual 0.5"));
  }
  SECTION("inf vs number") {
    edit(t.expected / "m3/iterations.csv", "0,0.25", "0,inf");
    const Difference d = only_difference(compare_results(t.expected, t.actual));
    CHECK(d.column == "rms_q_err_1_rad");
    CHECK(std::isinf(d.deviation));
  }
  SECTION("a quoted text cell of sweep.csv") {
    edit(t.actual / "sw/sweep.csv", "\"payload=0.25,gain=0.5\"", "\"payload=0.25,gain=1\"");
    const Difference d = only_difference(compare_results(t.expected, t.actual));
    CHECK(d.kind == Kind::text);
    CHECK(d.file == "sw/sweep.csv");
    CHECK(d.column == "run_dir");
    CHECK(d.row == 2);
    CHECK_THAT(describe(d), Contains("expected \"payload=0.25,gain=0.5\", actual \"payload=0.25,gain=1\""));
  }
  SECTION("status text") {
    edit(t.actual / "sw/sweep.csv", "0,ok", "0,diverged");
    const Difference d = only_difference(compare_results(t.expected, t.actual));
    CHECK(d.column == "status");
    CHECK(d.row == 1);
  }
}

TEST_CASE("compare: a missing file fails, a file only in ACTUAL is a note", "[compare]") {
  Trees t;
  fs::remove(t.actual / "m3/summary.json");
  test::write_text((t.actual / "m3/trace.csv").string(), "iteration,t_s\n1,0\n");
  const CompareReport report = compare_results(t.expected, t.actual);
  const Difference d = only_difference(report);
  CHECK(d.kind == Kind::missing_file);
  CHECK(describe(d) == "m3/summary.json: missing in ACTUAL");
  CHECK(report.only_in_actual == std::vector<std::string>{"m3/trace.csv"});
  const std::string text = format_report(report);
  CAPTURE(text);
  CHECK_THAT(text, Contains("DIFF m3/summary.json: missing in ACTUAL") &&
                       Contains("note: 1 file only in ACTUAL (not compared, not a difference): m3/trace.csv") &&
                       Contains("compare: 5 files, 1 differ"));
}

TEST_CASE("compare: a missing column, an extra column, another order and a different row count fail, named", "[compare]") {
  Trees t;
  const fs::path csv = t.actual / "m3/iterations.csv";
  SECTION("missing column") {
    test::write_text(csv.string(),
                     "iteration,samples,rms_q_err_1_rad,max_pos_err_m\n"
                     "1,12000,0.0014387853470674953,0.009598246813797659\n"
                     "2,12000,0.25,0.01347063114038575\n"
                     "3,12000,0.0012,0\n");
    const Difference d = only_difference(compare_results(t.expected, t.actual));
    CHECK(d.kind == Kind::missing_column);
    CHECK(describe(d) == "m3/iterations.csv: column rms_q_err_2_rad missing in ACTUAL");
  }
  SECTION("extra column") {
    edit(csv, "max_pos_err_m\n", "max_pos_err_m,collisions\n");
    edit(csv, "0.009598246813797659\n", "0.009598246813797659,0\n");
    edit(csv, "0.01347063114038575\n", "0.01347063114038575,0\n");
    edit(csv, "nan,0\n", "nan,0,0\n");
    CompareOptions strict;
    strict.strict = true;  // by default an added column is accepted (next test case)
    const Difference d = only_difference(compare_results(t.expected, t.actual, strict));
    CHECK(d.kind == Kind::extra_column);
    CHECK(describe(d) == "m3/iterations.csv: extra column collisions in ACTUAL (not in EXPECTED)");
  }
  SECTION("columns in another order") {
    test::write_text(csv.string(),
                     "samples,iteration,rms_q_err_1_rad,rms_q_err_2_rad,max_pos_err_m\n"
                     "12000,1,0.0014387853470674953,0.004709348850558904,0.009598246813797659\n"
                     "12000,2,0.25,0.006190301036507688,0.01347063114038575\n"
                     "12000,3,0.0012,nan,0\n");
    const Difference d = only_difference(compare_results(t.expected, t.actual));
    CHECK(d.kind == Kind::column_order);
    CHECK_THAT(describe(d), Contains("columns in another order: expected iteration,samples,"));
  }
  SECTION("fewer rows") {
    edit(csv, "3,12000,0.0012,nan,0\n", "");
    const CompareReport report = compare_results(t.expected, t.actual);
    const Difference d = only_difference(report);  // the two rows both have still match
    CHECK(d.kind == Kind::row_count);
    CHECK(describe(d) == "m3/iterations.csv: row count: expected 3 data rows, actual 2");
  }
  SECTION("a row with a cell too few") {
    edit(csv, "nan,0\n", "nan\n");
    const Difference d = only_difference(compare_results(t.expected, t.actual));
    CHECK(d.kind == Kind::unreadable);
    CHECK(describe(d) == "m3/iterations.csv: unreadable: ACTUAL: data row 3 has 4 cells for 5 columns");
  }
}

TEST_CASE("compare: summary.json by key path, wall_time_s never compared", "[compare]") {
  Trees t;
  const fs::path json = t.actual / "m3/summary.json";
  SECTION("wall_time_s differs: still equal") {
    edit(json, "0.41", "17.5");
    CHECK(compare_results(t.expected, t.actual).ok());
    edit(json, "  \"wall_time_s\": 17.5\n", "  \"wall_time_s\": null\n");
    CHECK(compare_results(t.expected, t.actual).ok());
  }
  SECTION("a nested number beyond tolerance") {
    edit(json, "\"rms_q_err_1_rad\": 0.0012", "\"rms_q_err_1_rad\": 0.0013");
    const Difference d = only_difference(compare_results(t.expected, t.actual));
    CHECK(d.kind == Kind::value);
    CHECK(d.column == "final_iteration.rms_q_err_1_rad");
    CHECK_THAT(describe(d), Contains("m3/summary.json: final_iteration.rms_q_err_1_rad: expected 0.0012, actual 0.0013"));
  }
  SECTION("a string is compared exactly, even when it looks like a number") {
    edit(json, "1234567890123456", "1234567890123457");  // within rtol as numbers
    const Difference d = only_difference(compare_results(t.expected, t.actual));
    CHECK(d.kind == Kind::text);
    CHECK(d.column == "config_hash");
  }
  SECTION("null against an object") {
    edit(json, "\"divergence\": null", "\"divergence\": {\"iteration\": 2, \"reason\": \"q beyond bound\"}");
    const Difference d = only_difference(compare_results(t.expected, t.actual));
    CHECK(d.kind == Kind::type);
    CHECK_THAT(describe(d), Contains("divergence: expected null, actual an object"));
  }
  SECTION("a missing and an extra key") {
    edit(json, "  \"iterations_recorded\": 3,\n", "  \"iterations_done\": 3,\n");
    CompareOptions strict;
    strict.strict = true;  // by default an added key is accepted (the schema-change test case)
    const CompareReport report = compare_results(t.expected, t.actual, strict);
    const FileResult& f = result_for(report, "m3/summary.json");
    REQUIRE(f.differences.size() == 2);
    CHECK(describe(f.differences[0]) == "m3/summary.json: key iterations_recorded missing in ACTUAL (expected 3)");
    CHECK(describe(f.differences[1]) == "m3/summary.json: extra key iterations_done in ACTUAL (actual 3)");
  }
  SECTION("not JSON") {
    test::write_text(json.string(), "{\"a\": [1, 2\n");
    const Difference d = only_difference(compare_results(t.expected, t.actual));
    CHECK(d.kind == Kind::unreadable);
    CHECK_THAT(describe(d), Contains("m3/summary.json: unreadable: ACTUAL: "));
  }
}

TEST_CASE("compare: a column or key added in ACTUAL is a schema change, listed and accepted, --strict fails on it", "[compare]") {
  Trees t;
  const fs::path csv = t.actual / "m3/iterations.csv";
  const fs::path json = t.actual / "m3/summary.json";
  // A new column in the middle (a new feature's per-lap column) and its final-iteration key.
  edit(csv, "iteration,samples,", "iteration,cells_touched,samples,");
  edit(csv, "1,12000,", "1,7,12000,");
  edit(csv, "2,12000,", "2,8,12000,");
  edit(csv, "3,12000,", "3,9,12000,");
  edit(json, "    \"iteration\": 3,\n", "    \"iteration\": 3,\n    \"cells_touched\": 9,\n");
  SECTION("accepted by default, and named in a note") {
    const CompareReport report = compare_results(t.expected, t.actual);
    const std::string text = format_report(report);
    INFO(text);
    CHECK(report.ok());
    CHECK(result_for(report, "m3/iterations.csv").added.size() == 1);
    CHECK(result_for(report, "m3/iterations.csv").values == 3 * 5);  // the common columns are compared
    CHECK(result_for(report, "m3/summary.json").added.size() == 1);
    CHECK_THAT(text, Contains("note: m3/iterations.csv: 1 column added in ACTUAL (a schema change, accepted; --strict fails on it): cells_touched") &&
                         Contains("note: m3/summary.json: 1 key added in ACTUAL (a schema change, accepted; --strict fails on it): final_iteration.cells_touched"));
  }
  SECTION("--strict: each added column or key is a difference") {
    CompareOptions strict;
    strict.strict = true;
    const CompareReport report = compare_results(t.expected, t.actual, strict);
    CHECK(report.differing() == 2);
    CHECK(result_for(report, "m3/iterations.csv").differences.at(0).kind == Kind::extra_column);
    CHECK(result_for(report, "m3/summary.json").differences.at(0).kind == Kind::extra_key);
  }
  SECTION("a removed column still fails, and so do the columns both have in another order") {
    edit(csv, "rms_q_err_1_rad,rms_q_err_2_rad", "rms_q_err_2_rad,rms_q_err_1_rad");
    const CompareReport reordered = compare_results(t.expected, t.actual);
    CHECK(result_for(reordered, "m3/iterations.csv").differences.at(0).kind == Kind::column_order);  // structural first
    edit(csv, "rms_q_err_2_rad,rms_q_err_1_rad", "rms_q_err_2_rad,rms_q_err_1_radx");
    edit(csv, "rms_q_err_2_rad,rms_q_err_1_radx", "rms_q_err_1_radx,rms_q_err_2_rad");
    const CompareReport report = compare_results(t.expected, t.actual);
    const FileResult& f = result_for(report, "m3/iterations.csv");
    REQUIRE(f.differences.size() == 1);
    CHECK(describe(f.differences[0]) == "m3/iterations.csv: column rms_q_err_1_rad missing in ACTUAL");
  }
  SECTION("the program: exit 0 by default, 1 with --strict") {
    const std::string args = "compare \"" + t.expected.string() + "\" \"" + t.actual.string() + "\"";
    auto r = test::run_cli(args, t.dir);
    INFO(r.output);
    CHECK(r.status == 0);
    CHECK_THAT(r.output, Contains("1 column added in ACTUAL"));
    r = test::run_cli(args + " --strict", t.dir);
    CHECK(r.status == 1);
    CHECK_THAT(r.output, Contains("extra column cells_touched in ACTUAL (not in EXPECTED)"));
  }
}

TEST_CASE("compare: comparing nothing fails (an empty EXPECTED, figures only, everything ignored)", "[compare]") {
  Trees t;
  SECTION("an empty EXPECTED tree") {
    const fs::path empty = t.dir.path() / "empty";
    fs::create_directories(empty);
    const CompareReport report = compare_results(empty, t.actual);
    CHECK(report.files.empty());
    CHECK_FALSE(report.ok());
    CHECK_THAT(format_report(report), Contains("compare: 0 files, 0 differ\ncompare: FAILED: nothing compared"));
    const auto r = test::run_cli("compare \"" + empty.string() + "\" \"" + t.actual.string() + "\"", t.dir);
    INFO(r.output);
    CHECK(r.status == 1);
    CHECK_THAT(r.output, Contains("nothing compared"));
  }
  SECTION("figures only") {
    const CompareReport report = compare_results(t.expected / "figures", t.actual / "figures");
    CHECK(report.skipped.size() == 1);
    CHECK_FALSE(report.ok());
    CHECK_FALSE(compare_results(t.expected / "figures/fig5_1.png", t.actual / "figures/fig5_1.png").ok());
  }
  SECTION("everything ignored") {
    CompareOptions options;
    options.ignore = {"m3", "sw"};
    CHECK_FALSE(compare_results(t.expected, t.actual, options).ok());
  }
}

TEST_CASE("compare: a directory that cannot be listed is an error naming its path", "[compare][cli]") {
  Trees t;
  const fs::path locked = t.actual / "m3";
  fs::permissions(locked, fs::perms::none);
  // Root reads any directory: run the program as the unprivileged user 'nobody' then.
  const bool root = ::geteuid() == 0;
  if (root && std::system("command -v setpriv >/dev/null") != 0) {
    fs::permissions(locked, fs::perms::owner_all);
    WARN("setpriv missing: cannot drop root, skipped");
    return;
  }
  const std::string log = t.dir.file("locked.log");
  const std::string as_user = std::string(root ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "") + "\"" +
                              fdcmac::test::cli_path() + "\" compare \"" + t.expected.string() + "\" ";
  // The unprivileged user must reach the program and the trees at all (a build under a private
  // directory or a umask of 077 would stop it earlier): check with EXPECTED against itself.
  if (std::system((as_user + "\"" + t.expected.string() + "\" >/dev/null 2>&1").c_str()) != 0) {
    fs::permissions(locked, fs::perms::owner_all);
    WARN("the program or the test trees are not reachable without root here: skipped");
    return;
  }
  const std::string cmd = as_user + "\"" + t.actual.string() + "\" >\"" + log + "\" 2>&1";
  const int raw = std::system(cmd.c_str());
  fs::permissions(locked, fs::perms::owner_all);
  const std::string output = test::read_text(log);
  INFO(output);
  CHECK(WIFEXITED(raw));
  CHECK(WEXITSTATUS(raw) == 2);
  CHECK_THAT(output, Contains("compare: cannot read ACTUAL directory " + locked.string() + ": Permission denied"));
}

TEST_CASE("compare: JSON is read with the JSON reader: a YAML alias bomb is refused at once", "[compare]") {
  test::TempDir dir("compare-bomb");
  // Nine levels of ten aliases: 10^9 nodes when expanded by a YAML parser (issue 12.4).
  std::string bomb = "a0: &a0 [x]\n";
  for (int level = 1; level <= 9; ++level) {
    bomb += fmt::format("a{}: &a{} [", level, level);
    for (int k = 0; k < 10; ++k) bomb += fmt::format("{}*a{}", k ? ", " : "", level - 1);
    bomb += "]\n";
  }
  test::write_text(dir.file("a.json"), bomb);
  test::write_text(dir.file("b.json"), bomb);
  const CompareReport report = compare_results(dir.file("a.json"), dir.file("b.json"));
  REQUIRE(report.files.size() == 1);
  REQUIRE(report.files[0].differences.size() == 1);
  CHECK_THAT(describe(report.files[0].differences[0]), Contains("unreadable: EXPECTED: ") && Contains("malformed JSON"));
}

TEST_CASE("compare: YAML as text line by line, except the source path of sweep-plan.yaml", "[compare]") {
  Trees t;
  SECTION("a config line differs") {
    edit(t.actual / "m3/config.yaml", "gain: 0.5", "gain: 0.50");
    const Difference d = only_difference(compare_results(t.expected, t.actual));
    CHECK(d.kind == Kind::text);
    CHECK(d.row == 5);
    CHECK(describe(d) == "m3/config.yaml: line 5: expected \"  gain: 0.5\", actual \"  gain: 0.50\"");
    CHECK_THAT(format_report(compare_results(t.expected, t.actual)), Contains("DIFF m3/config.yaml: 1 of 5 lines differ"));
  }
  SECTION("a line more") {
    edit(t.actual / "m3/config.yaml", "iterations: 3\n", "iterations: 3\nseed: 1\n");
    const CompareReport report = compare_results(t.expected, t.actual);
    const FileResult& f = result_for(report, "m3/config.yaml");
    REQUIRE_FALSE(f.differences.empty());
    CHECK(describe(f.differences.front()) == "m3/config.yaml: line count: expected 5 lines, actual 6");
  }
  SECTION("the plan's source path") {
    edit(t.actual / "sw/sweep-plan.yaml", "source: configs/thesis/sw.yaml", "source: /home/someone/fdcmac/configs/thesis/sw.yaml");
    CHECK(compare_results(t.expected, t.actual).ok());
    edit(t.actual / "sw/sweep-plan.yaml", "name: sw", "name: sw2");
    CHECK(only_difference(compare_results(t.expected, t.actual)).row == 2);
  }
}

TEST_CASE("compare: the worst difference comes first: structural, then by |diff| / tolerance", "[compare]") {
  Trees t;
  const fs::path csv = t.actual / "m3/iterations.csv";
  test::write_text(csv.string(),
                   "iteration,samples,rms_q_err_1_rad,rms_q_err_2_rad,max_pos_err_m\n"
                   "1,12000,0.0014387853470674953,0.004709348850558904,0.009598246813797659\n"
                   "2,12000,0.26,0.006190301036507688,0.01347063114038575\n"  // 4e-2 relative
                   "3,12000,0.0012,nan,0.5\n"                                  // 0.5 absolute, e = 0
                   "4,12000,0.0012,nan,0\n");
  edit(csv, "0.0014387853470674953", "0.0014387853470674960");  // 5e-16 relative: within
  edit(csv, "0.004709348850558904", "0.0047094");               // 1.1e-5 relative
  const CompareReport report = compare_results(t.expected, t.actual, {});
  const FileResult& f = result_for(report, "m3/iterations.csv");
  INFO(format_report(report));
  REQUIRE(f.differences.size() == 4);
  CHECK(f.differences[0].kind == Kind::row_count);
  CHECK((f.differences[1].column == "max_pos_err_m" && f.differences[1].row == 3));  // 5e11× tolerance
  CHECK((f.differences[2].column == "rms_q_err_1_rad" && f.differences[2].row == 2));  // 4e4×
  CHECK((f.differences[3].column == "rms_q_err_2_rad" && f.differences[3].row == 1));  // 110×
  for (std::size_t i = 2; i < f.differences.size(); ++i) CHECK(f.differences[i - 1].excess() >= f.differences[i].excess());

  // At most max_rows lines per file, with a count of the rest.
  const std::string text = format_report(report, 2);
  CAPTURE(text);
  CHECK_THAT(text, Contains("DIFF m3/iterations.csv: 1 structural difference, 3 of 15 values differ, worst first") &&
                       Contains("  row count: expected 3 data rows, actual 4\n" +
                                fmt::format("  column max_pos_err_m, row 3: expected 0, actual 0.5, |diff| 0.5 > tolerance {}",
                                            kDefaultCompareAtol)) &&
                       Contains("  ... and 2 more differences in m3/iterations.csv\n"));
  CHECK(text.find("rms_q_err_2_rad") == std::string::npos);
}

TEST_CASE("compare: --ignore globs match a path component or the whole relative path", "[compare]") {
  Trees t;
  edit(t.actual / "m3/iterations.csv", "0.25,", "0.3,");
  edit(t.actual / "sw/sweep.csv", "0.002", "0.003");
  CompareOptions options;
  options.ignore = {"iterations.csv"};
  CompareReport report = compare_results(t.expected, t.actual, options);
  CHECK(only_difference(report).file == "sw/sweep.csv");
  CHECK(report.ignored == std::vector<std::string>{"m3/iterations.csv"});
  options.ignore = {"sw/*.csv", "m3"};
  report = compare_results(t.expected, t.actual, options);
  CHECK(report.ok());
  CHECK(report.files.size() == 1);  // sw/sweep-plan.yaml
  options.ignore = {"*/sweep.csv", "m?/*.csv"};
  CHECK(compare_results(t.expected, t.actual, options).ok());
}

TEST_CASE("compare: two files, and bad arguments throw ConfigError", "[compare]") {
  Trees t;
  CHECK(compare_results(t.expected / "m3/iterations.csv", t.actual / "m3/iterations.csv").ok());
  edit(t.actual / "m3/iterations.csv", "0.25,", "0.3,");
  const CompareReport report = compare_results(t.expected / "m3/iterations.csv", t.actual / "m3/iterations.csv");
  CHECK(only_difference(report).file == "iterations.csv");
  CHECK_THROWS_AS(compare_results(t.dir.path() / "nothing", t.actual), ConfigError);
  CHECK_THROWS_AS(compare_results(t.expected, t.dir.path() / "nothing"), ConfigError);
  CHECK_THROWS_WITH(compare_results(t.expected, t.actual / "m3/iterations.csv"), Contains("is a directory but"));
  CompareOptions bad;
  bad.rtol = -1;
  CHECK_THROWS_WITH(compare_results(t.expected, t.actual, bad), Contains("rtol must be a finite number >= 0"));
  bad.rtol = 0;
  bad.atol = std::nan("");
  CHECK_THROWS_AS(compare_results(t.expected, t.actual, bad), ConfigError);
}

TEST_CASE("compare: the fdcmac compare program exits 0 when equal, 1 on a difference, 2 on bad usage", "[compare][cli]") {
  Trees t;
  const std::string e = "\"" + t.expected.string() + "\"";
  const std::string a = "\"" + t.actual.string() + "\"";
  auto r = test::run_cli("compare " + e + " " + a, t.dir);
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK_THAT(r.output, Contains("note: 1 file of EXPECTED skipped (not CSV, JSON or YAML): figures/fig5_1.png") &&
                           Contains("compare: 5 files, 0 differ"));

  edit(t.actual / "m3/iterations.csv", "0.25,", "0.2500003,");
  r = test::run_cli("compare " + e + " " + a, t.dir);
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Contains(fmt::format("DIFF m3/iterations.csv: 1 of 15 values differ, worst first (rtol {}, atol {})\n",
                                            kDefaultCompareRtol, kDefaultCompareAtol) +
                                "  column rms_q_err_1_rad, row 2: expected 0.25, actual 0.2500003, |diff| ") &&
                           Contains("compare: 5 files, 1 differ"));
  // A looser tolerance from the command line, and --ignore.
  CHECK(test::run_cli("compare " + e + " " + a + " --rtol 1e-5", t.dir).status == 0);
  CHECK(test::run_cli("compare " + e + " " + a + " --ignore iterations.csv", t.dir).status == 0);
  r = test::run_cli("compare " + e + " " + a + " --rtol 1e-5 -v", t.dir);
  CHECK_THAT(r.output, Contains("same m3/iterations.csv: 15 values, 1 not bit-identical, max |diff| "));

  r = test::run_cli("compare \"" + (t.dir.path() / "nothing").string() + "\" " + a, t.dir);
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Contains("does not exist"));
  r = test::run_cli("compare " + e + " " + a + " --rtol -1", t.dir);
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Contains("--rtol: expected a finite number >= 0, got '-1'"));
  CHECK(test::run_cli("compare " + e, t.dir).status == 2);
  CHECK(test::run_cli("compare " + e + " " + a + " --max-rows x", t.dir).status == 2);
  CHECK(test::run_cli("compare " + e + " \"" + (t.actual / "m3/iterations.csv").string() + "\"", t.dir).status == 2);
  r = test::run_cli("compare --help", t.dir);
  CHECK(r.status == 0);
  CHECK_THAT(r.output, Contains("only in") && Contains("wall_time_s") && Contains("docs/regression.md"));
}
