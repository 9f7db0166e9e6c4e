// Model perturbation (issue 14, as the Robotics Toolbox's `perturb`): the controller's nominal
// model or the real plant with each of m1, m2, l1, l2 scaled by its own random factor
//   uniform:  f = 1 + p·u,  u uniform in [−1, 1)
//   normal:   f = 1 + p·u,  u = n/2 with n standard normal, drawn again while |u| > 1
//             (a normal of standard deviation p/2 truncated to ±p)
// so every factor lies within 1 ± p, p in [0, 1). The four factors are drawn in the order m1, m2,
// l1, l2 from GaussianNoise(seed) (model/gaussian_noise.hpp: the same numbers on every platform);
// p = 0 makes every factor exactly 1, i.e. no perturbation. Gravity is the world's, not perturbed.
//
// An arm from a robot description (UrdfArm): each segment of the chain, in chain order (base to
// tip, fixed-joint segments included), gets 7 factors drawn the same way, f_m, f_cx, f_cy, f_cz,
// f_1, f_2, f_3:
//   m' = f_m m,   c' = (f_cx cx, f_cy cy, f_cz cz)   (the centre of mass in the link frame),
//   Σ = ½ tr(I_c) 1 − I_c          (the second moment ∫ r rᵀ dm about the COM, link-frame axes),
//   Σ' = f_m D Σ D,  D = diag(√f_1, √f_2, √f_3),   I_c' = tr(Σ') 1 − Σ'
// (Σ'_ij = f_m √(f_i f_j) Σ_ij: the body stretched by √f_i along the link frame's axis i and its
// density scaled by f_m). I_c is physical (symmetric, positive semi-definite, principal moments
// satisfying the triangle inequality) exactly when Σ is positive semi-definite (about Σ's
// principal axes I_a = σ_b + σ_c, so I_b + I_c − I_a = 2 σ_a), and a congruence by D with
// positive factors keeps Σ positive semi-definite, so every draw is a physical body. (Scaling
// I's principal moments directly could break the triangle inequality.) The kinematics (joint
// origins and axes) are not perturbed: a chain has no link lengths l1, l2.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "fdcmac/io/config_schema.hpp"
#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/urdf_arm.hpp"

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

// `segments` (UrdfArm::segments()) with each one's mass, centre of mass and inertia perturbed.
std::vector<UrdfArm::Segment> perturbed(const std::vector<UrdfArm::Segment>& segments, const ArmPerturbation& p);
// `arm` with its segments perturbed (UrdfArm::with_segments); the arm itself when p = 0.
std::unique_ptr<UrdfArm> perturbed(std::unique_ptr<UrdfArm> arm, const ArmPerturbation& p);

// The keys of `perturbation:` (docs/config.md).
const ConfigSection<ArmPerturbation>& perturbation_section();

}  // namespace fdcmac
