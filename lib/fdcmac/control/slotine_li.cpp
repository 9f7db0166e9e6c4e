#include "fdcmac/control/slotine_li.hpp"

#include <cmath>
#include <stdexcept>

namespace fdcmac {
SlotineLi::SlotineLi(const Arm& model, const SlotineLiParams& params)
    : params_(params),
      gravity_(model.has_gravity()),
      estimate_(model, params.adaptation, params.param_floor) {
  if (!std::isfinite(params.lambda) || !(params.lambda > 0.0)) throw std::invalid_argument("SlotineLi: lambda must be > 0");
  if (!params.kd.allFinite() || !(params.kd.minCoeff() > 0.0)) throw std::invalid_argument("SlotineLi: kd must be > 0");
  if (!std::isfinite(params.control_period) || !(params.control_period > 0.0)) {
    throw std::invalid_argument("SlotineLi: control_period must be > 0");
  }
}

Vec2 SlotineLi::compute(const ControlInput& in) {
  const double lambda = params_.lambda;
  const Vec2 e1 = in.q - in.ref.q;
  const Vec2 e2 = in.dq - in.ref.dq;
  s_ = e2 + lambda * e1;
  const Vec2 dq_r = in.ref.dq - lambda * e1;
  const Vec2 ddq_r = in.ref.ddq - lambda * e2;
  const ArmRegressor Y = arm_regressor(in.q, in.dq, dq_r, ddq_r, gravity_);
  const Vec2 tau = Y * estimate_.value() - params_.kd.cwiseProduct(s_);
  non_finite_torque_ = non_finite_torque_ || !tau.allFinite();
  estimate_.descend(params_.control_period, Y.transpose() * s_);  // θ̂ ← Proj(θ̂ − Tc Γ Yᵀ s)
  return tau;
}

void SlotineLi::trace_columns(ColumnSink& out) const {
  estimate_.trace_columns(out);
  out.put("s_1_rad_s", "rad/s", "the sliding variable s = e2 + Λ e1", s_(0));
  out.put("s_2_rad_s", "rad/s", "the sliding variable s = e2 + Λ e1", s_(1));
  estimate_.projected_column(out);
}

void SlotineLi::lap_columns(ColumnSink& out) const { estimate_.lap_columns(out); }

std::optional<std::string> SlotineLi::fault() const {
  if (estimate_.non_finite() || non_finite_torque_) return std::string("non-finite parameter estimate");
  return std::nullopt;
}

}  // namespace fdcmac
