// The signals a forward CMAC can take as inputs, on an arm of n joints (ch. 7.1 for n = 2;
// issue 15): per joint k = 1 … n the measured q_k, q̇_k and the reference q_kd, q̇_kd, q̈_kd,
// named `q3`, `dq3`, `q3d`, `dq3d`, `ddq3d`.
//
// A signal's index in the controller's signal vector is kind·n + (k − 1), kinds in the order
// q, dq, qd, dqd, ddqd — for n = 2 the thesis's order q1 q2 dq1 dq2 q1d q2d dq1d dq2d ddq1d
// ddq2d — so CmacNetwork reads its inputs through one table look-up.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fdcmac/control/controller.hpp"

namespace fdcmac {

enum class CmacSignalKind { q, dq, qd, dqd, ddqd };
inline constexpr int kCmacSignalKinds = 5;

struct CmacSignal {
  CmacSignalKind kind = CmacSignalKind::q;
  int joint = 1;  // 1-based, as in the name
  bool operator==(const CmacSignal& o) const { return kind == o.kind && joint == o.joint; }
};

std::string joint_signal_name(const CmacSignal& s);
// The signal this name denotes, whatever the joint count (`q7` parses; joint 0 or a missing
// number does not); std::nullopt when the name is not of the five forms.
std::optional<CmacSignal> parse_joint_signal(const std::string& name);
// Index in the signal vector of an arm with `joints` joints (see the header comment).
inline int joint_signal_index(const CmacSignal& s, int joints) { return static_cast<int>(s.kind) * joints + (s.joint - 1); }
// Every signal of an arm with `joints` joints, in index order (for n = 2 the two-link ten).
std::vector<std::string> all_joint_signal_names(int joints);
// The default inputs of a network on an n-joint arm: all 5n signals when they fit a CMAC's
// input limit (n ≤ 3), else the measured state q1…qn, dq1…dqn (2n; M⁻¹ depends on q and
// M⁻¹(V + G) on q, q̇ only).
std::vector<std::string> default_joint_signal_names(int joints);
// Default domain of a signal: for n = 2 SPEC §5's (q1, q1d ∈ [0, π]; q2, q2d ∈ [−π, 0]), so the
// thesis configs run the same on the two-link arm from any source; for other n every angle
// ∈ [−π, π]; rates and accelerations ∈ [−1, 1] (rad/s, rad/s²) for every n.
std::pair<double, double> default_joint_signal_domain(const CmacSignal& s, int joints);

// The signal vector of `in` (5n values in index order) into `out`, which holds ≥ 5n doubles.
// Two joints: the ten values inline (the forward CMAC's every control step).
inline void joint_signal_values(const ControlInput& in, double* out) {
  const double all[10] = {in.q(0),      in.q(1),      in.dq(0),     in.dq(1),      in.ref.q(0),
                          in.ref.q(1),  in.ref.dq(0), in.ref.dq(1), in.ref.ddq(0), in.ref.ddq(1)};
  for (int i = 0; i < 10; ++i) out[i] = all[i];
}
void joint_signal_values(const ControlInputT<ArmDynamics>& in, double* out);

// The indices in the signal vector of `signals` on an arm of `joints` joints. Throws
// std::invalid_argument naming the first signal whose joint is beyond the arm's (`which`: the
// network, for the message).
std::vector<int> joint_signal_indices(const std::vector<CmacSignal>& signals, int joints, const char* which);

}  // namespace fdcmac
