// Tests for fdcmac::UrdfArm (lib/fdcmac/model/urdf_arm.hpp) on the shipped robots
// (configs/robots/): each against a model computed here independently of KDL — the two-link
// closed form (model/arm.hpp), the three-link planar closed form of uniform rods, a
// Denavit–Hartenberg composite of the published UR5 table — plus M symmetric positive definite,
// V from Christoffel (finite differences of the independent M), J̇q̇ against finite differences,
// energy conservation of the unforced plant (RK4), the payload and the bad-input messages.
#include "fdcmac/model/urdf_arm.hpp"

#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "robot_files.hpp"

#include "fdcmac/io/config_error.hpp"
#include "fdcmac/model/plant.hpp"
#include "fdcmac/model/two_link_dynamics.hpp"
#include "reference_data.hpp"
#include "test_paths.hpp"

using Catch::Matchers::Contains;
using fdcmac::ArmDynamics;
using fdcmac::ArmParams;
using fdcmac::ConfigError;
using fdcmac::MatX;
using fdcmac::TwoLinkDynamics;
using fdcmac::UrdfArm;
using fdcmac::VecX;
using fdcmac::test::check_close;
using Eigen::Matrix3d;
using Eigen::Vector3d;

using fdcmac::test::robot;

namespace {


const Vector3d kGravityY(0.0, -9.81, 0.0);  // the planar arms' vertical plane
const Vector3d kGravityZ(0.0, 0.0, -9.81);  // the UR5, base z up
const Vector3d kNoGravity = Vector3d::Zero();

// Reproducible joint states in [−π, π] and rates in [−2, 2] rad/s.
std::vector<std::pair<VecX, VecX>> states(int n, int count, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  std::uniform_real_distribution<double> rate(-2.0, 2.0);
  std::vector<std::pair<VecX, VecX>> out;
  for (int s = 0; s < count; ++s) {
    VecX q(n), dq(n);
    for (int i = 0; i < n; ++i) {
      q(i) = angle(gen);
      dq(i) = rate(gen);
    }
    out.emplace_back(q, dq);
  }
  return out;
}

// V = Ṁ q̇ − ½ ∇_q (q̇ᵀ M q̇) (Lagrange), both terms by central differences of an independent
// M(q): a check of KDL's V that shares nothing with it but the mass matrix's definition.
VecX christoffel_v(const std::function<MatX(const VecX&)>& mass, const VecX& q, const VecX& dq) {
  const double h = 1e-5;
  const VecX mdot_dq = (mass(q + h * dq) - mass(q - h * dq)) * dq / (2.0 * h);
  VecX grad(q.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    VecX e = VecX::Zero(q.size());
    e(i) = h;
    grad(i) = 0.5 * (dq.dot(mass(q + e) * dq) - dq.dot(mass(q - e) * dq)) / (2.0 * h);
  }
  return mdot_dq - grad;
}

// --- the three-link planar arm of uniform rods, in closed form --------------------------------
struct Rods {
  std::array<double, 3> l{0.5, 0.4, 0.3};
  std::array<double, 3> m{2.0, 1.5, 1.0};
  double g = 0.0;  // along −y
  // θ_a = q1 + … + qa; link a's COM at r_a = l_a / 2 along it.
  // Jacobian of COM k: column i (i ≤ k) = Σ_{a=i..k} ρ_a [−sin θ_a, cos θ_a], ρ_a = l_a (a < k), l_k/2.
  MatX com_jacobian(const VecX& q, int k) const {
    MatX j = MatX::Zero(2, 3);
    double theta = 0.0;
    std::array<double, 3> th{};
    for (int a = 0; a < 3; ++a) th[a] = (theta += q(a));
    for (int i = 0; i <= k; ++i) {
      for (int a = i; a <= k; ++a) {
        const double rho = a < k ? l[a] : 0.5 * l[a];
        j(0, i) += -rho * std::sin(th[a]);
        j(1, i) += rho * std::cos(th[a]);
      }
    }
    return j;
  }
  MatX mass(const VecX& q) const {
    MatX mm = MatX::Zero(3, 3);
    for (int k = 0; k < 3; ++k) {
      const MatX j = com_jacobian(q, k);
      MatX w = MatX::Zero(1, 3);
      w.leftCols(k + 1).setOnes();  // ω_k = q̇1 + … + q̇k
      mm += m[k] * j.transpose() * j + (m[k] * l[k] * l[k] / 12.0) * w.transpose() * w;
    }
    return mm;
  }
  // V = Σ m_k J_kᵀ (J̇_k q̇), J̇_k q̇ = −Σ_{a ≤ k} ρ_a ω_a² [cos θ_a, sin θ_a] (planar rotation:
  // no gyroscopic term, the angular Jacobian is constant).
  VecX coriolis(const VecX& q, const VecX& dq) const {
    VecX v = VecX::Zero(3);
    double theta = 0.0;
    double omega = 0.0;
    std::array<double, 3> th{}, w{};
    for (int a = 0; a < 3; ++a) {
      th[a] = (theta += q(a));
      w[a] = (omega += dq(a));
    }
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector2d acc = Eigen::Vector2d::Zero();
      for (int a = 0; a <= k; ++a) {
        const double rho = a < k ? l[a] : 0.5 * l[a];
        acc += -rho * w[a] * w[a] * Eigen::Vector2d(std::cos(th[a]), std::sin(th[a]));
      }
      v += m[k] * com_jacobian(q, k).transpose() * acc;
    }
    return v;
  }
  // G = −Σ m_k J_kᵀ g⃗ with g⃗ = (0, −g).
  VecX gravity(const VecX& q) const {
    VecX gv = VecX::Zero(3);
    for (int k = 0; k < 3; ++k) gv += m[k] * g * com_jacobian(q, k).row(1).transpose();
    return gv;
  }
  Eigen::Vector2d tool(const VecX& q) const {
    double theta = 0.0;
    Eigen::Vector2d p = Eigen::Vector2d::Zero();
    for (int a = 0; a < 3; ++a) {
      theta += q(a);
      p += l[a] * Eigen::Vector2d(std::cos(theta), std::sin(theta));
    }
    return p;
  }
};

// --- the UR5 from Universal Robots' published DH table --------------------------------------
struct Ur5Dh {
  std::array<double, 6> d{0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823};
  std::array<double, 6> a{0.0, -0.425, -0.39225, 0.0, 0.0, 0.0};
  std::array<double, 6> alpha{fdcmac::kPi / 2, 0.0, 0.0, fdcmac::kPi / 2, -fdcmac::kPi / 2, 0.0};
  std::array<double, 6> m{3.7, 8.393, 2.275, 1.219, 1.219, 0.1879};
  std::array<Vector3d, 6> com{Vector3d(0, -0.02561, 0.00193), Vector3d(0.2125, 0, 0.11336),
                              Vector3d(0.15, 0, 0.0265),      Vector3d(0, -0.0018, 0.01634),
                              Vector3d(0, 0.0018, 0.01634),   Vector3d(0, 0, -0.001159)};
  // The file's cylinder inertias about the COM, in DH frame i's axes (not published by UR).
  std::array<Vector3d, 6> inertia{Vector3d(0.006413, 0.00666, 0.006413), Vector3d(0.0151074, 0.133886, 0.133886),
                                  Vector3d(0.004095, 0.031217, 0.031217), Vector3d(0.0016329, 0.0016329, 0.0012343),
                                  Vector3d(0.0016329, 0.0016329, 0.0012343), Vector3d(0.00020118, 0.00020118, 0.00019025)};
  // Frames 0..6: T_i = T_{i−1} Rz(q_i) Tz(d_i) Tx(a_i) Rx(α_i).
  std::array<Eigen::Isometry3d, 7> frames(const VecX& q) const {
    std::array<Eigen::Isometry3d, 7> t;
    t[0] = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 6; ++i) {
      t[i + 1] = t[i] * Eigen::AngleAxisd(q(i), Vector3d::UnitZ()) * Eigen::Translation3d(a[i], 0.0, d[i]) *
                 Eigen::AngleAxisd(alpha[i], Vector3d::UnitX());
    }
    return t;
  }
  // Geometric Jacobian (6×6) of a point p fixed to link k (1-based): columns j ≤ k.
  MatX point_jacobian(const std::array<Eigen::Isometry3d, 7>& t, const Vector3d& p, int k) const {
    MatX j = MatX::Zero(6, 6);
    for (int c = 0; c < k; ++c) {
      const Vector3d z = t[c].linear().col(2);
      j.block<3, 1>(0, c) = z.cross(p - t[c].translation());
      j.block<3, 1>(3, c) = z;
    }
    return j;
  }
  MatX mass(const VecX& q) const {
    const auto t = frames(q);
    MatX mm = MatX::Zero(6, 6);
    for (int k = 1; k <= 6; ++k) {
      const MatX j = point_jacobian(t, t[k] * com[k - 1], k);
      const Matrix3d r = t[k].linear();
      const Matrix3d i_world = r * inertia[k - 1].asDiagonal() * r.transpose();
      mm += m[k - 1] * j.topRows(3).transpose() * j.topRows(3) + j.bottomRows(3).transpose() * i_world * j.bottomRows(3);
    }
    return mm;
  }
  VecX gravity(const VecX& q, const Vector3d& g) const {
    const auto t = frames(q);
    VecX gv = VecX::Zero(6);
    for (int k = 1; k <= 6; ++k) gv -= m[k - 1] * point_jacobian(t, t[k] * com[k - 1], k).topRows(3).transpose() * g;
    return gv;
  }
};

double energy(const UrdfArm& arm, const VecX& x) {
  const int n = arm.joints();
  const VecX q = x.head(n), dq = x.tail(n);
  return 0.5 * dq.dot(arm.mass_matrix(q) * dq) + arm.potential_energy(q);
}

// Largest change of T + U over `seconds` of the unforced plant (PlantT<ArmDynamics>'s RK4, step dt),
// relative to the initial kinetic energy (E0 itself may be near zero with gravity).
double energy_drift(const std::string& file, const Vector3d& g, double seconds, double dt) {
  fdcmac::PlantT<ArmDynamics> plant(UrdfArm::from_file(file, g));
  const auto& arm = dynamic_cast<const UrdfArm&>(plant.arm());
  const int n = arm.joints();
  const auto [q0, dq0] = states(n, 1, 53).front();
  VecX x(2 * n);
  x << q0, dq0;
  const double e0 = energy(arm, x);
  const double t0 = plant.kinetic_energy(x);
  double worst = 0.0;
  const int steps = static_cast<int>(std::lround(seconds / dt));
  for (int k = 0; k < steps; ++k) {
    x = plant.step(x, dt, VecX::Zero(n));
    worst = std::max(worst, std::abs(energy(arm, x) - e0));
  }
  return worst / t0;
}

void check_spd(const MatX& m) {
  CHECK((m - m.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * m.cwiseAbs().maxCoeff());
  const Eigen::SelfAdjointEigenSolver<MatX> eig(m);
  CHECK(eig.eigenvalues().minCoeff() > 0.0);
}

}  // namespace

TEST_CASE("two_link.urdf agrees with the two-link closed form to 1e-12", "[urdf_arm]") {
  for (const Vector3d& g : {kNoGravity, kGravityY}) {
    const auto urdf = UrdfArm::from_file(robot("two_link.urdf"), g);
    const TwoLinkDynamics closed{ArmParams{0.6, 0.6, 1.0, 1.0, -g(1)}};
    REQUIRE(urdf->joints() == 2);
    CHECK(urdf->joint_names() == std::vector<std::string>{"joint1", "joint2"});
    for (const auto& [q, dq] : states(2, 20, 7)) {
      CAPTURE(q.transpose(), dq.transpose(), g(1));
      check_close(urdf->mass_matrix(q), closed.mass_matrix(q), 1e-12, 1e-12);
      check_close(urdf->coriolis_centrifugal(q, dq), closed.coriolis_centrifugal(q, dq), 1e-12, 1e-12);
      check_close(urdf->gravity(q), closed.gravity(q), 1e-12, 1e-12);
      check_close(urdf->tool_pose(q).matrix(), closed.tool_pose(q).matrix(), 1e-12, 1e-12);
      check_close(urdf->jacobian(q), closed.jacobian(q), 1e-12, 1e-12);
      check_close(urdf->jacobian_dot_times_dq(q, dq), closed.jacobian_dot_times_dq(q, dq), 1e-12, 1e-12);
      // A payload at the tool is mass added to m2 (SPEC §1).
      const auto loaded = urdf->with_payload(1.3);
      const auto closed_loaded = closed.with_payload(1.3);
      check_close(loaded->mass_matrix(q), closed_loaded->mass_matrix(q), 1e-12, 1e-12);
      check_close(loaded->bias(q, dq), closed_loaded->bias(q, dq), 1e-12, 1e-12);
    }
  }
}

TEST_CASE("three_link_planar.urdf agrees with the closed form of three uniform rods", "[urdf_arm]") {
  Rods rods;
  rods.g = 9.81;
  const auto arm = UrdfArm::from_file(robot("three_link_planar.urdf"), kGravityY);
  REQUIRE(arm->joints() == 3);
  for (const auto& [q, dq] : states(3, 20, 11)) {
    CAPTURE(q.transpose(), dq.transpose());
    const MatX m = arm->mass_matrix(q);
    check_spd(m);
    check_close(m, rods.mass(q), 1e-12, 1e-13);
    check_close(arm->coriolis_centrifugal(q, dq), rods.coriolis(q, dq), 1e-12, 1e-12);
    check_close(arm->gravity(q), rods.gravity(q), 1e-12, 1e-12);
    const Eigen::Isometry3d pose = arm->tool_pose(q);
    check_close(pose.translation().head<2>(), rods.tool(q), 1e-12, 1e-13);
    CHECK(std::abs(pose.translation()(2)) <= 1e-15);
    // The tool's planar Jacobian is the COM Jacobian of a rod-3 point at l3 instead of l3/2:
    // compare with a central difference of the closed-form tool position.
    MatX jfd(2, 3);
    for (int i = 0; i < 3; ++i) {
      VecX e = VecX::Zero(3);
      e(i) = 1e-6;
      jfd.col(i) = (rods.tool(q + e) - rods.tool(q - e)) / 2e-6;
    }
    const MatX j = arm->jacobian(q);
    check_close(j.topRows(2), jfd, 1e-8, 1e-9);
    check_close(j.row(5), MatX::Ones(1, 3), 1e-15, 1e-15);
  }
}

TEST_CASE("ur5.urdf agrees with a DH computation of the published UR5 parameters", "[urdf_arm]") {
  const Ur5Dh dh;
  const auto arm = UrdfArm::from_file(robot("ur5.urdf"), kGravityZ);
  REQUIRE(arm->joints() == 6);
  // Hand value: at q = 0 the UR5's flange is at (a2 + a3, −(d4 + d6), d1 − d5)
  // = (−0.81725, −0.19145, −0.005491) m, its z axis along −y of the base.
  const Eigen::Isometry3d home = arm->tool_pose(VecX::Zero(6));
  check_close(home.translation(), Vector3d(-0.81725, -0.19145, -0.005491), 1e-12, 1e-12);
  check_close(home.linear().col(2), Vector3d(0, -1, 0), 1e-12, 1e-12);
  // Hand value: at q = 0 the shoulder (joint 2) holds both arm links and the wrist out along
  // −x: G2 = g Σ_{k≥2} m_k x_k over the COMs' x (link 2 at a2 + 0.2125, link 3 at
  // a2 + a3 + 0.15, links 4–6 at a2 + a3).
  const double x2 = -0.425 + 0.2125, x3 = -0.425 - 0.39225 + 0.15, x456 = -0.425 - 0.39225;
  const double g2 = 9.81 * (8.393 * x2 + 2.275 * x3 + (1.219 + 1.219 + 0.1879) * x456);
  CHECK_THAT(arm->gravity(VecX::Zero(6))(1), Catch::Matchers::WithinRel(g2, 1e-12));
  for (const auto& [q, dq] : states(6, 12, 23)) {
    CAPTURE(q.transpose(), dq.transpose());
    const auto t = dh.frames(q);
    const Eigen::Isometry3d pose = arm->tool_pose(q);
    check_close(pose.matrix(), t[6].matrix(), 1e-12, 1e-12);
    check_close(arm->jacobian(q), dh.point_jacobian(t, t[6].translation(), 6), 1e-12, 1e-12);
    const MatX m = arm->mass_matrix(q);
    check_spd(m);
    check_close(m, dh.mass(q), 1e-10, 1e-12);
    check_close(arm->gravity(q), dh.gravity(q, kGravityZ), 1e-10, 1e-12);
    // The one-pass bias is V + G.
    check_close(arm->bias(q, dq), arm->coriolis_centrifugal(q, dq) + arm->gravity(q), 1e-12, 1e-12);
    check_close(arm->coriolis_centrifugal(q, dq),
                christoffel_v([&](const VecX& x) { return dh.mass(x); }, q, dq), 1e-6, 1e-7);
    // Payload: a point mass at the flange adds −m J_toolᵀ g⃗ to G.
    const auto loaded = arm->with_payload(2.0);
    const MatX jt = arm->jacobian(q).topRows(3);
    check_close(loaded->gravity(q) - arm->gravity(q), -2.0 * jt.transpose() * kGravityZ, 1e-10, 1e-11);
    check_close(loaded->mass_matrix(q) - m, 2.0 * jt.transpose() * jt, 1e-10, 1e-11);
  }
}

TEST_CASE("UrdfArm V is the Christoffel form of its own M on every shipped robot", "[urdf_arm]") {
  for (const char* name : {"two_link.urdf", "three_link_planar.urdf", "ur5.urdf"}) {
    const auto arm = UrdfArm::from_file(robot(name), kNoGravity);
    for (const auto& [q, dq] : states(arm->joints(), 5, 31)) {
      CAPTURE(name, q.transpose(), dq.transpose());
      check_close(arm->coriolis_centrifugal(q, dq),
                  christoffel_v([&](const VecX& x) { return arm->mass_matrix(x); }, q, dq), 1e-6, 1e-7);
      CHECK(arm->gravity(q).cwiseAbs().maxCoeff() == 0.0);
    }
  }
}

TEST_CASE("UrdfArm J̇q̇ agrees with a central difference of J(q(t)) q̇", "[urdf_arm]") {
  for (const char* name : {"three_link_planar.urdf", "ur5.urdf"}) {
    const auto arm = UrdfArm::from_file(robot(name), kNoGravity);
    for (const auto& [q, dq] : states(arm->joints(), 5, 41)) {
      CAPTURE(name, q.transpose(), dq.transpose());
      const double h = 1e-6;
      const VecX fd = (arm->jacobian(q + h * dq) - arm->jacobian(q - h * dq)) * dq / (2.0 * h);
      check_close(arm->jacobian_dot_times_dq(q, dq), fd, 1e-6, 1e-7);
    }
  }
}

TEST_CASE("UrdfArm unforced plant conserves T + U under RK4, with and without gravity", "[urdf_arm]") {
  for (const char* name : {"three_link_planar.urdf", "ur5.urdf"}) {
    for (const Vector3d& g : {kNoGravity, std::string(name) == "ur5.urdf" ? kGravityZ : kGravityY}) {
      CAPTURE(name, g.transpose());
      // RK4's energy error is O(dt⁴): small at 1 ms, and 16 times smaller at 0.5 ms. A V or G
      // inconsistent with T + U would leave an error that does not shrink with dt.
      const double coarse = energy_drift(robot(name), g, 2.0, 1e-3);
      const double fine = energy_drift(robot(name), g, 2.0, 0.5e-3);
      CAPTURE(coarse, fine);
      CHECK(coarse < 1e-4);
      CHECK((fine < coarse / 10.0 || coarse < 1e-10));  // measured: 3.5e-5 → 2.2e-6 (three-link, gravity)
    }
  }
}

TEST_CASE("UrdfArm rejects bad descriptions with the file and the reason", "[urdf_arm]") {
  const auto rejects = [](const std::string& xml, const std::string& what) {
    CAPTURE(xml);
    CHECK_THROWS_MATCHES(UrdfArm::from_string(xml, "robots/bad.urdf", kNoGravity), ConfigError,
                         Catch::Matchers::Predicate<ConfigError>(
                             [&](const ConfigError& e) {
                               const std::string m = e.what();
                               return m.find("robots/bad.urdf: ") == 0 && m.find(what) != std::string::npos;
                             },
                             "message names the file and " + what));
  };
  CHECK_THROWS_WITH(UrdfArm::from_file("/nonexistent/arm.urdf", kNoGravity),
                    Contains("/nonexistent/arm.urdf") && Contains("robot description"));
  rejects("<robot name='x'><link name='a'>", "not a valid URDF robot description");
  rejects("<robot name='x'><link name='a'/><joint name='j' type='revolute'><parent link='a'/><child link='b'/></joint></robot>",
          "not a valid URDF robot description");
  const std::string link = "<inertial><mass value='1'/><inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial>";
  const auto joint = [](const std::string& n, const std::string& type, const std::string& p, const std::string& c) {
    return "<joint name='" + n + "' type='" + type + "'><parent link='" + p + "'/><child link='" + c +
           "'/><axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint>";
  };
  rejects("<robot name='x'><link name='a'/><link name='b'>" + link + "</link><link name='c'>" + link + "</link>" +
              joint("j1", "continuous", "a", "b") + joint("j2", "continuous", "a", "c") + "</robot>",
          "the candidate tips: 'b' (1 of the 2 movable joints), 'c' (1 of the 2 movable joints)");
  rejects("<robot name='x'><link name='a'/><link name='b'>" + link + "</link>" + joint("j", "fixed", "a", "b") + "</robot>",
          "no movable joint");
  rejects("<robot name='x'><link name='a'/><link name='b'>" + link + "</link>" + joint("j", "floating", "a", "b") + "</robot>",
          "joint 'j' is floating");
  rejects("<robot name='x'><link name='a'/><link name='b'/>" + joint("j", "continuous", "a", "b") + "</robot>",
          "not positive definite");
  const auto arm = UrdfArm::from_file(robot("two_link.urdf"), kNoGravity);
  CHECK_THROWS_WITH(arm->mass_matrix(VecX::Zero(3)), Contains("q has 3 entries, the arm has 2 joints"));
  CHECK_THROWS_WITH(arm->with_payload(-0.1), Contains("payload must be finite and >= 0"));
}

// ---- Chains out of trees (issue 28 item 1) and the checks at load (item 2, issue 25) ----

namespace {

// M, V + G (both paths), FK and J equal, bit for bit.
void check_same_dynamics(const UrdfArm& a, const UrdfArm& b) {
  REQUIRE(a.joints() == b.joints());
  for (const auto& [q, dq] : states(a.joints(), 5, 28)) {
    CHECK(a.mass_matrix(q) == b.mass_matrix(q));
    CHECK(a.mass_matrix_kdl(q) == b.mass_matrix_kdl(q));
    CHECK(a.bias(q, dq) == b.bias(q, dq));
    CHECK(a.bias_kdl(q, dq) == b.bias_kdl(q, dq));
    CHECK(a.gravity(q) == b.gravity(q));
    CHECK(a.tool_position(q) == b.tool_position(q));
    CHECK(a.jacobian(q) == b.jacobian(q));
  }
}

std::string two_links(const std::string& inertial_b, const std::string& axis = "0 0 1") {
  return "<robot name='x'><link name='a'/><link name='b'>" + inertial_b +
         "</link><joint name='j' type='revolute'><parent link='a'/><child link='b'/><axis xyz='" + axis +
         "'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>";
}

std::string inertial(const std::string& mass, const std::string& ixx, const std::string& iyy, const std::string& izz,
                     const std::string& ixy = "0") {
  return "<inertial><mass value='" + mass + "'/><inertia ixx='" + ixx + "' ixy='" + ixy + "' ixz='0' iyy='" + iyy +
         "' iyz='0' izz='" + izz + "'/></inertial>";
}

}  // namespace

TEST_CASE("a chain taken out of a tree has the hand-pruned chain's dynamics bit for bit", "[urdf_arm]") {
  SECTION("Franka Panda: self-collision frames off the chain, tip the flange") {
    UrdfArm::Selection tip;
    tip.tip = "panda_link8";
    const auto tree = UrdfArm::from_file(robot("franka_panda.urdf"), kGravityZ, tip);
    const auto pruned = UrdfArm::from_file(fdcmac::test::source_path() + "/tests/data/franka_panda_pruned.urdf", kGravityZ);
    CHECK(tree->joints() == 7);
    CHECK(tree->tip_link() == "panda_link8");
    CHECK(tree->base_link() == "panda_link0");
    CHECK(tree->ignored_links().size() == 8);  // panda_link0_sc … panda_link7_sc
    check_same_dynamics(*tree, *pruned);
  }
  SECTION("three-link gripper: fingers past the tip ignored, rotated base frame kept") {
    UrdfArm::Selection tip;
    tip.tip = "hand";
    const auto tree = UrdfArm::from_file(robot("three_link_gripper.urdf"), kGravityZ, tip);
    const auto pruned =
        UrdfArm::from_file(fdcmac::test::source_path() + "/tests/data/three_link_gripper_pruned.urdf", kGravityZ);
    check_same_dynamics(*tree, *pruned);
    // The base frame turned by Rx(π/2) lifted 0.2 m: the arm's plane is the world's x–z plane,
    // at q = 0 the tool is at (1.2, 0, 0.2) and joint 1 lifts it: at q1 = π/2 it is at (0, 0, 1.4).
    check_close(tree->tool_position(VecX::Zero(3)), Vector3d(1.2, 0.0, 0.2), 1e-14, 1e-14);
    VecX q = VecX::Zero(3);
    q(0) = M_PI / 2;
    check_close(tree->tool_position(q), Vector3d(0.0, 0.0, 1.4), 1e-14, 1e-14);
    // Gravity (0, 0, −9.81) in the world acts in the arm's plane: G1 at q = 0 is the whole
    // arm's moment about joint 1, Σ m_i g x_i (a rigid arm held horizontal), hand included.
    const double moment = 9.81 * (2.0 * 0.25 + 1.5 * 0.7 + 1.0 * 1.05 + 0.4 * 1.22);
    CHECK(tree->gravity(VecX::Zero(3))(0) == Approx(moment).epsilon(1e-12));
  }
  SECTION("a serial description through the chain keys is the chain of the old walk") {
    UrdfArm::Selection both;
    both.base = "base";
    both.tip = "tool";
    check_same_dynamics(*UrdfArm::from_file(robot("ur5.urdf"), kGravityZ, both), *UrdfArm::from_file(robot("ur5.urdf"), kGravityZ));
  }
}

TEST_CASE("the default tip is the one leaf after every movable joint, else the candidates are listed", "[urdf_arm]") {
  // Kinova Gen3 and ROS-Industrial's UR5 are serial below their root; the tip is their end effector.
  CHECK(UrdfArm::from_file(robot("kinova_gen3_7dof.urdf"), kGravityZ)->tip_link() == "EndEffector_Link");
  CHECK(UrdfArm::from_file(robot("kinova_gen3_6dof.urdf"), kGravityZ)->tip_link() == "end_effector_link");
  const auto ur5 = UrdfArm::from_file(robot("ur5_ros_industrial.urdf"), kGravityZ);
  CHECK(ur5->tip_link() == "ee_link");
  CHECK(ur5->base_link() == "world");
  // Panda: two leaves after joint 7 (panda_link7_sc and panda_link8).
  CHECK_THROWS_WITH(UrdfArm::from_file(robot("franka_panda.urdf"), kGravityZ),
                    Contains("franka_panda.urdf: the description is a tree with no single tip below 'panda_link0'") &&
                        Contains("'panda_link7_sc' (7 of the 7 movable joints)") && Contains("'panda_link8' (7 of the 7 movable joints)"));
  // The gripper: each finger's leaf misses the other finger's joint.
  CHECK_THROWS_WITH(UrdfArm::from_file(robot("three_link_gripper.urdf"), kGravityZ),
                    Contains("'left_finger' (4 of the 5 movable joints)") && Contains("'right_finger' (4 of the 5 movable joints)"));
  UrdfArm::Selection bad;
  bad.tip = "panda_link9";
  CHECK_THROWS_WITH(UrdfArm::from_file(robot("franka_panda.urdf"), kGravityZ, bad),
                    Contains("the chain's tip 'panda_link9' is no link of the description; its links: "));
  UrdfArm::Selection above;
  above.base = "panda_link3";
  above.tip = "panda_link1";
  CHECK_THROWS_WITH(UrdfArm::from_file(robot("franka_panda.urdf"), kGravityZ, above),
                    Contains("the chain's tip 'panda_link1' does not hang below its base 'panda_link3'"));
  try {
    UrdfArm::from_file(robot("franka_panda.urdf"), kGravityZ, bad);
  } catch (const fdcmac::UrdfChainError& e) {
    CHECK(e.key() == "tip");
  }
}

TEST_CASE("a chain from a named base drops the links above it, and lump_past_tip adds the fingers to the hand", "[urdf_arm]") {
  UrdfArm::Selection sel;
  sel.base = "base";
  sel.tip = "hand";
  const auto from_base = UrdfArm::from_file(robot("three_link_gripper.urdf"), kGravityZ, sel);
  // In the base frame (turned by Rx(π/2)), gravity (0, 0, −9.81) of that frame is along the
  // joint axes: no gravity torque at all.
  CHECK(from_base->gravity(VecX::Zero(3)).norm() < 1e-12);
  check_close(from_base->tool_position(VecX::Zero(3)), Vector3d(1.2, 0.0, 0.0), 1e-14, 1e-14);
  sel.base.clear();
  sel.lump_past_tip = true;
  const auto lumped = UrdfArm::from_file(robot("three_link_gripper.urdf"), kGravityZ, sel);
  CHECK(lumped->ignored_links().empty());
  // Fingers of 0.05 kg each with COM 0.07 m past the hand frame: G1 grows by 0.1·g·1.27.
  const double moment = 9.81 * (2.0 * 0.25 + 1.5 * 0.7 + 1.0 * 1.05 + 0.4 * 1.22 + 0.1 * 1.27);
  CHECK(lumped->gravity(VecX::Zero(3))(0) == Approx(moment).epsilon(1e-12));
  const std::vector<UrdfArm::Segment> segs = lumped->segments();
  CHECK(segs.back().link == "hand");
  CHECK(segs.back().mass == Approx(0.5).epsilon(1e-15));
}

TEST_CASE("description limits: the joints' position, velocity and effort limits are read", "[urdf_arm]") {
  const auto gen3 = UrdfArm::from_file(robot("kinova_gen3_7dof.urdf"), kGravityZ);
  const auto& l = gen3->joint_limits();
  REQUIRE(l.size() == 7);
  CHECK_FALSE(l[0].position);  // continuous
  CHECK(l[0].effort == 39.0);
  CHECK(l[0].velocity == 0.8727);
  CHECK(l[1].position);
  CHECK(l[1].lower == -2.41);
  CHECK(l[1].upper == 2.41);
  CHECK(l[6].effort == 9.0);
}

TEST_CASE("a description's inertials are checked at load, naming the link and the value", "[urdf_arm][reliability]") {
  const auto refused = [](const std::string& xml, const std::string& what) {
    CAPTURE(xml);
    CHECK_THROWS_WITH(UrdfArm::from_string(xml, "bad.urdf", kNoGravity), Contains("bad.urdf: link 'b': ") && Contains(what));
  };
  refused(two_links(inertial("-1", "1", "1", "1")), "expected a mass > 0 kg (or mass 0 with a zero inertia, a massless frame), got mass -1 kg");
  refused(two_links(inertial("0", "1", "1", "1")), "got mass 0 kg with inertia [ixx 1, ixy 0, ixz 0, iyy 1, iyz 0, izz 1] kg m^2");
  refused(two_links(inertial("1", "-0.1", "1", "1")), "is not positive semi-definite (principal moments -0.1, 1, 1 kg m^2)");
  refused(two_links(inertial("1", "1", "1", "3")), "break the triangle inequality 3 > 1 + 1");
  refused(two_links(inertial("1", "1", "1", "1", "2")), "not positive semi-definite");
  // A massless frame (mass 0, inertia 0, as Kinova's end effector link) and a slender rod
  // (a zero moment about its axis) load.
  CHECK_NOTHROW(UrdfArm::from_file(robot("kinova_gen3_6dof.urdf"), kNoGravity));
  CHECK_NOTHROW(UrdfArm::from_string(two_links(inertial("1", "0", "1", "1")), "rod.urdf", kNoGravity));
  // urdfdom logs a malformed inertial and keeps the link without it: refused as malformed.
  CHECK_THROWS_WITH(UrdfArm::from_string(two_links(inertial("nan", "1", "1", "1")), "bad.urdf", kNoGravity),
                    Contains("bad.urdf: not a valid URDF robot description") && Contains("mass [nan] is not a float"));
}

TEST_CASE("hostile descriptions are refused quickly with the element named", "[urdf_arm][reliability]") {
  const std::string rod = inertial("1", "0", "1", "1");
  CHECK_THROWS_WITH(UrdfArm::from_string(two_links(rod, "0 0 0"), "bad.urdf", kNoGravity),
                    Contains("bad.urdf: joint 'j': expected a non-zero axis, got <axis xyz=\"0 0 0\"/>"));
  // A link with two parent joints: urdfdom keeps one and the links loop; refused before any walk.
  const std::string loop =
      "<robot name='x'><link name='a'/><link name='b'>" + rod + "</link><link name='c'>" + rod +
      "</link><joint name='j1' type='continuous'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/></joint>"
      "<joint name='j2' type='continuous'><parent link='b'/><child link='c'/><axis xyz='0 0 1'/></joint>"
      "<joint name='j3' type='continuous'><parent link='c'/><child link='b'/><axis xyz='0 0 1'/></joint></robot>";
  CHECK_THROWS_WITH(UrdfArm::from_string(loop, "loop.urdf", kNoGravity),
                    Contains("loop.urdf: link 'b' is the child of two joints, 'j1' and 'j3'"));
  // 30 000 joints: refused from the text, before urdfdom builds anything.
  std::string big = "<robot name='x'><link name='l0'/>";
  for (int i = 1; i <= 30000; ++i) {
    big += "<link name='l" + std::to_string(i) + "'/><joint name='j" + std::to_string(i) +
           "' type='continuous'><parent link='l" + std::to_string(i - 1) + "'/><child link='l" + std::to_string(i) +
           "'/><axis xyz='0 0 1'/></joint>";
  }
  big += "</robot>";
  CHECK_THROWS_WITH(UrdfArm::from_string(big, "big.urdf", kNoGravity),
                    Contains("big.urdf: the robot description has more than 1000 <joint> elements"));
  CHECK_THROWS_WITH(UrdfArm::from_file("", kNoGravity), Contains("expected a robot description file path, got an empty string"));
}
