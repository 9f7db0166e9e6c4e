// fdcmac-bench forward-cmac: ns per ForwardCmacT<ArmDynamics>::compute (both networks, the control law, the
// projection) on n joints, with a model whose M and V + G are constant, so the figure is the
// controller's own cost without the arm model's; then, on the shipped three-link arm and the
// UR5 (KDL), the whole closed-loop control step of simulate with method 3 (plant RK4 +
// controller with its KDL model + recorder) and the controller alone on the same model.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace fdcmac::bench {

struct ForwardCmacBenchOptions {
  std::vector<int> joints{2, 3, 6};
  int steps = 20000;
  int repeats = 9;
  int method = 3;
  std::string robots = "configs/robots";  // the shipped descriptions; "" skips the URDF arms
};

void add_forward_cmac_bench(CLI::App& app, ForwardCmacBenchOptions& options);
int run_forward_cmac_bench(const ForwardCmacBenchOptions& options);

}  // namespace fdcmac::bench
