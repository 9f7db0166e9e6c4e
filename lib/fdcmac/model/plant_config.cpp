#include "fdcmac/model/plant_config.hpp"

#include <cmath>

#include <fmt/format.h>

namespace fdcmac {

Vec2 read_joint_pair(MapReader& r, const std::string& key, const Vec2& fallback, const NumberRange& range) {
  const std::vector<double> v = r.numbers_or_one(key, {fallback(0), fallback(1)}, 2, range, "both joints");
  return Vec2(v[0], v[1]);
}

namespace {

std::string pair_text(const Vec2& v) { return fmt::format("[{}, {}]", v(0), v(1)); }

}  // namespace

void read_plant_section(MapReader& plant, PlantConfig& out) {
  const NumberRange non_negative = NumberRange::non_negative();
  const NumberRange positive = NumberRange::positive();
  out.gravity = plant.number("gravity", out.gravity, NumberRange::closed(0.0, 100.0));
  PlantOptions& o = out.options;

  MapReader friction = plant.child("friction");
  o.friction.viscous = read_joint_pair(friction, "viscous", o.friction.viscous, non_negative);
  o.friction.coulomb = read_joint_pair(friction, "coulomb", o.friction.coulomb, non_negative);
  o.friction.smoothing = friction.number("smoothing", o.friction.smoothing, non_negative);
  friction.finish();

  MapReader dist = plant.child("disturbance");
  const std::string type = dist.choice("type", to_string(o.disturbance.type), {"none", "constant", "sinusoid", "random"});
  for (auto t : {DisturbanceParams::Type::none, DisturbanceParams::Type::constant, DisturbanceParams::Type::sinusoid,
                 DisturbanceParams::Type::random}) {
    if (type == to_string(t)) o.disturbance.type = t;
  }
  o.disturbance.torque = read_joint_pair(dist, "torque", o.disturbance.torque, NumberRange::any());
  o.disturbance.amplitude = read_joint_pair(dist, "amplitude", o.disturbance.amplitude, non_negative);
  o.disturbance.frequency = dist.number("frequency", o.disturbance.frequency, positive);
  o.disturbance.phase = read_joint_pair(dist, "phase", o.disturbance.phase, NumberRange::any());
  o.disturbance.std_dev = read_joint_pair(dist, "std", o.disturbance.std_dev, non_negative);
  o.disturbance.bandwidth = dist.number("bandwidth", o.disturbance.bandwidth, positive);
  o.disturbance.components = static_cast<int>(dist.integer("components", o.disturbance.components, 1, 4096));
  o.disturbance.seed = static_cast<std::uint64_t>(dist.integer("seed", static_cast<long long>(o.disturbance.seed), 0, 1LL << 62));
  dist.finish();

  MapReader noise = plant.child("sensor_noise");
  o.sensor_noise.q_std = read_joint_pair(noise, "q_std", o.sensor_noise.q_std, non_negative);
  o.sensor_noise.dq_std = read_joint_pair(noise, "dq_std", o.sensor_noise.dq_std, non_negative);
  o.sensor_noise.seed = static_cast<std::uint64_t>(noise.integer("seed", static_cast<long long>(o.sensor_noise.seed), 0, 1LL << 62));
  noise.finish();

  o.torque_limit = read_joint_pair(plant, "torque_limit", o.torque_limit, positive);

  MapReader sched = plant.child("payload_schedule");
  PayloadSchedule& s = o.payload_schedule;
  s.mass = sched.number("mass", s.mass, NumberRange::closed(0.0, 1000.0));
  s.pick_at = sched.number("pick_at", s.pick_at, NumberRange{0.0, 1.0, false, true});
  s.drop_at = sched.number("drop_at", s.drop_at, NumberRange{0.0, 1.0, false, true});
  if (s.pick_at == s.drop_at) sched.fail("drop_at", fmt::format("expected a lap fraction different from pick_at = {}", s.pick_at));
  s.from_iteration = static_cast<int>(sched.integer("from_iteration", s.from_iteration, 1, 100000));
  sched.finish();

  plant.finish();
}

std::string plant_section_yaml(const PlantConfig& plant) {
  if (!plant.any()) return "";
  const PlantOptions& o = plant.options;
  std::string s = "plant:\n";
  auto line = [&s](const std::string& text) { s += text; s += '\n'; };
  line(fmt::format("  gravity: {}", plant.gravity));
  if (o.friction.enabled()) {
    line("  friction:");
    line(fmt::format("    viscous: {}", pair_text(o.friction.viscous)));
    line(fmt::format("    coulomb: {}", pair_text(o.friction.coulomb)));
    line(fmt::format("    smoothing: {}", o.friction.smoothing));
  }
  const DisturbanceParams& d = o.disturbance;
  if (d.enabled()) {
    line("  disturbance:");
    line(fmt::format("    type: {}", to_string(d.type)));
    switch (d.type) {
      case DisturbanceParams::Type::constant:
        line(fmt::format("    torque: {}", pair_text(d.torque)));
        break;
      case DisturbanceParams::Type::sinusoid:
        line(fmt::format("    amplitude: {}", pair_text(d.amplitude)));
        line(fmt::format("    frequency: {}", d.frequency));
        line(fmt::format("    phase: {}", pair_text(d.phase)));
        break;
      case DisturbanceParams::Type::random:
        line(fmt::format("    std: {}", pair_text(d.std_dev)));
        line(fmt::format("    bandwidth: {}", d.bandwidth));
        line(fmt::format("    components: {}", d.components));
        line(fmt::format("    seed: {}", d.seed));
        break;
      case DisturbanceParams::Type::none:
        break;
    }
  }
  if (o.sensor_noise.enabled()) {
    line("  sensor_noise:");
    line(fmt::format("    q_std: {}", pair_text(o.sensor_noise.q_std)));
    line(fmt::format("    dq_std: {}", pair_text(o.sensor_noise.dq_std)));
    line(fmt::format("    seed: {}", o.sensor_noise.seed));
  }
  if (o.saturates()) {
    // An infinite limit on one joint is written as a large finite one (YAML has .inf, our reader does not).
    line(fmt::format("  torque_limit: [{}, {}]", std::isfinite(o.torque_limit(0)) ? o.torque_limit(0) : 1e300,
                     std::isfinite(o.torque_limit(1)) ? o.torque_limit(1) : 1e300));
  }
  if (o.payload_schedule.enabled()) {
    const PayloadSchedule& p = o.payload_schedule;
    line("  payload_schedule:");
    line(fmt::format("    mass: {}", p.mass));
    line(fmt::format("    pick_at: {}", p.pick_at));
    line(fmt::format("    drop_at: {}", p.drop_at));
    line(fmt::format("    from_iteration: {}", p.from_iteration));
  }
  return s;
}

}  // namespace fdcmac
