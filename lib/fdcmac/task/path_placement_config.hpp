// `task.placement:` (docs/config.md): with `arm.description`, giving `task.path` (any kind but
// joint_sinusoids; `square` for the thesis's) makes the reference that path placed in the arm's
// workspace (task/cartesian_joint_reference.hpp) instead of `joint_task`. Which keys apply
// depends on the arm's joint count: `elbow` (2 or 3 joints, analytic IK), `tool_orientation`
// (3 or 6 and more; a two-joint arm cannot hold one), `start` (6 joints or more, numerical IK;
// required there), `posture` (7 joints or more, the redundant arm's self-motion target).
// Each key is declared once here; nothing is written for a two-link or a joint_task config.
#pragma once

#include <memory>

#include "fdcmac/io/config_schema.hpp"
#include "fdcmac/task/path.hpp"
#include "fdcmac/task/path_config.hpp"
#include "fdcmac/task/path_placement.hpp"

namespace fdcmac {

struct CartesianTaskConfig {
  bool given = false;  // task.path given with arm.description: a Cartesian reference, no joint_task
  int joints = 0;      // of arm.description (decides which keys apply); set before reading
  PathPlacement placement;
};

const ConfigSection<CartesianTaskConfig>& placement_section();

// The configured path's Cartesian part in its own plane, without the two-link arm's checks (the
// n-joint reference checks it on its arm): the square (SPEC §2) as the polygon of its corners
// (the same profile per side), any other kind as path_config builds it. Throws
// std::invalid_argument for joint_sinusoids (a two-link joint-space path: use joint_task).
std::unique_ptr<Path> make_plane_path(const PathConfig& path, const SquareTaskParams& square);

}  // namespace fdcmac
