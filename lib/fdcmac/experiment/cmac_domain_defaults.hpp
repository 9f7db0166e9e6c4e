// The forward CMAC's input domains on an arm from a description (issue 28 item 3). The
// defaults of control/cmac_signal.hpp ([−π, π] per angle, [−1, 1] per rate on n ≠ 2 joints) were
// chosen for the thesis's arm; a real arm's natural poses sit near ±π and its joints move faster,
// so a lap clamped thousands of inputs with nothing to show it but `clamped_inputs`. On an arm
// from a description every input whose `domain.<signal>` is not given takes instead
//   [lo, hi] = [min(c − w, d_lo), max(c + w, d_hi)],  c = (min + max)/2,  w = 1.25·(max − min)/2 + m0,
//   m0 = 0.1 rad, 0.1 rad/s, 0.1 rad/s²,  [d_lo, d_hi] the default of cmac_signal.hpp,
// with min and max the range the references span over one lap each (sampled at sim.dt; with
// task.path_schedule, task.path's and every scheduled path's the run reaches): for q_k and
// q_kd the reference's q_kd, for dq_k and dq_kd its q̇_kd, for ddq_kd its q̈_kd (the measured
// state follows the reference: the 25 % and m0 take its tracking error). So the domain covers the
// reference and is never narrower than the default: with the same cells, a narrower domain has
// narrower cells, which generalise less (measured on ur5_forward_cmac.yaml, a reference inside
// [−π, π] × [−1, 1]: the reference's range alone took lap 3's max error from 2.9 to 10.6 mm).
// An angle's domain is then cut to the joint's position limits, where it has them: the joint
// never leaves them, so cells beyond are never reached. The velocity domains come from the
// reference, not from the description's velocity limits: those bound what the motors can do
// (3.15 rad/s on the UR5), typically far beyond a lap's speeds, and a domain that wide would leave
// the few cells a run visits to learn everything. A given domain is kept as given; the chosen
// numbers are written into the resolved config.yaml (which then gives them all, so it reruns the
// same). A lap that still clamps inputs is reported on stderr (experiment/run_warnings.hpp). The
// two-link closed form keeps the defaults of cmac_signal.hpp.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "fdcmac/control/forward_cmac_config.hpp"
#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/task/joint_reference.hpp"

namespace fdcmac {

// Margins m0 above, per signal kind.
inline constexpr double kDomainMarginAngle = 0.1;         // rad
inline constexpr double kDomainMarginRate = 0.1;          // rad/s
inline constexpr double kDomainMarginAcceleration = 0.1;  // rad/s²
inline constexpr double kDomainWiden = 1.25;

// Replaces the domain of every input of `network` that was not given (domain_given): from the
// range of the `references` (at least one, each over its lap, sampled every `dt` s, once for all
// inputs) and, for an angle, the joint's limits.
void default_cmac_domains(CmacNetworkConfig& network, const std::vector<const JointReferenceSource*>& references,
                          const std::vector<UrdfArm::JointLimit>& limits, double dt);

// The above on a config with arm.description and controller.type forward_cmac (after its
// reference and controller were read), on both networks; nothing on another config.
void default_cmac_domains(ExperimentConfig& config);

}  // namespace fdcmac
