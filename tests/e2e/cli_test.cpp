// End-to-end tests of the fdcmac program: real processes, real files.
#include <cstdlib>
#include <filesystem>

#include <catch2/catch.hpp>
#include <sys/wait.h>

#include "robot_files.hpp"
#include "test_util.hpp"
#include "test_paths.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

std::string header_of(const std::string& csv_path) {
  const std::string text = test::read_text(csv_path);
  return text.substr(0, text.find('\n'));
}

std::size_t line_count(const std::string& path) {
  const std::string text = test::read_text(path);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace

TEST_CASE("cli: a 2-lap run writes the four files with the documented columns", "[cli]") {
  test::TempDir dir("cli");
  const std::string config = dir.file("e2e.yaml");
  test::write_text(config, "name: e2e\niterations: 2\ncontroller: {type: computed_torque, gain: 5, model: real}\n"
                           "output: {trace_stride: 100}\n");
  const auto r = test::run_cli("run \"" + config + "\" --out \"" + dir.file("out") + "\"", dir);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, Contains("e2e: ok, 2 laps"));
  const fs::path run = dir.path() / "out" / "e2e";
  for (const char* f : {"config.yaml", "iterations.csv", "trace.csv", "summary.json"}) {
    CAPTURE(f);
    CHECK(fs::is_regular_file(run / f));
  }
  CHECK(header_of((run / "iterations.csv").string()) ==
        "iteration,samples,rms_q_err_1_rad,rms_q_err_2_rad,rms_dq_err_1_rad_s,rms_dq_err_2_rad_s,"
        "rms_tau_1_Nm,rms_tau_2_Nm,max_tau_1_Nm,max_tau_2_Nm,rms_tau_norm_first_second_Nm,max_tau_norm_Nm,"
        "rms_tau_norm_all_laps_Nm,rms_pos_err_m,max_pos_err_m");
  CHECK(line_count((run / "iterations.csv").string()) == 3);
  CHECK(header_of((run / "trace.csv").string()) ==
        "iteration,t_s,q_1_rad,q_2_rad,dq_1_rad_s,dq_2_rad_s,q_des_1_rad,q_des_2_rad,dq_des_1_rad_s,"
        "dq_des_2_rad_s,ddq_des_1_rad_s2,ddq_des_2_rad_s2,tau_1_Nm,tau_2_Nm,x_m,y_m,x_des_m,y_des_m,pos_err_m");
  CHECK(line_count((run / "trace.csv").string()) == 1 + 2 * 120);  // laps 1 and 2 (= last), every 100th step
  const std::string summary = test::read_text((run / "summary.json").string());
  CHECK_THAT(summary, Contains("\"status\": \"ok\""));
  CHECK_THAT(summary, Contains("\"config_hash\": \""));
  CHECK_THAT(summary, Contains("\"wall_time_s\": "));
  CHECK_THAT(summary, Contains("\"max_pos_err_m\": "));
  // No temporary files are left behind.
  for (const auto& entry : fs::directory_iterator(run)) CHECK(entry.path().filename().string()[0] != '.');

  // The resolved config is re-runnable as is and gives the same results.
  const auto again = test::run_cli("run \"" + (run / "config.yaml").string() + "\" --out \"" + dir.file("again") + "\"", dir);
  INFO(again.output);
  REQUIRE(again.status == 0);
  for (const char* f : {"config.yaml", "iterations.csv", "trace.csv"}) {
    CAPTURE(f);
    CHECK(test::read_text((run / f).string()) == test::read_text((dir.path() / "again" / "e2e" / f).string()));
  }
}

TEST_CASE("cli: --set overrides a key from the shell", "[cli]") {
  test::TempDir dir("cli-set");
  const std::string config = dir.file("s.yaml");
  test::write_text(config, "iterations: 1\n");
  const auto r = test::run_cli("run \"" + config + "\" --out \"" + dir.file("out") + "\" --set controller.gain=3 --set name=renamed", dir);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const std::string resolved = test::read_text(dir.file("out/renamed/config.yaml"));
  CHECK_THAT(resolved, Contains("gain: 3\n"));
}

TEST_CASE("cli: bad input exits 2 with the location and writes nothing", "[cli]") {
  test::TempDir dir("cli-bad");
  struct Case {
    const char* what;
    const char* yaml;  // nullptr: the file does not exist
    const char* extra;
    const char* message;
  };
  const Case cases[] = {
      {"typo'd key", "iterations: 2\ncontroller: {gian: 5}\n", "", "bad.yaml:2:14: controller.gian: unknown key; did you mean 'gain'?"},
      {"duplicate key", "iterations: 2\niterations: 3\n", "", "bad.yaml:2:1: iterations: duplicate key"},
      {"bad --set", "iterations: 2\n", "--set sim.dt=0", "--set sim.dt=0: sim.dt: expected a number in (0, 1]"},
      {"malformed", "iterations: [2\n", "", "malformed YAML"},
      {"missing file", nullptr, "", "bad.yaml"},
      {"unknown option", "iterations: 2\n", "--frobnicate", "frobnicate"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.what);
    const std::string config = dir.file("bad.yaml");
    fs::remove(config);
    if (c.yaml != nullptr) test::write_text(config, c.yaml);
    const std::string out = dir.file("out");
    const auto r = test::run_cli("run \"" + config + "\" --out \"" + out + "\" " + c.extra, dir);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Contains(c.message));
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("cli: a plant option of the wrong length on a described arm exits 2 naming its joint count, nothing written", "[cli]") {
  test::TempDir dir("cli-joints");
  const std::string config = dir.file("bad.yaml");
  test::write_text(config, "arm: {description: \"" + test::robot("three_link_planar.urdf") +
                               "\"}\njoint_task: {from: [0, 0, 0], to: [1, 1, 1]}\nplant:\n  friction: {viscous: [0.1, 0.2]}\n");
  const std::string out = dir.file("out");
  const auto r = test::run_cli("run \"" + config + "\" --out \"" + out + "\"", dir);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Contains("bad.yaml:4:23: plant.friction.viscous: expected a number >= 0 (each of the arm's 3 joints) or a "
                                "list of 3 such numbers"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("cli: --help and --version", "[cli]") {
  test::TempDir dir("cli-help");
  const auto help = test::run_cli("run --help", dir);
  CHECK(help.status == 0);
  CHECK_THAT(help.output, Contains("--set"));
  const auto version = test::run_cli("--version", dir);
  CHECK(version.status == 0);
  CHECK_THAT(version.output, Contains("fdcmac "));
  const auto none = test::run_cli("", dir);
  CHECK(none.status == 2);
}

TEST_CASE("cli: output to a full standard output exits 1 with a message on stderr", "[cli]") {
  test::TempDir dir("cli-full");
  const std::string config = dir.file("full.yaml");
  test::write_text(config, "name: full\niterations: 1\ncontroller: {type: computed_torque, model: nominal}\n"
                           "output: {trace_stride: 500}\n");
  // stdout to /dev/full (every write fails with ENOSPC), stderr to a file.
  auto to_full = [&](const std::string& args) {
    const std::string log = dir.file("stderr.txt");
    const std::string cmd = std::string("\"") + fdcmac::test::cli_path() + "\" " + args + " >/dev/full 2>\"" + log + "\"";
    const int raw = std::system(cmd.c_str());
    test::CommandResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;  // -1: killed by a signal (abort)
    r.output = test::read_text(log);
    return r;
  };
  const std::string message = "fdcmac: error: cannot write to standard output: No space left on device";
  auto r = to_full("run \"" + config + "\" --out \"" + dir.file("out") + "\"");
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Contains(message));
  CHECK(fs::exists(dir.path() / "out" / "full" / "summary.json"));  // the run itself is written
  // A report longer than stdio's buffer (fmt::print used to throw and abort here).
  const std::string results = fdcmac::test::source_path() + "/results/thesis";
  r = to_full("compare -v \"" + results + "\" \"" + results + "\"");
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Contains(message));
  r = to_full("--help");
  CHECK(r.status == 1);
  CHECK_THAT(r.output, Contains(message));
}

TEST_CASE("reliability: errors and progress survive a full or closed stderr, exit status kept", "[reliability][cli]") {
  test::TempDir dir("stderr");
  test::write_text(dir.file("bad.yaml"), "iterations: -1\n");
  test::write_text(dir.file("ok.yaml"), "name: ok\niterations: 1\ntask: {section_time: 0.25}\nsim: {dt: 0.005}\n"
                                        "controller: {type: computed_torque}\n");
  struct Case {
    std::string args;
    int status;
  };
  const std::vector<Case> cases = {
      {"run " + dir.file("bad.yaml") + " --out " + dir.file("o1"), 2},
      {"run " + dir.file("ok.yaml") + " --out " + dir.file("o2") + " --progress", 0},
      {"run " + dir.file("ok.yaml") + " --out /dev/null/x --progress", 1},
      {"summarize " + dir.path().string(), 2},
      {"merge " + dir.path().string(), 2},
      {"compare " + dir.file("bad.yaml") + " " + dir.file("ok.yaml"), 1},
      {"run --no-such-option", 2},
  };
  for (const Case& c : cases) {
    for (const char* redirect : {" 2>/dev/full", " 2>&-"}) {
      const std::string cmd = std::string("\"") + fdcmac::test::cli_path() + "\" " + c.args + " >/dev/null" + redirect;
      INFO(cmd);
      const int raw = std::system(cmd.c_str());
      REQUIRE(WIFEXITED(raw));  // not killed by SIGABRT (std::terminate)
      CHECK(WEXITSTATUS(raw) == c.status);
    }
  }
  // With stderr closed, no file opened later receives the messages (descriptor 2 stays taken).
  const std::string cmd = std::string("\"") + fdcmac::test::cli_path() + "\" run " + dir.file("ok.yaml") + " --out " + dir.file("o3") +
                          " --progress >/dev/null 2>&-";
  REQUIRE(std::system(cmd.c_str()) == 0);
  for (const auto& [name, text] : test::tree(dir.path() / "o3", false)) {
    INFO(name);
    CHECK(text.find("runs/s") == std::string::npos);
  }
}

TEST_CASE("reliability: --resume over a complete sweep keeps its provenance.json", "[reliability][cli]") {
  test::TempDir dir("resume-provenance");
  test::write_text(dir.file("s.yaml"), "iterations: 1\ntask: {section_time: 0.25}\nsim: {dt: 0.005}\n"
                                       "controller: {type: computed_torque}\nsweep:\n  controller.gain: [1, 5]\n");
  const std::string run = "run " + dir.file("s.yaml") + " --out " + dir.file("out") + " --quiet";
  REQUIRE(test::run_cli(run, dir).status == 0);
  const auto before = test::tree(dir.path() / "out", false);
  REQUIRE(before.count("s/provenance.json") == 1);
  const auto resumed = test::run_cli(run + " --resume", dir);
  CHECK(resumed.status == 0);
  CHECK(test::tree(dir.path() / "out", false) == before);  // provenance.json and every run as they were
}

TEST_CASE("reliability: a sweep run name longer than 255 characters is refused at validation", "[reliability][cli]") {
  test::TempDir dir("long-run-name");
  const std::string name(250, 'n');
  test::write_text(dir.file("s.yaml"), "name: " + name + "\niterations: 1\ncontroller: {type: computed_torque}\n"
                                       "sweep:\n  controller.gain: [1, 5]\n");
  const auto r = test::run_cli("run " + dir.file("s.yaml") + " --out " + dir.file("out"), dir);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Contains("characters: the sweep name, '_' and the run id) is longer than the 255"));
  CHECK_FALSE(fs::exists(dir.file("out")));
}
