// `task.placement:` (docs/config.md): with `arm.description`, giving `task.path` (`square` for
// the thesis's) makes the reference that path placed in the arm's workspace
// (task/cartesian_joint_reference.hpp) instead of `joint_task` — or, for joint_sinusoids, those
// sinusoids, one per joint, with nothing to place; so does each task.path_schedule entry. Which keys apply
// depends on the arm's joint count: `elbow` (2 or 3 joints, analytic IK), `tool_orientation`
// (3 or 6 and more; a two-joint arm cannot hold one), `start` (6 joints or more, numerical IK;
// required there), `posture` (7 joints or more, the redundant arm's self-motion target).
// Each key is declared once here; nothing is written for a two-link or a joint_task config.
#pragma once

#include <memory>

#include "fdcmac/io/config_schema.hpp"
#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/task/joint_reference.hpp"
#include "fdcmac/task/path.hpp"
#include "fdcmac/task/path_config.hpp"
#include "fdcmac/task/path_placement.hpp"
#include "fdcmac/task/plane_trajectory.hpp"

namespace fdcmac {

struct CartesianTaskConfig {
  bool given = false;   // task.path given with arm.description: that path (and task.path_schedule) the reference, no joint_task
  bool placed = false;  // and one of them is a Cartesian path (needs_placement): task.placement is read and written
  int joints = 0;      // of arm.description (decides which keys apply); set before reading
  PathPlacement placement;
};

const ConfigSection<CartesianTaskConfig>& placement_section();

// The configured path's trajectory in its own plane, without an arm (the n-joint reference
// checks it on its arm): the square (SPEC §2) as the polygon of its corners (the same profile
// per side), any other Cartesian kind as path_config builds it. Throws std::invalid_argument for
// joint_sinusoids (a joint-space path: make_joint_reference).
std::unique_ptr<PlaneTrajectory> make_plane_path(const PathConfig& path, const SquareTaskParams& square);

// The joint reference of a configured path (task.path or a task.path_schedule entry) on an arm
// from a description: a Cartesian kind (the square included) placed by `placement` and solved by
// the arm's IK at sample_period (CartesianJointReference, which keeps a reference to `arm`), or
// joint_sinusoids as a JointTask of its sums (one per joint). Throws std::invalid_argument (a
// placement the IK cannot take, sinusoids of another joint count) or std::domain_error (the
// first sample the arm cannot track, as CartesianJointReference).
std::unique_ptr<JointReferenceSource> make_joint_reference(const ArmDynamics& arm, const PathConfig& path,
                                                           const SquareTaskParams& square, const PathPlacement& placement,
                                                           double sample_period);
// Whether a path of this kind is placed (task.placement applies): every kind but joint_sinusoids.
bool needs_placement(PathKind kind);

}  // namespace fdcmac
