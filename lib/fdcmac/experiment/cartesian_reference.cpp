#include "fdcmac/experiment/cartesian_reference.hpp"

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <mutex>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/task/cartesian_joint_reference.hpp"
#include "fdcmac/task/path_placement_config.hpp"

namespace fdcmac {

std::unique_ptr<JointReferenceSource> make_reference(const ExperimentConfig& config, const ArmDynamics& arm, const PathConfig& path) {
  return make_joint_reference(arm, path, config.task, config.described_arm().cartesian.placement, config.sim.dt);
}

std::shared_ptr<const TabulatedCartesianReference> tabulate_cartesian_reference(const ExperimentConfig& config) {
  auto t = std::make_shared<TabulatedCartesianReference>();
  t->arm = config.described_arm().description.load_arm(Eigen::Vector3d::Zero());
  t->reference = make_reference(config, *t->arm, config.path);
  for (const PathScheduleEntry& e : config.path_schedule) {
    if (e.from_iteration > config.iterations) break;  // never reached: neither built nor tabulated
    t->schedule.push_back({e.from_iteration, make_reference(config, *t->arm, e.path)});
  }
  return t;
}

namespace {

// A byte string as its length and its bytes (no two strings run together in the key).
void add_bytes(std::string& key, const std::string& bytes) {
  key += fmt::format("{}:", bytes.size());
  key += bytes;
  key += '\n';
}

// fmt's "{}" writes the shortest text that reads back to the same double: equal text, equal value.
void add_path(std::string& key, const PathConfig& path) {
  key += fmt::format("kind {} limits {} {} {}\n", static_cast<int>(path.kind), path.limits.max_speed, path.limits.max_accel,
                     path.limits.min_abs_sin_q2);
  if (path.kind == PathKind::file) add_bytes(key, path.file.text);
}

std::size_t samples_of(const JointReferenceSource* reference) {
  const auto* c = dynamic_cast<const CartesianJointReference*>(reference);
  return c == nullptr ? 0 : c->samples();
}

std::size_t samples_of(const TabulatedCartesianReference& t) {
  std::size_t n = samples_of(t.reference.get());
  for (const TabulatedCartesianReference::Entry& e : t.schedule) n += samples_of(e.reference.get());
  return n;
}

struct Cache {
  struct Kept {
    std::string key;
    std::shared_ptr<const TabulatedCartesianReference> tabulated;
    std::size_t samples = 0;
  };
  std::mutex mutex;
  std::vector<Kept> kept;  // least recently used first
};

Cache& cache() {
  static Cache c;
  return c;
}

}  // namespace

std::string tabulation_key(const ExperimentConfig& config) {
  const DescribedArmSetup& described = config.described_arm();
  const DescriptionConfig& d = described.description;
  std::string key;
  add_bytes(key, d.arm_text);
  add_bytes(key, d.arm_chain.base);
  add_bytes(key, d.arm_chain.tip);
  key += fmt::format("lump {} dt {}\n", d.arm_chain.lump_past_tip, config.sim.dt);
  // Every kind's keys as the resolved config writes them (the square's always: a schedule's
  // square entries take the task's), then what that text leaves out: limits and file bytes.
  task_section().write(config.task, "", key);
  key += path_yaml(config.path, config.task, config.path_schedule, true, "");
  add_path(key, config.path);
  std::size_t reached = 0;
  for (const PathScheduleEntry& e : config.path_schedule) {
    add_path(key, e.path);
    if (e.from_iteration <= config.iterations) ++reached;
  }
  key += fmt::format("schedule {} of {}\n", reached, config.path_schedule.size());
  const PathPlacement& p = described.cartesian.placement;
  key += fmt::format("placement {} {} {} {} {} {} {} {} {} elbow {} start [{}] posture [{}] ik {} sigma {}\n", p.origin(0), p.origin(1),
                     p.origin(2), p.rotation(0), p.rotation(1), p.rotation(2), p.tool_orientation(0), p.tool_orientation(1),
                     p.tool_orientation(2), p.elbow_positive, fmt::join(p.start, " "), fmt::join(p.posture, " "), p.ik_tolerance,
                     p.min_singular_value);
  return key;
}

std::shared_ptr<const TabulatedCartesianReference> find_tabulated_reference(const ExperimentConfig& config) {
  const std::string key = tabulation_key(config);
  Cache& c = cache();
  const std::lock_guard<std::mutex> lock(c.mutex);
  const auto hit = std::find_if(c.kept.begin(), c.kept.end(), [&](const Cache::Kept& k) { return k.key == key; });
  if (hit == c.kept.end()) return nullptr;
  std::rotate(hit, std::next(hit), c.kept.end());  // now the most recently used
  return c.kept.back().tabulated;
}

std::shared_ptr<const TabulatedCartesianReference> keep_tabulated_reference(const ExperimentConfig& config,
                                                                           std::shared_ptr<const TabulatedCartesianReference> tabulated) {
  const std::size_t samples = samples_of(*tabulated);
  if (samples > kCachedSamples) return tabulated;
  std::string key = tabulation_key(config);
  Cache& c = cache();
  const std::lock_guard<std::mutex> lock(c.mutex);
  // Another thread may have kept the same table meanwhile: keep one.
  c.kept.erase(std::remove_if(c.kept.begin(), c.kept.end(), [&](const Cache::Kept& k) { return k.key == key; }), c.kept.end());
  std::size_t total = samples;
  for (const Cache::Kept& k : c.kept) total += k.samples;
  std::size_t drop = 0;
  while (drop < c.kept.size() && (c.kept.size() - drop >= kCachedReferences || total > kCachedSamples)) total -= c.kept[drop++].samples;
  c.kept.erase(c.kept.begin(), c.kept.begin() + static_cast<std::ptrdiff_t>(drop));
  c.kept.push_back({std::move(key), tabulated, samples});
  return tabulated;
}

std::vector<ScheduledReference> reference_schedule(const TabulatedCartesianReference& tabulated) {
  std::vector<ScheduledReference> out{{1, tabulated.reference.get()}};
  for (const TabulatedCartesianReference::Entry& e : tabulated.schedule) {
    out.push_back({static_cast<int>(e.from_iteration), e.reference.get()});
  }
  return out;
}

}  // namespace fdcmac
