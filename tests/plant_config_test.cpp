// The `plant:` config section: defaults off (and then absent from the resolved config), every key
// read and written back, bad values rejected with file:line:column and the key.
#include <catch2/catch.hpp>

#include "fdcmac/experiment/experiment_config.hpp"
#include "test_util.hpp"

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
  CHECK(c.arm.gravity == 0.0);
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
  const PlantOptions& o = a.plant_config.options;
  CHECK(a.arm.gravity == 9.81);
  CHECK(a.model.gravity == 9.81);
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
      {"plant:\n  friction: {viscous: [0.1]}\n", "plant.yaml:2:23: plant.friction.viscous: expected a number >= 0 (both joints) or a list of 2 such numbers, got a list"},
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
