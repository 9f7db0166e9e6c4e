// The Cartesian reference of an arm from a description is tabulated once per run (issue 28):
// the config keeps the table its load-time check built (ExperimentConfig::cartesian_reference),
// and the run follows that one, with the same numbers as a table built at run time.
#include <string>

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
