// Model perturbation (issue 14, as the Robotics Toolbox's `perturb`): the controller's nominal
// model or the real plant with each of m1, m2, l1, l2 scaled by its own random factor
//   uniform:  f = 1 + p·u,  u uniform in [−1, 1)
//   normal:   f = 1 + p·u,  u = n/2 with n standard normal, drawn again while |u| > 1
//             (a normal of standard deviation p/2 truncated to ±p)
// so every factor lies within 1 ± p, p in [0, 1). The four factors are drawn in the order m1, m2,
// l1, l2 from GaussianNoise(seed) (model/gaussian_noise.hpp: the same numbers on every platform);
// p = 0 makes every factor exactly 1, i.e. no perturbation. Gravity is the world's, not perturbed.
#pragma once

#include <array>
#include <cstdint>

#include "fdcmac/io/config_schema.hpp"
#include "fdcmac/model/arm.hpp"

namespace fdcmac {

struct ArmPerturbation {
  enum class Target { model, plant };
  enum class Distribution { uniform, normal };
  double fraction = 0.0;  // p, in [0, 1)
  Target target = Target::model;
  Distribution distribution = Distribution::uniform;
  std::uint64_t seed = 1;
  bool enabled() const { return fraction > 0.0; }
};

// The factors of m1, m2, l1, l2 (all 1 when p = 0).
std::array<double, 4> perturbation_factors(const ArmPerturbation& p);

// `arm` with m1, m2, l1, l2 multiplied by perturbation_factors(p).
ArmParams perturbed(const ArmParams& arm, const ArmPerturbation& p);

// The keys of `perturbation:` (docs/config.md).
const ConfigSection<ArmPerturbation>& perturbation_section();

}  // namespace fdcmac
