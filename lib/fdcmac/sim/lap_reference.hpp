// One lap of the exact reference at the plant steps t = k·dt, k = 0 … lap_steps − 1: the joint
// reference (qd, q̇d, q̈d) and the tool's reference position. Every lap sees the same values: the
// reference is periodic and each value is the same pure function of k·dt. Up to
// kMaxTabulatedSteps steps it is tabulated once (a look-up per step); a longer lap (a small dt)
// evaluates it at each step instead, so memory does not grow with the step count (at dt = 1 µs
// a table would take 1.1 GB). Both ways give the same values bit for bit.
//
// One class for every arm model type (model/arm_model.hpp): on the two-link arm from a Path
// (its joint reference and its exact Cartesian point), on a chain from a JointReferenceSource
// (the tool reference is the forward kinematics of qd).
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/model/arm_model.hpp"
#include "fdcmac/task/joint_reference.hpp"
#include "fdcmac/task/path.hpp"

namespace fdcmac {

template <class Model>
class LapReferenceT {
 public:
  using Joint = JointReferenceT<ArmVec<Model>>;
  // The reference at time t of the lap: writes the joint reference and the tool's point.
  using Source = std::function<void(double t, Joint& joint, ArmPoint<Model>& tool)>;

  static constexpr std::int64_t kMaxTabulatedSteps = std::int64_t{1} << 17;  // 12.6 MB of table (two-link)
  // The steps a run's laps tabulate in all (a path schedule's entries together): 2^20, 101 MB on
  // the two-link arm; the entries beyond are evaluated per step (docs/reliability.md "Limits").
  static constexpr std::int64_t kMaxTabulatedRunSteps = std::int64_t{1} << 20;

  // Tabulated when lap_steps ≤ max_tabulated (≤ kMaxTabulatedSteps), else evaluated per step.
  LapReferenceT(Source source, double dt, std::int64_t lap_steps, std::int64_t max_tabulated = kMaxTabulatedSteps)
      : source_(std::move(source)), dt_(dt) {
    if (lap_steps > std::min(max_tabulated, kMaxTabulatedSteps)) return;
    joint_.reserve(static_cast<std::size_t>(lap_steps));
    tool_.reserve(static_cast<std::size_t>(lap_steps));
    for (std::int64_t k = 0; k < lap_steps; ++k) {  // each entry made in place (not the whole table cleared first)
      source_(static_cast<double>(k) * dt, joint_.emplace_back(), tool_.emplace_back());
    }
  }

  bool tabulated() const { return !joint_.empty(); }

  // The references at step k of the lap; valid until the next step is asked for (when not tabulated).
  const Joint& joint(std::int64_t k) {
    if (tabulated()) return joint_[static_cast<std::size_t>(k)];
    evaluate(k);
    return joint_now_;
  }
  const ArmPoint<Model>& tool(std::int64_t k) {
    if (tabulated()) return tool_[static_cast<std::size_t>(k)];
    evaluate(k);
    return tool_now_;
  }

 private:
  void evaluate(std::int64_t k) {
    if (k == now_) return;
    source_(static_cast<double>(k) * dt_, joint_now_, tool_now_);
    now_ = k;
  }

  Source source_;
  double dt_;
  std::vector<Joint> joint_;
  std::vector<ArmPoint<Model>> tool_;
  Joint joint_now_{};
  ArmPoint<Model> tool_now_{};
  std::int64_t now_ = -1;
};

using LapReference = LapReferenceT<Arm>;

// The two-link lap of `path`: its joint reference and its Cartesian point (tabulated up to
// max_tabulated steps).
LapReference lap_reference(const Path& path, double dt, std::int64_t lap_steps,
                           std::int64_t max_tabulated = LapReference::kMaxTabulatedSteps);
// A chain's lap of `task` (which must outlive it), the tool point FK(qd) on `arm`'s kinematics.
LapReferenceT<ArmDynamics> lap_reference(const JointReferenceSource& task, const ArmDynamics& arm, double dt, std::int64_t lap_steps,
                            std::int64_t max_tabulated = LapReferenceT<ArmDynamics>::kMaxTabulatedSteps);
// A two-link path's lap on a two-joint chain: its joint reference, the tool point FK(qd) on `arm`.
LapReferenceT<ArmDynamics> lap_reference(const Path& path, const ArmDynamics& arm, double dt, std::int64_t lap_steps);

}  // namespace fdcmac
