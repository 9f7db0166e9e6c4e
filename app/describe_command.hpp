// `fdcmac describe ROBOT.urdf [--base LINK] [--tip LINK] [--lump-past-tip] [--q ANGLES]
//  [--gravity G]`
//
// What a user checks before trusting a robot description (issue 28 item 7): the chain fdcmac
// takes out of the description's tree (base, tip, the links it ignores), each joint's type and
// limits, each segment's mass, centre of mass and inertia about it (with its principal moments),
// and at a pose q (default 0) the tool position, the mass matrix M(q) with its eigenvalue range
// and condition number, and the gravity torques G(q) for gravity G m/s² along the base's −z.
// The description is loaded as a run loads it (the same checks and refusals). Exit status: 0;
// 2 a bad command line or a description that is refused (the reason on stderr, nothing on
// stdout).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace fdcmac::cli {

struct DescribeOptions {
  std::string description;
  std::string base, tip;
  bool lump_past_tip = false;
  std::vector<double> q;  // rad; empty: zeros
  double gravity = 9.81;  // m/s², along the base's −z
};

void add_describe_command(CLI::App& app, DescribeOptions& options);
int describe_command(const DescribeOptions& options);

}  // namespace fdcmac::cli
