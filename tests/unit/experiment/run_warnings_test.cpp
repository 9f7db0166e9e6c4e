// The warnings a run's laps give beside its status (experiment/run_warnings): by hand on
// iterations tables and sweep.csv texts, and through `fdcmac run` on the published Kinova Gen3
// (6 joints, 0.8727 rad/s on every joint) driven faster than its maker allows.
#include "fdcmac/experiment/run_warnings.hpp"

#include <catch2/catch.hpp>

#include "test_util.hpp"
#include "test_paths.hpp"

using Catch::Matchers::Contains;

TEST_CASE("run warnings: the clamp warning counts the laps that clamped", "[run_warnings]") {
  fdcmac::Table it;
  it.columns = {"iteration", "clamped_inputs"};
  it.values = {1, 0, 2, 7, 3, 0, 4, 2};
  CHECK(fdcmac::cmac_clamp_warning("r", it) ==
        std::optional<std::string>("warning: r: lap 2 clamped 7 CMAC inputs to their domain (2 of 4 laps clamped; "
                                   "controller.cmac_m.domain and controller.cmac_f.domain set them)"));
  it.values = {1, 0, 2, 0};
  CHECK_FALSE(fdcmac::cmac_clamp_warning("r", it));
  it.columns = {"iteration", "other"};
  CHECK_FALSE(fdcmac::cmac_clamp_warning("r", it));
}

TEST_CASE("run warnings: the velocity warning names the first lap over a limit, its time and worst ratio", "[run_warnings]") {
  fdcmac::Table it;
  it.columns = {"iteration", "max_velocity_limit_ratio", "velocity_over_limit_time_s", "clamped_inputs"};
  it.values = {1, 0.5, 0, 0, 2, 1.25, 0.125, 3, 3, 1.5, 0.25, 0};
  CHECK(fdcmac::velocity_limit_warning("r", it) ==
        std::optional<std::string>("warning: r: in lap 2 a joint moved faster than the description's velocity limit for "
                                   "0.125 s, at most 1.25 times it (2 of 3 laps did; max_velocity_limit_ratio, "
                                   "velocity_over_limit_time_s)"));
  const std::vector<std::string> both = fdcmac::run_warnings("r", it);
  REQUIRE(both.size() == 2);
  CHECK_THAT(both[0], Contains("warning: r: lap 2 clamped 3 CMAC inputs"));
  CHECK_THAT(both[1], Contains("warning: r: in lap 2 a joint moved faster"));
  // A ratio up to 1 is within the limit; the two-link arm has no such columns.
  it.values = {1, 1.0, 0, 0};
  CHECK(fdcmac::run_warnings("r", it).empty());
  it.columns = {"iteration", "clamped_inputs"};
  it.values = {1, 0};
  CHECK(fdcmac::run_warnings("r", it).empty());
}

TEST_CASE("run warnings: a sweep counts the last laps of its runs that did not diverge, naming the first", "[run_warnings]") {
  const std::string csv =
      "k,status,iteration,clamped_inputs,max_velocity_limit_ratio,velocity_over_limit_time_s,run_dir\n"
      "1,ok,1,0,0.9,0,k=1\n"
      "2,diverged,1,9,inf,0.5,k=2\n"
      "3,failed,1,4,1.5,0.25,k=3\n"
      "4,ok,1,2,2.0,0.125,k=4\n"
      "5,missing,,,,,k=5\n";
  const std::vector<std::string> w = fdcmac::sweep_warnings("s", csv);
  REQUIRE(w.size() == 2);
  CHECK(w[0] == "warning: s: 2 of 3 runs clamped CMAC inputs to their domain in their last lap (first: k=3, 4 inputs; "
                "controller.cmac_m.domain and controller.cmac_f.domain set them)");
  CHECK(w[1] == "warning: s: 2 of 3 runs moved a joint faster than the description's velocity limit in their last lap "
                "(first: k=3, for 0.25 s, at most 1.5 times it)");
  // Nothing to say: no such column, or none above zero.
  CHECK(fdcmac::sweep_warnings("s", "k,status,iteration,run_dir\n1,ok,1,k=1\n").empty());
  CHECK(fdcmac::sweep_warnings("s", "k,status,clamped_inputs,run_dir\n1,ok,0,k=1\n").empty());
}

TEST_CASE("run warnings: a run and a sweep faster than the description's velocity limits say so on stderr", "[run_warnings][cli]") {
  fdcmac::test::TempDir tmp("run_warnings");
  // A lap of 1.2 s: 0.6 rad of joint 1 in 0.2 s of motion (dwell 0.2 s at each end) is far above
  // 0.8727 rad/s; at task.section_time 1 (a 12 s lap) no joint comes near it.
  const std::string base = "name: fast\niterations: 1\narm: {description: " + fdcmac::test::source_path() +
                           "/configs/robots/kinova_gen3_6dof.urdf}\n"
                           "joint_task: {from: [0.0, 0.3, 1.8, 0.0, 0.8, 0.0], to: [0.6, 0.7, 1.2, 0.5, 1.2, 0.6], dwell: 0.2}\n"
                           "plant: {gravity: 9.81}\ncontroller: {type: computed_torque, gain: 20, model: real}\n"
                           "output: {trace_iterations: [1], trace_stride: 1000}\n";
  fdcmac::test::write_text(tmp.file("one.yaml"), base + "task: {section_time: 0.1}\n");
  const auto one = fdcmac::test::run_cli("run \"" + tmp.file("one.yaml") + "\" -o \"" + tmp.file("out") + "\"", tmp);
  CAPTURE(one.output);
  CHECK(one.status == 0);
  CHECK_THAT(one.output, Contains("fast: ok, 1 laps") &&
                             Contains("warning: fast: in lap 1 a joint moved faster than the description's velocity limit for "));
  fdcmac::test::write_text(tmp.file("sweep.yaml"), base + "sweep: {task.section_time: [0.1, 1.0]}\n");
  const auto sweep = fdcmac::test::run_cli("run \"" + tmp.file("sweep.yaml") + "\" -o \"" + tmp.file("out") + "\"", tmp);
  CAPTURE(sweep.output);
  CHECK(sweep.status == 0);
  CHECK_THAT(sweep.output, Contains("warning: fast: 1 of 2 runs moved a joint faster than the description's velocity limit "
                                    "in their last lap (first: section_time=0.1, for "));
  // The slow lap alone: nothing to say; -q: nothing at all.
  fdcmac::test::write_text(tmp.file("slow.yaml"), base + "task: {section_time: 1.0}\n");
  const auto slow = fdcmac::test::run_cli("run \"" + tmp.file("slow.yaml") + "\" -o \"" + tmp.file("out2") + "\"", tmp);
  CHECK(slow.status == 0);
  CHECK_THAT(slow.output, !Contains("warning:"));
  const auto quiet = fdcmac::test::run_cli("run \"" + tmp.file("sweep.yaml") + "\" -q -o \"" + tmp.file("out3") + "\"", tmp);
  CHECK(quiet.status == 0);
  CHECK(quiet.output.empty());
}
