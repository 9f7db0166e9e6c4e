// Iterative learning control (issue 26; Arimoto's P/D-type update with a Q-filter, as surveyed by
// Bristow, Tharayil and Alleyne, IEEE Control Systems 26(3), 2006), written once for every arm
// model type (model/arm_model.hpp). Per control step j of lap k:
//   τ_k(j) = τ_fb(j) + u_k(j)
//   τ_fb = M̂(q)(q̈d − Kv e2 − Kp e1) + V̂ + Ĝ, Kp = Kv = gain·I      (feedback: computed_torque)
//   τ_fb = −Kp e1 − Kv e2 + M̂(q) q̈d + Ĝ(q)                          (feedback: pd)
// (e1 = q − qd, e2 = q̇ − q̇d, measured; q̈d dropped with feedforward off), and at the end of the lap
//   u_{k+1}(j) = Q[ u_k(j) + Γp ε_k(j + δ) + Γd ε̇_k(j + δ) ],   ε = qd − q, ε̇ = q̇d − q̇
// with δ a whole number of control steps, indices wrapping around the lap (the reference repeats),
// and Q the zero-phase filter of control/ilc_filter.hpp over the stored lap. u_1 = 0. The lap is
// the span between two start_lap() calls of the recorder; its control steps are counted here, so
// the controller needs nothing from the simulator but the seam. docs/ilc.md: the keys and the
// monotone-convergence condition ‖Q(I − L P)‖ < 1 the learning gains must meet.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fdcmac/control/controller.hpp"
#include "fdcmac/control/ilc_filter.hpp"
#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_dynamics.hpp"

namespace fdcmac {

enum class IlcFeedback { pd, computed_torque };

struct IlcParams {
  IlcFeedback feedback = IlcFeedback::computed_torque;
  double gain = 0.5;        // computed_torque: Kp = gain·I (1/s²), Kv = gain·I (1/s)
  VecX kp, kv;              // pd: N·m/rad, N·m·s/rad, one per joint
  bool feedforward = true;  // the q̈d term of the feedback law
  VecX learning_p;          // Γp, N·m/rad, one per joint, ≥ 0
  VecX learning_d;          // Γd, N·m·s/rad, one per joint, ≥ 0
  int shift_steps = 1;      // δ, control steps, ≥ 0
  QFilterSpec q_filter;
};

template <class Model>
class IlcControllerT final : public ControllerT<Model> {
 public:
  using Vec = ArmVec<Model>;
  // Throws std::invalid_argument for gains of the wrong length or sign.
  IlcControllerT(std::unique_ptr<const Model> model, const IlcParams& params);

  Vec compute(const ControlInputT<Model>& in) override;
  void trace_columns(ColumnSink& out) const override;
  void lap_columns(ColumnSink& out) const override;
  void start_lap() override;  // the learning update from the lap just ended

 private:
  Vec feedback(const ControlInputT<Model>& in) const;

  std::unique_ptr<const Model> model_;
  IlcParams params_;
  int joints_;
  Vec kp_, kv_, gp_, gd_;
  bool learns_;
  std::vector<Vec> ff_;               // u_k(j), N·m
  std::vector<Vec> err_, derr_;       // ε_k(j), rad; ε̇_k(j), rad/s
  std::size_t step_ = 0;              // control steps so far in this lap
  Vec last_ff_;                       // u_k of the last compute()
  double ff_square_sum_ = 0.0;        // Σ‖u_k(j)‖² over the lap, N²·m²
  std::vector<std::string> trace_names_;
};

using IlcController = IlcControllerT<Arm>;
extern template class IlcControllerT<Arm>;
extern template class IlcControllerT<ArmDynamics>;

}  // namespace fdcmac
