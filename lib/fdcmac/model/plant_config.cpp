#include "fdcmac/model/plant_config.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

namespace fdcmac {

namespace {

using Type = DisturbanceType;

// "[a, b, …]": one entry per joint (the two-link arm's text is the `pair` text, "[a, b]").
std::string joint_list_text(const VecX& v, double infinite_as = std::numeric_limits<double>::infinity()) {
  std::vector<std::string> items;
  for (Eigen::Index i = 0; i < v.size(); ++i) items.push_back(number_text(std::isfinite(v(i)) ? v(i) : infinite_as));
  return fmt::format("[{}]", fmt::join(items, ", "));
}

// A per-joint key: one number for every joint, or a list of one per joint of the arm the config
// is read for (the member's length, set before reading: 2 on the two-link arm, the described
// arm's joint count otherwise). A list of another length fails at the key, naming the count.
void read_per_joint(MapReader& r, const char* name, VecX& v, const NumberRange& range) {
  const std::size_t n = static_cast<std::size_t>(v.size());
  const std::string one_means = n == 2 ? "both joints" : fmt::format("each of the arm's {} joints", n);
  const std::vector<double> values = r.numbers_or_one(name, std::vector<double>(v.data(), v.data() + n), n, range, one_means);
  v = Eigen::Map<const VecX>(values.data(), static_cast<Eigen::Index>(n));
}

template <class T>
ConfigSection<T>& per_joint(ConfigSection<T>& s, const char* name, VecX T::*m, const NumberRange& range, KeyInfo info) {
  return s.custom(
      name, std::move(info), range_text(range), [=](MapReader& r, T& t) { read_per_joint(r, name, t.*m, range); },
      [=](const T& t) { return joint_list_text(t.*m); });
}

ConfigSection<FrictionParamsT<VecX>> friction_section() {
  const NumberRange non_negative = NumberRange::non_negative();
  ConfigSection<FrictionParamsT<VecX>> s;
  per_joint(s, "viscous", &FrictionParamsT<VecX>::viscous, non_negative, {"B in τ_f = B q̇ + F_c sgn(q̇), per joint", "N·m·s/rad"});
  per_joint(s, "coulomb", &FrictionParamsT<VecX>::coulomb, non_negative, {"F_c, per joint", "N·m"});
  s.number("smoothing", &FrictionParamsT<VecX>::smoothing, non_negative,
           {"sgn(q̇) is replaced by tanh(q̇ / smoothing) when > 0, so RK4 keeps its order; 0 = the exact sign "
            "(discontinuous at q̇ = 0)", "rad/s"});
  return s;
}

ConfigSection<DisturbanceParamsT<VecX>> disturbance_section() {
  const NumberRange non_negative = NumberRange::non_negative();
  const NumberRange positive = NumberRange::positive();
  auto of = [](Type t) { return [t](const DisturbanceParamsT<VecX>& d) { return d.type == t; }; };
  ConfigSection<DisturbanceParamsT<VecX>> s;
  s.choice("type", &DisturbanceParamsT<VecX>::type,
           {{"none", Type::none}, {"constant", Type::constant}, {"sinusoid", Type::sinusoid}, {"random", Type::random}},
           {"external torque d(t) added to the applied torque"});
  per_joint(s, "torque", &DisturbanceParamsT<VecX>::torque, NumberRange::any(), {"constant: d = torque", "N·m"}).when(of(Type::constant));
  per_joint(s, "amplitude", &DisturbanceParamsT<VecX>::amplitude, non_negative, {"sinusoid: A_j of d_j = A_j sin(2π f t + φ_j)", "N·m"})
      .when(of(Type::sinusoid));
  s.number("frequency", &DisturbanceParamsT<VecX>::frequency, positive, {"sinusoid: f", "Hz"}).when(of(Type::sinusoid));
  per_joint(s, "phase", &DisturbanceParamsT<VecX>::phase, NumberRange::angle(), {"sinusoid: φ_j", "rad"}).when(of(Type::sinusoid));
  per_joint(s, "std", &DisturbanceParamsT<VecX>::std_dev, non_negative,
         {"random: σ_j of d_j = σ_j √(2/N) Σ_k sin(2π f_jk t + φ_jk), N = `components` sinusoids of frequencies uniform "
          "in (0, bandwidth] and phases uniform in [0, 2π) drawn from the seed: band-limited, smooth, time-averaged "
          "standard deviation σ_j, the same on every platform", "N·m"})
      .when(of(Type::random));
  s.number("bandwidth", &DisturbanceParamsT<VecX>::bandwidth, positive, {"random: highest frequency", "Hz"}).when(of(Type::random));
  s.integer("components", &DisturbanceParamsT<VecX>::components, 1, 4096, {"random: sinusoids summed per joint, N"}).when(of(Type::random));
  s.integer("seed", &DisturbanceParamsT<VecX>::seed, 0, 1LL << 62,
            {"random: seed of the frequencies and phases; given, it pins them for every `replicate`"})
      .when(of(Type::random))
      .default_is("seed_stream(`seed`, `replicate`, \"plant.disturbance\")");
  return s;
}

ConfigSection<SensorNoiseParamsT<VecX>> sensor_noise_section() {
  const NumberRange non_negative = NumberRange::non_negative();
  ConfigSection<SensorNoiseParamsT<VecX>> s;
  per_joint(s, "q_std", &SensorNoiseParamsT<VecX>::q_std, non_negative,
         {"standard deviation of the Gaussian noise on the q the controller measures at each control step (the "
          "recorded errors are those of the true state)", "rad"});
  per_joint(s, "dq_std", &SensorNoiseParamsT<VecX>::dq_std, non_negative, {"likewise on q̇", "rad/s"});
  s.integer("seed", &SensorNoiseParamsT<VecX>::seed, 0, 1LL << 62,
            {"seed of the noise (mt19937-64 with Box–Muller: the same sequence everywhere); given, it pins the noise "
             "for every `replicate`"})
      .default_is("seed_stream(`seed`, `replicate`, \"plant.sensor_noise\")");
  return s;
}

ConfigSection<PayloadSchedule> payload_schedule_section() {
  const NumberRange lap_fraction{0.0, 1.0, false, true};
  ConfigSection<PayloadSchedule> s;
  s.number("mass", &PayloadSchedule::mass, NumberRange::closed(0.0, 1000.0),
           {"mass picked up and dropped at the end effector every lap (added to m2 on top of `arm.payload`; with "
            "`arm.description` a point mass at the tool frame, like `arm.payload`); the state is continuous at the switch",
            "kg"})
      .default_is("`0` (off)");
  s.number("pick_at", &PayloadSchedule::pick_at, lap_fraction,
           {"lap fraction of the pick-up (0, 0.25, 0.5, 0.75 are the square's corners for the default task)"});
  s.number("drop_at", &PayloadSchedule::drop_at, lap_fraction,
           {"lap fraction of the drop-off; drop_at < pick_at carries it through the lap's start"})
      .note("different from `pick_at`")
      .then([](MapReader& r, PayloadSchedule& p) {
        if (p.pick_at == p.drop_at) r.fail("drop_at", fmt::format("expected a lap fraction different from pick_at = {}", p.pick_at));
      });
  s.integer("from_iteration", &PayloadSchedule::from_iteration, 1, 100000, {"first lap in which the payload is handled"});
  return s;
}

// The option keys before `torque_limit` (friction, disturbance, sensor noise), or after it (the
// payload schedule); plant_section declares torque_limit between them (it may take the
// description's effort limits).
ConfigSection<PlantOptionsT<VecX>> options_section(bool after_limit) {
  using O = PlantOptionsT<VecX>;
  ConfigSection<O> s;
  if (after_limit) {
    s.section("payload_schedule", &O::payload_schedule, payload_schedule_section(), {})
        .when([](const O& o) { return o.payload_schedule.enabled(); });
    return s;
  }
  s.section("friction", &O::friction, friction_section(), {}).when([](const O& o) { return o.friction.enabled(); });
  s.section("disturbance", &O::disturbance, disturbance_section(), {}).when([](const O& o) { return o.disturbance.enabled(); });
  s.section("sensor_noise", &O::sensor_noise, sensor_noise_section(), {}).when([](const O& o) { return o.sensor_noise.enabled(); });
  return s;
}

// `plant.torque_limit`: per joint, or `description` (issue 28): the effort limits of
// arm.description, every joint's given (> 0).
void read_torque_limit(MapReader& r, PlantConfig& p) {
  const NumberRange positive = NumberRange::positive();
  if (!r.has("torque_limit")) return;
  const YAML::Node v = r.raw("torque_limit");
  if (!(v.IsScalar() && v.Scalar() == "description")) {
    read_per_joint(r, "torque_limit", p.options.torque_limit, positive);
    return;
  }
  if (!p.described || !p.effort_limits) {
    r.fail("torque_limit", "expected a number > 0 (both joints) or a list of 2 such numbers on the two-link arm; `description` "
                           "takes the effort limits of arm.description");
  }
  const std::vector<PlantConfig::EffortLimit> limits = p.effort_limits();
  VecX out(static_cast<Eigen::Index>(limits.size()));
  for (std::size_t j = 0; j < limits.size(); ++j) {
    if (!(limits[j].effort > 0.0) || !std::isfinite(limits[j].effort)) {
      r.fail("torque_limit", fmt::format("expected an effort limit > 0 on every joint of the description for `description`, "
                                         "joint {} ({}) has none (its <limit effort=...>)", j + 1, limits[j].joint));
    }
    out(static_cast<Eigen::Index>(j)) = limits[j].effort;
  }
  p.options.torque_limit = out;
}

}  // namespace

const ConfigSection<PlantConfig>& plant_section() {
  static const ConfigSection<PlantConfig> section([](ConfigSection<PlantConfig>& s) {
    s.custom("gravity",
             {"g, a number: along −y of the arm's plane on the two-link closed form (vertical arm): G(q) = [p4 c1 + p5 c12, "
              "p5 c12], p4 = (m1 + m2) L1 g, p5 = m2 L2 g; along the base's −z with `arm.description` (the URDF convention, "
              "z up: a planar arm in the base's x–y plane stays horizontal). Or, with `arm.description`, the vector "
              "`[gx, gy, gz]` in the base frame (a planar arm about x, in the y–z plane, hangs under `[0, -9.81, 0]`); "
              "the resolved config of a described arm always writes the vector. Applies to the real arm **and** to the "
              "controller's model (the masses may differ, the world does not); C_F then models −M⁻¹(V + G) and the model "
              "estimate g4,5 is −M̂⁻¹(V̂ + Ĝ)", "m/s²"},
             "a number in [0, 100]; with `arm.description` also a list of 3 numbers of norm ≤ 100",
             [](MapReader& r, PlantConfig& p) {
               if (!r.has("gravity")) return;
               if (!r.raw("gravity").IsSequence()) {
                 p.gravity = r.number("gravity", p.gravity, NumberRange::closed(0.0, 100.0));
                 return;
               }
               if (!p.described) {
                 r.fail("gravity", "expected a number g in [0, 100] on the two-link arm (its closed form pulls along −y of its "
                                   "plane); a vector [gx, gy, gz] in the base frame needs arm.description "
                                   "(configs/robots/two_link.urdf describes this arm)");
               }
               const std::vector<double> v = r.numbers("gravity", {}, 3);
               const Eigen::Vector3d g(v[0], v[1], v[2]);
               if (!(g.norm() <= 100.0)) {
                 r.fail("gravity", fmt::format("expected a vector of norm at most 100 m/s^2, got norm {}", g.norm()));
               }
               p.gravity_vector = g;
             },
             [](const PlantConfig& p) {
               if (!p.described) return number_text(p.gravity);
               const Eigen::Vector3d g = p.gravity_in_base();
               return fmt::format("[{}, {}, {}]", number_text(g(0)), number_text(g(1)), number_text(g(2)));
             })
        .default_is("`0`");
    s.embed(&PlantConfig::options, options_section(false));
    s.custom("torque_limit",
             {"actuator limit per joint: the plant gets τ clipped to ±limit, the controller keeps its commanded τ (what it "
              "computes with). Adds the saturated time per lap and the applied torque to the outputs. With `arm.description` "
              "also `description`: the effort limits of its joints' `<limit effort>` (every joint must give one); the "
              "resolved config writes the numbers", "N·m"},
             range_text(NumberRange::positive()) + "; `description`", read_torque_limit,
             // An infinite limit on one joint is written as a large finite one (YAML has .inf, our reader does not).
             [](const PlantConfig& p) { return joint_list_text(p.options.torque_limit, 1e300); })
        .when([](const PlantConfig& p) { return p.options.saturates(); })
        .default_is("none");
    s.embed(&PlantConfig::options, options_section(true));
  });
  return section;
}

void read_plant_section(MapReader& plant, PlantConfig& out) {
  plant_section().read(plant, out);
  plant.finish();
}

std::string plant_section_yaml(const PlantConfig& plant) {
  if (!plant.any() && !plant.described) return "";
  std::string s = "plant:\n";
  plant_section().write(plant, "  ", s);
  return s;
}

}  // namespace fdcmac
