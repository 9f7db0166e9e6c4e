// What a forward-dynamics learning controller currently believes, at its last control step: its
// network outputs and its model estimate g (SPEC §5, §6), on any arm model type
// (model/arm_model.hpp). M⁻¹ is held by its upper triangle, row by row (n(n+1)/2 entries; two
// joints: m11, m12, m22; control/small_linalg.hpp), −M⁻¹(V + G) by its n entries. An optional
// interface beside the controller: the recorder asks a controller for it (dynamic_cast) and,
// when it is there, scores the beliefs against the true plant, which the controller never sees
// (sim/forward_model_score).
#pragma once

#include <Eigen/Core>

#include "fdcmac/control/small_linalg.hpp"
#include "fdcmac/model/arm_model.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

// The view's vector types per model: fixed sizes on the two-link arm, fixed capacity on a chain.
template <class Model>
struct ForwardModelViewTypes;
template <>
struct ForwardModelViewTypes<Arm> {
  using Upper = Eigen::Vector3d;  // m11, m12, m22
  using Vec = Vec2;
};
template <>
struct ForwardModelViewTypes<ArmDynamics> {
  using Upper = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, upper_triangle_size(kSmallMaxJoints), 1>;
  using Vec = VecJ;
};

template <class Model>
struct ForwardModelViewT {
  using Upper = typename ForwardModelViewTypes<Model>::Upper;
  using Vec = typename ForwardModelViewTypes<Model>::Vec;
  // Zero entries for an arm of `joints` joints (fixed sizes ignore it).
  explicit ForwardModelViewT(int joints = ArmTraits<Model>::kJoints == Eigen::Dynamic ? 0 : ArmTraits<Model>::kJoints)
      : cmac_minv(Upper::Zero(upper_triangle_size(joints))),
        cmac_f(Vec::Zero(joints)),
        model_minv(Upper::Zero(upper_triangle_size(joints))),
        model_f(Vec::Zero(joints)) {}
  Upper cmac_minv;   // Ĉ_M's upper triangle
  Vec cmac_f;        // Ĉ_F ≈ −M⁻¹(V + G)
  Upper model_minv;  // g's M⁻¹ part: the model estimate of M⁻¹
  Vec model_f;       // g's C_F part: the model estimate of −M⁻¹(V + G)
  // Where g was evaluated: the controller's nominal model and the measured q, q̇. The two-link
  // score takes g as the truth when the plant's arm has the same coefficients and the true state
  // is the measured one bit for bit (the same function of the same inputs).
  const Model* model = nullptr;
  Vec q, dq;
  int joints() const { return static_cast<int>(cmac_f.size()); }
};

template <class Model>
class ForwardModelSourceT {
 public:
  virtual ~ForwardModelSourceT() = default;
  virtual const ForwardModelViewT<Model>& forward_model() const = 0;
};

using ForwardModelView = ForwardModelViewT<Arm>;
using ForwardModelSource = ForwardModelSourceT<Arm>;

}  // namespace fdcmac
