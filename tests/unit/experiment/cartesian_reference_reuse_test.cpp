// The Cartesian reference of an arm from a description is tabulated once per run (issue 28):
// the config keeps the table its load-time check built (DescribedArmSetup::cartesian_reference),
// and the run follows that one, with the same numbers as a table built at run time; a config read
// again with the same arm and path takes the table kept in the process.
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include <catch2/catch.hpp>

#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/experiment/cartesian_reference.hpp"
#include "fdcmac/task/cartesian_joint_reference.hpp"
#include "test_paths.hpp"

TEST_CASE("the Cartesian reference is tabulated when the config is read, and the run uses that table", "[cartesian_reference_reuse][sim]") {
  const std::string text = "iterations: 2\narm: {description: ../robots/three_link_planar.urdf}\n"
                           "task: {path: square, center: [0.55, 0.45], section_time: 0.25}\n"
                           "controller: {type: computed_torque, gain: 20}\noutput: {trace_iterations: [2], trace_stride: 50}\n";
  const fdcmac::ExperimentConfig c =
      fdcmac::parse_experiment(fdcmac::YamlDocument::from_string(text, fdcmac::test::source_path() + "/configs/examples/inline.yaml"), "inline");
  REQUIRE(c.described_arm().cartesian_reference);
  CHECK(dynamic_cast<const fdcmac::CartesianJointReference&>(*c.described_arm().cartesian_reference->reference).samples() == 3000);  // the 3 s lap at sim.dt
  // A copy of the config shares the table (a sweep's runs each hold their own config).
  const fdcmac::ExperimentConfig copy = c;
  CHECK(copy.described_arm().cartesian_reference == c.described_arm().cartesian_reference);
  // Without the kept table the run tabulates its own: the same results, bit for bit.
  fdcmac::ExperimentConfig fresh = c;
  fresh.described_arm().cartesian_reference.reset();
  const fdcmac::ExperimentResult kept = fdcmac::run_experiment(c), built = fdcmac::run_experiment(fresh);
  CHECK(kept.simulation.iterations.columns == built.simulation.iterations.columns);
  CHECK(kept.simulation.iterations.values == built.simulation.iterations.values);
  CHECK(kept.simulation.trace.values == built.simulation.trace.values);
}

namespace {

const std::string kCacheArm = "iterations: 2\narm: {description: ../robots/three_link_planar.urdf}\n"
                              "controller: {type: computed_torque, gain: 20}\n";

fdcmac::ExperimentConfig cache_config(const std::string& task, const std::string& extra = "") {
  return fdcmac::parse_experiment(
      fdcmac::YamlDocument::from_string(kCacheArm + task + extra, fdcmac::test::source_path() + "/configs/examples/inline.yaml"), "inline");
}

// Every sample of two tables, and the times between them, compared with ==.
void check_same_table(const fdcmac::JointReferenceSource& a, const fdcmac::JointReferenceSource& b, double dt) {
  const auto& ta = dynamic_cast<const fdcmac::CartesianJointReference&>(a);
  const auto& tb = dynamic_cast<const fdcmac::CartesianJointReference&>(b);
  REQUIRE(ta.samples() == tb.samples());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < ta.samples(); ++k) {
    for (const double t : {static_cast<double>(k) * dt, (static_cast<double>(k) + 0.37) * dt}) {
      const fdcmac::JointReferenceT<fdcmac::VecX> ra = a.at(t), rb = b.at(t);
      differ += !(ra.q == rb.q && ra.dq == rb.dq && ra.ddq == rb.ddq);
    }
  }
  CHECK(differ == 0);
}

}  // namespace

TEST_CASE("a config read again takes the kept Cartesian table: the same numbers as a fresh tabulation", "[cartesian_reference_reuse]") {
  const std::string square = "task: {path: square, center: [0.55, 0.45], section_time: 0.25}\n";
  const fdcmac::ExperimentConfig first = cache_config(square);
  // Another controller, another seed, more laps: none of them is an input of the table.
  const fdcmac::ExperimentConfig again = cache_config(square, "seed: 7\n");
  CHECK(again.described_arm().cartesian_reference == first.described_arm().cartesian_reference);
  // The kept table against one built from scratch (not through the cache), sample for sample.
  const std::shared_ptr<const fdcmac::TabulatedCartesianReference> fresh = fdcmac::tabulate_cartesian_reference(again);
  REQUIRE(fresh != again.described_arm().cartesian_reference);
  check_same_table(*again.described_arm().cartesian_reference->reference, *fresh->reference, again.sim.dt);

  // Each input of the tabulation gives another table: the centre, sim.dt, the placement, the
  // chain (the same bytes, another tip) and a schedule entry.
  const fdcmac::ExperimentConfig moved = cache_config("task: {path: square, center: [0.55, 0.46], section_time: 0.25}\n");
  const fdcmac::ExperimentConfig finer = cache_config(square, "sim: {dt: 0.0005, control_period: 0.001}\n");
  const fdcmac::ExperimentConfig elbow = cache_config("task: {path: square, center: [0.55, 0.45], section_time: 0.25, "
                                                      "placement: {elbow: positive}}\n");
  for (const fdcmac::ExperimentConfig* other : {&moved, &finer, &elbow}) {
    CHECK(other->described_arm().cartesian_reference != first.described_arm().cartesian_reference);
    CHECK(fdcmac::tabulation_key(*other) != fdcmac::tabulation_key(first));
  }
  const auto& a = *first.described_arm().cartesian_reference->reference;
  CHECK(moved.described_arm().cartesian_reference->reference->at(0.0).q != a.at(0.0).q);
  CHECK(dynamic_cast<const fdcmac::CartesianJointReference&>(*finer.described_arm().cartesian_reference->reference).samples() == 6000);
  CHECK(elbow.described_arm().cartesian_reference->reference->at(0.0).q(1) * a.at(0.0).q(1) < 0.0);  // the other elbow
  fdcmac::ExperimentConfig scheduled = first;
  scheduled.path_schedule.push_back({2, first.path});
  CHECK(fdcmac::tabulation_key(scheduled) != fdcmac::tabulation_key(first));
  scheduled.path_schedule.back().from_iteration = 3;  // beyond the 2 laps: not in the table, still checked
  CHECK(fdcmac::tabulation_key(scheduled) != fdcmac::tabulation_key(first));
  fdcmac::ExperimentConfig tip = first;
  tip.described_arm().description.arm_chain.lump_past_tip = true;
  CHECK(fdcmac::tabulation_key(tip) != fdcmac::tabulation_key(first));

  // A config that fails its check is not kept: read again, it fails again, with its message.
  const std::string far = "task: {path: square}\n";  // beyond the arm's 1.2 m reach
  for (int i = 0; i < 2; ++i) CHECK_THROWS_WITH(cache_config(far), Catch::Contains("the square path is not trackable"));
}

TEST_CASE("the kept Cartesian tables are bounded, and threads reading configs share them", "[cartesian_reference_reuse]") {
  // Short tables (a 1.2 s lap at 10 ms: 120 samples), so the test costs little under ASan.
  auto centred = [](int i) {
    return cache_config(fmt::format("task: {{path: square, center: [0.55, {}], section_time: 0.1}}\n", 0.40 + 0.01 * i),
                        "sim: {dt: 0.01, control_period: 0.01}\n");
  };
  const fdcmac::ExperimentConfig oldest = centred(0);
  for (int i = 1; i <= static_cast<int>(fdcmac::kCachedReferences); ++i) centred(i);
  // kCachedReferences newer tables: the oldest one was dropped and is built again.
  CHECK(centred(0).described_arm().cartesian_reference != oldest.described_arm().cartesian_reference);
  const fdcmac::ExperimentConfig newest = centred(static_cast<int>(fdcmac::kCachedReferences));
  CHECK(centred(static_cast<int>(fdcmac::kCachedReferences)).described_arm().cartesian_reference == newest.described_arm().cartesian_reference);

  // Four threads read the same three configs: every table equals a fresh tabulation.
  std::vector<std::vector<fdcmac::ExperimentConfig>> read(4);
  std::vector<std::thread> threads;
  for (auto& r : read) {
    threads.emplace_back([&r, &centred] {
      for (int i = 20; i < 23; ++i) r.push_back(centred(i));
    });
  }
  for (std::thread& t : threads) t.join();
  for (int i = 0; i < 3; ++i) {
    const std::shared_ptr<const fdcmac::TabulatedCartesianReference> fresh = fdcmac::tabulate_cartesian_reference(read[0][i]);
    for (const auto& r : read) check_same_table(*r[i].described_arm().cartesian_reference->reference, *fresh->reference, r[i].sim.dt);
  }
}
