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
#include "fdcmac/model/plant_n.hpp"
#include "fdcmac/model/two_link_dynamics.hpp"
#include "reference_data.hpp"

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

// Largest change of T + U over `seconds` of the unforced plant (PlantN's RK4, step dt),
// relative to the initial kinetic energy (E0 itself may be near zero with gravity).
double energy_drift(const std::string& file, const Vector3d& g, double seconds, double dt) {
  const fdcmac::PlantN plant(UrdfArm::from_file(file, g));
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
          "link 'a' has 2 child links ('b', 'c')");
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
