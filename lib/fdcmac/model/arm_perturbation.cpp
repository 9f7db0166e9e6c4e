#include "fdcmac/model/arm_perturbation.hpp"

#include <cmath>

#include <Eigen/Core>

#include "fdcmac/model/gaussian_noise.hpp"

namespace fdcmac {

namespace {

// The next factor 1 + p·u of the stream (the top of arm_perturbation.hpp).
double next_factor(GaussianNoise& draw, const ArmPerturbation& p) {
  double u = 0.0;
  if (p.distribution == ArmPerturbation::Distribution::uniform) {
    u = 2.0 * draw.uniform() - 1.0;
  } else {
    do {
      u = 0.5 * draw.normal();
    } while (std::abs(u) > 1.0);
  }
  return 1.0 + p.fraction * u;
}

// The factors of every segment of a described arm, 7 per segment in the order of the header (all
// 1 when p = 0).
std::vector<std::array<double, 7>> segment_perturbation_factors(std::size_t segments, const ArmPerturbation& p) {
  std::array<double, 7> ones{};
  ones.fill(1.0);
  std::vector<std::array<double, 7>> f(segments, ones);
  if (!p.enabled()) return f;
  GaussianNoise draw(p.seed);
  for (auto& segment : f) {
    for (double& factor : segment) factor = next_factor(draw, p);
  }
  return f;
}

}  // namespace

std::array<double, 4> perturbation_factors(const ArmPerturbation& p) {
  std::array<double, 4> f{1.0, 1.0, 1.0, 1.0};
  if (!p.enabled()) return f;
  GaussianNoise draw(p.seed);
  for (double& factor : f) factor = next_factor(draw, p);
  return f;
}

std::vector<UrdfArm::Segment> perturbed(const std::vector<UrdfArm::Segment>& segments, const ArmPerturbation& p) {
  if (!p.enabled()) return segments;
  const std::vector<std::array<double, 7>> f = segment_perturbation_factors(segments.size(), p);
  std::vector<UrdfArm::Segment> out = segments;
  for (std::size_t s = 0; s < out.size(); ++s) {
    UrdfArm::Segment& seg = out[s];
    const std::array<double, 7>& k = f[s];
    seg.mass *= k[0];
    seg.com = seg.com.cwiseProduct(Eigen::Vector3d(k[1], k[2], k[3]));
    const Eigen::Matrix3d sigma = 0.5 * seg.inertia.trace() * Eigen::Matrix3d::Identity() - seg.inertia;
    const Eigen::Vector3d stretch = Eigen::Vector3d(k[4], k[5], k[6]).cwiseSqrt();
    const Eigen::Matrix3d sigma_new = k[0] * (stretch.asDiagonal() * sigma * stretch.asDiagonal());
    seg.inertia = sigma_new.trace() * Eigen::Matrix3d::Identity() - sigma_new;
    seg.inertia = 0.5 * (seg.inertia + seg.inertia.transpose());  // symmetric to the last bit
  }
  return out;
}

std::unique_ptr<UrdfArm> perturbed(std::unique_ptr<UrdfArm> arm, const ArmPerturbation& p) {
  if (!p.enabled()) return arm;
  return arm->with_segments(perturbed(arm->segments(), p));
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
  static const ConfigSection<P> section([](ConfigSection<P>& s) {
    s.number("fraction", &P::fraction, NumberRange{0.0, 1.0, false, true},
             {"p: each of m1, m2, l1, l2 of the target (the two-link arm), or each segment's mass, centre of mass and "
              "second moments (`arm.description`, docs/seeds.md), is scaled by its own random factor within 1 ± p; 0 = none"})
        .default_is("`0` (off)");
    s.choice("target", &P::target, {{"model", P::Target::model}, {"plant", P::Target::plant}},
             {"`model`: the controller's nominal model (`model:`); `plant`: the real arm (`arm:`, before `arm.payload` "
              "is added)"});
    s.choice("distribution", &P::distribution, {{"uniform", P::Distribution::uniform}, {"normal", P::Distribution::normal}},
             {"`uniform`: f = 1 + p·u, u uniform in [−1, 1); `normal`: u = n/2, n standard normal, redrawn while \\|u\\| > 1"});
    s.integer("seed", &P::seed, 0, 1LL << 62, {"seed of the factors (drawn m1, m2, l1, l2, or segment by segment); given, it pins them for every `replicate`"})
        .default_is("seed_stream(`seed`, `replicate`, \"perturbation\")");
  });
  return section;
}

}  // namespace fdcmac
