// Tests for the path keys of `task:` (lib/fdcmac/task/path_config.hpp) through the experiment
// reader: every kind parses and round-trips through the resolved YAML, a square config writes
// exactly what it wrote before paths existed, and bad input — unknown keys, fewer than 3
// waypoints, an unreachable path, a schedule that overlaps or goes backwards, a CSV with a bad
// row or column — is an error naming file:line:column and key (and, for a CSV, its row), and
// the CLI exits 2 writing nothing.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <sys/stat.h>

#include "fdcmac/control/forward_cmac_config.hpp"
#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/sim/lap_reference.hpp"
#include "test_util.hpp"
#include "test_paths.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

ExperimentConfig parse_text(const std::string& text) {
  return parse_experiment(YamlDocument::from_string(text, "paths.yaml"), "paths");
}

std::string error_of(const std::string& text) {
  return test::config_error_of([&] { parse_text(text); });
}

// Parses, writes, parses the written text, writes again: the two texts must be equal.
std::string round_trip(const std::string& text) {
  const std::string once = to_yaml(parse_text(text));
  CHECK(to_yaml(parse_text(once)) == once);
  return once;
}

}  // namespace

TEST_CASE("path config: a square config writes no path line and the same task keys as before", "[config][paths]") {
  const std::string yaml = to_yaml(parse_text("task: {side: 0.4}\n"));
  CHECK_THAT(yaml, Contains("task:\n  center: [0, 1.2]\n  side: 0.4\n  accel: 0.2\n  section_time: 1\n  direction: ccw\nsim:"));
  CHECK(yaml.find("\n  path:") == std::string::npos);
  // `path: square` given explicitly is the same config.
  CHECK(to_yaml(parse_text("task: {path: square, side: 0.4}\n")) == yaml);
  CHECK(parse_text("").lap_time() == 12.0);
}

TEST_CASE("path config: every kind parses, keeps its lap time and round-trips", "[config][paths]") {
  struct Kind {
    const char* yaml;
    PathKind kind;
    double lap;
  };
  const Kind kinds[] = {
      {"task: {path: circle, radius: 0.12, period: 10, start_angle: 1, direction: cw, timing: constant_speed}\n",
       PathKind::circle, 10.0},
      {"task: {path: figure_eight, half_width: 0.15, center: [0.1, 1.1]}\n", PathKind::figure_eight, 12.0},
      {"task: {path: polygon, corners: [[-0.1, 1.1], [0.1, 1.1], [0, 1.3]], section_time: 1.5}\n", PathKind::polygon, 13.5},
      {"task: {path: waypoints, points: [[-0.1, 1.1], [0.1, 1.1], [0.1, 1.3], [0, 1.25]], times: [0, 2, 5, 8], period: 10}\n",
       PathKind::waypoints, 10.0},
      {"task: {path: joint_sinusoids, period: 8, joints: [{offset: 1.2, terms: [{amplitude: 0.2, frequency: 0.125}]}, "
       "{offset: -1.6, terms: [{amplitude: 0.3, frequency: 0.25, phase: 0.3}]}]}\n",
       PathKind::joint_sinusoids, 8.0},
      {"task: {path: random, seed: 7, count: 5, radius: 0.08}\n", PathKind::random, 12.0},
  };
  for (const Kind& k : kinds) {
    CAPTURE(k.yaml);
    const ExperimentConfig c = parse_text(k.yaml);
    CHECK(c.path.kind == k.kind);
    CHECK(c.lap_time() == k.lap);
    const std::string yaml = round_trip(k.yaml);
    CHECK_THAT(yaml, Contains("  path: " + path_kind_name(k.kind) + "\n"));
    CHECK_THAT(yaml, Contains("  max_speed: 1\n"));
    CHECK(yaml.find("  side:") == std::string::npos);
    CHECK(make_paths(c).owned.front()->lap_time() == k.lap);
  }
  // Waypoint times default to equal spacing over the period.
  const ExperimentConfig w = parse_text("task: {path: waypoints, points: [[-0.1, 1.1], [0.1, 1.1], [0, 1.3]], period: 9}\n");
  CHECK(w.path.waypoints.times == std::vector<double>{0.0, 3.0, 6.0});
}

TEST_CASE("path config: every path's joint reference and point together are joint(t) and cartesian(t).p bit for bit", "[config][paths]") {
  // The lap's table takes both from one call (sim/lap_reference.hpp); each path computes what the
  // two share once, which must not change a bit of either. Every kind: the square, each plane
  // trajectory through the two-link IK, the joint sinusoids.
  test::TempDir dir("path-joint-and-point");
  test::write_text(dir.file("samples.csv"), "t,x,y\n0,0.1,1.2\n4,-0.05,1.29\n8,-0.05,1.11\n");
  test::write_text(dir.file("file.yaml"), "task:\n  path: file\n  file: samples.csv\n");
  std::vector<std::pair<std::string, ExperimentConfig>> configs{{"file", load_experiment(dir.file("file.yaml"))}};
  for (const char* yaml : {"task: {}\n", "task: {path: circle, radius: 0.12, period: 10}\n", "task: {path: figure_eight}\n",
                           "task: {path: joint_sinusoids, period: 8, joints: [{offset: 1.2, terms: [{amplitude: 0.2, frequency: 0.125}]}, "
                           "{offset: -1.6, terms: [{amplitude: 0.3, frequency: 0.25, phase: 0.3}]}]}\n",
                           "task: {path: polygon, corners: [[-0.1, 1.1], [0.1, 1.1], [0, 1.3]], section_time: 1.5}\n",
                           "task: {path: waypoints, points: [[-0.1, 1.1], [0.1, 1.1], [0.1, 1.3], [0, 1.25]], times: [0, 2, 5, 8], period: 10}\n",
                           "task: {path: waypoints, points: [[-0.1, 1.1], [0.1, 1.1], [0, 1.3]], profile: stop}\n",
                           "task: {path: random, seed: 7, count: 5, radius: 0.08}\n"}) {
    configs.emplace_back(yaml, parse_text(yaml));
  }
  std::vector<PathKind> kinds;
  for (const auto& [yaml, c] : configs) {
    CAPTURE(yaml);
    kinds.push_back(c.path.kind);
    const std::unique_ptr<Path> path = make_path(c.path, c.task, c.plant());
    for (const double t : {0.0, 0.001, 1.2345, 2.9999, 7.5, 11.999, 25.0}) {
      JointReference joint;
      Vec2 point;
      path->joint_and_point(t, joint, point);
      const JointReference expected = path->joint(t);
      CHECK(joint.q == expected.q);
      CHECK(joint.dq == expected.dq);
      CHECK(joint.ddq == expected.ddq);
      CHECK(point == path->cartesian(t).p);
    }
  }
  for (const PathKind kind : {PathKind::square, PathKind::circle, PathKind::figure_eight, PathKind::polygon, PathKind::waypoints,
                              PathKind::file, PathKind::joint_sinusoids, PathKind::random}) {
    CHECK(std::find(kinds.begin(), kinds.end(), kind) != kinds.end());
  }
}

TEST_CASE("path config: the waypoints profile defaults to spline, reads stop and names a bad value", "[config][paths]") {
  const std::string base = "task: {path: waypoints, points: [[-0.1, 1.1], [0.1, 1.1], [0, 1.3]]";
  CHECK(parse_text(base + "}\n").path.waypoints.profile == WaypointsProfile::spline);
  CHECK_THAT(round_trip(base + "}\n"), Contains("  profile: spline\n"));
  CHECK(parse_text(base + ", profile: stop}\n").path.waypoints.profile == WaypointsProfile::stop);
  CHECK_THAT(round_trip(base + ", profile: stop}\n"), Contains("  profile: stop\n"));
  CHECK_THAT(error_of(base + ", profile: stopp}\n"), Contains("paths.yaml:1:") && Contains("task.profile: expected one of spline, stop"));
}

TEST_CASE("path config: bad path keys name file, line, column and key", "[config][paths]") {
  CHECK_THAT(error_of("task: {path: circel}\n"), Contains("paths.yaml:1:14: task.path: expected one of square, circle") &&
                                                      Contains("did you mean 'circle'"));
  CHECK_THAT(error_of("task:\n  path: circle\n  side: 0.2\n"), Contains("paths.yaml:3:3: task.side: unknown key"));
  CHECK_THAT(error_of("task:\n  path: waypoints\n  points: [[0, 1.1], [0.1, 1.2]]\n"),
             Contains("paths.yaml:3:11: task.points: expected a list of at least 3 entries"));
  CHECK_THAT(error_of("task:\n  path: polygon\n  corners: [[0, 1.1], [0.1], [0, 1.3]]\n"),
             Contains("task.corners[1]: expected a list of 2 numbers"));
  CHECK_THAT(error_of("task:\n  path: waypoints\n  points: [[0, 1.1], [0.1, 1.2], [0, 1.3]]\n  times: [0, 5, 4]\n"),
             Contains("paths.yaml:4:10: task.times: WaypointsPath: times must increase"));
  CHECK_THAT(error_of("task:\n  path: circle\n  center: [0, 2.5]\n"),
             Contains("paths.yaml:2:9: task.path: the circle path is not trackable at t = 0 s, p = (0.1, 2.5) m: not reachable"));
  CHECK_THAT(error_of("task:\n  path: circle\n  period: 0.5\n  timing: constant_speed\n"),
             Contains("task.path: the circle path is not trackable at t = 0 s") && Contains("max_speed = 1 m/s"));
  CHECK_THAT(error_of("task:\n  path: joint_sinusoids\n"), Contains("task.joints: expected the 2 joints' sinusoids"));
  CHECK_THAT(error_of("task:\n  path: joint_sinusoids\n  joints: [{offset: 1, terms: [{amplitude: 1, frequency: 0.375}]}, {offset: -1}]\n"),
             Contains("task.joints: JointSinusoidsPath: joint 1 term 1: frequency 0.375 Hz makes 4.5 cycles"));
}

TEST_CASE("path config: a path schedule switches paths and refuses overlaps and bad laps", "[config][paths]") {
  const std::string ok = "iterations: 20\ntask:\n  path_schedule:\n    - {from_iteration: 11, path: circle, start_angle: -2.356}\n"
                         "    - {from_iteration: 15, path: square}\n";
  const ExperimentConfig c = parse_text(ok);
  REQUIRE(c.path_schedule.size() == 2);
  CHECK(c.path_schedule[0].from_iteration == 11);
  CHECK(c.path_schedule[0].path.kind == PathKind::circle);
  CHECK(c.path_schedule[1].path.kind == PathKind::square);
  const std::string yaml = round_trip(ok);
  CHECK_THAT(yaml, Contains("  path_schedule:\n    - from_iteration: 11\n      path: circle\n      center: [0, 1.2]\n"));
  const ConfiguredPaths paths = make_paths(c);
  REQUIRE(paths.schedule.size() == 3);
  CHECK(paths.schedule[2].from_iteration == 15);

  const std::string head = "iterations: 20\ntask:\n  path_schedule:\n";
  CHECK_THAT(error_of(head + "    - {from_iteration: 11, path: circle}\n    - {from_iteration: 11, path: square}\n"),
             Contains("paths.yaml:5:24: task.path_schedule[1].from_iteration: expected entries in increasing order") &&
                 Contains("must not overlap or go backwards"));
  CHECK_THAT(error_of(head + "    - {from_iteration: 11, path: circle}\n    - {from_iteration: 5, path: square}\n"),
             Contains("task.path_schedule[1].from_iteration: expected entries in increasing order of from_iteration, after lap 11: got 5"));
  // An entry beyond the run's laps never runs (a shortened run keeps its schedule).
  CHECK(parse_text(head + "    - {from_iteration: 21, path: circle}\n").path_schedule.size() == 1);
  CHECK_THAT(error_of(head + "    - {from_iteration: 1, path: circle}\n"), Contains("task.path_schedule[0].from_iteration"));
  CHECK_THAT(error_of(head + "    - {path: circle}\n"), Contains("task.path_schedule[0].from_iteration: expected the first lap"));
  CHECK_THAT(error_of(head + "    - {from_iteration: 5, path: circle, period: 10}\n"),
             Contains("task.path_schedule[0].path: expected a lap of 12 s like the first path") && Contains("got 10 s"));
  CHECK_THAT(error_of(head + "    - {from_iteration: 5, path: circle, side: 1}\n"), Contains("task.path_schedule[0].side: unknown key"));
}

TEST_CASE("path config: controller.learning_until is written only when set", "[config][paths]") {
  CHECK(to_yaml(parse_text("")).find("learning_until") == std::string::npos);
  const ExperimentConfig c = parse_text("iterations: 60\ncontroller: {type: forward_cmac, learning_until: 50}\n");
  CHECK_THAT(to_yaml(c), Contains("  learning_until: 50\n"));
  CHECK_THAT(error_of("controller: {learning_until: -1}\n"), Contains("controller.learning_until"));
}

TEST_CASE("path config: a file path reads its CSV relative to the config, errors name the row", "[config][paths]") {
  namespace fs = std::filesystem;
  test::TempDir dir("path-file");
  test::write_text(dir.file("samples.csv"), "t,x,y\n0,0.1,1.2\n4,-0.05,1.29\n8,-0.05,1.11\n");
  test::write_text(dir.file("ok.yaml"), "task:\n  path: file\n  file: samples.csv\n");
  const ExperimentConfig c = load_experiment(dir.file("ok.yaml"));
  CHECK(c.path.file.samples.t.size() == 3);
  CHECK_THAT(to_yaml(c), Contains("  file: \"path_samples.csv\"\n  period: 12\n"));  // the run directory's copy

  test::write_text(dir.file("bad.csv"), "t,x,y\n0,0.1,1.2\n4,-0.05\n8,-0.05,1.11\n");
  test::write_text(dir.file("bad.yaml"), "iterations: 2\ntask:\n  path: file\n  file: bad.csv\n");
  CHECK_THAT(test::config_error_of([&] { load_experiment(dir.file("bad.yaml")); }),
             Contains("bad.yaml:4:9: task.file: bad.csv: data row 2 has 2 cells for 3 columns"));
  test::write_text(dir.file("late.csv"), "t,x,y\n0,0.1,1.2\n4,-0.05,1.29\n3,-0.05,1.11\n");
  test::write_text(dir.file("late.yaml"), "iterations: 2\ntask:\n  path: file\n  file: late.csv\n");
  CHECK_THAT(test::config_error_of([&] { load_experiment(dir.file("late.yaml")); }),
             Contains("task.file: late.csv: data row 3 (line 4), column 't': expected times strictly increasing"));
  // The CLI: exit 2, nothing written.
  const std::string out = dir.file("out");
  const auto r = test::run_cli("run \"" + dir.file("late.yaml") + "\" --out \"" + out + "\"", dir);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Contains("data row 3 (line 4)"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("reliability: a path file is bounded, read once, copied into the run and part of the config hash",
          "[reliability][config][paths][cli]") {
  namespace fs = std::filesystem;
  test::TempDir dir("path-file-hardening");
  const std::string samples = "t,x,y\n0,0.1,1.2\n4,-0.05,1.29\n8,-0.05,1.11\n";
  // A quote and a backslash in the file's name: config.yaml stays valid YAML and names the copy.
  const std::string odd = "odd\"name\\x.csv";
  test::write_text(dir.file(odd), samples);
  const std::string config = "name: pf\niterations: 1\nsim: {dt: 0.005}\noutput: {trace_stride: 100}\n"
                             "controller: {type: computed_torque}\ntask:\n  path: file\n  file: 'odd\"name\\x.csv'\n";
  test::write_text(dir.file("pf.yaml"), config);
  const ExperimentConfig c = load_experiment(dir.file("pf.yaml"));
  CHECK(c.path.file.text == samples);
  const auto r = test::run_cli("run " + dir.file("pf.yaml") + " --out " + dir.file("out") + " --quiet", dir);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const fs::path run = dir.path() / "out" / "pf";
  CHECK(test::read_text((run / "path_samples.csv").string()) == samples);
  CHECK_THAT(test::read_text((run / "config.yaml").string()), Contains("  file: \"path_samples.csv\"\n"));
  // The resolved config runs as is from anywhere: its path file is beside it.
  fs::rename(run, dir.path() / "moved");
  const auto again = test::run_cli("run " + (dir.path() / "moved" / "config.yaml").string() + " --out " + dir.file("again") +
                                   " --quiet", dir);
  INFO(again.output);
  CHECK(again.status == 0);
  CHECK(test::tree(dir.path() / "again" / "pf") == test::tree(dir.path() / "moved"));
  // The hash covers the bytes: an edited file is another config, and --resume reruns it.
  const std::string hash = config_hash(c);
  test::write_text(dir.file(odd), "t,x,y\n0,0.1,1.2\n4,-0.05,1.28\n8,-0.05,1.11\n");
  CHECK(config_hash(load_experiment(dir.file("pf.yaml"))) != hash);
  const auto resumed = test::run_cli("run " + dir.file("pf.yaml") + " --out " + dir.file("again") + " --resume", dir);
  CHECK(resumed.status == 0);
  CHECK_THAT(resumed.output, !Contains("skipped"));
  CHECK_THAT(test::read_text(dir.file("again/pf/path_samples.csv")), Contains("1.28"));
  // Bounded: /dev/zero is refused at the key, exit 2, nothing written.
  test::write_text(dir.file("zero.yaml"), "task:\n  path: file\n  file: /dev/zero\n");
  const auto zero = test::run_cli("run " + dir.file("zero.yaml") + " --out " + dir.file("zero"), dir);
  CHECK(zero.status == 2);
  CHECK_THAT(zero.output, Contains("zero.yaml:3:9: task.file: /dev/zero: cannot read path samples: more than 16777216 bytes"));
  CHECK_FALSE(fs::exists(dir.file("zero")));
}

TEST_CASE("reliability: a FIFO as a sweep's path file is read once, not once per run", "[reliability][config][paths][cli]") {
  test::TempDir dir("path-fifo");
  const std::string fifo = dir.file("samples.fifo");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  test::write_text(dir.file("s.yaml"), "iterations: 1\nsim: {dt: 0.005}\noutput: {trace_stride: 100}\n"
                                       "controller: {type: computed_torque}\ntask:\n  path: file\n  file: samples.fifo\n"
                                       "sweep:\n  controller.gain: [1, 2, 3]\n");
  // One writer, once: a second open for reading would block for ever (the test would hang).
  const std::string cmd = "(printf 't,x,y\\n0,0.1,1.2\\n4,-0.05,1.29\\n8,-0.05,1.11\\n' > " + fifo + " &) ; \"" +
                          fdcmac::test::cli_path() + "\" run " + dir.file("s.yaml") + " --out " + dir.file("out") + " --quiet";
  const auto r = test::run_shell(cmd, dir);
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(std::filesystem::exists(dir.file("out/s/sweep.csv")));
}

TEST_CASE("reliability: path inputs are bounded: points, schedule entries, angle magnitudes", "[reliability][config][paths]") {
  std::string points = "[";
  for (int i = 0; i <= 10000; ++i) points += fmt::format("{}[{}, 1.2],", i ? " " : "", 0.1 * std::sin(i));
  points.back() = ']';
  CHECK_THAT(error_of("task:\n  path: waypoints\n  points: " + points + "\n"),
             Contains("paths.yaml:3:11: task.points: expected at most 10000 points, got 10001"));
  // The spline profile's 1000 points (a dense solve) are blamed on task.points, not task.times.
  std::string spline = "[";
  for (int i = 0; i <= 1000; ++i) spline += fmt::format("{}[{}, 1.2],", i ? " " : "", 0.1 * std::sin(i));
  spline.back() = ']';
  const std::string many = error_of("task:\n  path: waypoints\n  profile: spline\n  points: " + spline + "\n");
  CHECK_THAT(many, Contains("paths.yaml:4:11: task.points: ") && Contains("at most 1000 points for the spline profile (its solve is dense), got 1001"));
  std::string schedule = "iterations: 2\ntask:\n  path_schedule:\n";
  for (int i = 0; i < 1001; ++i) schedule += fmt::format("    - {{from_iteration: {}, path: square}}\n", i + 2);
  CHECK_THAT(error_of(schedule), Contains("paths.yaml:4:5: task.path_schedule: expected at most 1000 entries, got 1001"));
  // Only the entries a run reaches are built (and tabulated): memory grows with the laps run.
  const ExperimentConfig three = parse_text("iterations: 3\ntask:\n  path_schedule:\n    - {from_iteration: 2, path: square}\n"
                                            "    - {from_iteration: 3, path: square}\n    - {from_iteration: 4, path: square}\n");
  CHECK(three.path_schedule.size() == 3);
  CHECK(make_paths(three).schedule.size() == 3);  // the path and the entries of laps 2 and 3
  CHECK_THAT(error_of("task:\n  path: circle\n  start_angle: 1e300\n"), Contains("task.start_angle"));
  CHECK_THAT(error_of("task:\n  path: circle\n  start_angle: 1e300\n"), Contains("1000000"));
  CHECK_NOTHROW(parse_text("task:\n  path: circle\n  start_angle: -1e6\n"));
  CHECK_THAT(error_of("task:\n  path: joint_sinusoids\n  joints: [{terms: [{amplitude: 0.1, frequency: 0.25, phase: 1e300}]}, "
                      "{terms: []}]\n"),
             Contains("phase"));
}

TEST_CASE("reliability: the path check samples every waypoint segment, however short", "[reliability][config][paths]") {
  // A rest-to-rest segment of 1 mm in 1 ms peaks at 1.875 m/s and 5.77e3 m/s² (the quintic
  // 10τ³ − 15τ⁴ + 6τ⁵: peak rate 15/8, peak curvature 10/√3 of d/Δ and d/Δ²), beyond max_speed
  // 1 m/s and max_accel 10 m/s². It lies between two of the lap's 4000 samples (3 ms apart,
  // t = 6.000 and 6.003 s, where it is at rest), so only a sample inside it sees it.
  const std::string text = "task:\n  path: waypoints\n  profile: stop\n  period: 12\n"
                           "  points: [[0.1, 1.2], [0.0, 1.25], [0.001, 1.25], [-0.05, 1.15]]\n  times: [0, 6, 6.001, 9]\n";
  const std::string e = error_of(text);
  CHECK_THAT(e, Contains("task.path: the waypoints path is not trackable at t = 6.000"));
  CHECK_THAT(e, Contains("> max_"));
  // The same points with the short segment slowed to 10 ms (0.19 m/s, 58 m/s²): only the
  // acceleration limit is crossed, and raising it accepts the path.
  CHECK_NOTHROW(parse_text("task:\n  path: waypoints\n  profile: stop\n  period: 12\n  max_accel: 100\n"
                           "  points: [[0.1, 1.2], [0.0, 1.25], [0.001, 1.25], [-0.05, 1.15]]\n  times: [0, 6, 6.01, 9]\n"));
  // Its acceleration peaks at 10/√3 · 1 mm / (10 ms)² = 57.735 m/s² at s = 1/2 − √3/6
  // (t = 6.0021132 s), between the segment's 16 samples (at most 57.129 m/s², s = 3/16): a limit
  // of 57.5 m/s² is crossed only at the peak itself, which the check samples; 57.8 accepts.
  const std::string peak = error_of("task:\n  path: waypoints\n  profile: stop\n  period: 12\n  max_accel: 57.5\n"
                                    "  points: [[0.1, 1.2], [0.0, 1.25], [0.001, 1.25], [-0.05, 1.15]]\n  times: [0, 6, 6.01, 9]\n");
  CHECK_THAT(peak, Contains("at t = 6.00211324") && Contains("acceleration 57.735026") && Contains("> max_accel = 57.5 m/s^2"));
  CHECK_NOTHROW(parse_text("task:\n  path: waypoints\n  profile: stop\n  period: 12\n  max_accel: 57.8\n"
                           "  points: [[0.1, 1.2], [0.0, 1.25], [0.001, 1.25], [-0.05, 1.15]]\n  times: [0, 6, 6.01, 9]\n"));
}

TEST_CASE("reliability: a path's lap too long for sim.dt is blamed on task.period at its line:column", "[reliability][config][paths]") {
  const std::string e = error_of("task:\n  path: circle\n  period: 1e300\n");
  CHECK_THAT(e, Contains("paths.yaml:3:11: task.period: "));
  CHECK_THAT(e, Contains("plant steps per lap, more than the limit"));
  // With sim.dt given too, the step is blamed, as for the square.
  CHECK_THAT(error_of("sim: {dt: 0.001}\ntask:\n  path: circle\n  period: 1e300\n"), Contains("sim.dt"));
}

TEST_CASE("reliability: a path schedule's memory has a fixed bound: tables within 2^20 steps, path files within one file's limits",
          "[reliability][config][paths]") {
  // A lap reference beyond its table budget is evaluated per step instead: the same values bit
  // for bit (simulate() gives a schedule's entries LapReference::kMaxTabulatedRunSteps in all).
  const ExperimentConfig c = parse_text("task: {path: circle}\n");
  const std::unique_ptr<Path> circle = make_path(c.path, c.task, c.plant());
  LapReference table = lap_reference(*circle, 0.01, 1200), evaluated = lap_reference(*circle, 0.01, 1200, 1199);
  CHECK(table.tabulated());
  CHECK_FALSE(evaluated.tabulated());
  for (std::int64_t k : {0, 1, 599, 1199}) {
    CHECK(evaluated.joint(k).q == table.joint(k).q);
    CHECK(evaluated.joint(k).dq == table.joint(k).dq);
    CHECK(evaluated.joint(k).ddq == table.joint(k).ddq);
    CHECK(evaluated.tool(k) == table.tool(k));
  }
  CHECK(LapReference::kMaxTabulatedRunSteps == 8 * LapReference::kMaxTabulatedSteps);  // 101 MB of tables per run
  // The path files of a schedule hold at most one file's rows (100 000) in all: two files of
  // 50 001 rows are refused at the second entry's file.
  test::TempDir dir("schedule-files");
  std::string rows = "t,x,y\n";
  const int n = 50001;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    rows += fmt::format("{:.17g},{:.17g},{:.17g}\n", 12.0 * i / n, 0.1 * std::cos(a), 1.2 + 0.1 * std::sin(a));
  }
  test::write_text(dir.file("half.csv"), rows);
  const std::string config = dir.file("s.yaml");
  test::write_text(config, "iterations: 3\ntask:\n  path_schedule:\n    - {from_iteration: 2, path: file, file: half.csv}\n"
                           "    - {from_iteration: 3, path: file, file: half.csv}\n");
  CHECK_THAT(test::config_error_of([&] { parse_experiment(YamlDocument::from_file(config), "s"); }),
             Contains(config + ":5:45: task.path_schedule[1].file: expected the path files of task.path_schedule to hold at most "
                      "16777216 bytes and 100000 rows in all (one file's limits), got ") &&
                 Contains(" bytes and 100002 rows up to this entry"));
}
