// Joint sinusoids on every arm (lib/fdcmac/task/joint_sinusoids_path.hpp).
#include "fdcmac/task/joint_sinusoids_path.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/model/arm_kinematics.hpp"
#include "fdcmac/task/cartesian_path.hpp"

namespace fdcmac {

void check_joint_sinusoids(const JointSinusoidsParams& params) {
  const double period = params.period;
  require_positive(period, "JointSinusoidsPath", "the period");
  if (params.joints.empty()) throw std::invalid_argument("JointSinusoidsPath: no joint");
  for (std::size_t j = 0; j < params.joints.size(); ++j) {
    const SinusoidSum& sum = params.joints[j];
    if (!std::isfinite(sum.offset)) throw std::invalid_argument(fmt::format("JointSinusoidsPath: joint {} offset is not finite", j + 1));
    for (std::size_t k = 0; k < sum.terms.size(); ++k) {
      const SinusoidTerm& term = sum.terms[k];
      if (!std::isfinite(term.amplitude) || !std::isfinite(term.phase) || !std::isfinite(term.frequency) || term.frequency < 0.0) {
        throw std::invalid_argument(fmt::format("JointSinusoidsPath: joint {} term {}: expected finite values and a frequency >= 0", j + 1, k + 1));
      }
      const double cycles = term.frequency * period;
      if (std::abs(cycles - std::round(cycles)) > 1e-9 * std::max(1.0, cycles)) {
        throw std::invalid_argument(fmt::format(
            "JointSinusoidsPath: joint {} term {}: frequency {} Hz makes {} cycles per lap of {} s; expected a whole number "
            "(the reference must repeat every lap)", j + 1, k + 1, term.frequency, cycles, period));
      }
    }
  }
}

namespace {

class JointSinusoidsPath final : public Path {
 public:
  JointSinusoidsPath(const JointSinusoidsParams& params, const ArmParams& arm) : arm_(arm), params_(params) {}

  double lap_time() const override { return params_.period; }
  JointReference joint(double t) const override {
    const double tl = time_in_lap(t, params_.period, "JointSinusoidsPath");
    const ScalarReference a = params_.joints[0].at(tl);
    const ScalarReference b = params_.joints[1].at(tl);
    return JointReference{Vec2(a.s, b.s), Vec2(a.ds, b.ds), Vec2(a.dds, b.dds)};
  }
  void joint_and_point(double t, JointReference& joint, Vec2& point) const override {
    joint = this->joint(t);
    point = forward_kinematics(arm_, joint.q);
  }
  CartesianReference cartesian(double t) const override {
    const JointReference r = joint(t);
    const Mat2 j = jacobian(arm_, r.q);
    return CartesianReference{forward_kinematics(arm_, r.q), j * r.dq, j * r.ddq + jacobian_dot(arm_, r.q, r.dq) * r.dq};
  }

 private:
  ArmParams arm_;
  JointSinusoidsParams params_;
};

}  // namespace

std::unique_ptr<Path> make_joint_sinusoids_path(const JointSinusoidsParams& params, const ArmParams& arm) {
  Arm{arm};
  check_joint_sinusoids(params);
  if (params.joints.size() != 2) {
    throw std::invalid_argument(fmt::format("JointSinusoidsPath: the two-link arm takes 2 joints' sinusoids, got {}",
                                            params.joints.size()));
  }
  return std::make_unique<JointSinusoidsPath>(params, arm);
}

JointTask joint_sinusoids_task(const JointSinusoidsParams& params) {
  check_joint_sinusoids(params);
  return JointTask(params.period, std::vector<JointSignal>(params.joints.begin(), params.joints.end()));
}

}  // namespace fdcmac
