// What a forward-dynamics learning controller currently believes, at its last control step: its
// network outputs and its model estimate g (SPEC §5, §6). An optional interface beside
// Controller: the recorder asks a controller for it (dynamic_cast) and, when it is there, scores
// the beliefs against the true plant, which the controller never sees (sim/forward_model_score).
#pragma once

#include <Eigen/Core>

#include "fdcmac/model/types.hpp"

namespace fdcmac {

struct ForwardModelView {
  Eigen::Vector3d cmac_minv = Eigen::Vector3d::Zero();   // Ĉ_M entries m11, m12, m22
  Vec2 cmac_f = Vec2::Zero();                            // Ĉ_F ≈ −M⁻¹V
  Eigen::Vector3d model_minv = Eigen::Vector3d::Zero();  // g1..3: model estimate of M⁻¹
  Vec2 model_f = Vec2::Zero();                           // g4,5: model estimate of −M⁻¹V
};

class ForwardModelSource {
 public:
  virtual ~ForwardModelSource() = default;
  virtual const ForwardModelView& forward_model() const = 0;
};

}  // namespace fdcmac
