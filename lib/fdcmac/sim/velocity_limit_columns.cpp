// VelocityLimitColumnsT (lib/fdcmac/sim/velocity_limit_columns.hpp).
#include "fdcmac/sim/velocity_limit_columns.hpp"

namespace fdcmac {
namespace {

VecX velocity_limits_of(const Arm&) { return VecX(); }  // the closed form has no description
VecX velocity_limits_of(const ArmDynamics& arm) { return arm.velocity_limits(); }

}  // namespace

template <class Model>
VelocityLimitColumnsT<Model>::VelocityLimitColumnsT(const PlantT<Model>& plant) {
  const VecX limits = velocity_limits_of(plant.arm());
  inverse_limit_ = VecX::Zero(limits.size());
  for (Eigen::Index j = 0; j < limits.size(); ++j) {
    if (limits(j) > 0.0) {
      inverse_limit_(j) = 1.0 / limits(j);
      on_ = true;
    }
  }
}

template <class Model>
void VelocityLimitColumnsT<Model>::lap_columns(ColumnSink& out, double dt) const {
  if (!on_) return;
  out.put("max_velocity_limit_ratio", "—",
          "max over the lap's plant steps and the joints with a velocity limit in the description of |q̇_j| / limit_j "
          "(> 1: a limit was crossed; arms from a description only)",
          worst_ratio_);
  out.put("velocity_over_limit_time_s", "s",
          "time in the lap during which some joint's |q̇_j| exceeded its velocity limit (arms from a description only)",
          static_cast<double>(over_steps_) * dt);
}

template class VelocityLimitColumnsT<Arm>;
template class VelocityLimitColumnsT<ArmDynamics>;

}  // namespace fdcmac
