// SlotineLiN (lib/fdcmac/control/slotine_li_n.hpp).
#include "fdcmac/control/slotine_li_n.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "fdcmac/control/joint_gains.hpp"

namespace fdcmac {

SlotineLiN::SlotineLiN(UrdfArm::Regressor regressor, VecX theta0, const SlotineLiNParams& params)
    : regressor_(std::move(regressor)), theta0_(std::move(theta0)), theta_(theta0_), params_(params) {
  const int n = regressor_.joints();
  const int p = regressor_.parameters();
  if (!std::isfinite(params.lambda) || !(params.lambda > 0.0)) throw std::invalid_argument("SlotineLiN: lambda must be > 0");
  if (!std::isfinite(params.control_period) || !(params.control_period > 0.0)) {
    throw std::invalid_argument("SlotineLiN: control_period must be > 0");
  }
  check_joint_gains(params.kd, n, "SlotineLiN", "kd");
  if (theta0_.size() != p || !theta0_.allFinite()) {
    throw std::invalid_argument(fmt::format("SlotineLiN: theta0 needs {} finite entries, got {}", p, theta0_.size()));
  }
  if (params.adaptation.size() != p || !params.adaptation.allFinite() || params.adaptation.minCoeff() < 0.0) {
    throw std::invalid_argument(fmt::format("SlotineLiN: adaptation needs {} finite entries ≥ 0, got {}", p, params.adaptation.size()));
  }
  s_ = VecX::Zero(n);
}

VecX SlotineLiN::compute(const ControlInputN& in) {
  const double lambda = params_.lambda;
  const VecX e1 = in.q - in.ref.q;
  const VecX e2 = in.dq - in.ref.dq;
  s_ = e2 + lambda * e1;
  const VecX dq_r = in.ref.dq - lambda * e1;
  const VecX ddq_r = in.ref.ddq - lambda * e2;
  const MatX y = regressor_(in.q, in.dq, dq_r, ddq_r);
  const VecX tau = y * theta_ - params_.kd.cwiseProduct(s_);
  theta_ -= params_.control_period * params_.adaptation.cwiseProduct(y.transpose() * s_);  // θ̂ ← θ̂ − Tc Γ Yᵀ s
  non_finite_ = non_finite_ || !tau.allFinite() || !theta_.allFinite();
  return tau;
}

void SlotineLiN::trace_columns(ColumnSink& out) const {
  for (Eigen::Index i = 0; i < s_.size(); ++i) {
    out.put(fmt::format("s_{}_rad_s", i + 1), "rad/s", "the sliding variable s = e2 + Λ e1", s_(i));
  }
}

void SlotineLiN::lap_columns(ColumnSink& out) const {
  double mass = 0.0;  // θ̂'s masses, every 10th entry from the first (urdf_arm.hpp's order)
  for (Eigen::Index k = 0; k < theta_.size(); k += 10) mass += theta_(k);
  out.put("mass_hat_total_kg", "kg", "Σ of the segments' estimated masses m̂ at lap end (the payload shows here)", mass);
}

std::optional<std::string> SlotineLiN::fault() const {
  if (non_finite_) return std::string("non-finite parameter estimate");
  return std::nullopt;
}

}  // namespace fdcmac
