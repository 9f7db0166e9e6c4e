// `fdcmac-bench chain-run` (bench_chain_run.hpp). Method: the whole experiment (run_experiment: the
// description loaded, the simulation, the recorder; no file output), ns per control step, median
// of `repeats`; plant: one RK4 step (PlantT<ArmDynamics>::step_in_place) of the config's plant from the
// reference states, timed alone; controller: the config's law on one lap of reference states
// with a small tracking error (as in a converged run), its own model, timed alone.
#include "bench_chain_run.hpp"

#include <cstdio>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "bench_run.hpp"
#include "bench_timing.hpp"
#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/model/plant.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/task/joint_task.hpp"

namespace fdcmac::bench {
namespace {

struct Split {
  double plant_ns = 0.0, controller_ns = 0.0;
};

// The plant, reference and controller as run_experiment<ArmDynamics> builds them (joint_task only).
Split split_ns(const ExperimentConfig& config, int repeats) {
  const DescriptionConfig& d = config.described_arm().description;
  const Eigen::Vector3d g = config.plant_config.gravity_in_base();
  const std::unique_ptr<UrdfArm> arm = d.load_arm(g);
  const std::unique_ptr<UrdfArm> nominal = d.load_model(g);
  const PlantT<ArmDynamics> plant(arm->with_payload(config.payload));
  const JointTask task = d.task(12.0 * config.task.section_time);
  const int n = plant.joints();
  const double tc = config.sim.control_period;
  const int steps = static_cast<int>(task.lap_time() / tc + 0.5);
  std::vector<ControlInputT<ArmDynamics>> inputs;
  for (int k = 0; k < steps; ++k) {
    const JointReferenceT<VecX> r = task.at(k * tc);
    inputs.push_back(ControlInputT<ArmDynamics>{k * tc, r.q + VecX::Constant(n, 1e-3), r.dq - VecX::Constant(n, 1e-3), r});
  }
  std::vector<double> plant_samples, controller_samples;
  for (int rep = 0; rep < repeats; ++rep) {
    const VecX tau = VecX::Constant(n, 0.01);
    auto t0 = Clock::now();
    for (const ControlInputT<ArmDynamics>& in : inputs) {
      VecX x(2 * n);
      x << in.ref.q, in.ref.dq;
      plant.step_in_place(x, config.sim.dt, tau);
      keep(x);
    }
    auto t1 = Clock::now();
    plant_samples.push_back(elapsed_ns(t0, t1) / steps * config.control_every());
    const std::unique_ptr<ControllerT<ArmDynamics>> law = config.controller.make(ControllerSettingT<ArmDynamics>{&plant.arm(), nominal.get(), tc});
    VecX sum = VecX::Zero(n);
    t0 = Clock::now();
    for (const ControlInputT<ArmDynamics>& in : inputs) sum += law->compute(in);
    t1 = Clock::now();
    keep(sum);
    controller_samples.push_back(elapsed_ns(t0, t1) / steps);
  }
  return Split{median(plant_samples), median(controller_samples)};
}

}  // namespace

void add_chain_run_bench(CLI::App& app, ChainRunBenchOptions& options) {
  CLI::App* cmd = app.add_subcommand("chain-run", "n-joint experiments: ns per control step, split into plant and controller");
  cmd->add_option("configs", options.configs,
                  "Experiment configs with arm.description and joint_task (default: configs/examples/ur5_computed_torque.yaml, "
                  "ur5_forward_cmac.yaml, ur5_slotine_li.yaml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("-r,--repeats", options.repeats, "Repetitions; the median is printed")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--laps", options.laps, "Run this many laps instead of the config's iterations")->check(CLI::Range(1, 100000));
  cmd->add_flag("--whole-only", options.whole_only, "Only the whole run (for callgrind: no plant and controller split)");
  cmd->add_flag("--machine", options.machine, "One line per figure: case=<chain_run|chain_plant|chain_controller> config=<name> ns=<median>");
}

int run_chain_run_bench(const ChainRunBenchOptions& options) {
  std::vector<std::string> paths = options.configs;
  if (paths.empty()) {
    paths = {"configs/examples/ur5_computed_torque.yaml", "configs/examples/ur5_forward_cmac.yaml", "configs/examples/ur5_slotine_li.yaml"};
  }
  if (!options.machine) {
    fmt::print("{:<22} {:>10} {:>14} {:>12} {:>14} {:>10}\n", "config", "steps", "ns/ctrl step", "plant ns", "controller ns", "rest ns");
  }
  for (const std::string& path : paths) {
    std::optional<ExperimentConfig> loaded = load_bench_config(path);
    if (!loaded) return 2;
    ExperimentConfig& config = *loaded;
    if (!config.described() || config.described_arm().cartesian.given) {
      fmt::print(stderr, "fdcmac-bench: error: {}: chain-run needs a config (arm.description) with a joint_task\n", path);
      return 2;
    }
    if (options.laps > 0) config.iterations = options.laps;
    const RunWall run = median_run_wall(config, options.repeats);
    const std::int64_t steps = run.control_steps;
    const double w = run.seconds * 1e9 / static_cast<double>(steps);
    const Split split = options.whole_only ? Split{} : split_ns(config, options.repeats);
    if (options.machine) {
      fmt::print("case=chain_run config={} steps={} ns={:.1f}\n", config.name, steps, w);
      if (!options.whole_only) {
        fmt::print("case=chain_plant config={} ns={:.1f}\ncase=chain_controller config={} ns={:.1f}\n", config.name, split.plant_ns, config.name,
                   split.controller_ns);
      }
    } else if (options.whole_only) {
      fmt::print("{:<22} {:>10} {:>14.1f} {:>12} {:>14} {:>10}\n", config.name, steps, w, "-", "-", "-");
    } else {
      fmt::print("{:<22} {:>10} {:>14.1f} {:>12.1f} {:>14.1f} {:>10.1f}\n", config.name, steps, w, split.plant_ns, split.controller_ns,
                 w - split.plant_ns - split.controller_ns);
    }
  }
  if (!options.machine) {
    fmt::print("chain-run: the whole experiment (description, simulation, recorder; no file output), median of {}; plant: the\n"
               "RK4 steps of one control period; controller: one compute() on the reference; rest: simulator loop, reference,\n"
               "recorder (the tool position twice a step). Instructions per step: see the head of app/bench/bench_chain_run.hpp.\n",
               options.repeats);
  }
  return 0;
}

}  // namespace fdcmac::bench
