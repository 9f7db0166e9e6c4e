// SlotineLiT's definitions (slotine_li.hpp), included only by the instantiation units
// slotine_li_two_link.cpp and slotine_li_serial.cpp.
#pragma once

#include "fdcmac/control/slotine_li.hpp"

namespace fdcmac {

template <class Model>
typename SlotineLiT<Model>::Vec SlotineLiT<Model>::compute(const ControlInputT<Model>& in) {
  const double lambda = params_.lambda;
  // Into members sized once (a chain's vectors then allocate nothing).
  Vec& e1 = e1_;
  Vec& e2 = e2_;
  e1 = in.q - in.ref.q;
  e2 = in.dq - in.ref.dq;
  s_ = e2 + lambda * e1;
  dq_r_ = in.ref.dq - lambda * e1;
  ddq_r_ = in.ref.ddq - lambda * e2;
  const auto& Y = regressor_(in.q, in.dq, dq_r_, ddq_r_);  // a chain's Y is its regressor's workspace
  const Vec tau = Y * estimate_.value() - params_.kd.cwiseProduct(s_);
  gradient_.noalias() = Y.transpose() * s_;
  estimate_.descend(gradient_);  // θ̂ ← Proj(θ̂ − Tc Γ Yᵀ s)
  if (estimate_.non_finite() || !tau.allFinite()) this->set_fault("non-finite parameter estimate");
  return tau;
}

template <class Model>
void SlotineLiT<Model>::trace_columns(ColumnSink& out) const {
  estimate_.trace_columns(out);
  put_joints(out, s_names_, s_, "rad/s", "the sliding variable s = e2 + Λ e1");
  estimate_.projected_column(out);
}

}  // namespace fdcmac
