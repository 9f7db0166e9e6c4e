// The thesis's computed-torque runs (configs/thesis/ct_real_k0.5.yaml, ct_real_k5.yaml) through
// the n-joint pipeline — plant and model from configs/robots/two_link.urdf (KDL), the square as
// a joint reference, ComputedTorqueT<ArmDynamics> — agree with the stored two-link closed-form results
// (results/thesis) to 1e-9 relative on every per-lap metric both tables have. The first 10 of
// the 50 laps (a deterministic subset, ~1 s per config instead of ~5 s).
#include <algorithm>
#include <cmath>
#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "fdcmac/control/computed_torque.hpp"
#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/io/csv.hpp"
#include "fdcmac/io/file_reader.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/sim/simulator.hpp"
#include "fdcmac/task/square_task.hpp"
#include "test_paths.hpp"

using fdcmac::VecX;

TEST_CASE("Thesis computed-torque runs from two_link.urdf agree with results/thesis to 1e-9", "[thesis_from_urdf][slow]") {
  const std::string root = fdcmac::test::source_path();
  const std::string urdf = root + "/configs/robots/two_link.urdf";
  constexpr int kLaps = 10;
  for (const auto& [name, gain] : {std::pair<const char*, double>{"ct_real_k0.5", 0.5}, {"ct_real_k5", 5.0}}) {
    CAPTURE(name);
    const fdcmac::ExperimentConfig cfg = fdcmac::load_experiment(root + "/configs/thesis/" + name + ".yaml");
    REQUIRE(cfg.plant_config.gravity == 0.0);  // horizontal: no gravity direction to agree on
    const std::string stored_config = fdcmac::read_file(root + "/results/thesis/" + name + "/config.yaml");
    REQUIRE(stored_config.find(fmt::format("gain: {}", gain)) != std::string::npos);
    const fdcmac::SquareTask square(cfg.task, cfg.plant());
    fdcmac::PlantT<fdcmac::ArmDynamics> plant(fdcmac::UrdfArm::from_file(urdf, Eigen::Vector3d::Zero()));
    fdcmac::ComputedTorqueT<fdcmac::ArmDynamics> ct(fdcmac::UrdfArm::from_file(urdf, Eigen::Vector3d::Zero()),
                               fdcmac::ComputedTorqueParamsT<fdcmac::ArmDynamics>{VecX::Constant(2, gain), VecX::Constant(2, gain), true});
    fdcmac::SimulationOptions o;
    o.dt = cfg.sim.dt;
    o.control_every = cfg.control_every();
    o.iterations = kLaps;
    o.recorder.trace_iterations = {};
    const fdcmac::SimulationResult run = simulate(plant, square, ct, o);
    REQUIRE_FALSE(run.status.diverged);
    REQUIRE(run.iterations.rows() == static_cast<std::size_t>(kLaps));

    const auto stored = fdcmac::parse_csv(fdcmac::read_file(root + "/results/thesis/" + name + "/iterations.csv"));
    REQUIRE(stored.size() > static_cast<std::size_t>(kLaps));
    const std::vector<std::string>& header = stored[0];
    int compared = 0;
    double worst = 0.0;  // largest relative difference, shown with -s
    for (std::size_t c = 0; c < header.size(); ++c) {
      const auto it = std::find(run.iterations.columns.begin(), run.iterations.columns.end(), header[c]);
      if (it == run.iterations.columns.end()) continue;
      const std::size_t rc = static_cast<std::size_t>(it - run.iterations.columns.begin());
      for (int lap = 0; lap < kLaps; ++lap) {
        double expected = 0.0;
        REQUIRE(fdcmac::parse_number(stored[static_cast<std::size_t>(lap) + 1][c], expected));
        const double actual = run.iterations.at(static_cast<std::size_t>(lap), rc);
        CAPTURE(header[c], lap + 1, expected, actual);
        CHECK(std::abs(actual - expected) <= 1e-9 * std::abs(expected));
        if (expected != 0.0) worst = std::max(worst, std::abs(actual - expected) / std::abs(expected));
        ++compared;
      }
    }
    // every per-lap metric of the two-link table (15 columns: the errors, torques and the three
    // ‖τ‖ norms the stored results gained in issue 24's regeneration)
    CHECK(compared == 15 * kLaps);
    CAPTURE(worst);
    CHECK(worst <= 1e-9);
  }
}
