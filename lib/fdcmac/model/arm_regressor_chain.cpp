// ChainRegressor (model/arm_regressor_chain.hpp).
#include "fdcmac/model/arm_regressor_chain.hpp"

#include <stdexcept>
#include <utility>

namespace fdcmac {
namespace {

UrdfArm::Regressor regressor_of(const ArmDynamics& model) {
  const auto* urdf = dynamic_cast<const UrdfArm*>(&model);
  if (urdf == nullptr) {
    throw std::invalid_argument("the regressor of an n-joint arm needs a model from a robot description (UrdfArm), got " +
                                model.source());
  }
  return urdf->regressor();
}

}  // namespace

ChainRegressor::ChainRegressor(const ArmDynamics& model) : ChainRegressor(regressor_of(model)) {}

ChainRegressor::ChainRegressor(UrdfArm::Regressor regressor) : regressor_(std::move(regressor)) {
  for (const std::string& name : regressor_.parameter_names()) columns_.push_back(estimate_column(name));
}

std::optional<double> ChainRegressor::total_mass(const VecX& theta) {
  double mass = 0.0;
  for (Eigen::Index k = 0; k < theta.size(); k += kPerSegment) mass += theta(k);
  return mass;
}

}  // namespace fdcmac
