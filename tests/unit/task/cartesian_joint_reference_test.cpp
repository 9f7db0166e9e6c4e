// Tests of the Cartesian references for n-joint arms (task/arm_ik, task/path_placement,
// task/cartesian_joint_reference): the analytic planar IK against an independent closed-form FK,
// the two-link URDF arm on the thesis square against the closed-form square, SquareTask::joint (≤ 1e-9),
// the three-link and UR5 references by finite differences of q(t) against q̇d, q̈d and by the FK
// of q(t) against the placed path, and the load-time rejections (first bad time and point).
#include "fdcmac/task/cartesian_joint_reference.hpp"

#include <cmath>
#include <memory>
#include <string>

#include <catch2/catch.hpp>

#include "fdcmac/model/types.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/task/circle_path.hpp"
#include "fdcmac/task/figure_eight_path.hpp"
#include "fdcmac/task/path_placement_config.hpp"
#include "fdcmac/task/square_task.hpp"
#include "robot_files.hpp"
#include "test_paths.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using fdcmac::CartesianJointReference;
using fdcmac::PathPlacement;
using fdcmac::VecX;

namespace {

std::unique_ptr<fdcmac::UrdfArm> cjr_arm(const char* file) {
  return fdcmac::UrdfArm::from_file(fdcmac::test::robot(file), Eigen::Vector3d::Zero());
}

std::unique_ptr<fdcmac::PlaneTrajectory> cjr_square(const fdcmac::SquareTaskParams& square) {
  return fdcmac::make_plane_path(fdcmac::PathConfig{}, square);
}

std::unique_ptr<fdcmac::PlaneTrajectory> cjr_circle(Eigen::Vector2d center, double radius, double period) {
  fdcmac::CircleParams c;
  c.center = center;
  c.radius = radius;
  c.period = period;
  return fdcmac::make_circle_path(c);
}

fdcmac::SquareTaskParams cjr_centred(double x, double y) {
  fdcmac::SquareTaskParams s;
  s.center = Eigen::Vector2d(x, y);
  return s;
}

// The independent planar FK: p = Σ l_i (cos θ_i, sin θ_i), θ_i = q_1 + … + q_i (the shipped
// planar arms have no offsets and their base at the origin).
Eigen::Vector2d cjr_planar_fk(const std::vector<double>& l, const VecX& q) {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();
  double theta = 0.0;
  for (std::size_t i = 0; i < l.size(); ++i) {
    theta += q(static_cast<Eigen::Index>(i));
    p += l[i] * Eigen::Vector2d(std::cos(theta), std::sin(theta));
  }
  return p;
}

// Central differences of q(t) and q̇d(t) against q̇d(t), q̈d(t) at t (inside a smooth piece), and
// the FK of q(t) against the placed path. With h = 1e-4 s the truncation error is h²/6·|q⃛| ≲ 1e-8
// rad/s and the rounding 1e-16/h ≈ 1e-12, so the analytic IK is held to 1e-6 (q̇) and 1e-5 (q̈).
// The numerical IK stops anywhere below its tolerance 1e-10 (m, rad): q(t) is off by up to
// ~|e|/σ_min ≈ 1.4e-10/0.2 = 7e-10 rad, which the difference divides by 2h: up to 7e-6 rad/s
// (measured 1.5e-6), so its q̇ bound is 1e-5; q̇d(q) is smooth in q, so q̈ keeps 1e-5.
void cjr_check_consistency(const CartesianJointReference& ref, const fdcmac::ArmDynamics& arm, double t,
                           const Eigen::Matrix3d* tool) {
  const double dq_bound = ref.ik() == CartesianJointReference::Ik::numerical ? 1e-5 : 1e-6;
  CAPTURE(t);
  const double h = 1e-4;
  const fdcmac::JointReferenceT<fdcmac::VecX> r = ref.at(t), a = ref.at(t + h), b = ref.at(t - h);
  const VecX dq_fd = (a.q - b.q) / (2.0 * h);
  const VecX ddq_fd = (a.dq - b.dq) / (2.0 * h);
  CAPTURE(r.q.transpose(), r.dq.transpose(), dq_fd.transpose(), r.ddq.transpose(), ddq_fd.transpose());
  CHECK((dq_fd - r.dq).cwiseAbs().maxCoeff() < dq_bound);
  CHECK((ddq_fd - r.ddq).cwiseAbs().maxCoeff() < 1e-5);
  const Eigen::Isometry3d pose = arm.tool_pose(r.q);
  CHECK((pose.translation() - ref.cartesian(t).p).norm() < 1e-10);
  if (tool != nullptr) CHECK(Eigen::AngleAxisd(*tool * pose.linear().transpose()).angle() < 1e-10);
  // The Cartesian velocity and acceleration: J q̇ = [ṗ; 0], J q̈ + J̇ q̇ = [p̈; 0] in the task rows.
  // Exact IKs (planar, six joints): to rounding. The redundant reference is one integrated
  // trajectory whose task error e the feedback holds at the RK4 error, ~1e-11 m: J q̇ − ẋ = −ė
  // and J q̈ + J̇ q̇ − ẍ = −ë then measure up to 1.2e-9 m/s and 8.7e-8 m/s² (the circle below),
  // so 1e-8 and 1e-6 there.
  const bool redundant = ref.ik() == CartesianJointReference::Ik::redundant;
  const double v_bound = redundant ? 1e-8 : 1e-12, a_bound = redundant ? 1e-6 : 1e-11;
  const fdcmac::PlacedPoint x = ref.cartesian(t);
  const VecX v = arm.jacobian(r.q) * r.dq;
  const VecX acc = arm.jacobian(r.q) * r.ddq + arm.jacobian_dot_times_dq(r.q, r.dq);
  CHECK((v.head<3>() - x.dp).norm() < v_bound);
  CHECK((acc.head<3>() - x.ddp).norm() < a_bound);
  if (tool != nullptr) {
    CHECK(v.tail<3>().norm() < v_bound);
    CHECK(acc.tail<3>().norm() < a_bound);
  }
}

// The UR5 placement of the tests: under the tool at the UR home pose, which points it down
// (roll π, yaw π/2 there), started from that pose.
PathPlacement cjr_ur5_home() {
  PathPlacement p;
  p.origin = {-0.49, -0.11, 0.35};
  p.tool_orientation = {fdcmac::kPi, 0, fdcmac::kPi / 2};
  p.start = {0, -fdcmac::kPi / 2, fdcmac::kPi / 2, -fdcmac::kPi / 2, -fdcmac::kPi / 2, 0};
  return p;
}

}  // namespace

TEST_CASE("rpy_rotation is Rz(yaw) Ry(pitch) Rx(roll)", "[cartesian_joint_reference]") {
  // Hand values: yaw π/2 turns x into y; pitch π/2 turns z into x; roll π/2 turns y into z.
  const double h = fdcmac::kPi / 2;
  CHECK((fdcmac::rpy_rotation({0, 0, h}) * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm() < 1e-15);
  CHECK((fdcmac::rpy_rotation({0, h, 0}) * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm() < 1e-15);
  CHECK((fdcmac::rpy_rotation({h, 0, 0}) * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm() < 1e-15);
  // Order: roll first, then pitch, then yaw (about fixed axes): x →(roll) x →(pitch π/2) −z →(yaw) −z.
  CHECK((fdcmac::rpy_rotation({h, h, h}) * Eigen::Vector3d::UnitX() + Eigen::Vector3d::UnitZ()).norm() < 1e-15);
  // The placement: [x, y] ↦ origin + R [x, y, 0].
  PathPlacement p;
  p.origin = {0.1, 0.2, 0.3};
  p.rotation = {h, 0, 0};  // the path's plane becomes the base's x–z plane
  // Rounding only: cos(π/2) is 6e-17 in double, times entries up to 6 (measured ≤ 1e-15).
  const fdcmac::PlacedPoint x = fdcmac::place(p, fdcmac::CartesianReference{{1, 2}, {3, 4}, {5, 6}});
  CHECK((x.p - Eigen::Vector3d(1.1, 0.2, 2.3)).norm() < 1e-14);
  CHECK((x.dp - Eigen::Vector3d(3, 0, 4)).norm() < 1e-14);
  CHECK((x.ddp - Eigen::Vector3d(5, 0, 6)).norm() < 1e-14);
}

TEST_CASE("PlanarArm reads the shipped planar arms and inverts their FK", "[cartesian_joint_reference]") {
  std::string why;
  const auto three = fdcmac::PlanarArm::from(*cjr_arm("three_link_planar.urdf"), why);
  REQUIRE(three);
  CHECK_THAT(three->length(0), WithinAbs(0.5, 1e-15));
  CHECK_THAT(three->length(1), WithinAbs(0.4, 1e-15));
  CHECK_THAT(three->length(2), WithinAbs(0.3, 1e-15));
  const auto two = fdcmac::PlanarArm::from(*cjr_arm("two_link.urdf"), why);
  REQUIRE(two);
  CHECK_THAT(two->length(0), WithinAbs(1.0, 1e-15));
  CHECK_FALSE(fdcmac::PlanarArm::from(*cjr_arm("ur5.urdf"), why));
  CHECK_THAT(why, Contains("2 or 3 joints"));

  // IK then the independent FK: the point, the tool angle θ3 = φ, the elbow's sign.
  for (bool positive : {false, true}) {
    for (const auto& [x, y, phi] : {std::tuple{0.6, 0.5, 0.3}, std::tuple{-0.2, 0.7, 2.0}, std::tuple{0.4, -0.3, -1.0}}) {
      CAPTURE(positive, x, y, phi);
      const VecX q = three->solve({x, y}, phi, positive);
      CHECK((cjr_planar_fk({0.5, 0.4, 0.3}, q) - Eigen::Vector2d(x, y)).norm() < 1e-14);
      CHECK_THAT(std::remainder(q.sum() - phi, 2 * fdcmac::kPi), WithinAbs(0.0, 1e-14));
      CHECK((std::sin(q(1)) > 0) == positive);
    }
  }
  CHECK_THROWS_WITH(three->solve({2.0, 0.0}, 0.0, false), Contains("out of reach"));
}

TEST_CASE("The two-link URDF arm on the thesis square agrees with the closed-form square to 1e-9", "[cartesian_joint_reference]") {
  const auto arm = cjr_arm("two_link.urdf");
  for (bool ccw : {true, false}) {
    CAPTURE(ccw);
    fdcmac::SquareTaskParams params;
    params.counter_clockwise = ccw;
    const fdcmac::SquareTask square(params, fdcmac::ArmParams{});
    const CartesianJointReference ref(*arm, cjr_square(params), PathPlacement{}, fdcmac::PathLimits{}, 1e-3);
    CHECK(ref.ik() == CartesianJointReference::Ik::analytic_planar);
    CHECK(ref.samples() == 12000);
    CHECK(ref.lap_time() == square.lap_time());
    double worst = 0.0;
    // Every tabulated sample, the samples of a later lap, and times between samples (solved).
    for (int k = 0; k < 12000; k += 7) {
      for (double t : {k * 1e-3, 12.0 * 3 + k * 1e-3, k * 1e-3 + 3.3e-4}) {
        const fdcmac::JointReferenceT<fdcmac::VecX> a = ref.at(t);
        const fdcmac::JointReference b = square.joint(t);
        worst = std::max({worst, (a.q - b.q).cwiseAbs().maxCoeff(), (a.dq - b.dq).cwiseAbs().maxCoeff(),
                          (a.ddq - b.ddq).cwiseAbs().maxCoeff()});
      }
    }
    CAPTURE(worst);
    CHECK(worst <= 1e-9);
  }
}

TEST_CASE("Three-link planar arm: the square and a circle with a fixed tool angle", "[cartesian_joint_reference]") {
  const auto arm = cjr_arm("three_link_planar.urdf");
  PathPlacement p;
  p.tool_orientation = {0, 0, 0.6};
  fdcmac::SquareTaskParams square;
  square.center = {0.55, 0.45};
  const CartesianJointReference ref(*arm, cjr_square(square), p, fdcmac::PathLimits{}, 1e-3);
  REQUIRE(ref.ik() == CartesianJointReference::Ik::analytic_planar);
  const Eigen::Matrix3d tool = fdcmac::rpy_rotation(p.tool_orientation);
  // Inside the sections (the square's p̈ jumps at their ends), on and off the samples.
  for (double t : {0.5, 1.5, 2.5004, 4.25, 7.77, 11.5}) cjr_check_consistency(ref, *arm, t, &tool);
  // The elbow-down (negative) branch throughout the lap.
  for (int k = 0; k < 12000; k += 100) CHECK(ref.at(k * 1e-3).q(1) < 0.0);

  p.elbow_positive = true;
  const CartesianJointReference up(*arm, cjr_circle({0.5, 0.4}, 0.1, 6.0), p, fdcmac::PathLimits{}, 1e-3);
  for (double t : {0.3, 1.7, 3.00005, 5.9}) cjr_check_consistency(up, *arm, t, &tool);
  for (int k = 0; k < 6000; k += 100) CHECK(up.at(k * 1e-3).q(1) > 0.0);
}

TEST_CASE("UR5: damped least squares along the square, tool pointing down", "[cartesian_joint_reference]") {
  const auto arm = cjr_arm("ur5.urdf");
  PathPlacement p = cjr_ur5_home();
  fdcmac::SquareTaskParams square;
  square.center = {0, 0};
  const CartesianJointReference ref(*arm, cjr_square(square), p, fdcmac::PathLimits{}, 1e-3);
  REQUIRE(ref.ik() == CartesianJointReference::Ik::numerical);
  const Eigen::Matrix3d tool = fdcmac::rpy_rotation(p.tool_orientation);
  for (double t : {0.5, 1.5, 2.5004, 4.25, 7.77, 11.5}) cjr_check_consistency(ref, *arm, t, &tool);
  // The branch of `start`: the solution stays near it (no joint moves by more than 1 rad).
  for (int k = 0; k < 12000; k += 100) {
    const VecX q = ref.at(k * 1e-3).q;
    CHECK((q - Eigen::Map<const VecX>(p.start.data(), 6)).cwiseAbs().maxCoeff() < 1.0);
  }
  // A vertical plane (the x–z plane through the origin) works as well.
  p.rotation = {fdcmac::kPi / 2, 0, 0};
  const CartesianJointReference vertical(*arm, cjr_circle({0, 0}, 0.08, 6.0), p, fdcmac::PathLimits{}, 1e-3);
  for (double t : {0.3, 1.7, 3.00005, 5.9}) cjr_check_consistency(vertical, *arm, t, &tool);
}

TEST_CASE("Unreachable, singular, off-plane and winding paths are refused at the first bad sample", "[cartesian_joint_reference]") {
  const auto two = cjr_arm("two_link.urdf");
  const auto three = cjr_arm("three_link_planar.urdf");
  const auto ur5 = cjr_arm("ur5.urdf");
  const fdcmac::PathLimits limits;
  fdcmac::SquareTaskParams far;
  far.center = {0, 3.0};
  CHECK_THROWS_WITH(CartesianJointReference(*two, cjr_square(far), PathPlacement{}, limits, 1e-3),
                    Contains("at t = 0 s, p = (") && Contains("out of reach"));
  // The square's far corner at 1.99 m: |sin q2| ≈ 0.2 there, so σ_min of J ≈ 0.1 < 0.2.
  fdcmac::SquareTaskParams edge;
  edge.center = {0, 1.89};
  PathPlacement strict;
  strict.min_singular_value = 0.2;
  CHECK_THROWS_WITH(CartesianJointReference(*two, cjr_square(edge), strict, limits, 1e-3), Contains("too near a singularity"));
  PathPlacement lifted;
  lifted.origin = {0, 0, 0.01};
  CHECK_THROWS_WITH(CartesianJointReference(*three, cjr_square(cjr_centred(0.55, 0.45)), lifted, limits, 1e-3),
                    Contains("at t = 0 s") && Contains("not in the arm's plane z = 0 m"));
  // A circle around the base: joint 1 gains 2π over the lap.
  CHECK_THROWS_WITH(CartesianJointReference(*three, cjr_circle({0, 0}, 0.5, 8.0), PathPlacement{}, limits, 1e-3),
                    Contains("at t = 8 s") && Contains("the lap does not close: joint 1"));
  PathPlacement tilted;
  tilted.tool_orientation = {0.1, 0, 0};
  CHECK_THROWS_AS(CartesianJointReference(*three, cjr_square(cjr_centred(0.55, 0.45)), tilted, limits, 1e-3), std::invalid_argument);
  PathPlacement ur5_far;
  ur5_far.origin = {-2.0, 0, 0.35};  // beyond the UR5's reach of about 0.95 m
  ur5_far.tool_orientation = {fdcmac::kPi, 0, fdcmac::kPi / 2};
  ur5_far.start = {0, -fdcmac::kPi / 2, fdcmac::kPi / 2, -fdcmac::kPi / 2, -fdcmac::kPi / 2, 0};
  fdcmac::SquareTaskParams at_origin;
  at_origin.center = {0, 0};
  CHECK_THROWS_WITH(CartesianJointReference(*ur5, cjr_square(at_origin), ur5_far, limits, 1e-3),
                    Contains("at t = 0 s") && Contains("the IK did not converge"));
  ur5_far.start.pop_back();
  CHECK_THROWS_AS(CartesianJointReference(*ur5, cjr_square(at_origin), ur5_far, limits, 1e-3), std::invalid_argument);
}

namespace {

// The Panda-like seven-joint arm of tests/data (its header: the Panda's kinematic chain, made-up
// inertias), at the Panda's "ready" pose, whose tool points down (roll π, yaw −π/4).
std::unique_ptr<fdcmac::UrdfArm> cjr_seven() {
  return fdcmac::UrdfArm::from_file(fdcmac::test::source_path() + "/tests/data/panda_like_7dof.urdf", Eigen::Vector3d::Zero());
}

PathPlacement cjr_seven_vertical() {
  PathPlacement p;
  p.origin = {0.3, 0.0, 0.5};
  p.rotation = {fdcmac::kPi / 2, 0, 0};  // the path's plane is the base's x–z plane: vertical
  p.tool_orientation = {fdcmac::kPi, 0, -fdcmac::kPi / 4};
  p.start = {0, -fdcmac::kPi / 4, 0, -3 * fdcmac::kPi / 4, 0, fdcmac::kPi / 2, fdcmac::kPi / 4};
  return p;
}

}  // namespace

TEST_CASE("Seven joints: a circle in a vertical plane by the redundant IK, on the path, consistent and bounded",
          "[cartesian_joint_reference]") {
  const auto arm = cjr_seven();
  const PathPlacement p = cjr_seven_vertical();
  const double period = 6.0, dt = 1e-3;
  const CartesianJointReference ref(*arm, cjr_circle({0, 0}, 0.1, period), p, fdcmac::PathLimits{}, dt);
  REQUIRE(ref.ik() == CartesianJointReference::Ik::redundant);
  REQUIRE(ref.samples() == 6000);
  CHECK(ref.settling_laps() >= 1);
  CHECK(ref.settling_laps() < 30);
  const Eigen::Matrix3d tool = fdcmac::rpy_rotation(p.tool_orientation);
  // Off the samples (RK4 from the nearest one) and on them: finite differences, FK, J q̇ = ẋ.
  for (double t : {0.3, 1.7, 3.00005, 4.2, 5.9}) cjr_check_consistency(ref, *arm, t, &tool);
  // Every sample on the path to 1e-9 m and on the tool orientation; the self-motion bounded and
  // the lap repeating, walked at the plant step over 50 laps.
  const VecX posture = Eigen::Map<const VecX>(p.start.data(), 7);
  double worst_fk = 0.0, worst_posture = 0.0, worst_step = 0.0;
  VecX previous = ref.at(0.0).q;
  for (std::int64_t k = 1; k <= 50 * 6000; ++k) {
    const double t = static_cast<double>(k) * dt;
    const fdcmac::JointReferenceT<fdcmac::VecX> r = ref.at(t);
    worst_step = std::max(worst_step, (r.q - previous).cwiseAbs().maxCoeff());
    previous = r.q;
    worst_posture = std::max(worst_posture, (r.q - posture).cwiseAbs().maxCoeff());
    if (k <= 6000) worst_fk = std::max(worst_fk, (arm->tool_pose(r.q).translation() - ref.cartesian(t).p).norm());
  }
  CAPTURE(worst_fk, worst_posture, worst_step);
  CHECK(worst_fk < 1e-9);
  // The circle (0.2 m across) needs the joints to move by tenths of a radian about the posture.
  CHECK(worst_posture < 1.0);
  // No jump at the lap's end either: a step is |q̇|·dt ≲ 1e-3 rad.
  CHECK(worst_step < 2e-3);
}

TEST_CASE("Seven joints: the self-motion is pulled toward task.placement.posture", "[cartesian_joint_reference]") {
  const auto arm = cjr_seven();
  PathPlacement p = cjr_seven_vertical();
  const auto mean_distance = [&](const CartesianJointReference& ref, const VecX& to) {
    double sum = 0.0;
    for (int k = 0; k < 60; ++k) sum += std::abs(ref.at(k * 0.1).q(2) - to(2));
    return sum / 60.0;
  };
  const VecX start = Eigen::Map<const VecX>(p.start.data(), 7);
  const CartesianJointReference near_start(*arm, cjr_circle({0, 0}, 0.1, 6.0), p, fdcmac::PathLimits{}, 1e-3);
  // Joint 3 (the Panda's elbow roll) 0.4 rad away: the self-motion follows it there.
  p.posture = p.start;
  p.posture[2] = 0.4;
  const VecX posture = Eigen::Map<const VecX>(p.posture.data(), 7);
  const CartesianJointReference pulled(*arm, cjr_circle({0, 0}, 0.1, 6.0), p, fdcmac::PathLimits{}, 1e-3);
  // The self-motion is one direction here (7 − 6): joint 3 cannot reach 0.4 rad alone without
  // the others leaving their posture, so the pull balances them: measured 0.27 of 0.4 rad left.
  CAPTURE(mean_distance(near_start, posture), mean_distance(pulled, posture));
  CHECK(mean_distance(pulled, posture) < 0.75 * mean_distance(near_start, posture));
  CHECK(mean_distance(near_start, start) < 0.1);
}

TEST_CASE("Branch checks: a start far from the lap's, and the message of an arm without an IK", "[cartesian_joint_reference]") {
  const auto ur5 = cjr_arm("ur5.urdf");
  PathPlacement p = cjr_ur5_home();
  fdcmac::SquareTaskParams square;
  square.center = {0, 0};
  CHECK_NOTHROW(CartesianJointReference(*ur5, cjr_square(square), p, fdcmac::PathLimits{}, 1e-3));
  // A start guess 1.2 rad off on the shoulder: DLS still lands on the same solution family,
  // but the lap's first sample is then more than π/4 from the start the user wrote.
  p.start[0] = 1.2;
  CHECK_THROWS_WITH(CartesianJointReference(*ur5, cjr_square(square), p, fdcmac::PathLimits{}, 1e-3),
                    Contains("at t = 0 s: the lap starts far from task.placement.start: joint 1 at") && Contains("start 1.2 rad"));
}

TEST_CASE("Branch checks: a path through the shoulder of the thesis's arm really jumps, and is refused with the angles",
          "[cartesian_joint_reference]") {
  // The thesis's arm (L1 = L2 = 1 m) at the origin is folded (q2 = π) and its shoulder angle is
  // undefined: q1 = atan2(y, x) − q2/2 (L1 = L2), and atan2(y, x) turns by π as a path passes
  // through the origin, so the IK's q1 jumps by about π in one sample while q̇1 = J⁻¹ṗ stays
  // finite on both sides (radial motion). A figure-eight centred on the origin crosses it twice,
  // so the lap still closes (the two jumps cancel) and only the branch check can see it; with
  // min_singular_value = 0 nothing else refuses it.
  const auto two = cjr_arm("two_link.urdf");
  fdcmac::FigureEightParams eight;
  eight.center = {0, 0};
  eight.half_width = 0.5;
  eight.period = 8.0;
  eight.start_angle = fdcmac::kPi / 2;  // the lap starts at (0.5, 0), away from the crossing
  PathPlacement through;
  through.min_singular_value = 0.0;
  const std::string why = [&] {
    try {
      CartesianJointReference(*two, fdcmac::make_figure_eight_path(eight), through,
                              fdcmac::PathLimits{}, 1e-3);
    } catch (const std::domain_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  }();
  CAPTURE(why);
  CHECK_THAT(why, Contains("joint 1 jumps from") && Contains("the IK changed branch (q = [") && Contains("] then ["));
  // The same path shifted 0.3 m off the origin never passes the singular point: no jump.
  eight.center = {0, 0.8};
  CHECK_NOTHROW(CartesianJointReference(*two, fdcmac::make_figure_eight_path(eight), through,
                                        fdcmac::PathLimits{}, 1e-3));
}
