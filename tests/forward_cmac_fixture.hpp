// Small forward_cmac set-ups shared by the controller tests: a dense network over (q1, q2) whose
// every weight a test can read, the method presets on it, and a control input on the square.
#pragma once

#include "fdcmac/control/forward_cmac.hpp"
#include "fdcmac/task/square_task.hpp"
#include "fdcmac/model/types.hpp"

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

}  // namespace fdcmac::test
