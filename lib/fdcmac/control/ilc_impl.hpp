// IlcControllerT's members (control/ilc.hpp), included by the one translation unit of each
// instantiation (ilc_arm.cpp, ilc_arm_dynamics.cpp).
#pragma once

#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "fdcmac/control/ilc.hpp"

namespace fdcmac {
namespace ilc_detail {

// The model's terms the feedback laws use, for each model type.
inline int joints(const Arm&) { return 2; }
inline int joints(const ArmDynamics& m) { return m.joints(); }
inline Vec2 mass_times(const Arm& m, const Vec2& q, const Vec2& a) { return m.mass_matrix(q) * a; }
inline VecX mass_times(const ArmDynamics& m, const VecX& q, const VecX& a) { return m.mass_matrix(q) * a; }
inline Vec2 bias(const Arm& m, const Vec2& q, const Vec2& dq) { return m.bias_vector(q, dq); }
inline VecX bias(const ArmDynamics& m, const VecX& q, const VecX& dq) { return m.bias(q, dq); }
inline Vec2 gravity(const Arm& m, const Vec2& q) { return m.has_gravity() ? m.gravity_vector(q) : Vec2::Zero(); }
inline VecX gravity(const ArmDynamics& m, const VecX& q) { return m.gravity(q); }

// A per-joint gain of `n` entries, finite and ≥ 0 (> 0 when `positive`), as the model's vector.
template <class Vec>
Vec joint_gains(const VecX& v, int n, const char* what, bool positive) {
  if (v.size() != n) throw std::invalid_argument(fmt::format("IlcController: {} has {} entries, the arm has {} joints", what, v.size(), n));
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(v(i)) || v(i) < 0.0 || (positive && v(i) == 0.0)) {
      throw std::invalid_argument(fmt::format("IlcController: {} of joint {} must be finite and {} 0, got {}", what, i + 1,
                                              positive ? ">" : "≥", v(i)));
    }
  }
  Vec out = zero_joints<Vec>(n);
  for (Eigen::Index i = 0; i < n; ++i) out(i) = v(i);
  return out;
}

}  // namespace ilc_detail

template <class Model>
IlcControllerT<Model>::IlcControllerT(std::unique_ptr<const Model> model, const IlcParams& params)
    : model_(std::move(model)), params_(params) {
  if (!model_) throw std::invalid_argument("IlcController: no model");
  joints_ = ilc_detail::joints(*model_);
  if (params.feedback == IlcFeedback::pd) {
    kp_ = ilc_detail::joint_gains<Vec>(params.kp, joints_, "kp", true);
    kv_ = ilc_detail::joint_gains<Vec>(params.kv, joints_, "kv", true);
  } else {
    if (!std::isfinite(params.gain) || !(params.gain > 0.0)) throw std::invalid_argument("IlcController: gain must be finite and > 0");
    kp_ = kv_ = zero_joints<Vec>(joints_);
  }
  gp_ = ilc_detail::joint_gains<Vec>(params.learning_p, joints_, "learning_p", false);
  gd_ = ilc_detail::joint_gains<Vec>(params.learning_d, joints_, "learning_d", false);
  if (params.shift_steps < 0) throw std::invalid_argument("IlcController: the shift must be ≥ 0 control steps");
  learns_ = (gp_.array() > 0.0).any() || (gd_.array() > 0.0).any();
  last_ff_ = zero_joints<Vec>(joints_);
  for (int i = 1; i <= joints_; ++i) trace_names_.push_back(fmt::format("ilc_ff_{}_Nm", i));
}

template <class Model>
typename IlcControllerT<Model>::Vec IlcControllerT<Model>::feedback(const ControlInputT<Model>& in) const {
  const Vec e1 = in.q - in.ref.q;
  const Vec e2 = in.dq - in.ref.dq;
  if (params_.feedback == IlcFeedback::computed_torque) {
    // As ComputedTorque writes it, so that lap 1 (u = 0) is that law to the last bit.
    const Vec ddq_ff = params_.feedforward ? Vec(in.ref.ddq) : zero_joints<Vec>(joints_);
    const Vec a = ddq_ff - params_.gain * e2 - params_.gain * e1;
    return ilc_detail::mass_times(*model_, in.q, a) + ilc_detail::bias(*model_, in.q, in.dq);
  }
  Vec tau = -kp_.cwiseProduct(e1) - kv_.cwiseProduct(e2);
  if (params_.feedforward) tau += ilc_detail::mass_times(*model_, in.q, in.ref.ddq);
  return tau + ilc_detail::gravity(*model_, in.q);
}

template <class Model>
typename IlcControllerT<Model>::Vec IlcControllerT<Model>::compute(const ControlInputT<Model>& in) {
  last_ff_ = step_ < ff_.size() ? ff_[step_] : zero_joints<Vec>(joints_);
  ++step_;
  ff_square_sum_ += last_ff_.squaredNorm();
  if (learns_) {
    err_.push_back(in.ref.q - in.q);
    derr_.push_back(in.ref.dq - in.dq);
  }
  return feedback(in) + last_ff_;
}

template <class Model>
void IlcControllerT<Model>::start_lap() {
  const std::size_t n = err_.size();
  if (learns_ && n > 0) {
    // u_k + L ε_k(· + δ), then Q over the lap, one joint at a time.
    ff_.resize(n, zero_joints<Vec>(joints_));
    const std::size_t shift = static_cast<std::size_t>(params_.shift_steps) % n;
    std::vector<Vec> next(n);
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t s = (j + shift) % n;
      next[j] = ff_[j] + gp_.cwiseProduct(err_[s]) + gd_.cwiseProduct(derr_[s]);
    }
    if (params_.q_filter.kind != QFilterKind::none) {
      VecX series(static_cast<Eigen::Index>(n));
      for (int i = 0; i < joints_; ++i) {
        for (std::size_t j = 0; j < n; ++j) series(static_cast<Eigen::Index>(j)) = next[j](i);
        apply_q_filter(params_.q_filter, series);
        for (std::size_t j = 0; j < n; ++j) next[j](i) = series(static_cast<Eigen::Index>(j));
      }
    }
    ff_ = std::move(next);
  }
  err_.clear();
  derr_.clear();
  step_ = 0;
  ff_square_sum_ = 0.0;
}

template <class Model>
void IlcControllerT<Model>::trace_columns(ColumnSink& out) const {
  for (int i = 0; i < joints_; ++i) {
    out.put(trace_names_[static_cast<std::size_t>(i)], "N·m", "the ILC feed-forward u_k(t) of the joint, added to the feedback law's torque", last_ff_(i));
  }
}

template <class Model>
void IlcControllerT<Model>::lap_columns(ColumnSink& out) const {
  const double rms = step_ > 0 ? std::sqrt(ff_square_sum_ / static_cast<double>(step_)) : 0.0;
  out.put("rms_ilc_ff_Nm", "N·m", "RMS over the lap's control steps of ‖u_k‖, the ILC feed-forward the lap applied", rms);
}

}  // namespace fdcmac
