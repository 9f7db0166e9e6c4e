#include "fdcmac/model/arm_perturbation.hpp"

#include <cmath>

#include "fdcmac/model/gaussian_noise.hpp"

namespace fdcmac {

std::array<double, 4> perturbation_factors(const ArmPerturbation& p) {
  std::array<double, 4> f{1.0, 1.0, 1.0, 1.0};
  if (!p.enabled()) return f;
  GaussianNoise draw(p.seed);
  for (double& factor : f) {
    double u = 0.0;
    if (p.distribution == ArmPerturbation::Distribution::uniform) {
      u = 2.0 * draw.uniform() - 1.0;
    } else {
      do {
        u = 0.5 * draw.normal();
      } while (std::abs(u) > 1.0);
    }
    factor = 1.0 + p.fraction * u;
  }
  return f;
}

ArmParams perturbed(const ArmParams& arm, const ArmPerturbation& p) {
  if (!p.enabled()) return arm;
  const std::array<double, 4> f = perturbation_factors(p);
  ArmParams out = arm;
  out.m1 *= f[0];
  out.m2 *= f[1];
  out.l1 *= f[2];
  out.l2 *= f[3];
  return out;
}

const ConfigSection<ArmPerturbation>& perturbation_section() {
  using P = ArmPerturbation;
  static const ConfigSection<P> section = [] {
    ConfigSection<P> s;
    s.number("fraction", &P::fraction, NumberRange{0.0, 1.0, false, true},
             {"p: each of m1, m2, l1, l2 of the target is scaled by its own random factor within 1 ± p; 0 = none"})
        .default_is("`0` (off)");
    s.choice("target", &P::target, {{"model", P::Target::model}, {"plant", P::Target::plant}},
             {"`model`: the controller's nominal model (`model:`); `plant`: the real arm (`arm:`, before `arm.payload` "
              "is added)"});
    s.choice("distribution", &P::distribution, {{"uniform", P::Distribution::uniform}, {"normal", P::Distribution::normal}},
             {"`uniform`: f = 1 + p·u, u uniform in [−1, 1); `normal`: u = n/2, n standard normal, redrawn while \\|u\\| > 1"});
    s.integer("seed", &P::seed, 0, 1LL << 62, {"seed of the factors (drawn m1, m2, l1, l2); given, it pins them for every `replicate`"})
        .default_is("seed_stream(`seed`, `replicate`, \"perturbation\")");
    return s;
  }();
  return section;
}

}  // namespace fdcmac
