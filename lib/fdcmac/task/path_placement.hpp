// PathPlacement: where a planar reference path (task/path.hpp: p, ṗ, p̈ in its own x–y plane)
// lies in an n-joint arm's workspace, and how the tool is held along it (issue 15 item 4):
//   p_base = origin + R_plane [x; y; 0],  ṗ_base = R_plane [ẋ; ẏ; 0],  p̈_base = R_plane [ẍ; ÿ; 0]
// with R_plane = Rz(yaw) Ry(pitch) Rx(roll) of `rotation` (the URDF rpy convention); the tool's
// orientation is the fixed R_tool of `tool_orientation` (so ω = ω̇ = 0 along the path), and the
// IK branch is `elbow` (planar arms, analytic IK) or the one `start` lies on (six joints or more,
// damped least squares; beyond six the self-motion is pulled toward `posture`). Identity placement: the path's plane is the base's
// x–y plane, as the thesis's square for a two-link arm in that plane.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "fdcmac/task/plane_trajectory.hpp"

namespace fdcmac {

struct PathPlacement {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();            // m, base frame
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();          // rad, roll pitch yaw of the path's plane
  Eigen::Vector3d tool_orientation = Eigen::Vector3d::Zero();  // rad, roll pitch yaw of the tool, base frame
  bool elbow_positive = false;  // planar arms: the sign of the elbow angle (the thesis's branch: negative)
  std::vector<double> start;    // rad, 6 joints or more: the IK's first guess (picks the branch)
  std::vector<double> posture;  // rad, 7 joints or more: the self-motion's target; empty: `start`
  double ik_tolerance = 1e-10;  // m and rad: the pose error every sample is solved to
  double min_singular_value = 0.01;  // smallest σ of the task Jacobian allowed on the path
};

// A point of the placed path in the base frame.
struct PlacedPoint {
  Eigen::Vector3d p, dp, ddp;  // m, m/s, m/s²
};

PlacedPoint place(const PathPlacement& placement, const CartesianReference& c);

}  // namespace fdcmac
