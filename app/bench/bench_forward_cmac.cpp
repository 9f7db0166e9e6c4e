#include "bench_forward_cmac.hpp"

#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "bench_timing.hpp"
#include "fdcmac/control/forward_cmac.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/sim/simulator.hpp"
#include "fdcmac/task/joint_task.hpp"

namespace fdcmac::bench {
namespace {

// M = diag(2, 3, …) + 0.1 off the diagonal, V + G constant: the controller's cost only.
class ConstantArm final : public ArmDynamics {
 public:
  explicit ConstantArm(int n) : m_(MatX::Constant(n, n, 0.1)), bias_(VecX::LinSpaced(n, 1.0, 2.0)) {
    for (int i = 0; i < n; ++i) m_(i, i) = 2.0 + i;
  }
  int joints() const override { return static_cast<int>(bias_.size()); }
  std::string source() const override { return "bench constant arm"; }
  MatX mass_matrix(const VecX&) const override { return m_; }
  VecX coriolis_centrifugal(const VecX&, const VecX&) const override { return bias_; }
  VecX gravity(const VecX&) const override { return VecX::Zero(bias_.size()); }
  VecX bias(const VecX&, const VecX&) const override { return bias_; }
  Eigen::Isometry3d tool_pose(const VecX&) const override { return Eigen::Isometry3d::Identity(); }
  MatX jacobian(const VecX&) const override { return MatX::Zero(6, bias_.size()); }
  VecX jacobian_dot_times_dq(const VecX&, const VecX&) const override { return VecX::Zero(6); }
  std::unique_ptr<ArmDynamics> with_payload(double) const override { return std::make_unique<ConstantArm>(joints()); }

 private:
  MatX m_;
  VecX bias_;
};

// Mean ns per compute over `steps` steps of a smooth reference with a small offset.
double run_once(int joints, int method, int steps) {
  ForwardCmacParamsT<ArmDynamics> p;
  p.joints = joints;
  p.gains = method_preset(method, joints);
  p.cmac_m = p.cmac_f = default_network_params(joints);
  ForwardCmacT<ArmDynamics> c(std::make_shared<ConstantArm>(joints), p);
  ControlInputT<ArmDynamics> in;
  in.q = in.dq = in.ref.q = in.ref.dq = in.ref.ddq = VecX::Zero(joints);
  const auto start = Clock::now();
  for (int k = 0; k < steps; ++k) {
    const double t = 1e-3 * k;
    for (int i = 0; i < joints; ++i) {
      const double w = 1.0 + 0.2 * i;
      in.ref.q(i) = 0.5 * std::sin(w * t);
      in.ref.dq(i) = 0.5 * w * std::cos(w * t);
      in.ref.ddq(i) = -0.5 * w * w * std::sin(w * t);
      in.q(i) = in.ref.q(i) + 0.01 * std::cos(i + t);
      in.dq(i) = in.ref.dq(i) - 0.01 * std::sin(i + t);
    }
    keep(c.compute(in)(0));
  }
  return elapsed_ns(start, Clock::now()) / steps;
}

ForwardCmacParamsT<ArmDynamics> method_params(int joints, int method) {
  ForwardCmacParamsT<ArmDynamics> p;
  p.joints = joints;
  p.gains = method_preset(method, joints);
  p.G1 = p.G2 = MatX::Identity(joints, joints);  // gain 1
  p.cmac_m = p.cmac_f = default_network_params(joints);
  return p;
}

// Every joint swings between two angles and back in a 4 s lap (min-jerk, 0.2 s dwell).
JointTask swing(const VecX& from, const VecX& to) {
  std::vector<JointSignal> joints;
  for (Eigen::Index i = 0; i < from.size(); ++i) joints.emplace_back(MinJerkCycle{{from(i), to(i)}, 0.2});
  return JointTask(4.0, std::move(joints));
}

struct UrdfCase {
  const char* name;
  const char* file;
  Eigen::Vector3d gravity;
  std::vector<double> from, to;
};

// ns per control step of simulate (two laps) and of compute() alone; medians of `repeats`.
void run_urdf_case(const std::string& robots, const UrdfCase& c, int method, int repeats) {
  const std::string path = robots + "/" + c.file;
  PlantT<ArmDynamics> plant(UrdfArm::from_file(path, c.gravity));
  const int n = plant.joints();
  const JointTask task = swing(Eigen::Map<const VecX>(c.from.data(), n), Eigen::Map<const VecX>(c.to.data(), n));
  SimulationOptions o;
  o.iterations = 2;
  o.recorder.trace_iterations = {};
  std::vector<double> whole, ctrl;
  for (int r = 0; r < repeats; ++r) {
    ForwardCmacT<ArmDynamics> fc(UrdfArm::from_file(path, c.gravity), method_params(n, method));
    const auto t0 = Clock::now();
    const SimulationResult result = simulate(plant, task, fc, o);
    whole.push_back(elapsed_ns(t0, Clock::now()) / static_cast<double>(result.control_steps));
    ForwardCmacT<ArmDynamics> alone(UrdfArm::from_file(path, c.gravity), method_params(n, method));
    ControlInputT<ArmDynamics> in;
    const int steps = 4000;
    double sum = 0.0;
    const auto t1 = Clock::now();
    for (int k = 0; k < steps; ++k) {
      in.t = 1e-3 * k;
      in.ref = task.at(in.t);
      in.q = in.ref.q + VecX::Constant(n, 1e-3);
      in.dq = in.ref.dq;
      sum += alone.compute(in)(0);
    }
    ctrl.push_back(elapsed_ns(t1, Clock::now()) / steps);
    keep(sum);
  }
  fmt::print("{:<22} {:>6} {:>16.1f} {:>16.1f}\n", c.name, n, median(whole), median(ctrl));
}

}  // namespace

void add_forward_cmac_bench(CLI::App& app, ForwardCmacBenchOptions& o) {
  CLI::App* cmd = app.add_subcommand("forward-cmac", "ns per n-joint forward CMAC control step (controller only, constant arm model)");
  cmd->add_option("--joints", o.joints, "joint counts to measure")->check(CLI::Range(1, kForwardCmacMaxJoints));
  cmd->add_option("--steps", o.steps, "control steps per run")->check(CLI::Range(100, 10000000));
  cmd->add_option("--repeats", o.repeats, "runs per case (median reported)")->check(CLI::Range(1, 1000));
  cmd->add_option("--method", o.method, "Table 4.1 method")->check(CLI::Range(1, 3));
  cmd->add_option("--robots", o.robots, "directory of the shipped robot descriptions (\"\": skip the URDF arms)");
}

int run_forward_cmac_bench(const ForwardCmacBenchOptions& o) {
  fmt::print("fdcmac-bench forward-cmac: ForwardCmacT<ArmDynamics>::compute, method {}, default networks (16 layers, 2^16 rows), {} steps, median of {}\n",
             o.method, o.steps, o.repeats);
  fmt::print("{:>6} {:>8} {:>10} {:>14}\n", "joints", "inputs", "C_M outs", "ns/step");
  for (int n : o.joints) {
    std::vector<double> runs;
    for (int r = 0; r < o.repeats; ++r) runs.push_back(run_once(n, o.method, o.steps));
    fmt::print("{:>6} {:>8} {:>10} {:>14.1f}\n", n, default_network_params(n).inputs.size(), cmac_m_outputs(n), median(runs));
  }
  if (o.robots.empty()) return 0;
  const UrdfCase cases[] = {
      {"three_link_planar.urdf", "three_link_planar.urdf", {0.0, -9.81, 0.0}, {0.3, -0.8, 0.5}, {1.2, -1.6, 1.1}},
      {"ur5.urdf", "ur5.urdf", {0.0, 0.0, -9.81}, {0.0, -1.2, 1.0, -1.4, -1.57, 0.0}, {0.8, -1.6, 1.6, -0.9, -1.0, 0.6}},
  };
  fmt::print("\nmethod {}, gain 1, real model, gravity, two 4 s min-jerk laps at dt = Tc = 1 ms; median of {}\n", o.method,
             o.repeats);
  fmt::print("{:<22} {:>6} {:>16} {:>16}\n", "arm", "joints", "ns/ctrl step", "controller ns");
  try {
    for (const UrdfCase& c : cases) run_urdf_case(o.robots, c, o.method, o.repeats);
  } catch (const ConfigError& e) {
    fmt::print(stderr, "fdcmac-bench: error: {}\n", e.what());
    return 2;
  }
  fmt::print("ns/ctrl step: the whole simulate step (plant RK4 through RigidBodyChain, controller, recorder);\n"
             "controller ns: compute() alone with its own UrdfArm model (M, V + G, a Cholesky inverse) on the reference.\n");
  return 0;
}

}  // namespace fdcmac::bench
