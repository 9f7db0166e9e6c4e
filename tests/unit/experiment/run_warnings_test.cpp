// The warnings a run's laps give beside its status (experiment/run_warnings): by hand on
// iterations tables and sweep.csv texts, and through `fdcmac run`: the three-link arm with a CMAC
// domain too narrow for its lap, and the published Kinova Gen3
// (6 joints, 0.8727 rad/s on every joint) driven faster than its maker allows.
#include "fdcmac/experiment/run_warnings.hpp"

#include <catch2/catch.hpp>

#include "test_util.hpp"
#include "test_paths.hpp"

using Catch::Matchers::Contains;

namespace {

// Writes `text` to NAME.yaml in `tmp` and runs it with `flags`, into tmp/out-NAME.
fdcmac::test::CommandResult run_text(const fdcmac::test::TempDir& tmp, const std::string& name, const std::string& text,
                                     const std::string& flags = "") {
  fdcmac::test::write_text(tmp.file(name + ".yaml"), text);
  return fdcmac::test::run_cli("run \"" + tmp.file(name + ".yaml") + "\" " + flags + " -o \"" + tmp.file("out-" + name) + "\"", tmp);
}

}  // namespace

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

TEST_CASE("run warnings: a run and a sweep whose laps clamp CMAC inputs say so on stderr with the run, lap and count",
          "[run_warnings][cmac_domain_defaults][cli]") {
  fdcmac::test::TempDir tmp("cmac_clamp");
  // The three-link arm's swing of q1 from 0.3 to 1.2 rad, with q1's domain [0, 0.5]: every step
  // past 0.5 rad clamps C_M's q1 (C_F's domains are wider than any angle).
  const std::string base = "name: clamped\niterations: 1\n"
                           "arm: {description: " + fdcmac::test::source_path() + "/configs/robots/three_link_planar.urdf}\n"
                           "joint_task: {from: [0.3, -0.8, 0.5], to: [1.2, -1.6, 1.1], dwell: 0.5}\n"
                           "task: {section_time: 0.25}\noutput: {trace_iterations: [1], trace_stride: 1000}\n"
                           "controller:\n  type: forward_cmac\n  cmac_f: {inputs: [q1, q2, q3], domain: {q1: [-100, 100], q2: [-100, 100], q3: [-100, 100]}}\n";
  const auto small = run_text(tmp, "small", base + "  cmac_m: {inputs: [q1, q2, q3], domain: {q1: [0, 0.5]}}\n");
  CAPTURE(small.output);
  CHECK(small.status == 0);
  CHECK_THAT(small.output, Contains("warning: clamped: lap 1 clamped ") && Contains("CMAC inputs to their domain (1 of 1 laps"));
  // Domains no angle reaches: no warning.
  const auto fits = run_text(tmp, "fits", base + "  cmac_m: {inputs: [q1, q2, q3], domain: {q1: [-100, 100], q2: [-100, 100], q3: [-100, 100]}}\n");
  CAPTURE(fits.output);
  CHECK(fits.status == 0);
  CHECK_THAT(fits.output, !Contains("warning:"));
  // A sweep over both: one of its two runs, named.
  const auto sweep = run_text(tmp, "sweep", base + "  cmac_m: {inputs: [q1, q2, q3]}\nsweep:\n  controller.cmac_m.domain.q1: [[-100, 100], [0, 0.5]]\n");
  CAPTURE(sweep.output);
  CHECK(sweep.status == 0);
  CHECK_THAT(sweep.output, Contains("warning: clamped: 1 of 2 runs clamped CMAC inputs to their domain in their last lap (first: "));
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
  const auto one = run_text(tmp, "one", base + "task: {section_time: 0.1}\n");
  CAPTURE(one.output);
  CHECK(one.status == 0);
  CHECK_THAT(one.output, Contains("fast: ok, 1 laps") &&
                             Contains("warning: fast: in lap 1 a joint moved faster than the description's velocity limit for "));
  const std::string sweep_text = base + "sweep: {task.section_time: [0.1, 1.0]}\n";
  const auto sweep = run_text(tmp, "sweep", sweep_text);
  CAPTURE(sweep.output);
  CHECK(sweep.status == 0);
  CHECK_THAT(sweep.output, Contains("warning: fast: 1 of 2 runs moved a joint faster than the description's velocity limit "
                                    "in their last lap (first: section_time=0.1, for "));
  // Run as two shards (one run each), then merged, as on a cluster: merge says the same.
  for (const char* shard : {"1/2", "2/2"}) CHECK(run_text(tmp, "sharded", sweep_text, std::string("-q --shard ") + shard).status == 0);
  const auto merged = fdcmac::test::run_cli("merge \"" + tmp.file("out-sharded/fast") + "\"", tmp);
  CAPTURE(merged.output);
  CHECK(merged.status == 0);
  CHECK_THAT(merged.output, Contains("warning: fast: 1 of 2 runs moved a joint faster than the description's velocity limit "
                                     "in their last lap (first: section_time=0.1, for "));
  // The slow lap alone: nothing to say; -q: nothing at all.
  const auto slow = run_text(tmp, "slow", base + "task: {section_time: 1.0}\n");
  CHECK(slow.status == 0);
  CHECK_THAT(slow.output, !Contains("warning:"));
  const auto quiet = run_text(tmp, "quiet", sweep_text, "-q");
  CHECK(quiet.status == 0);
  CHECK(quiet.output.empty());
}
