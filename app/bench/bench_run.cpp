#include "bench_run.hpp"

#include <cstdio>

#include <fmt/format.h>

#include "bench_arms.hpp"
#include "bench_timing.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/model/rk4.hpp"
#include "fdcmac/model/two_link_dynamics.hpp"
#include "fdcmac/sim/simulator.hpp"
#include "fdcmac/task/square_task.hpp"

namespace fdcmac::bench {
namespace {

// Median ns per control step of the controller alone, on the reference path with a small
// tracking error (as in a converged run), over one lap of control steps.
double controller_ns(const ExperimentConfig& config, int repeats) {
  const std::unique_ptr<Path> task = make_path(config.path, config.task, config.plant());
  const int steps = static_cast<int>(task->lap_time() / config.sim.control_period + 0.5);
  std::vector<ControlInput> inputs(static_cast<std::size_t>(steps));
  for (int k = 0; k < steps; ++k) {
    ControlInput& in = inputs[static_cast<std::size_t>(k)];
    in.t = k * config.sim.control_period;
    in.ref = task->joint(in.t);
    in.q = in.ref.q + Vec2(1e-3, -2e-3);
    in.dq = in.ref.dq + Vec2(-1e-3, 1e-3);
  }
  std::vector<double> samples;
  for (int r = 0; r < repeats; ++r) {
    auto controller = config.controller.make(config.controller_setting());
    Vec2 sum = Vec2::Zero();
    const auto t0 = Clock::now();
    for (const ControlInput& in : inputs) sum += controller->compute(in);
    const auto t1 = Clock::now();
    keep(sum);
    samples.push_back(elapsed_ns(t0, t1) / steps);
  }
  return median(samples);
}

// Median ns of one RK4 plant step (four evaluations of the forward dynamics).
double plant_ns(const ExperimentConfig& config, int repeats) {
  const Arm plant(config.plant());
  const std::unique_ptr<Path> task = make_path(config.path, config.task, config.plant());
  const Vec2 tau(0.05, 0.02);
  auto f = [&](const Vec4& s) { return plant.state_derivative(s, tau); };
  std::vector<double> samples;
  const int steps = 200000;
  for (int r = 0; r < repeats; ++r) {
    Vec4 x;
    x << task->joint(0.0).q, Vec2::Zero();
    const auto t0 = Clock::now();
    for (int k = 0; k < steps; ++k) x = rk4_step(x, config.sim.dt, f);
    const auto t1 = Clock::now();
    keep(x);
    samples.push_back(elapsed_ns(t0, t1) / steps);
  }
  return median(samples);
}

// Median ns per control step of the same experiment through the n-joint pipeline: the closed-form
// two-link dynamics as an ArmDynamics (TwoLinkDynamics) with the config's n-joint law on the
// thesis square (its joint reference on the chain), recorded without a trace. The like-for-like figure of
// the two instantiations of one pipeline (docs/architecture.md).
double n2_closed_form_ns(const ExperimentConfig& config, int repeats) {
  PlantT<ArmDynamics> plant(std::make_unique<TwoLinkDynamics>(config.plant()));
  const TwoLinkDynamics nominal(config.nominal_model());
  const SquareTask square(config.task, config.plant());
  SimulationOptions options = simulation_options(config);
  options.recorder.trace_iterations = {};
  std::vector<double> samples;
  for (int r = 0; r < repeats; ++r) {
    const std::unique_ptr<ControllerT<ArmDynamics>> controller =
        config.controller.make(ControllerSettingT<ArmDynamics>{&plant.arm(), &nominal, config.sim.control_period});
    const auto t0 = Clock::now();
    const SimulationResult result = simulate(plant, square, *controller, options);
    const auto t1 = Clock::now();
    samples.push_back(elapsed_ns(t0, t1) / static_cast<double>(result.control_steps));
  }
  return median(samples);
}

}  // namespace

std::optional<ExperimentConfig> load_bench_config(const std::string& path) {
  try {
    return load_experiment(path);
  } catch (const ConfigError& e) {
    fmt::print(stderr, "fdcmac-bench: error: {}\n", e.what());
    return std::nullopt;
  }
}

RunWall median_run_wall(const ExperimentConfig& config, int repeats) {
  std::vector<double> walls;
  RunWall out;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    const ExperimentResult result = run_experiment(config);
    const auto t1 = Clock::now();
    out.control_steps = result.simulation.control_steps;
    walls.push_back(elapsed_ns(t0, t1) * 1e-9);
  }
  out.seconds = median(walls);
  return out;
}

void add_run_bench(CLI::App& app, RunBenchOptions& options) {
  CLI::App* cmd = app.add_subcommand("run", "Whole experiments: wall time and ns per control step, with a breakdown");
  cmd->add_option("configs", options.configs, "Experiment configs (default: configs/thesis/method3.yaml, ct_real_k0.5.yaml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("-r,--repeats", options.repeats, "Repetitions; the median is printed")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_flag("--machine", options.machine, "One line per figure: case=<run|plant|controller> config=<name> ns=<median>");
  cmd->add_flag("--arms", options.arms,
                "Also the n-joint arms (n = 2 closed form and URDF, 3, 6): ns per control step of simulate with computed torque and method 3");
  cmd->add_option("--robots", options.robots, "Directory of the shipped robot descriptions (with --arms)")
      ->check(CLI::ExistingDirectory)->capture_default_str();
}

int run_run_bench(const RunBenchOptions& options) {
  std::vector<std::string> paths = options.configs;
  if (paths.empty() && !options.arms) paths = {"configs/thesis/method3.yaml", "configs/thesis/ct_real_k0.5.yaml"};
  if (!options.machine && !paths.empty()) {
    fmt::print("{:<16} {:>12} {:>14} {:>12} {:>14} {:>16} {:>12}\n", "config", "run wall s", "ns/ctrl step", "plant ns", "controller ns",
               "rest ns (rec.)", "n2 ns/step");
  }
  for (const auto& path : paths) {
    std::optional<ExperimentConfig> loaded = load_bench_config(path);
    if (!loaded) return 2;
    ExperimentConfig& config = *loaded;
    if (config.described()) {  // the split below is the closed form's (chain-run times a described arm)
      fmt::print(stderr,
                 "fdcmac-bench: error: {}: run needs a config of the closed-form two-link arm (no arm.description); "
                 "`fdcmac-bench chain-run` times an arm from a description\n",
                 path);
      return 2;
    }
    const RunWall run = median_run_wall(config, options.repeats);
    const double wall = run.seconds;
    const double per_step = wall * 1e9 / static_cast<double>(run.control_steps);
    const double plant = plant_ns(config, options.repeats) * config.control_every();
    const double ctrl = controller_ns(config, options.repeats);
    const double n2 = n2_closed_form_ns(config, options.repeats);
    if (options.machine) {
      fmt::print("case=run config={} ns={:.1f}\ncase=plant config={} ns={:.1f}\ncase=controller config={} ns={:.1f}\n"
                 "case=n2_closed_form config={} ns={:.1f}\n",
                 config.name, per_step, config.name, plant, config.name, ctrl, config.name, n2);
    } else {
      fmt::print("{:<16} {:>12.3f} {:>14.1f} {:>12.1f} {:>14.1f} {:>16.1f} {:>12.1f}\n", config.name, wall, per_step, plant, ctrl,
                 per_step - plant - ctrl, n2);
    }
  }
  if (!options.machine && !paths.empty()) {
    fmt::print("run: the whole experiment (reference table, simulation, recording; no file output), median of {}.\n"
               "plant: the RK4 steps of one control period; controller: one compute() on the path; rest: the\n"
               "simulator loop and the recorder (end-effector kinematics, lap statistics, trace rows). n2: the same\n"
               "experiment through the n-joint pipeline (the closed form as an ArmDynamics, no trace), ns per control step.\n",
               options.repeats);
  }
  if (options.arms) return run_arms_bench(options.robots, options.repeats, options.machine);
  return 0;
}

}  // namespace fdcmac::bench
