#include "describe_command.hpp"

#include <cmath>
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <fmt/format.h>

#include "exit_codes.hpp"
#include "standard_output.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/model/urdf_arm.hpp"

namespace fdcmac::cli {
namespace {

std::string vec_text(const Eigen::VectorXd& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += fmt::format("{}{:.6g}", i ? ", " : "", v(i));
  return s + "]";
}

std::string limit_text(bool given, double v) { return given ? fmt::format("{:.6g}", v) : std::string("-"); }

void print_report(const UrdfArm& arm, const DescribeOptions& o) {
  const int n = arm.joints();
  print_out("robot description: {}\n", arm.source());
  print_out("chain: base '{}' -> tip '{}' (the tool frame), {} movable joints\n", arm.base_link(), arm.tip_link(), n);
  if (!arm.ignored_links().empty()) {
    std::string ignored;
    double mass = 0.0;
    for (const auto& [name, kg] : arm.ignored_links()) {
      ignored += fmt::format("{}{} ({:.6g} kg)", ignored.empty() ? "" : ", ", name, kg);
      mass += kg;
    }
    print_out("links not on the chain (ignored, {:.6g} kg in all): {}\n", mass, ignored);
  }
  print_out("\njoints (limits as the description gives them; - none):\n");
  print_out("  {:<3} {:<24} {:>12} {:>12} {:>14} {:>12}\n", "#", "joint", "lower", "upper", "velocity", "effort");
  const auto& limits = arm.joint_limits();
  for (int i = 0; i < n; ++i) {
    const UrdfArm::JointLimit& l = limits[static_cast<std::size_t>(i)];
    print_out("  {:<3} {:<24} {:>12} {:>12} {:>14} {:>12}\n", i + 1, arm.joint_names()[static_cast<std::size_t>(i)],
               limit_text(l.position, l.lower), limit_text(l.position, l.upper), limit_text(l.velocity > 0, l.velocity),
               limit_text(l.effort > 0, l.effort));
  }
  print_out("  (rad and rad/s, N m; m and m/s, N for a prismatic joint)\n");
  print_out("\nsegments (inertia about the centre of mass, in the link frame's axes):\n");
  print_out("  {:<24} {:<24} {:>10} {:<32} {:<44} {}\n", "link", "joint above", "mass_kg", "com_m [x, y, z]",
             "inertia_kg_m2 [ixx, iyy, izz, ixy, ixz, iyz]", "principal_kg_m2");
  double total = 0.0;  // the segments a joint moves: from the first movable one on
  bool moving = false;
  for (const UrdfArm::Segment& s : arm.segments()) {
    moving = moving || s.movable;
    const Eigen::Matrix3d& I = s.inertia;
    Eigen::VectorXd six(6);
    six << I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2);
    const Eigen::Vector3d principal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I, Eigen::EigenvaluesOnly).eigenvalues();
    print_out("  {:<24} {:<24} {:>10.6g} {:<32} {:<44} {}\n", s.link, s.joint + (s.movable ? "" : " (fixed)"), s.mass,
               vec_text(s.com), vec_text(six), vec_text(principal));
    if (moving) total += s.mass;
  }
  print_out("  moving mass {:.6g} kg (the segments before the first movable joint are fixed with the base '{}')\n", total,
             arm.base_link());

  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) q(i) = o.q[static_cast<std::size_t>(i)];
  print_out("\nat q = {} rad, gravity {:.6g} m/s^2 along the base's -z:\n", vec_text(q), o.gravity);
  print_out("  tool position (base frame) m: {}\n", vec_text(arm.tool_position(q)));
  // [roll, pitch, yaw] with R = Rz(yaw) Ry(pitch) Rx(roll), as task.placement.tool_orientation.
  const Eigen::Vector3d ypr = arm.tool_pose(q).linear().eulerAngles(2, 1, 0);
  print_out("  tool orientation [roll, pitch, yaw] rad: {}\n", vec_text(Eigen::Vector3d(ypr(2), ypr(1), ypr(0))));
  const Eigen::MatrixXd m = arm.mass_matrix(q);
  print_out("  M(q) kg m^2 (rows):\n");
  for (int r = 0; r < n; ++r) print_out("    {}\n", vec_text(m.row(r).transpose()));
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m, Eigen::EigenvaluesOnly).eigenvalues();
  print_out("  eigenvalues of M: {:.6g} ... {:.6g} kg m^2, condition number {:.6g}\n", ev(0), ev(n - 1), ev(n - 1) / ev(0));
  print_out("  gravity torques G(q) N m: {}\n", vec_text(arm.gravity(q)));
}

}  // namespace

void add_describe_command(CLI::App& app, DescribeOptions& options) {
  CLI::App* d = app.add_subcommand(
      "describe", "Show the chain fdcmac takes out of a URDF robot description: masses, inertias, limits, M, G");
  d->footer(
      "The description is loaded as `arm.description` is in a run: the same chain keys and the same\n"
      "checks (a refused description exits 2 with the reason). Mesh files are never opened.\n"
      "Exit status: 0 described, 2 bad command line or a refused description.");
  d->add_option("description", options.description, "A URDF robot description file")->required();
  d->add_option("--base", options.base, "The chain's base link (default: the root link)")->type_name("LINK");
  d->add_option("--tip", options.tip, "The chain's tip link, the tool frame (default: the one leaf after every movable joint)")
      ->type_name("LINK");
  d->add_flag("--lump-past-tip", options.lump_past_tip, "Lump the links below the tip (fingers) into the tip body");
  d->add_option("--q", options.q, "The pose for M and G: one angle per movable joint, comma-separated (default 0)")
      ->delimiter(',')
      ->type_name("RAD,...");
  d->add_option("--gravity", options.gravity, "Gravity along the base's -z, m/s^2")->capture_default_str();
}

int describe_command(const DescribeOptions& options) {
  try {
    if (!std::isfinite(options.gravity)) throw ConfigError(fmt::format("--gravity: expected a finite number, got {}", options.gravity));
    UrdfChainSelection chain;
    chain.base = options.base;
    chain.tip = options.tip;
    chain.lump_past_tip = options.lump_past_tip;
    const auto arm = UrdfArm::from_file(options.description, Eigen::Vector3d(0.0, 0.0, -options.gravity), chain);
    if (!options.q.empty() && options.q.size() != static_cast<std::size_t>(arm->joints())) {
      throw ConfigError(fmt::format("--q: expected {} angles (one per movable joint of {}), got {}", arm->joints(),
                                    options.description, options.q.size()));
    }
    for (double x : options.q) {
      if (!std::isfinite(x)) throw ConfigError(fmt::format("--q: expected finite angles, got {}", x));
    }
    DescribeOptions o = options;
    if (o.q.empty()) o.q.assign(static_cast<std::size_t>(arm->joints()), 0.0);
    print_report(*arm, o);
  } catch (const ConfigError& e) {
    print_err("fdcmac: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    print_err("fdcmac: error: {}: out of memory while loading the robot description\n", options.description);
    return kExitBadInput;
  } catch (const std::exception& e) {
    print_err("fdcmac: error: {}: {}\n", options.description, e.what());
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace fdcmac::cli
