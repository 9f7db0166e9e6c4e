// A per-joint gain key of a controller (pd's kp, kv; slotine_li's kd): one number (every joint)
// or a list of one number per joint of the arm the config is read for (ControllerConfig::joints).
// The two-link law keeps its Vec2 member (`two`), read and written exactly as a collapsing
// `pair` (a number when both are equal); the n-joint law reads `per_joint`, which holds the
// value on any arm. A list whose length is not the joint count fails at the key.
#pragma once

#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "fdcmac/io/config_schema.hpp"
#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/model/arm_model.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

template <class C>
ConfigSection<C>& declare_joint_gain(ConfigSection<C>& s, const char* name, Vec2 C::*two, VecX C::*per_joint,
                                     const NumberRange& range, KeyInfo info) {
  return s.custom(
      name, std::move(info), range_text(range),
      [=](MapReader& r, C& c) {
        const std::size_t n = static_cast<std::size_t>(c.joints);
        std::vector<double> fallback(n, (c.*two)(0));  // the two-link default, uniform
        if (n == 2) fallback = {(c.*two)(0), (c.*two)(1)};
        const std::vector<double> v = r.numbers_or_one(name, fallback, n, range, n == 2 ? "both joints" : "every joint");
        c.*per_joint = Eigen::Map<const VecX>(v.data(), static_cast<Eigen::Index>(v.size()));
        if (n == 2) c.*two = Vec2(v[0], v[1]);
      },
      [=](const C& c) {
        const VecX v = c.joints == 2 || (c.*per_joint).size() == 0 ? VecX(c.*two) : c.*per_joint;
        if ((v.array() == v(0)).all()) return number_text(v(0));
        std::vector<std::string> items;
        for (Eigen::Index i = 0; i < v.size(); ++i) items.push_back(number_text(v(i)));
        return fmt::format("[{}]", fmt::join(items, ", "));
      });
}

// The gain the law on arm model type Model takes: the two-link arm's Vec2 member, a chain's
// per-joint one.
template <class Model>
const ArmVec<Model>& joint_gain(const Vec2& two, const VecX& per_joint) {
  if constexpr (std::is_same_v<ArmVec<Model>, Vec2>) {
    return two;
  } else {
    return per_joint;
  }
}

}  // namespace fdcmac
