// `fdcmac-bench run` (bench_run.hpp), one body for both arm model types. Method: the whole
// experiment (run_experiment: the reference, the simulation, the recorder; no file output), ns
// per control step, median of `repeats`; plant: one RK4 step (PlantT::step_in_place) of the run's
// plant from each reference state of a lap, timed alone; controller: the config's law on one lap
// of reference states with a small tracking error (as in a converged run), its own model, timed
// alone. The plant, the reference and the law are the run's own (experiment/experiment_arm.hpp).
#include "bench_run.hpp"

#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "bench_arms.hpp"
#include "bench_timing.hpp"
#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/experiment/experiment_arm.hpp"
#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/model/two_link_dynamics.hpp"
#include "fdcmac/sim/simulator.hpp"
#include "fdcmac/task/square_task.hpp"

namespace fdcmac::bench {
namespace {

// The joint reference at time t, and the lap time, of a run's reference (its first lap's).
JointReference reference_at(const ScheduledPath& s, double t) { return s.path->joint(t); }
JointReferenceT<VecX> reference_at(const ScheduledReference& s, double t) { return s.reference->at(t); }
double lap_time_of(const ScheduledPath& s) { return s.path->lap_time(); }
double lap_time_of(const ScheduledReference& s) { return s.reference->lap_time(); }

struct Split {
  double plant_ns = 0.0, controller_ns = 0.0;
};

template <class Model>
Split split_ns(const ExperimentConfig& config, int repeats) {
  using Vec = ArmVec<Model>;
  using State = ArmState<Model>;
  const ExperimentArm<Model> arm(config);
  const int n = arm.plant.joints();
  const double tc = config.sim.control_period;
  const auto& reference = arm.reference().front();
  const int steps = static_cast<int>(lap_time_of(reference) / tc + 0.5);
  Vec dq_error = zero_joints<Vec>(n), q_error = dq_error;
  for (int j = 0; j < n; ++j) {
    q_error(j) = j % 2 ? -2e-3 : 1e-3;
    dq_error(j) = j % 2 ? 1e-3 : -1e-3;
  }
  std::vector<ControlInputT<Model>> inputs;
  for (int k = 0; k < steps; ++k) {
    const auto r = reference_at(reference, k * tc);
    inputs.push_back(ControlInputT<Model>{k * tc, r.q + q_error, r.dq + dq_error, r});
  }
  std::vector<double> plant_samples, controller_samples;
  for (int rep = 0; rep < repeats; ++rep) {
    const Vec tau = Vec::Constant(n, 0.01);
    State x = zero_joints<State>(2 * n);
    auto t0 = Clock::now();
    for (const ControlInputT<Model>& in : inputs) {
      x << in.ref.q, in.ref.dq;
      arm.plant.step_in_place(x, config.sim.dt, tau);
      keep(x);
    }
    auto t1 = Clock::now();
    plant_samples.push_back(elapsed_ns(t0, t1) / steps * config.control_every());
    const std::unique_ptr<ControllerT<Model>> law = config.controller.make(arm.setting(config));
    Vec sum = zero_joints<Vec>(n);
    t0 = Clock::now();
    for (const ControlInputT<Model>& in : inputs) sum += law->compute(in);
    t1 = Clock::now();
    keep(sum);
    controller_samples.push_back(elapsed_ns(t0, t1) / steps);
  }
  return Split{median(plant_samples), median(controller_samples)};
}

// Median ns per control step of a two-link experiment through the n-joint pipeline: the
// closed-form two-link dynamics as an ArmDynamics (TwoLinkDynamics) with the config's n-joint law
// on the thesis square (its joint reference on the chain), recorded without a trace. The
// like-for-like figure of the two instantiations of one pipeline (docs/architecture.md).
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

// The config at `path`, or nothing after printing the error (the caller exits 2).
std::optional<ExperimentConfig> load_bench_config(const std::string& path) {
  try {
    return load_experiment(path);
  } catch (const ConfigError& e) {
    fmt::print(stderr, "fdcmac-bench: error: {}\n", e.what());
    return std::nullopt;
  }
}

// Median wall time, s, of `repeats` whole runs of `config` (run_experiment, no file output), and
// the control steps of a run.
struct RunWall {
  double seconds = 0.0;
  std::int64_t control_steps = 0;
};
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

}  // namespace

void add_run_bench(CLI::App& app, RunBenchOptions& options) {
  CLI::App* cmd = app.add_subcommand("run", "Whole experiments on either arm kind: ns per control step, split into plant and controller");
  cmd->add_option("configs", options.configs,
                  "Experiment configs (default: configs/thesis/method3.yaml, ct_real_k0.5.yaml, configs/examples/ur5_computed_torque.yaml, "
                  "ur5_forward_cmac.yaml, ur5_slotine_li.yaml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("-r,--repeats", options.repeats, "Repetitions; the median is printed")->check(CLI::Range(1, 1000))->capture_default_str();
  cmd->add_option("--laps", options.laps, "Run this many laps instead of the config's iterations")->check(CLI::Range(1, 100000));
  cmd->add_flag("--whole-only", options.whole_only, "Only the whole run (for callgrind: no plant and controller split)");
  cmd->add_flag("--machine", options.machine,
                "One line per figure: case=<run|plant|controller|n2_closed_form> config=<name> ns=<median> (run: steps=<control steps>)");
  cmd->add_flag("--arms", options.arms,
                "Also the n-joint arms (n = 2 closed form and URDF, 3, 6): ns per control step of simulate with computed torque and method 3");
  cmd->add_option("--robots", options.robots, "Directory of the shipped robot descriptions (with --arms)")
      ->check(CLI::ExistingDirectory)->capture_default_str();
}

int run_run_bench(const RunBenchOptions& options) {
  std::vector<std::string> paths = options.configs;
  if (paths.empty() && !options.arms) {
    paths = {"configs/thesis/method3.yaml", "configs/thesis/ct_real_k0.5.yaml", "configs/examples/ur5_computed_torque.yaml",
             "configs/examples/ur5_forward_cmac.yaml", "configs/examples/ur5_slotine_li.yaml"};
  }
  if (!options.machine && !paths.empty()) {
    fmt::print("{:<22} {:>10} {:>12} {:>14} {:>12} {:>14} {:>16} {:>12}\n", "config", "steps", "run wall s", "ns/ctrl step", "plant ns",
               "controller ns", "rest ns (rec.)", "n2 ns/step");
  }
  for (const auto& path : paths) {
    std::optional<ExperimentConfig> loaded = load_bench_config(path);
    if (!loaded) return 2;
    ExperimentConfig& config = *loaded;
    if (options.laps > 0) config.iterations = options.laps;
    const RunWall run = median_run_wall(config, options.repeats);
    const double per_step = run.seconds * 1e9 / static_cast<double>(run.control_steps);
    std::optional<Split> split;
    std::optional<double> n2;
    if (!options.whole_only) {
      split = config.described() ? split_ns<ArmDynamics>(config, options.repeats) : split_ns<Arm>(config, options.repeats);
      if (!config.described()) n2 = n2_closed_form_ns(config, options.repeats);
    }
    if (options.machine) {
      fmt::print("case=run config={} steps={} ns={:.1f}\n", config.name, run.control_steps, per_step);
      if (split) fmt::print("case=plant config={} ns={:.1f}\ncase=controller config={} ns={:.1f}\n", config.name, split->plant_ns, config.name, split->controller_ns);
      if (n2) fmt::print("case=n2_closed_form config={} ns={:.1f}\n", config.name, *n2);
    } else {
      auto figure = [](std::optional<double> v) { return v ? fmt::format("{:.1f}", *v) : std::string("-"); };
      fmt::print("{:<22} {:>10} {:>12.3f} {:>14.1f} {:>12} {:>14} {:>16} {:>12}\n", config.name, run.control_steps, run.seconds, per_step,
                 figure(split ? std::optional<double>(split->plant_ns) : std::nullopt),
                 figure(split ? std::optional<double>(split->controller_ns) : std::nullopt),
                 figure(split ? std::optional<double>(per_step - split->plant_ns - split->controller_ns) : std::nullopt), figure(n2));
    }
  }
  if (!options.machine && !paths.empty()) {
    fmt::print("run: the whole experiment (reference table, simulation, recording; no file output), median of {}.\n"
               "plant: the RK4 steps of one control period; controller: one compute() on the reference; rest: the\n"
               "simulator loop, the reference and the recorder (end-effector kinematics, lap statistics, trace rows). n2 (two-link\n"
               "configs): the same experiment through the n-joint pipeline (the closed form as an ArmDynamics, no trace).\n",
               options.repeats);
  }
  if (options.arms) return run_arms_bench(options.robots, options.repeats, options.machine);
  return 0;
}

}  // namespace fdcmac::bench
