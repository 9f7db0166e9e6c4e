// Fuzz target: the robot-description loader (model/urdf_arm.hpp UrdfArm::from_string: urdfdom's
// parser, the tree-to-chain extraction, the physical checks of issue 28, KDL's dynamics) on
// arbitrary text, the whole input being the description (so the shipped robot files are its
// seeds as they are); the input's length, odd or even, picks whether the links past the tip are
// lumped into it. Its documented failure, ConfigError naming the description, is
// accepted; a crash, hang, leak or undefined behaviour is a finding. On an accepted description
// the dynamics are evaluated at rest and at a moving state, as a run would.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <Eigen/Core>

#include "fdcmac/io/config_error.hpp"
#include "fdcmac/model/urdf_arm.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fdcmac::UrdfChainSelection selection;
  selection.lump_past_tip = size % 2 == 1;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto arm = fdcmac::UrdfArm::from_string(text, "fuzz.urdf", Eigen::Vector3d(0.0, 0.0, -9.81), selection);
    const int n = arm->joints();
    const fdcmac::VecX q = fdcmac::VecX::Constant(n, 0.3);
    const fdcmac::VecX dq = fdcmac::VecX::Constant(n, -0.2);
    const double sum = arm->mass_matrix(q).sum() + arm->bias(q, dq).sum();
    if (sum == 1.2345e300) std::abort();  // keeps the evaluations
  } catch (const fdcmac::ConfigError&) {
  }
  return 0;
}
