// The config of the adaptive baselines' estimate θ̂ (parameter_estimate.hpp), shared by
// `controller.type: slotine_li` and `adaptive_ct`: Γ and the projection floor of the two-link law
// (`adaptation`, `param_floor`), Γ per segment of the law on an arm from a description
// (`link_adaptation`), their key declarations and refusals, and the law built from them.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <fmt/format.h>

#include "fdcmac/control/controller_registry.hpp"
#include "fdcmac/control/parameter_estimate.hpp"
#include "fdcmac/model/arm_dynamics.hpp"

namespace fdcmac {

// Γ of the adaptive baselines (slotine_li, adaptive_ct) for p1..p5; docs/config.md says why.
inline constexpr std::array<double, 5> kDefaultAdaptation{1000.0, 1000.0, 1000.0, 10.0, 10.0};

// Γ of the adaptive baselines on an n-joint arm for [m, m·c, I] of every segment; docs/config.md says why.
inline constexpr std::array<double, 3> kDefaultLinkAdaptation{10.0, 10.0, 10.0};

// The keys' members, a base of each adaptive baseline's config.
struct ParameterEstimateConfig {
  std::array<double, 5> adaptation = kDefaultAdaptation;  // Γ diagonal (p1..p5)
  double param_floor = 0.2;                               // θ̂ ∈ [f θ0, θ0/f]
  // Γ of the n-joint law for each segment's mass, first moments m·c and inertias about its
  // origin (urdf_arm.hpp's parameter order), per unit of the law's gradient, per s.
  Eigen::Vector3d link_adaptation = Eigen::Vector3d(kDefaultLinkAdaptation[0], kDefaultLinkAdaptation[1], kDefaultLinkAdaptation[2]);
};

// Declares `adaptation` and `param_floor` (the closed-form two-link law's Γ and box: an arm from a
// description refuses them, two_link.urdf too, so its resolved config omits them) and
// `link_adaptation` (the n-joint law's Γ, an arm from a description only); `gradient` names the
// law's gradient, the unit of Γ.
template <class C>
void declare_adaptation_keys(ConfigSection<C>& s, const std::string& gradient) {
  const auto two_link_only = [](const C& c) { return !c.described; };
  s.five("adaptation", &C::adaptation, NumberRange::non_negative(), "Γ of all five parameters p1..p5",
         {"Γ = diag(γ1 … γ5) for p1 … p5, a number (all five) or a list of five; γ4, γ5 are used only with gravity. "
          "The closed-form two-link arm only: refused with `arm.description`",
          "θ_i per unit of " + gradient + ", per s"})
      .note("0 freezes that parameter")
      .when(two_link_only);
  s.number("param_floor", &C::param_floor, NumberRange{0.0, 1.0, true, true},
           {"f of the projection box [f θ̂(0), θ̂(0)/f]. The closed-form two-link arm only: refused with `arm.description`"})
      .when(two_link_only);
  s.custom("link_adaptation",
           {"Γ of the n-joint law (`arm.description`) for every segment's [mass, first moments m·c, inertias about its "
            "origin]: a number (all three) or a list of three. An arm from `arm.description` only: refused on the closed-form "
            "two-link arm",
            "kg, kg·m, kg·m² per unit of " + gradient + ", per s"},
           "≥ 0",
           [](MapReader& r, C& c) {
             const Eigen::Vector3d& g = c.link_adaptation;
             const std::vector<double> v = r.numbers_or_one("link_adaptation", {g(0), g(1), g(2)}, 3, NumberRange::non_negative(),
                                                            "mass, first moments and inertias");
             c.link_adaptation = Eigen::Vector3d(v[0], v[1], v[2]);
           },
           [](const C& c) {
             const Eigen::Vector3d& g = c.link_adaptation;
             return fmt::format("[{}, {}, {}]", number_text(g(0)), number_text(g(1)), number_text(g(2)));
           })
      .when([](const C& c) { return c.described; })
      .note("0 freezes those parameters");
}

// When the controller runs, the keys of the other arm kind's law are refused at their key: the
// closed form's Γ (p1 … p5) and box on an arm from a description (two_link.urdf too), a chain's
// per-segment Γ (`link_adaptation`) on the closed form.
void refuse_other_arm_kind_adaptation_keys(MapReader& r, bool described, bool active);

// Γ, the projection and Tc of the update on each arm: the two-link arm's Γ (p1 … p5) and box; a
// chain's Γ per parameter of its regressor from link_adaptation.
ParameterAdaptationT<Arm> parameter_adaptation(const ParameterEstimateConfig& c, const ClosedFormRegressor& y, double control_period);
ParameterAdaptationT<ArmDynamics> parameter_adaptation(const ParameterEstimateConfig& c, const ChainRegressor& y,
                                                       double control_period);

// The adaptive law Law<Model> (SlotineLiT, AdaptiveComputedTorqueT) on the model `choice` names:
// Y from it (a chain's built numerically from its description), θ̂(0) its own parameters, the
// adaptation from `c`, the law's own gains from `params`.
template <template <class> class Law, class Model>
std::unique_ptr<ControllerT<Model>> make_adaptive_law(ModelChoice choice, const ParameterEstimateConfig& c,
                                                      const ControllerSettingT<Model>& s, typename Law<Model>::Params params) {
  const OwnedModel<Model> model = controller_model(choice, s);
  typename Law<Model>::Regressor y(*model);
  auto theta0 = y.parameters_of_arm();
  static_cast<ParameterAdaptationT<Model>&>(params) = parameter_adaptation(c, y, s.control_period);
  return std::make_unique<Law<Model>>(std::move(y), std::move(theta0), params);
}

}  // namespace fdcmac
