// Tests for fdcmac::RigidBodyChain (lib/fdcmac/model/rigid_body_chain.hpp), the allocation-free
// M, V + G, q̈ and tool position behind UrdfArm: on every shipped robot (with and without a
// payload) against KDL's own solvers (JntToMass, ChainIdSolver_RNE, ChainFkSolverPos) and
// q̈ against M⁻¹(τ − V − G) from KDL's values, to ~1e-12; on hand-built chains against closed
// forms (a prismatic joint under gravity, a pendulum); and the allocation-free forms of
// ArmDynamics against the by-value forms; the quarter-turn placements against the full rotation.
#include "fdcmac/model/rigid_body_chain.hpp"

#include <cmath>
#include <iterator>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "robot_files.hpp"

#include "fdcmac/model/plant.hpp"
#include "fdcmac/model/two_link_dynamics.hpp"
#include "fdcmac/model/urdf_arm.hpp"

using fdcmac::BodyInertia;
using fdcmac::ChainBody;
using fdcmac::MatX;
using fdcmac::RigidBodyChain;
using fdcmac::UrdfArm;
using fdcmac::VecX;
using fdcmac::test::robot;
using Eigen::Vector3d;
using Approx = Catch::Detail::Approx;

namespace {

struct RobotCase {
  const char* file;
  Vector3d gravity;
  const char* tip;  // "": the default
};

// Every shipped description (configs/robots).
const RobotCase kRobots[] = {
    {"two_link.urdf", Vector3d(0.0, -9.81, 0.0), ""},
    {"three_link_planar.urdf", Vector3d(0.0, -9.81, 0.0), ""},
    {"three_link_gripper.urdf", Vector3d(0.0, 0.0, -9.81), "hand"},
    {"ur5.urdf", Vector3d(0.0, 0.0, -9.81), ""},
    {"ur5_ros_industrial.urdf", Vector3d(0.0, 0.0, -9.81), ""},
    {"kinova_gen3_6dof.urdf", Vector3d(0.0, 0.0, -9.81), ""},
    {"kinova_gen3_7dof.urdf", Vector3d(0.0, 0.0, -9.81), ""},
    {"franka_panda.urdf", Vector3d(0.0, 0.0, -9.81), "panda_link8"},
};

std::unique_ptr<UrdfArm> load(const RobotCase& c, const Vector3d& gravity) {
  UrdfArm::Selection selection;
  selection.tip = c.tip;
  return UrdfArm::from_file(robot(c.file), gravity, selection);
}

double relative(const MatX& a, const MatX& b) { return (a - b).norm() / std::max(1.0, b.norm()); }

// ‖a − b‖ / ‖b‖ for vectors whose norm may be small: relative to max(‖b‖, scale).
double relative_to(const VecX& a, const VecX& b, double scale) { return (a - b).norm() / std::max(scale, b.norm()); }

void check_against_kdl(const UrdfArm& arm, unsigned seed) {
  const int n = arm.joints();
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159), rate(-3.0, 3.0), torque(-20.0, 20.0);
  for (int s = 0; s < 20; ++s) {
    VecX q(n), dq(n), tau(n);
    for (int i = 0; i < n; ++i) {
      q(i) = angle(gen);
      dq(i) = rate(gen);
      tau(i) = torque(gen);
    }
    const MatX m_kdl = arm.mass_matrix_kdl(q);
    const VecX b_kdl = arm.bias_kdl(q, dq);
    const MatX m = arm.mass_matrix(q);
    CHECK(relative(m, m_kdl) < 1e-12);
    CHECK(m == m.transpose());
    CHECK(Eigen::SelfAdjointEigenSolver<MatX>(m).eigenvalues().minCoeff() > 0.0);
    CHECK(relative_to(arm.bias(q, dq), b_kdl, 1.0) < 1e-12);
    // τ = M q̈ + V + G in one RNE pass, against KDL's M and RNE.
    VecX tau_id(n);
    arm.inverse_dynamics_into(q, dq, tau, tau_id);
    CHECK(relative_to(tau_id, m_kdl * tau + b_kdl, 1.0) < 1e-12);
    // The brief's check: q̈ = M⁻¹(τ − V − G) with M, V + G from KDL.
    const VecX ddq_kdl = m_kdl.llt().solve(tau - b_kdl);
    VecX ddq(n);
    arm.forward_dynamics_into(q, dq, tau, ddq);
    CHECK(relative_to(ddq, ddq_kdl, 1.0) < 1e-12);
    CHECK((arm.tool_position(q) - arm.tool_pose(q).translation()).norm() < 1e-12);
    // M⁻¹ from the chain's own Cholesky factor, against Eigen's LLT inverse of KDL's M.
    MatX minv(n, n);
    arm.inverse_mass_matrix_into(q, minv);
    const MatX minv_kdl = m_kdl.llt().solve(MatX::Identity(n, n));
    CHECK(relative(minv, minv_kdl) < 1e-12);
    CHECK(minv == minv.transpose());
    CHECK(relative(m_kdl * minv, MatX::Identity(n, n)) < 1e-12);
  }
}

}  // namespace

TEST_CASE("RigidBodyChain M, V + G, q̈ and tool position agree with KDL on every shipped robot", "[rigid_body_chain]") {
  unsigned seed = 11;
  for (const RobotCase& c : kRobots) {
    INFO(c.file);
    const auto arm = load(c, c.gravity);
    check_against_kdl(*arm, seed++);
    const auto loaded = arm->with_payload(1.5);
    check_against_kdl(dynamic_cast<const UrdfArm&>(*loaded), seed++);
    const auto no_gravity = load(c, Vector3d::Zero());
    check_against_kdl(*no_gravity, seed++);
  }
}

TEST_CASE("RigidBodyChain: a prismatic joint carrying a point mass under gravity", "[rigid_body_chain]") {
  // One body of m = 2 kg at c = (0.1, 0, 0) sliding along its x axis, tilted 30° about the base
  // y axis: M = m, V = 0, G = −m g·a with a the slide axis in the base frame.
  const double m = 2.0, tilt = M_PI / 6.0;
  ChainBody b;
  b.R0 = Eigen::AngleAxisd(tilt, Vector3d::UnitY()).toRotationMatrix();
  b.axis = Vector3d::UnitX();
  b.prismatic = true;
  b.inertia.m = m;
  b.inertia.h = m * Vector3d(0.1, 0.0, 0.0);
  const Vector3d g(0.0, 0.0, -9.81);
  const RigidBodyChain chain({b}, Eigen::Isometry3d::Identity(), g);
  VecX q(1), dq(1), out(1);
  q << 0.3;
  dq << 1.7;
  MatX M(1, 1);
  chain.mass_matrix(q, M);
  CHECK(M(0, 0) == Approx(m).epsilon(1e-15));
  chain.bias(q, dq, out);
  const Vector3d a_base = b.R0 * Vector3d::UnitX();  // (cos 30°, 0, −sin 30°)
  CHECK(out(0) == Approx(-m * g.dot(a_base)).epsilon(1e-14));
  CHECK(out(0) == Approx(-m * 9.81 * std::sin(tilt)).epsilon(1e-14));  // gravity pulls down the slope
  CHECK((chain.tool_position(q) - 0.3 * a_base).norm() < 1e-15);
}

TEST_CASE("RigidBodyChain: a pendulum about z with a point mass, hand-computed", "[rigid_body_chain]") {
  // Link 1 revolute about z at the base, a point mass m1 at (L, 0, 0) of its frame; link 2's frame
  // at (L, 0, 0) rotating about z, a point mass m2 at (L2, 0, 0): the thesis two-link arm with
  // point masses, M = [[m1 L² + m2 (L² + L2² + 2 L L2 c2), m2 (L2² + L L2 c2)], [·, m2 L2²]],
  // V = [−m2 L L2 s2 (2 q̇1 q̇2 + q̇2²), m2 L L2 s2 q̇1²], gravity along −y: G = [(m1 + m2) g L c1 + m2 g L2 c12, m2 g L2 c12].
  const double m1 = 1.3, m2 = 0.7, L = 0.4, L2 = 0.3, gv = 9.81;
  ChainBody b1, b2;
  b1.inertia.m = m1;
  b1.inertia.h = m1 * Vector3d(L, 0.0, 0.0);
  b1.inertia.I = m1 * L * L * Vector3d(0.0, 1.0, 1.0).asDiagonal();  // point mass: I_o = m(|c|² I − c cᵀ)
  b2.p0 = Vector3d(L, 0.0, 0.0);
  b2.inertia.m = m2;
  b2.inertia.h = m2 * Vector3d(L2, 0.0, 0.0);
  b2.inertia.I = m2 * L2 * L2 * Vector3d(0.0, 1.0, 1.0).asDiagonal();
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation() = Vector3d(L2, 0.0, 0.0);
  const RigidBodyChain chain({b1, b2}, tool, Vector3d(0.0, -gv, 0.0));
  VecX q(2), dq(2), out(2);
  q << 0.4, -1.1;
  dq << 0.8, -1.5;
  const double c1 = std::cos(q(0)), c2 = std::cos(q(1)), s2 = std::sin(q(1)), c12 = std::cos(q(0) + q(1));
  MatX M(2, 2), expected(2, 2);
  chain.mass_matrix(q, M);
  expected << m1 * L * L + m2 * (L * L + L2 * L2 + 2.0 * L * L2 * c2), m2 * (L2 * L2 + L * L2 * c2),
      m2 * (L2 * L2 + L * L2 * c2), m2 * L2 * L2;
  CHECK(relative(M, expected) < 1e-14);
  chain.bias(q, dq, out);
  VecX v(2);
  v << -m2 * L * L2 * s2 * (2.0 * dq(0) * dq(1) + dq(1) * dq(1)) + (m1 + m2) * gv * L * c1 + m2 * gv * L2 * c12,
      m2 * L * L2 * s2 * dq(0) * dq(0) + m2 * gv * L2 * c12;
  CHECK(relative_to(out, v, 1.0) < 1e-14);
  const Vector3d tip(L * c1 + L2 * c12, L * std::sin(q(0)) + L2 * std::sin(q(0) + q(1)), 0.0);
  CHECK((chain.tool_position(q) - tip).norm() < 1e-15);
}

TEST_CASE("ArmDynamics allocation-free forms equal the by-value forms", "[rigid_body_chain]") {
  const fdcmac::TwoLinkDynamics two(fdcmac::ArmParams{});  // the defaults of the seam
  const auto ur5 = UrdfArm::from_file(robot("ur5.urdf"), Vector3d(0.0, 0.0, -9.81));
  for (const fdcmac::ArmDynamics* arm : {static_cast<const fdcmac::ArmDynamics*>(&two), static_cast<const fdcmac::ArmDynamics*>(ur5.get())}) {
    const int n = arm->joints();
    const VecX q = VecX::LinSpaced(n, 0.3, -0.9), dq = VecX::LinSpaced(n, -1.0, 0.5), tau = VecX::LinSpaced(n, 2.0, -1.0);
    MatX m(n, n);
    VecX b(n), ddq(n);
    arm->mass_matrix_into(q, m);
    arm->bias_into(q, dq, b);
    arm->forward_dynamics_into(q, dq, tau, ddq);
    CHECK(m == arm->mass_matrix(q));
    CHECK(b == arm->bias(q, dq));
    CHECK(relative_to(ddq, arm->mass_matrix(q).llt().solve(tau - arm->bias(q, dq)), 1.0) < 1e-15);
    if (arm == &two) {
      CHECK(arm->tool_position(q) == arm->tool_pose(q).translation());  // the seam's default
    } else {
      // The chain carries the tool point inwards (p ← p_i + R_i p); KDL's pose multiplies the
      // frames outwards: the same point to rounding.
      CHECK((arm->tool_position(q) - arm->tool_pose(q).translation()).norm() <= 4e-16 * arm->tool_pose(q).translation().norm());
    }
  }
}

TEST_CASE("plant on a chain: step_in_place equals rk4_step's arithmetic through step", "[rigid_body_chain]") {
  fdcmac::PlantT<fdcmac::ArmDynamics> plant(UrdfArm::from_file(robot("ur5.urdf"), Vector3d(0.0, 0.0, -9.81)));
  VecX x(12);
  x << 0.1, -1.2, 1.0, -1.4, -1.57, 0.0, 0.2, -0.1, 0.3, 0.0, 0.5, -0.4;
  const VecX tau = VecX::LinSpaced(6, 5.0, -1.0);
  // The classical RK4 written out here on the plant's own state_derivative.
  const double dt = 1e-3;
  const VecX k1 = plant.state_derivative(x, tau);
  const VecX k2 = plant.state_derivative(x + 0.5 * dt * k1, tau);
  const VecX k3 = plant.state_derivative(x + 0.5 * dt * k2, tau);
  const VecX k4 = plant.state_derivative(x + dt * k3, tau);
  const VecX expected = x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  VecX y = x;
  plant.step_in_place(y, dt, tau);
  CHECK((y - expected).norm() <= 1e-15 * expected.norm());
  CHECK(plant.step(x, dt, tau) == y);
}

TEST_CASE("RigidBodyChain reuses a placement only for the same q", "[rigid_body_chain]") {
  // Calls alternating between q1, q2 and q3 (and a NaN q between) give what a fresh arm gives at
  // each q: a kept placement (of the last two q), its factor of M and its V + G (kept for the
  // last q̇) never leak into a call at another q or q̇.
  const auto arm = UrdfArm::from_file(robot("ur5.urdf"), Vector3d(0.0, 0.0, -9.81));
  const auto fresh = [] { return UrdfArm::from_file(robot("ur5.urdf"), Vector3d(0.0, 0.0, -9.81)); };
  const VecX q1 = VecX::LinSpaced(6, 0.3, -0.9), q2 = VecX::LinSpaced(6, -1.2, 0.4), dq = VecX::LinSpaced(6, -1.0, 0.5);
  const VecX nan = VecX::Constant(6, std::numeric_limits<double>::quiet_NaN());
  const VecX tau = VecX::LinSpaced(6, 3.0, -1.0);
  const VecX q3 = VecX::LinSpaced(6, 0.7, 0.1);
  const VecX dq2 = VecX::LinSpaced(6, 0.4, -0.2);
  for (const VecX* q : {&q1, &q2, &q1, &q2, &q3, &q1, &nan, &q1, &q1, &q3, &q2, &q3}) {
    MatX m(6, 6), m_fresh(6, 6), minv(6, 6), minv_fresh(6, 6);
    VecX b(6), b_fresh(6), a(6), a_fresh(6), a2(6), a2_fresh(6);
    arm->mass_matrix_into(*q, m);
    arm->inverse_mass_matrix_into(*q, minv);
    arm->bias_into(*q, dq, b);
    arm->forward_dynamics_into(*q, dq, tau, a);
    arm->forward_dynamics_into(*q, dq2, tau, a2);
    fresh()->mass_matrix_into(*q, m_fresh);
    fresh()->inverse_mass_matrix_into(*q, minv_fresh);
    fresh()->bias_into(*q, dq, b_fresh);
    fresh()->forward_dynamics_into(*q, dq, tau, a_fresh);
    fresh()->forward_dynamics_into(*q, dq2, tau, a2_fresh);
    if (q == &nan) {
      CHECK(m.hasNaN());
      CHECK(b.hasNaN());
      continue;
    }
    CHECK(m == m_fresh);
    CHECK(minv == minv_fresh);
    CHECK(b == b_fresh);
    CHECK(a == a_fresh);
    CHECK(a2 == a2_fresh);
    CHECK(a2 != a);
    CHECK(arm->tool_position(*q) == fresh()->tool_position(*q));
  }
}

TEST_CASE("RigidBodyChain q̈ of two_link.urdf is the closed form's", "[rigid_body_chain]") {
  // M⁻¹ (τ − V − G) with the closed-form M, V, G (arm.hpp), with and without gravity and payload.
  for (const double g : {0.0, 9.81}) {
    for (const double payload : {0.0, 1.3}) {
      const auto urdf = UrdfArm::from_file(robot("two_link.urdf"), Vector3d(0.0, -g, 0.0))->with_payload(payload);
      const auto closed = fdcmac::TwoLinkDynamics(fdcmac::ArmParams{0.6, 0.6, 1.0, 1.0, g}).with_payload(payload);
      std::mt19937 gen(5);
      std::uniform_real_distribution<double> angle(-3.1, 3.1), rate(-3.0, 3.0);
      for (int s = 0; s < 20; ++s) {
        VecX q(2), dq(2), tau(2), ddq(2);
        q << angle(gen), angle(gen);
        dq << rate(gen), rate(gen);
        tau << 4.0 * rate(gen), 4.0 * rate(gen);
        urdf->forward_dynamics_into(q, dq, tau, ddq);
        const VecX expected = closed->mass_matrix(q).llt().solve(tau - closed->bias(q, dq));
        CHECK(relative_to(ddq, expected, 1.0) < 1e-12);
      }
    }
  }
}

TEST_CASE("RigidBodyChain: quarter-turn placements agree with the full rotation a hair away", "[rigid_body_chain]") {
  // A body whose R0 (in the chain's turned frames) is a quarter turn about x, y or z (or none) is
  // placed by Rz(q) and a signed permutation; the same chain with every R0 turned by a further
  // 1e-13 rad goes through the full 3×3 rotation. Over every pair of quarter turns on bodies 2
  // and 3, with revolute axes along ±x, ±y, ±z, M, V + G, q̈ and the tool point agree to
  // 1e-11 of their size (the turn itself moves them by ~1e-13).
  using Eigen::AngleAxisd;
  using Eigen::Matrix3d;
  const Matrix3d turns[] = {Matrix3d::Identity(),
                            AngleAxisd(M_PI / 2, Vector3d::UnitX()).toRotationMatrix(),
                            AngleAxisd(-M_PI / 2, Vector3d::UnitX()).toRotationMatrix(),
                            AngleAxisd(M_PI / 2, Vector3d::UnitY()).toRotationMatrix(),
                            AngleAxisd(-M_PI / 2, Vector3d::UnitY()).toRotationMatrix(),
                            AngleAxisd(M_PI / 2, Vector3d::UnitZ()).toRotationMatrix(),
                            AngleAxisd(-M_PI / 2, Vector3d::UnitZ()).toRotationMatrix()};
  const Vector3d axes[] = {Vector3d::UnitZ(), Vector3d::UnitX(), -Vector3d::UnitY(), Vector3d::UnitY(), -Vector3d::UnitZ()};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto body = [&](const Matrix3d& r0, const Vector3d& axis) {
    ChainBody b;
    b.R0 = r0;
    b.p0 = 0.3 * Vector3d(u(rng), u(rng), u(rng));
    b.axis = axis;
    b.inertia.m = 1.5 + u(rng);
    const Vector3d c = 0.2 * Vector3d(u(rng), u(rng), u(rng));
    b.inertia.h = b.inertia.m * c;
    const Matrix3d ic = Vector3d(0.02, 0.03, 0.04).asDiagonal();  // about the COM, then moved to the origin
    b.inertia.I = ic + b.inertia.m * (c.squaredNorm() * Matrix3d::Identity() - c * c.transpose());
    return b;
  };
  const Matrix3d hair = AngleAxisd(1e-13, Vector3d(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation() = Vector3d(0.05, 0.1, 0.2);
  int chains = 0;
  for (std::size_t t1 = 0; t1 < std::size(turns); ++t1) {
    for (std::size_t t2 = 0; t2 < std::size(turns); ++t2) {
      std::vector<ChainBody> exact = {body(turns[(t1 + t2) % std::size(turns)], axes[t1 % std::size(axes)]),
                                      body(turns[t1], axes[(t1 + t2) % std::size(axes)]), body(turns[t2], axes[t2 % std::size(axes)])};
      std::vector<ChainBody> turned = exact;
      for (ChainBody& b : turned) b.R0 = b.R0 * hair;
      const RigidBodyChain a(exact, tool, Vector3d(0.0, 0.0, -9.81)), b(turned, tool, Vector3d(0.0, 0.0, -9.81));
      VecX q(3), dq(3), tau(3);
      q << u(rng), u(rng), u(rng);
      dq << u(rng), u(rng), u(rng);
      tau << u(rng), u(rng), u(rng);
      MatX ma(3, 3), mb(3, 3);
      a.mass_matrix(q, ma);
      b.mass_matrix(q, mb);
      CHECK(relative(ma, mb) < 1e-11);
      VecX va(3), vb(3), da(3), db(3);
      a.bias(q, dq, va);
      b.bias(q, dq, vb);
      CHECK(relative_to(va, vb, 1.0) < 1e-11);
      a.forward_dynamics(q, dq, tau, da);
      b.forward_dynamics(q, dq, tau, db);
      CHECK(relative_to(da, db, 1.0) < 1e-11);
      CHECK((a.tool_position(q) - b.tool_position(q)).norm() < 1e-12);
      ++chains;
    }
  }
  CHECK(chains == 49);
}
