// ArmTraits: what every stage of the pipeline (plant, reference, controller seam, recorder,
// simulator) needs to know about an arm model type, declared once. The pipeline is written as
// templates on the model type (docs/architecture.md, "One pipeline"): the thesis's closed-form
// two-link Arm (model/arm.hpp), with fixed-size 2-vectors, 2×2 matrices and 4-vector states, so
// its instantiation is exactly the arithmetic of the thesis runs; and ArmDynamics
// (model/arm_dynamics.hpp), any serial chain, with dynamic sizes. The joint count is a trait of
// the model (kJoints, Eigen::Dynamic when only the instance knows it), never a free parameter.
#pragma once

#include <Eigen/Core>

#include "fdcmac/model/types.hpp"

namespace fdcmac {

class Arm;
class ArmDynamics;
class ClosedFormRegressor;  // model/arm_regressor.hpp
class ChainRegressor;       // model/arm_regressor_chain.hpp
class ParameterProjection;  // control/parameter_projection.hpp
class NoProjection;         // control/parameter_projection.hpp

template <class Model>
struct ArmTraits;

template <>
struct ArmTraits<Arm> {
  static constexpr int kJoints = 2;
  using Vec = Vec2;    // one entry per joint: q, q̇, τ
  using Mat = Mat2;    // joint × joint: M, M⁻¹
  using State = Vec4;  // x = [q; q̇]
  using Point = Vec2;  // tool position: the plane's x, y
  using Regressor = ClosedFormRegressor;  // Y θ, θ = p1 … p3 (p4, p5 with gravity)
  using Projection = ParameterProjection;  // the adaptive laws' box around θ̂(0)
};

template <>
struct ArmTraits<ArmDynamics> {
  static constexpr int kJoints = Eigen::Dynamic;
  using Vec = VecX;
  using Mat = MatX;
  using State = VecX;
  using Point = Eigen::Vector3d;  // tool position in the base frame
  using Regressor = ChainRegressor;  // Y θ, θ = 10 inertial parameters per segment
  using Projection = NoProjection;   // most of them have no sign: no box
};

template <class Model>
using ArmVec = typename ArmTraits<Model>::Vec;
template <class Model>
using ArmMat = typename ArmTraits<Model>::Mat;
template <class Model>
using ArmState = typename ArmTraits<Model>::State;
template <class Model>
using ArmPoint = typename ArmTraits<Model>::Point;

// A per-joint vector of the model type, zero: fixed sizes need no count, dynamic ones take `joints`.
template <class Vec>
Vec zero_joints(int joints) {
  if constexpr (Vec::SizeAtCompileTime == Eigen::Dynamic) {
    return Vec::Zero(joints);
  } else {
    return Vec::Zero();
  }
}

}  // namespace fdcmac
