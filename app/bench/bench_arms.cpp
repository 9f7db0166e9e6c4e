// `fdcmac-bench run --arms` (bench_arms.hpp). Method: one 4 s lap of a min-jerk swing of every
// joint at dt = Tc = 1 ms, computed torque with the exact model (kp = 400, kv = 40): the whole
// simulate_n (plant, controller, recorder, no trace) per control step; the plant's RK4 step and
// the controller's compute() each timed alone on the same states. Medians of `repeats`.
#include "bench_arms.hpp"

#include <cstdio>
#include <functional>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "bench_timing.hpp"
#include "fdcmac/control/computed_torque_n.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/model/two_link_dynamics.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/sim/simulator_n.hpp"
#include "fdcmac/task/joint_task.hpp"

namespace fdcmac::bench {
namespace {

struct ArmCase {
  std::string name;
  std::function<std::unique_ptr<ArmDynamics>()> make;
};

JointTask swing(int n) {
  std::vector<JointSignal> joints;
  for (int i = 0; i < n; ++i) joints.emplace_back(MinJerkCycle{{0.2 + 0.1 * i, 0.8 - 0.05 * i}, 0.2});
  return JointTask(4.0, std::move(joints));
}

}  // namespace

int run_arms_bench(const std::string& robots, int repeats, bool machine) {
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  std::vector<ArmCase> cases = {
      {"n2_closed_form", [] { return std::make_unique<TwoLinkDynamics>(ArmParams{}); }},
      {"n2_urdf", [&] { return UrdfArm::from_file(robots + "/two_link.urdf", Eigen::Vector3d::Zero()); }},
      {"n3_urdf", [&] { return UrdfArm::from_file(robots + "/three_link_planar.urdf", Eigen::Vector3d::Zero()); }},
      {"n6_ur5_urdf", [&] { return UrdfArm::from_file(robots + "/ur5.urdf", g); }},
  };
  if (!machine) fmt::print("{:<16} {:>14} {:>12} {:>14}\n", "arm", "ns/ctrl step", "plant ns", "controller ns");
  for (const ArmCase& c : cases) {
    try {
      const PlantN plant(c.make());
      const int n = plant.joints();
      const JointTask task = swing(n);
      const ComputedTorqueNParams gains{VecX::Constant(n, 400.0), VecX::Constant(n, 40.0), true};
      SimulationOptions o;
      o.iterations = 1;
      o.recorder.trace_iterations = {};
      std::vector<double> whole, plant_only, ctrl_only;
      std::vector<ControlInputN> inputs;
      for (int k = 0; k < 4000; ++k) {
        const JointReferenceN r = task.at(1e-3 * k);
        inputs.push_back(ControlInputN{1e-3 * k, r.q + VecX::Constant(n, 1e-3), r.dq, r});
      }
      for (int rep = 0; rep < repeats; ++rep) {
        ComputedTorqueN ct(c.make(), gains);
        auto t0 = Clock::now();
        const SimulationResult result = simulate_n(plant, task, ct, o);
        auto t1 = Clock::now();
        whole.push_back(elapsed_ns(t0, t1) / static_cast<double>(result.control_steps));
        VecX x(2 * n);
        x << inputs[0].q, VecX::Zero(n);
        const VecX tau = VecX::Constant(n, 0.01);
        t0 = Clock::now();
        for (std::size_t k = 0; k < inputs.size(); ++k) x = plant.step(x, 1e-3, tau);
        t1 = Clock::now();
        keep(x);
        plant_only.push_back(elapsed_ns(t0, t1) / static_cast<double>(inputs.size()));
        VecX sum = VecX::Zero(n);
        t0 = Clock::now();
        for (const ControlInputN& in : inputs) sum += ct.compute(in);
        t1 = Clock::now();
        keep(sum);
        ctrl_only.push_back(elapsed_ns(t0, t1) / static_cast<double>(inputs.size()));
      }
      if (machine) {
        fmt::print("case=arm_run arm={} ns={:.1f}\ncase=arm_plant arm={} ns={:.1f}\ncase=arm_controller arm={} ns={:.1f}\n",
                   c.name, median(whole), c.name, median(plant_only), c.name, median(ctrl_only));
      } else {
        fmt::print("{:<16} {:>14.1f} {:>12.1f} {:>14.1f}\n", c.name, median(whole), median(plant_only), median(ctrl_only));
      }
    } catch (const ConfigError& e) {
      fmt::print(stderr, "fdcmac-bench: error: {}\n", e.what());
      return 2;
    }
  }
  if (!machine) {
    fmt::print("arms: simulate_n with ComputedTorqueN (exact model) on a 4 s min-jerk lap at 1 ms, median of {};\n"
               "plant: one RK4 step (4 evaluations of M, V + G, a Cholesky solve); controller: one compute().\n",
               repeats);
  }
  return 0;
}

}  // namespace fdcmac::bench
