// The `plant:` config section: defaults off (and then absent from the resolved config), every key
// read and written back, bad values rejected with file:line:column and the key; plant.gravity as
// a number or, on a described arm, a base-frame vector.
#include <cmath>
#include <utility>

#include <catch2/catch.hpp>

#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/io/csv.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "test_util.hpp"
#include "test_paths.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;

namespace {

ExperimentConfig parse_plant_yaml(const std::string& text) {
  return parse_experiment(YamlDocument::from_string(text, "plant.yaml"), "p");
}

std::string plant_error_of(const std::string& text) {
  return test::config_error_of([&] { parse_plant_yaml(text); });
}

}  // namespace

TEST_CASE("plant config: every option is off by default and the resolved config has no plant section", "[plant][config]") {
  const ExperimentConfig c = parse_plant_yaml("iterations: 2\n");
  CHECK_FALSE(c.plant_config.any());
  CHECK(c.closed_form().arm.gravity == 0.0);
  CHECK(to_yaml(c).find("plant:") == std::string::npos);
}

TEST_CASE("plant config: all keys are read, copied to both arms, and parse back from the resolved config", "[plant][config]") {
  const std::string text =
      "plant:\n"
      "  gravity: 9.81\n"
      "  friction: {viscous: [0.1, 0.2], coulomb: 0.05, smoothing: 0.01}\n"
      "  disturbance: {type: sinusoid, amplitude: [0.3, 0.1], frequency: 0.25, phase: [0, 1.5]}\n"
      "  sensor_noise: {q_std: 1e-4, dq_std: [1e-3, 2e-3], seed: 9}\n"
      "  torque_limit: [3, 1.5]\n"
      "  payload_schedule: {mass: 2, pick_at: 0.5, drop_at: 0.0, from_iteration: 4}\n";
  const ExperimentConfig a = parse_plant_yaml(text);
  const PlantOptions o = fdcmac::plant_options_as<Vec2>(a.plant_config.options);
  CHECK(a.closed_form().arm.gravity == 9.81);
  CHECK(a.closed_form().model.gravity == 9.81);
  CHECK(a.plant().gravity == 9.81);
  CHECK(o.friction.viscous == Vec2(0.1, 0.2));
  CHECK(o.friction.coulomb == Vec2(0.05, 0.05));
  CHECK(o.disturbance.type == DisturbanceParams::Type::sinusoid);
  CHECK(o.disturbance.phase == Vec2(0.0, 1.5));
  CHECK(o.sensor_noise.q_std == Vec2(1e-4, 1e-4));
  CHECK(o.sensor_noise.seed == 9);
  CHECK(o.torque_limit == Vec2(3.0, 1.5));
  CHECK(o.payload_schedule.from_iteration == 4);
  const std::string yaml = to_yaml(a);
  const ExperimentConfig b = parse_experiment(YamlDocument::from_string(yaml, "resolved.yaml"), "p");
  CHECK(to_yaml(b) == yaml);
  CHECK(b.plant_config.options.payload_schedule.drop_at == 0.0);

  const ExperimentConfig r = parse_plant_yaml("plant: {disturbance: {type: random, std: 0.2, bandwidth: 3, components: 8, seed: 4}}\n");
  const std::string ry = to_yaml(r);
  CHECK_THAT(ry, Contains("type: random") && Contains("std: [0.2, 0.2]") && Contains("components: 8"));
  CHECK(to_yaml(parse_experiment(YamlDocument::from_string(ry, "r.yaml"), "p")) == ry);
}

TEST_CASE("plant config: bad values name the file, line, column and key", "[plant][config]") {
  struct Case {
    const char* yaml;
    const char* message;
  };
  const Case cases[] = {
      {"plant: {gravity: -9.81}\n", "plant.yaml:1:18: plant.gravity: expected a number in [0, 100], got '-9.81'"},
      {"plant:\n  friction: {viscous: [0.1]}\n", "plant.yaml:2:23: plant.friction.viscous: expected a number >= 0 (both joints) or a list of 2 such numbers, got a list of 1"},
      {"plant:\n  friction: {coulomb: -1}\n", "plant.friction.coulomb: expected a number >= 0 (both joints) or a list of 2 such numbers, got '-1'"},
      {"plant:\n  friction: {viscos: 1}\n", "plant.friction.viscos: unknown key; did you mean 'viscous'?"},
      {"plant: {disturbance: {type: noise}}\n", "plant.disturbance.type: expected one of none, constant, sinusoid, random, got 'noise'"},
      {"plant: {disturbance: {type: random, bandwidth: 0}}\n", "plant.disturbance.bandwidth: expected a number > 0"},
      {"plant: {disturbance: {components: 0}}\n", "plant.disturbance.components: expected a whole number in [1, 4096]"},
      {"plant: {sensor_noise: {q_std: [1e-3, -1e-3]}}\n", "plant.sensor_noise.q_std[1]: expected a number >= 0"},
      {"plant: {torque_limit: 0}\n", "plant.torque_limit: expected a number > 0"},
      {"plant: {payload_schedule: {mass: 1, pick_at: 1.0}}\n", "plant.payload_schedule.pick_at: expected a number in [0, 1)"},
      {"plant: {payload_schedule: {mass: 1, pick_at: 0.5, drop_at: 0.5}}\n",
       "plant.payload_schedule.drop_at: expected a lap fraction different from pick_at = 0.5"},
      {"plant: {payload_schedule: {from_iteration: 0}}\n", "plant.payload_schedule.from_iteration: expected a whole number in [1, 100000]"},
      {"plant: {gravty: 9.81}\n", "plant.gravty: unknown key; did you mean 'gravity'?"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.yaml);
    CHECK_THAT(plant_error_of(c.yaml), Contains(c.message));
  }
}

// --- plant.gravity on an arm from a description (issue 28 item 4) ---

namespace {

// A two-link arm whose joints turn about the base's x, links along +y, so it moves in the y–z
// plane: a vertical arm when gravity pulls along −y. Masses and lengths differ per link so a
// swapped index shows. Point masses at the link ends (as two_link.urdf).
constexpr double kM1 = 0.6, kM2 = 0.9, kL1 = 1.0, kL2 = 0.7;
const char* const kArmAboutX = R"(<?xml version="1.0"?>
<robot name="about_x">
  <link name="base"/>
  <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><origin xyz="0 0 0"/><axis xyz="1 0 0"/></joint>
  <link name="l1"><inertial><origin xyz="0 1 0"/><mass value="0.6"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0 1 0"/><axis xyz="1 0 0"/></joint>
  <link name="l2"><inertial><origin xyz="0 0.7 0"/><mass value="0.9"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
  <joint name="tool_joint" type="fixed"><parent link="l2"/><child link="tool"/><origin xyz="0 0.7 0"/></joint>
  <link name="tool"/>
</robot>
)";

ExperimentConfig parse_in(const std::string& dir, const std::string& text) {
  return parse_experiment(YamlDocument::from_string(text, dir + "/g.yaml"), "g");
}

}  // namespace

TEST_CASE("plant.gravity as a vector: a planar arm about x under gravity along -y has the closed-form torque",
          "[plant][config]") {
  const fdcmac::test::TempDir tmp("gravity-about-x");
  fdcmac::test::write_text(tmp.file("about_x.urdf"), kArmAboutX);
  const ExperimentConfig c = parse_in(tmp.path().string(),
                                      "arm: {description: about_x.urdf}\n"
                                      "joint_task: {from: [0.3, -0.8], to: [1.2, -1.6]}\n"
                                      "plant: {gravity: [0, -9.81, 0]}\n");
  REQUIRE(c.plant_config.gravity_in_base() == Eigen::Vector3d(0.0, -9.81, 0.0));
  const auto arm = UrdfArm::from_file(c.described_arm().description.arm, c.plant_config.gravity_in_base());
  // In the plane (u, w) = (y, z) the joint angles turn u toward w, so the masses sit at
  // u1 = L1 cos q1, u2 = u1 + L2 cos(q1 + q2), and U = g (m1 u1 + m2 u2): by hand,
  //   G1 = −g [(m1 + m2) L1 sin q1 + m2 L2 sin(q1 + q2)],  G2 = −g m2 L2 sin(q1 + q2).
  const double g = 9.81;
  for (const auto& [q1, q2] : {std::pair{0.0, 0.0}, std::pair{0.4, -1.1}, std::pair{-2.0, 2.5}, std::pair{1.5707963267948966, 0.3}}) {
    CAPTURE(q1, q2);
    VecX q(2);
    q << q1, q2;
    const VecX G = arm->gravity(q);
    const double s1 = std::sin(q1), s12 = std::sin(q1 + q2);
    // KDL's RNE against the closed form: rounding of a few 1e-15 N·m on ~15 N·m terms.
    CHECK_THAT(G(0), Catch::Matchers::WithinAbs(-g * ((kM1 + kM2) * kL1 * s1 + kM2 * kL2 * s12), 1e-12));
    CHECK_THAT(G(1), Catch::Matchers::WithinAbs(-g * kM2 * kL2 * s12, 1e-12));
  }
  // The resolved config says the vector and reads back to it.
  const std::string yaml = to_yaml(c);
  CHECK_THAT(yaml, Contains("plant:\n  gravity: [0, -9.81, 0]\n"));
}

TEST_CASE("plant.gravity: a number on a described arm is the vector (0, 0, -g), bit for bit", "[plant][config][sim]") {
  const std::string common = "arm: {description: ../robots/ur5.urdf}\n"
                             "joint_task: {from: [0, -1.2, 1.0, -1.4, -1.5, 0], to: [0.4, -0.9, 1.3, -1.6, -1.2, 0.3], dwell: 0.2}\n"
                             "task: {section_time: 0.25}\n"
                             "iterations: 1\ncontroller: {type: computed_torque, gain: 5}\n";
  const std::string examples = fdcmac::test::source_path() + "/configs/examples";
  const ExperimentConfig number = parse_in(examples, common + "plant: {gravity: 9.81}\n");
  const ExperimentConfig vector = parse_in(examples, common + "plant: {gravity: [0, 0, -9.81]}\n");
  const ExperimentConfig none = parse_in(examples, common);
  CHECK(to_yaml(number) == to_yaml(vector));
  CHECK_THAT(to_yaml(number), Contains("plant:\n  gravity: [0, 0, -9.81]\n"));
  // Gravity is written even when it is 0: the resolved config says what the arm felt.
  CHECK_THAT(to_yaml(none), Contains("plant:\n  gravity: [0, 0, 0]\n"));
  const ExperimentResult a = run_experiment(number), b = run_experiment(vector), off = run_experiment(none);
  REQUIRE(a.simulation.iterations.rows() == 1);
  CHECK(to_csv(a.simulation.iterations) == to_csv(b.simulation.iterations));
  CHECK(to_csv(a.simulation.trace) == to_csv(b.simulation.trace));
  // And gravity did act: the torques differ from the run without it.
  CHECK(to_csv(a.simulation.iterations) != to_csv(off.simulation.iterations));
}

TEST_CASE("plant.gravity: a vector is refused on the two-link closed form and beyond norm 100", "[plant][config]") {
  CHECK_THAT(plant_error_of("plant:\n  gravity: [0, -9.81, 0]\n"),
             Contains("plant.yaml:2:12: plant.gravity: expected a number g in [0, 100] on the two-link arm") &&
                 Contains("needs arm.description"));
  const fdcmac::test::TempDir tmp("gravity-refused");
  fdcmac::test::write_text(tmp.file("about_x.urdf"), kArmAboutX);
  const std::string arm = "arm: {description: about_x.urdf}\njoint_task: {from: [0, 0], to: [1, 1]}\n";
  const auto error_in = [&](const std::string& plant) {
    return fdcmac::test::config_error_of([&] { parse_in(tmp.path().string(), arm + plant); });
  };
  CHECK_THAT(error_in("plant: {gravity: [0, -99, -20]}\n"),
             Contains("g.yaml:3:18: plant.gravity: expected a vector of norm at most 100 m/s^2, got norm 101"));
  CHECK_THAT(error_in("plant: {gravity: [0, -9.81]}\n"), Contains("g.yaml:3:18: plant.gravity: expected a list of 3 numbers"));
  CHECK_THAT(error_in("plant: {gravity: -9.81}\n"), Contains("plant.gravity: expected a number in [0, 100], got '-9.81'"));
}
