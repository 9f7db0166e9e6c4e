// Parameter projection for the adaptive baselines (slotine_li, adaptive_ct): keeps the estimate
// θ̂ = [p1, p2, p3 (, p4, p5)] in the convex set
//
//   B = { θ : f θ0_i ≤ θ_i ≤ θ0_i / f  for every i,   p3² ≤ (1 − ε) p1 p2 }
//
// around the initial estimate θ0 (f = controller.param_floor ∈ (0, 1), ε = kInertiaMargin).
// The second condition makes M̂(q) = M(θ̂, q) positive definite for every q with
// det M̂ = p1 p2 − p3² cos² q2 ≥ ε p1 p2 ≥ ε f² p1_0 p2_0 > 0, so ‖M̂⁻¹‖ is bounded, as
// Craig–Hsu–Sastry's adaptive computed torque requires. (A box alone cannot do that:
// p1 p2 > p3² at every corner would exclude θ0 itself.) A physical arm has
// p3² / (p1 p2) = m2 / (m1 + m2), so B holds every arm with m1 ≥ ε/(1−ε)·m2 ≈ 0.053 m2
// whose parameters are within the factor f of θ0.
//
// project() clips each θ_i to its interval (for a diagonal Γ this is the projection in the
// Γ⁻¹-weighted norm, so ‖θ̂ − θ‖_Γ⁻¹ never grows when θ ∈ B) and then, if needed, lowers p3 to
// √((1 − ε) p1 p2); that value stays ≥ f p3_0 because θ0 itself satisfies the margin.
#pragma once

#include "fdcmac/model/arm_regressor.hpp"

namespace fdcmac {

class ParameterProjection {
 public:
  static constexpr bool kProjects = true;
  static constexpr double kInertiaMargin = 0.05;  // ε: det M̂ ≥ ε p1 p2

  // Throws std::invalid_argument unless 0 < floor < 1, every θ0_i > 0 and θ0 satisfies
  // p3² ≤ (1 − ε) p1 p2.
  ParameterProjection(const ArmParameters& theta0, double floor);

  // Moves θ into B; returns true when it had to change it.
  bool project(ArmParameters& theta) const;
  bool contains(const ArmParameters& theta) const;

  const ArmParameters& lower() const { return lo_; }
  const ArmParameters& upper() const { return hi_; }

 private:
  ArmParameters lo_, hi_;
};

// The projection of a model whose parameters have no box (a chain's 10 per segment: first
// moments and products of inertia have no sign): the estimate is never moved.
class NoProjection {
 public:
  static constexpr bool kProjects = false;
  template <class Theta>
  bool project(Theta& /*theta*/) const {
    return false;
  }
};

}  // namespace fdcmac
