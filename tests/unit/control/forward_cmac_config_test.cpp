// The forward_cmac config on an n-joint arm (control/forward_cmac_config.*): the same keys as
// on the two-link arm, the joint count's signals and defaults, and the n-joint errors at their
// key with file:line:column.
#include "fdcmac/control/forward_cmac_config.hpp"

#include <memory>

#include <catch2/catch.hpp>

#include "fdcmac/control/controller_registry.hpp"
#include "fdcmac/io/config_error.hpp"
#include "test_util.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;

namespace {

// `controller:` of `text`, read for an arm of `joints` joints.
ControllerSection read_controller(const std::string& text, int joints) {
  const YamlDocument doc = YamlDocument::from_string(text, "c.yaml");
  MapReader top(doc, doc.root(), "");
  MapReader ctl = top.child("controller");
  ControllerSection section;
  section.read(ctl, 1e-3, joints);
  ctl.finish();
  return section;
}

std::string error_of(const std::string& text, int joints) {
  return test::config_error_of([&] { read_controller(text, joints); });
}

// Constant M = diag(2, 3, …), bias 0: what the factory needs of an arm.
class DiagonalArm final : public ArmDynamics {
 public:
  explicit DiagonalArm(int n) : n_(n) {}
  int joints() const override { return n_; }
  std::string source() const override { return "diagonal test arm"; }
  MatX mass_matrix(const VecX&) const override {
    MatX m = MatX::Zero(n_, n_);
    for (int i = 0; i < n_; ++i) m(i, i) = 2.0 + i;
    return m;
  }
  VecX coriolis_centrifugal(const VecX&, const VecX&) const override { return VecX::Zero(n_); }
  VecX gravity(const VecX&) const override { return VecX::Zero(n_); }
  Eigen::Isometry3d tool_pose(const VecX&) const override { return Eigen::Isometry3d::Identity(); }
  MatX jacobian(const VecX&) const override { return MatX::Zero(6, n_); }
  VecX jacobian_dot_times_dq(const VecX&, const VecX&) const override { return VecX::Zero(6); }
  std::unique_ptr<ArmDynamics> with_payload(double) const override { return std::make_unique<DiagonalArm>(n_); }

 private:
  int n_;
};

}  // namespace

TEST_CASE("forward cmac config: the two-link keys give the n-joint defaults and parameters", "[forward_cmac][config]") {
  const ControllerSection s = read_controller("controller: {type: forward_cmac, method: 3, gain: 1}\n", 6);
  const ForwardCmacConfig& c = s.get<ForwardCmacConfig>();
  CHECK(c.joints == 6);
  CHECK(c.cmac_m.inputs == std::vector<std::string>{"q1", "q2", "q3", "q4", "q5", "q6", "dq1", "dq2", "dq3", "dq4", "dq5", "dq6"});
  REQUIRE(c.cmac_m.domain.size() == 12);
  CHECK(c.cmac_m.domain[0] == std::pair<double, double>(-M_PI, M_PI));
  CHECK(c.cmac_m.domain[11] == std::pair<double, double>(-1.0, 1.0));
  const ForwardCmacParamsT<ArmDynamics> p = forward_cmac_params<ArmDynamics>(c, 1e-3);
  CHECK(p.joints == 6);
  CHECK(p.G1 == MatX::Identity(6, 6));
  CHECK(p.G2 == MatX::Identity(6, 6));
  CHECK(p.lyapunov_q == MatX::Identity(12, 12));
  REQUIRE(p.gains.beta.size() == 27);
  CHECK(p.gains.beta[0] == 0.05);   // Table 4.1 method 3, C_M
  CHECK(p.gains.beta[21] == 5.0);   // C_F
  CHECK(p.gains.gamma[20] == 1000.0);
  CHECK(p.gains.nu[26] == 0.01);
  CHECK(p.cmac_m.inputs.size() == 12);
  CHECK(p.cmac_m.inputs[6] == CmacSignal{CmacSignalKind::dq, 1});

  const DiagonalArm arm(6);
  ControllerSettingT<ArmDynamics> setting;
  setting.plant = setting.nominal = &arm;
  const std::unique_ptr<ControllerT<ArmDynamics>> controller = s.make(setting);
  REQUIRE(controller != nullptr);
  CHECK(dynamic_cast<ForwardCmacT<ArmDynamics>&>(*controller).joints() == 6);

  // Three joints: all fifteen signals; listed ones by name, with their domains.
  const ControllerSection three = read_controller(
      "controller:\n  cmac_f: {inputs: [q3, dq2d, ddq1d], domain: {q3: [-1, 2]}}\n", 3);
  const ForwardCmacConfig& c3 = three.get<ForwardCmacConfig>();
  CHECK(c3.cmac_m.inputs.size() == 15);
  CHECK(c3.cmac_f.inputs == std::vector<std::string>{"q3", "dq2d", "ddq1d"});
  CHECK(c3.cmac_f.domain[0] == std::pair<double, double>(-1.0, 2.0));
  CHECK(c3.cmac_f.domain[2] == std::pair<double, double>(-1.0, 1.0));
}

TEST_CASE("forward cmac config: two joints read exactly as the two-link arm", "[forward_cmac][config]") {
  const ForwardCmacConfig two = read_controller("controller: {gain: 1}\n", 2).get<ForwardCmacConfig>();
  const ForwardCmacConfig defaults;
  CHECK(two.cmac_m.inputs == defaults.cmac_m.inputs);
  CHECK(two.cmac_m.domain == defaults.cmac_m.domain);
  std::string a, b;
  read_controller("controller: {gain: 1}\n", 2).write(a);
  ControllerSection plain;
  const YamlDocument doc = YamlDocument::from_string("controller: {gain: 1}\n", "c.yaml");
  MapReader top(doc, doc.root(), "");
  MapReader ctl = top.child("controller");
  plain.read(ctl, 1e-3);
  plain.write(b);
  CHECK(a == b);
}

TEST_CASE("forward cmac config: n-joint errors name the key, file, line and column", "[forward_cmac][config]") {
  CHECK_THAT(error_of("controller:\n  cmac_m: {inputs: [q1, q7]}\n", 6),
             Contains("c.yaml:2:") && Contains("controller.cmac_m.inputs") && Contains("got 'q7'") && Contains("dq6d"));
  CHECK_THAT(error_of("controller:\n  cmac_m: {inputs: [q1, q3]}\n", 2),
             Contains("controller.cmac_m.inputs: expected a non-empty list of distinct signal names"));
  CHECK_THAT(error_of("controller:\n  type: forward_cmac\n  g1: [[1, 0], [0, 2]]\n", 3),
             Contains("c.yaml:3:") && Contains("controller.g1") && Contains("on a 3-joint arm"));
  CHECK_THAT(error_of("controller:\n  type: forward_cmac\n  lyapunov_q: [[1,0,0,0],[0,2,0,0],[0,0,1,0],[0,0,0,1]]\n", 6),
             Contains("controller.lyapunov_q") && Contains("on a 6-joint arm"));
  CHECK_THAT(error_of("controller:\n  type: forward_cmac\n  beta: [0.1, 0.2, 0.1, 5, 5]\n", 3),
             Contains("controller.beta") && Contains("one value for C_M's columns"));
  CHECK_THAT(error_of("controller:\n  type: forward_cmac\n", 8), Contains("controller.type") && Contains("1 … 7 joints"));
  // Accepted: a uniform five-list and a number for g1 on three joints; a 2×2 g1 on two.
  CHECK(error_of("controller:\n  type: forward_cmac\n  beta: [0.1, 0.1, 0.1, 5, 5]\n  g1: 2\n", 3) == "<no error>");
  CHECK(error_of("controller:\n  type: forward_cmac\n  g1: [[1, 0], [0, 2]]\n", 2) == "<no error>");
}

TEST_CASE("forward cmac config: adaptive_ct's n-joint law needs a model from a description", "[forward_cmac][config]") {
  // Every controller type has an n-joint law now; adaptive_ct's (as slotine_li's) needs the
  // inertial parameters one by one, which only a description gives.
  const ControllerSection s = read_controller("controller: {type: adaptive_ct}\n", 3);
  const DiagonalArm arm(3);
  ControllerSettingT<ArmDynamics> setting;
  setting.plant = setting.nominal = &arm;
  CHECK_THROWS_WITH(s.make(setting), Contains("needs a model from a robot description"));
}

TEST_CASE("forward cmac config: the resolved config writes G1, G2 and Q in the n-joint form", "[forward_cmac][config]") {
  // A number s (s·I): the only form an n-joint arm reads; the written config reads back.
  std::string text;
  read_controller("controller: {type: forward_cmac, gain: 2, lyapunov_q: 3, cmac_m_prior: model}\n", 3).write(text);
  CHECK_THAT(text, Contains("g1: 2\n"));
  CHECK_THAT(text, Contains("g2: 2\n"));
  CHECK_THAT(text, Contains("lyapunov_q: 3\n"));
  CHECK_THAT(text, Contains("cmac_m_prior: model\n"));
  const ForwardCmacConfig back = read_controller(text, 3).get<ForwardCmacConfig>();
  CHECK(back.g1 == 2.0 * Mat2::Identity());
  CHECK(back.cmac_m_prior == CmacMPrior::model);
  CHECK(forward_cmac_params<ArmDynamics>(back, 1e-3).cmac_m_model_prior);
  std::string two;
  read_controller("controller: {type: forward_cmac, gain: 2}\n", 2).write(two);
  CHECK_THAT(two, Contains("g1: [[2, 0], [0, 2]]\n"));
}
