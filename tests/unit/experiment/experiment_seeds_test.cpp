// Seeds in a config (issue 14): the top-level `seed` and `replicate`, the per-source seeds derived
// from them or pinned, the resolved config, replicates in a sweep, and the model perturbation's keys.
#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/experiment/sweep.hpp"
#include "fdcmac/io/seed_stream.hpp"

#include <catch2/catch.hpp>

#include "test_util.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;

namespace {

ExperimentConfig parse_seeded(const std::string& text) {
  return parse_experiment(YamlDocument::from_string(text, "s.yaml"), "s");
}

const char* kNoisy = "plant:\n  disturbance: {type: random, std: 0.01}\n  sensor_noise: {q_std: 1e-4}\n";

}  // namespace

TEST_CASE("seeds: each source's seed is the stream of (seed, replicate, its key path)", "[seeds]") {
  const ExperimentConfig c = parse_seeded(std::string("seed: 42\nreplicate: 3\n") + kNoisy);
  CHECK(c.seed == 42u);
  CHECK(c.replicate == 3);
  CHECK(c.plant_config.options.disturbance.seed == seed_stream(42, 3, "plant.disturbance"));
  CHECK(c.plant_config.options.sensor_noise.seed == seed_stream(42, 3, "plant.sensor_noise"));
  const ExperimentConfig d = parse_seeded(kNoisy);  // default seed 1, replicate 0
  CHECK(d.seed == 1u);
  CHECK(d.plant_config.options.disturbance.seed == seed_stream(1, 0, "plant.disturbance"));
}

TEST_CASE("seeds: a source's own seed key pins it for every replicate", "[seeds]") {
  const ExperimentConfig c = parse_seeded("replicate: 5\nplant:\n  disturbance: {type: random, std: 0.01, seed: 7}\n  sensor_noise: {q_std: 1e-4}\n");
  CHECK(c.plant_config.options.disturbance.seed == 7u);
  CHECK(c.plant_config.options.sensor_noise.seed == seed_stream(1, 5, "plant.sensor_noise"));
}

TEST_CASE("seeds: the resolved config writes seed and replicate only when a source draws from them", "[seeds]") {
  // No random element (the thesis): the resolved text is what it was before the keys existed.
  const std::string plain = to_yaml(parse_seeded("iterations: 3\n"));
  CHECK_THAT(plain, !Contains("seed") && !Contains("replicate"));
  // Every source pinned (results/beyond/a1_friction): nothing draws from `seed`.
  const std::string pinned = to_yaml(parse_seeded("plant:\n  disturbance: {type: random, std: 0.01, seed: 1}\n"));
  CHECK_THAT(pinned, !Contains("\nseed:") && !Contains("replicate"));
  // Derived: written, with the derived source seed, and the text parses back to itself.
  const ExperimentConfig c = parse_seeded(std::string("seed: 9\nreplicate: 2\n") + kNoisy);
  const std::string text = to_yaml(c);
  CHECK_THAT(text, Contains("\nseed: 9\nreplicate: 2\n"));
  const ExperimentConfig back = parse_seeded(text);
  CHECK(back.plant_config.options.disturbance.seed == c.plant_config.options.disturbance.seed);
  CHECK(to_yaml(back) == text);
  // Not the default: written even without a random source.
  CHECK_THAT(to_yaml(parse_seeded("seed: 3\n")), Contains("\nseed: 3\n"));
}

TEST_CASE("seeds: a sweep's seed count replicates every point, each with its own streams", "[seeds][sweep]") {
  const std::string text = std::string(kNoisy) + "sweep:\n  controller.gain: [0.5, 5]\n  seed: {count: 3}\n";
  const std::optional<Sweep> s = load_sweep_from_string(text, "s.yaml", "s");
  REQUIRE(s.has_value());
  REQUIRE(s->runs.size() == 6);
  CHECK(s->keys == std::vector<std::string>{"controller.gain", "replicate"});
  CHECK(s->runs[0].id == "gain=0.5,replicate=0");
  CHECK(s->runs[5].id == "gain=5,replicate=2");
  CHECK(s->runs[5].config.name == "s_gain-5_replicate-2");
  for (const auto& r : s->runs) {
    CAPTURE(r.id);
    const long long k = static_cast<long long>(r.index % 3);
    CHECK(r.config.replicate == k);
    // Common random numbers: the same replicate has the same disturbance at every gain.
    CHECK(r.config.plant_config.options.disturbance.seed == seed_stream(1, static_cast<std::uint64_t>(k), "plant.disturbance"));
  }
  const std::optional<Sweep> repeat = load_sweep_from_string(std::string(kNoisy) + "sweep:\n  repeat: 2\n", "s.yaml", "s");
  REQUIRE(repeat.has_value());
  CHECK(repeat->runs.size() == 2);
  CHECK(repeat->runs[1].id == "replicate=1");
}

TEST_CASE("seeds: a bad seed count or perturbation is refused at its place", "[seeds][perturbation]") {
  struct Case {
    const char* yaml;
    const char* message;
  };
  const Case cases[] = {
      {"sweep:\n  seed: {count: -1}\n", "s.yaml:2:17: sweep.seed.count: expected a whole number in [1, 1000000], got '-1'"},
      {"sweep:\n  seed: {count: 2.5}\n", "s.yaml:2:17: sweep.seed.count: expected a whole number in [1, 1000000], got '2.5'"},
      {"sweep:\n  seed: {count: 0}\n", "sweep.seed.count: expected a whole number in [1, 1000000], got '0'"},
      {"sweep:\n  seed: {count: 2, cuont: 1}\n", "sweep.seed.cuont: unknown key"},
      {"sweep:\n  repeat: x\n", "s.yaml:2:11: sweep.repeat: expected a whole number in [1, 1000000], got 'x'"},
      {"sweep:\n  repeat: 2\n  replicate: [0, 1]\n", "replicate is swept twice"},
      {"seed: -1\n", "s.yaml:1:7: seed: expected a whole number in [0, 4611686018427387904], got '-1'"},
      {"perturbation: {fraction: 1}\n", "s.yaml:1:26: perturbation.fraction: expected a number in [0, 1), got '1'"},
      {"perturbation: {fraction: -0.1}\n", "perturbation.fraction: expected a number in [0, 1), got '-0.1'"},
      {"perturbation: {fraction: 0.1, target: arm}\n", "perturbation.target: expected one of model, plant"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.yaml);
    const std::string message = test::config_error_of([&] {
      if (!load_sweep_from_string(c.yaml, "s.yaml", "s")) parse_seeded(c.yaml);  // not a sweep: a config
    });
    CHECK_THAT(message, Contains(c.message));
  }
}

TEST_CASE("perturbation: the controller's model or the real plant, p = 0 the same config as none", "[perturbation]") {
  const ExperimentConfig none = parse_seeded("iterations: 2\n");
  const ExperimentConfig zero = parse_seeded("iterations: 2\nperturbation: {fraction: 0}\n");
  CHECK(to_yaml(zero) == to_yaml(none));
  CHECK(zero.nominal_model().m1 == none.nominal_model().m1);
  CHECK(zero.plant().l2 == none.plant().l2);

  const ExperimentConfig model = parse_seeded("seed: 4\narm: {payload: 0.5}\nperturbation: {fraction: 0.1}\n");
  const auto f = perturbation_factors(model.perturbation);
  CHECK(model.perturbation.seed == seed_stream(4, 0, "perturbation"));
  CHECK(model.nominal_model().m1 == 0.6 * f[0]);
  CHECK(model.nominal_model().l2 == 1.0 * f[3]);
  CHECK(model.plant().m2 == 0.6 + 0.5);  // the real arm untouched
  CHECK(model.controller_setting().nominal.m2 == 0.6 * f[1]);

  const ExperimentConfig plant = parse_seeded("arm: {payload: 0.5}\nperturbation: {fraction: 0.1, target: plant, distribution: normal}\n");
  const auto g = perturbation_factors(plant.perturbation);
  CHECK(plant.plant().m2 == 0.6 * g[1] + 0.5);  // payload added to the perturbed m2
  CHECK(plant.plant().l1 == 1.0 * g[2]);
  CHECK(plant.nominal_model().m1 == 0.6);
  const std::string text = to_yaml(plant);
  CHECK_THAT(text, Contains("perturbation:\n  fraction: 0.1\n  target: plant\n  distribution: normal\n  seed: "));
  CHECK(to_yaml(parse_seeded(text)) == text);
}

TEST_CASE("seeds: a random path draws from its stream unless its seed is given, in the schedule too", "[seeds][paths]") {
  const ExperimentConfig c = parse_seeded("seed: 5\nreplicate: 2\ntask: {path: random}\n");
  CHECK(c.path.random.seed == seed_stream(5, 2, "task.path"));
  CHECK(parse_seeded("replicate: 2\ntask: {path: random, seed: 9}\n").path.random.seed == 9u);
  CHECK(path_schedule_source(1) == "task.path_schedule.1");
  const std::string schedule = "seed: 5\ntask:\n  path: random\n  period: 12\n  path_schedule:\n"
                               "    - {from_iteration: 2, path: random, period: 12}\n"
                               "    - {from_iteration: 3, path: random, period: 12, seed: 4}\n";
  const ExperimentConfig s = parse_seeded(schedule);
  REQUIRE(s.path_schedule.size() == 2);
  CHECK(s.path_schedule[0].path.random.seed == seed_stream(5, 0, "task.path_schedule.0"));
  CHECK(s.path_schedule[1].path.random.seed == 4u);
  // Derived seeds are written with `seed`, so the resolved config runs as it ran.
  const ExperimentConfig back = parse_seeded(to_yaml(s));
  CHECK(back.path_schedule[0].path.random.seed == s.path_schedule[0].path.random.seed);
  CHECK(back.path.random.seed == s.path.random.seed);
}
