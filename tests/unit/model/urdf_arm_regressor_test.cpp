// Tests for ChainRegressor (model/urdf_arm_regressor.cpp), the numerically built regressor of
// Slotine–Li on n joints: Y θ = M a + C v + G with the Christoffel C, checked against the
// two-link closed form (arm.hpp's M, F, G, whose F is the Christoffel form), against KDL's own
// M, V, G on the three-link arm and the UR5, against a Christoffel C built from finite
// differences of M, and Ṁ − 2C skew-symmetric.
#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "reference_data.hpp"
#include "robot_files.hpp"

#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_regressor_chain.hpp"
#include "fdcmac/model/urdf_arm.hpp"

using fdcmac::MatX;
using fdcmac::UrdfArm;
using fdcmac::VecX;
using fdcmac::test::check_close;
using fdcmac::test::robot;

namespace {

struct RegressorState {
  VecX q, dq, v, a;
};

std::vector<RegressorState> regressor_states(int n, int count, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> angle(-3.1, 3.1), rate(-2.0, 2.0);
  std::vector<RegressorState> out;
  for (int s = 0; s < count; ++s) {
    RegressorState x{VecX(n), VecX(n), VecX(n), VecX(n)};
    for (int i = 0; i < n; ++i) {
      x.q(i) = angle(gen);
      x.dq(i) = rate(gen);
      x.v(i) = rate(gen);
      x.a(i) = 3.0 * rate(gen);
    }
    out.push_back(x);
  }
  return out;
}

// The Christoffel matrix from central differences of M (step h):
//   C_ij = Σ_k ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i) q̇_k
MatX christoffel_by_differences(const UrdfArm& arm, const VecX& q, const VecX& dq, double h) {
  const int n = arm.joints();
  std::vector<MatX> dm(static_cast<std::size_t>(n));  // ∂M/∂q_k
  for (int k = 0; k < n; ++k) {
    VecX up = q, down = q;
    up(k) += h;
    down(k) -= h;
    dm[static_cast<std::size_t>(k)] = (arm.mass_matrix(up) - arm.mass_matrix(down)) / (2.0 * h);
  }
  MatX c = MatX::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        const auto K = static_cast<std::size_t>(k), J = static_cast<std::size_t>(j), I = static_cast<std::size_t>(i);
        c(i, j) += 0.5 * (dm[K](i, j) + dm[J](i, k) - dm[I](j, k)) * dq(k);
      }
    }
  }
  return c;
}

// C(q, q̇) from the regressor: column j is Y(q, q̇, e_j, 0) θ − Y(q, q̇, 0, 0) θ (which is G).
MatX christoffel_of(const fdcmac::ChainRegressor& y, const VecX& theta, const VecX& q, const VecX& dq) {
  const int n = y.joints();
  const VecX zero = VecX::Zero(n);
  const VecX g = y(q, dq, zero, zero) * theta;
  MatX c(n, n);
  for (int j = 0; j < n; ++j) c.col(j) = y(q, dq, VecX::Unit(n, j), zero) * theta - g;
  return c;
}

}  // namespace

TEST_CASE("the regressor of two_link.urdf is the closed form M a + F v + G", "[urdf_regressor]") {
  for (const double gravity : {0.0, 9.81}) {
    const auto arm = UrdfArm::from_file(robot("two_link.urdf"), Eigen::Vector3d(0.0, -gravity, 0.0));
    const fdcmac::Arm closed(fdcmac::ArmParams{0.6, 0.6, 1.0, 1.0, gravity});
    const fdcmac::ChainRegressor y = arm->regressor();
    REQUIRE(y.joints() == 2);
    REQUIRE(y.parameters() == 10 * 3);  // link1, link2 and the (massless) tool segment
    for (const RegressorState& x : regressor_states(2, 20, 11)) {
      CAPTURE(x.q.transpose(), x.dq.transpose(), x.v.transpose(), gravity);
      const fdcmac::Vec2 q = x.q, dq = x.dq, v = x.v, a = x.a;
      const fdcmac::Vec2 expected = closed.mass_matrix(q) * a + closed.coriolis_matrix(q, dq) * v + closed.gravity_vector(q);
      check_close(y(x.q, x.dq, x.v, x.a) * y.parameters_of_arm(), expected, 1e-12, 1e-12);
    }
  }
}

TEST_CASE("Y θ of the arm is KDL's M a + V + G on the three-link arm and the UR5", "[urdf_regressor]") {
  const std::pair<const char*, Eigen::Vector3d> arms[] = {{"three_link_planar.urdf", {0.0, -9.81, 0.0}},
                                                          {"ur5.urdf", {0.0, 0.0, -9.81}}};
  for (const auto& [file, g] : arms) {
    CAPTURE(file);
    for (const double payload : {0.0, 1.5}) {
      const auto arm = UrdfArm::from_file(robot(file), g)->with_payload(payload);
      const auto& urdf = dynamic_cast<const UrdfArm&>(*arm);
      const fdcmac::ChainRegressor y = urdf.regressor();
      const VecX theta = y.parameters_of_arm();
      const int n = urdf.joints();
      for (const RegressorState& x : regressor_states(n, 10, 23)) {
        CAPTURE(x.q.transpose(), x.dq.transpose(), payload);
        // v = q̇: the inverse dynamics M a + V(q, q̇) + G(q), from KDL's ChainDynParam.
        const VecX expected = urdf.mass_matrix(x.q) * x.a + urdf.coriolis_centrifugal(x.q, x.dq) + urdf.gravity(x.q);
        check_close(y(x.q, x.dq, x.dq, x.a) * theta, expected, 1e-11, 1e-12);
        // q̇ = v = 0: M a + G, the mass matrix column by column.
        const VecX zero = VecX::Zero(n);
        for (int j = 0; j < n; ++j) {
          check_close(y(x.q, zero, zero, VecX::Unit(n, j)) * theta - urdf.gravity(x.q), urdf.mass_matrix(x.q).col(j), 1e-11, 1e-12);
        }
      }
    }
  }
}

TEST_CASE("the regressor's C is the Christoffel form and Mdot − 2C is skew-symmetric", "[urdf_regressor]") {
  for (const char* file : {"three_link_planar.urdf", "ur5.urdf"}) {
    CAPTURE(file);
    const auto arm = UrdfArm::from_file(robot(file), Eigen::Vector3d::Zero());
    const fdcmac::ChainRegressor y = arm->regressor();
    const VecX theta = y.parameters_of_arm();
    const int n = arm->joints();
    const double h = 1e-5;
    for (const RegressorState& x : regressor_states(n, 6, 31)) {
      CAPTURE(x.q.transpose(), x.dq.transpose());
      const MatX c = christoffel_of(y, theta, x.q, x.dq);
      // Against the Christoffel symbols of finite-differenced M (error O(h²)·|M'''|, ~1e-9).
      check_close(c, christoffel_by_differences(*arm, x.q, x.dq, h), 1e-7, 1e-7);
      // C v by polarisation against C (built from unit v) times v: linear in v.
      check_close(y(x.q, x.dq, x.v, VecX::Zero(n)) * theta, c * x.v, 1e-11, 1e-12);
      // Ṁ along q̇ by a central difference; Ṁ − 2C skew: its symmetric part vanishes.
      const MatX mdot = (arm->mass_matrix(x.q + h * x.dq) - arm->mass_matrix(x.q - h * x.dq)) / (2.0 * h);
      const MatX n_matrix = mdot - 2.0 * c;
      CHECK((n_matrix + n_matrix.transpose()).cwiseAbs().maxCoeff() < 1e-7 * (1.0 + mdot.cwiseAbs().maxCoeff()));
      // And it is not trivially so: C itself is not skew.
      CHECK((c + c.transpose()).cwiseAbs().maxCoeff() > 1e-3);
    }
  }
}

TEST_CASE("the regressor's parameters are the segments' inertias about their origins", "[urdf_regressor]") {
  // two_link.urdf: point masses 0.6 kg at the far end (1, 0, 0) of each 1 m link, so per link
  // m = 0.6, m·c = (0.6, 0, 0), I about the origin = m (|c|² 1 − c cᵀ) = diag(0, 0.6, 0.6).
  const auto arm = UrdfArm::from_file(robot("two_link.urdf"), Eigen::Vector3d::Zero());
  const fdcmac::ChainRegressor y = arm->regressor();
  REQUIRE(y.parameter_names().size() == 30);
  for (int s = 0; s < 2; ++s) {
    const VecX link = y.parameters_of_arm().segment(10 * s, 10);
    VecX expected(10);
    expected << 0.6, 0.6, 0, 0, 0, 0, 0, 0.6, 0, 0.6;
    check_close(link, expected, 1e-12, 1e-12);
  }
  CHECK(y.parameters_of_arm().tail(10).cwiseAbs().maxCoeff() == 0.0);  // the tool segment
  CHECK(y.parameter_names()[10] == "link2_m_kg");
  CHECK(y.parameter_names()[29] == "tool_izz_kg_m2");
  // The payload adds its mass at the tool frame's origin: only the last segment's m changes.
  const auto loaded_arm = arm->with_payload(2.0);
  const auto loaded = dynamic_cast<const UrdfArm&>(*loaded_arm).regressor();
  VecX diff = loaded.parameters_of_arm() - y.parameters_of_arm();
  CHECK(diff(20) == Approx(2.0));
  diff(20) = 0.0;
  CHECK(diff.cwiseAbs().maxCoeff() < 1e-14);
  CHECK_THROWS_AS(y(VecX::Zero(3), VecX::Zero(2), VecX::Zero(2), VecX::Zero(2)), std::invalid_argument);
}

TEST_CASE("the regressor's recursion equals KDL column by column on every shipped robot", "[urdf_regressor]") {
  // regressor() (the Newton–Euler recursion in the inertial parameters) against
  // regressor_kdl() (column k: KDL's RNE on the chain whose only inertia is the unit parameter
  // e_k, C by polarisation): every entry of Y, with and without gravity and payload, at states
  // with q̇ ≠ v (the Coriolis form's two arguments apart) and with v = q̇.
  struct Case {
    const char* file;
    Eigen::Vector3d g;
    const char* tip;  // "": the default
  };
  const Case arms[] = {{"two_link.urdf", {0.0, -9.81, 0.0}, ""},        {"three_link_planar.urdf", {0.0, -9.81, 0.0}, ""},
                       {"three_link_gripper.urdf", {0.0, 0.0, -9.81}, "hand"}, {"ur5.urdf", {0.0, 0.0, -9.81}, ""},
                       {"ur5_ros_industrial.urdf", {0.0, 0.0, -9.81}, ""},  {"kinova_gen3_6dof.urdf", {0.0, 0.0, -9.81}, ""},
                       {"kinova_gen3_7dof.urdf", {0.0, 0.0, -9.81}, ""},    {"franka_panda.urdf", {0.0, 0.0, -9.81}, "panda_link8"}};
  for (const auto& [file, g, tip] : arms) {
    UrdfArm::Selection selection;
    selection.tip = tip;
    for (const bool gravity : {false, true}) {
      for (const double payload : {0.0, 1.5}) {
        CAPTURE(file, gravity, payload);
        const auto arm = UrdfArm::from_file(robot(file), gravity ? g : Eigen::Vector3d::Zero(), selection)->with_payload(payload);
        const auto& urdf = dynamic_cast<const UrdfArm&>(*arm);
        const fdcmac::ChainRegressor fast = urdf.regressor(), kdl = urdf.regressor_kdl();
        REQUIRE(fast.parameters() == kdl.parameters());
        CHECK(fast.parameters_of_arm() == kdl.parameters_of_arm());
        CHECK(fast.parameter_names() == kdl.parameter_names());
        for (const RegressorState& x : regressor_states(urdf.joints(), 4, 41)) {
          CAPTURE(x.q.transpose(), x.dq.transpose(), x.v.transpose(), x.a.transpose());
          const MatX expected = kdl(x.q, x.dq, x.v, x.a);
          // Entries of Y are up to ~1e2 (N·m per kg of a far segment at 3 rad/s²); rounding of
          // two different orders of summation, ~1e-15 of the largest.
          const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
          CHECK((fast(x.q, x.dq, x.v, x.a) - expected).cwiseAbs().maxCoeff() < 1e-13 * scale);
          CHECK((fast(x.q, x.dq, x.dq, x.a) - kdl(x.q, x.dq, x.dq, x.a)).cwiseAbs().maxCoeff() < 1e-13 * scale);
        }
      }
    }
  }
}
