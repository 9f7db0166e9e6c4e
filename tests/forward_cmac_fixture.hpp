// Small forward_cmac set-ups shared by the controller tests: a dense network over (q1, q2) whose
// every weight a test can read, the method presets on it, and a control input on the square.
#pragma once

#include <memory>

#include "fdcmac/control/forward_cmac.hpp"
#include "fdcmac/model/two_link_dynamics.hpp"
#include "fdcmac/model/types.hpp"
#include "fdcmac/task/square_task.hpp"

namespace fdcmac::test {

inline CmacNetworkParams small_network(int layers = 4) {
  CmacNetworkParams n;
  n.inputs = {{CmacSignalKind::q, 1}, {CmacSignalKind::q, 2}};
  n.cmac.inputs = {{0.0, kPi, 4}, {-kPi, 0.0, 4}};
  n.cmac.layers = layers;
  n.cmac.hashed = false;
  return n;
}

inline ForwardCmacParams small_params(int method) {
  ForwardCmacParams p;
  p.gains = method_preset(method);
  p.cmac_m = small_network();
  p.cmac_f = small_network();
  return p;
}

// The reference at t, with the state offset from it.
inline ControlInput input_at(const SquareTask& task, double t, const Vec2& dq_offset = Vec2::Zero(),
                             const Vec2& q_offset = Vec2::Zero()) {
  ControlInput in;
  in.t = t;
  in.ref = task.joint(t);
  in.q = in.ref.q + q_offset;
  in.dq = in.ref.dq + dq_offset;
  return in;
}

// The two-link controller's set-up on either model type, for tests run on both instantiations
// (TEMPLATE_TEST_CASE): the closed-form Arm, or the same arm as a chain (TwoLinkDynamics).
template <class Model>
struct TwoLinkAs;
template <>
struct TwoLinkAs<Arm> {
  static Arm model(const ArmParams& p) { return Arm(p); }
  static ForwardCmacParams params(const ForwardCmacParams& p) { return p; }
  static ControlInput input(const ControlInput& in) { return in; }
};
template <>
struct TwoLinkAs<ArmDynamics> {
  static std::shared_ptr<const ArmDynamics> model(const ArmParams& p) { return std::make_shared<TwoLinkDynamics>(p); }
  static ForwardCmacParamsT<ArmDynamics> params(const ForwardCmacParams& p) {
    ForwardCmacParamsT<ArmDynamics> out;
    out.joints = 2;
    out.G1 = p.G1;
    out.G2 = p.G2;
    out.alpha = p.alpha;
    out.lyapunov_q = p.lyapunov_q;
    out.gains = p.gains;
    out.pd_floor = p.pd_floor;
    out.leakage_active_only = p.leakage_active_only;
    out.feedforward = p.feedforward;
    out.cmac_f_model_prior = p.cmac_f_model_prior;
    out.cmac_m_model_prior = p.cmac_m_model_prior;
    out.projection = p.projection;
    out.cmac_f_supervision = p.cmac_f_supervision;
    out.learning_until = p.learning_until;
    out.trained_fraction = p.trained_fraction;
    out.control_period = p.control_period;
    out.cmac_m = p.cmac_m;
    out.cmac_f = p.cmac_f;
    out.share_activation = p.share_activation;
    return out;
  }
  static ControlInputT<ArmDynamics> input(const ControlInput& in) {
    ControlInputT<ArmDynamics> out;
    out.t = in.t;
    out.q = in.q;
    out.dq = in.dq;
    out.ref.q = in.ref.q;
    out.ref.dq = in.ref.dq;
    out.ref.ddq = in.ref.ddq;
    return out;
  }
};

}  // namespace fdcmac::test
