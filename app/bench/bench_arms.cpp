// `fdcmac-bench run --arms` (bench_arms.hpp). Method: one 4 s lap of a min-jerk swing of every
// joint at dt = Tc = 1 ms with two laws on the exact model: computed torque (kp = 400, kv = 40)
// and the forward CMAC, method 3 at gain 1 (default networks). The whole simulate (plant,
// controller, recorder, no trace) per control step; the plant's RK4 step and the controller's
// compute() each timed alone on the reference states; rest = whole − plant − controller (the
// simulator loop, the reference and the recorder). Medians of `repeats`. A run that diverges
// (the forward CMAC on the UR5 with gravity, from Ĉ_M = I) is timed over the steps it ran.
#include "bench_arms.hpp"

#include <cstdio>
#include <functional>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "bench_timing.hpp"
#include "fdcmac/control/computed_torque.hpp"
#include "fdcmac/control/forward_cmac.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/model/two_link_dynamics.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/sim/simulator.hpp"
#include "fdcmac/task/joint_task.hpp"

namespace fdcmac::bench {
namespace {

struct ArmCase {
  std::string name;
  std::function<std::unique_ptr<ArmDynamics>()> make;
};

// The two laws of the bench, each on its own copy of the exact model.
std::unique_ptr<ControllerT<ArmDynamics>> make_law(bool forward_cmac, const ArmCase& c, int n) {
  if (!forward_cmac) return std::make_unique<ComputedTorqueT<ArmDynamics>>(c.make(), ComputedTorqueParamsT<ArmDynamics>{VecX::Constant(n, 400.0), VecX::Constant(n, 40.0), true});
  ForwardCmacParamsT<ArmDynamics> p;
  p.joints = n;
  p.gains = method_preset(3, n);
  p.G1 = p.G2 = MatX::Identity(n, n);  // gain 1
  p.cmac_m = p.cmac_f = default_network_params(n);
  return std::make_unique<ForwardCmacT<ArmDynamics>>(std::shared_ptr<const ArmDynamics>(c.make()), p);
}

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
  if (!machine) {
    fmt::print("{:<16} {:<6} {:>14} {:>10} {:>14} {:>10} {:>8}\n", "arm", "law", "ns/ctrl step", "plant ns", "controller ns", "rest ns",
               "steps");
  }
  for (const ArmCase& c : cases) {
    try {
      PlantT<ArmDynamics> plant(c.make());
      const int n = plant.joints();
      const JointTask task = swing(n);
      SimulationOptions o;
      o.iterations = 1;
      o.recorder.trace_iterations = {};
      std::vector<ControlInputT<ArmDynamics>> inputs;
      for (int k = 0; k < 4000; ++k) {
        const JointReferenceT<VecX> r = task.at(1e-3 * k);
        inputs.push_back(ControlInputT<ArmDynamics>{1e-3 * k, r.q + VecX::Constant(n, 1e-3), r.dq, r});
      }
      for (const bool forward_cmac : {false, true}) {
        const char* law = forward_cmac ? "m3" : "ct";
        std::vector<double> whole, plant_only, ctrl_only;
        std::int64_t steps = 0;
        for (int rep = 0; rep < repeats; ++rep) {
          const std::unique_ptr<ControllerT<ArmDynamics>> run_law = make_law(forward_cmac, c, n);
          auto t0 = Clock::now();
          const SimulationResult result = simulate(plant, task, *run_law, o);
          auto t1 = Clock::now();
          steps = result.control_steps;
          whole.push_back(elapsed_ns(t0, t1) / static_cast<double>(result.control_steps));
          VecX x(2 * n);
          x << inputs[0].q, VecX::Zero(n);
          const VecX tau = VecX::Constant(n, 0.01);
          t0 = Clock::now();
          for (std::size_t k = 0; k < inputs.size(); ++k) plant.step_in_place(x, 1e-3, tau);
          t1 = Clock::now();
          keep(x);
          plant_only.push_back(elapsed_ns(t0, t1) / static_cast<double>(inputs.size()));
          const std::unique_ptr<ControllerT<ArmDynamics>> alone = make_law(forward_cmac, c, n);
          VecX sum = VecX::Zero(n);
          t0 = Clock::now();
          for (const ControlInputT<ArmDynamics>& in : inputs) sum += alone->compute(in);
          t1 = Clock::now();
          keep(sum);
          ctrl_only.push_back(elapsed_ns(t0, t1) / static_cast<double>(inputs.size()));
        }
        const double w = median(whole), p = median(plant_only), k = median(ctrl_only);
        if (machine) {
          fmt::print("case=arm_run arm={} law={} ns={:.1f}\ncase=arm_plant arm={} law={} ns={:.1f}\n"
                     "case=arm_controller arm={} law={} ns={:.1f}\ncase=arm_rest arm={} law={} ns={:.1f}\n",
                     c.name, law, w, c.name, law, p, c.name, law, k, c.name, law, w - p - k);
        } else {
          fmt::print("{:<16} {:<6} {:>14.1f} {:>10.1f} {:>14.1f} {:>10.1f} {:>8}\n", c.name, law, w, p, k, w - p - k, steps);
        }
      }
    } catch (const ConfigError& e) {
      fmt::print(stderr, "fdcmac-bench: error: {}\n", e.what());
      return 2;
    }
  }
  if (!machine) {
    fmt::print("arms: simulate on a 4 s min-jerk lap at dt = Tc = 1 ms, median of {}; law ct: ComputedTorqueT<ArmDynamics> (exact model,\n"
               "kp = 400, kv = 40), m3: ForwardCmacT<ArmDynamics> method 3, gain 1, default networks (exact model); plant: one RK4 step\n"
               "(4 evaluations of M, V + G, a Cholesky solve); controller: one compute(); rest: simulator loop, reference,\n"
               "recorder; steps: control steps run (fewer than 4000: the run diverged).\n",
               repeats);
  }
  return 0;
}

}  // namespace fdcmac::bench
