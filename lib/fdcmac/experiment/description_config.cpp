// DescriptionConfig: arm.description, model.description, joint_task (description_config.hpp).
#include "fdcmac/experiment/description_config.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "fdcmac/io/atomic_file.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/io/file_reader.hpp"
#include "fdcmac/model/urdf_arm.hpp"

namespace fdcmac {
namespace {

// A description path as given, resolved against the config file's directory, absolute (the
// resolved config.yaml is written elsewhere and must still find it).
std::string resolve(const std::string& given, const std::string& base) {
  namespace fs = std::filesystem;
  fs::path p(given);
  if (p.is_relative()) p = fs::path(base) / p;
  return fs::absolute(p).lexically_normal().string();
}

// Reads `description`, loads the file to check it; returns its joint count (0 when absent).
int read_description(MapReader& r, const std::string& base, std::string& path) {
  if (!r.has("description")) return 0;
  path = resolve(r.text("description", ""), base);
  try {
    return UrdfArm::from_file(path, Eigen::Vector3d::Zero())->joints();
  } catch (const ConfigError& e) {
    r.fail("description", e.what());
  }
}

std::string quoted(const std::string& s) { return fmt::format("\"{}\"", s); }

std::string numbers_text(const std::vector<double>& v) {
  std::vector<std::string> items;
  for (double x : v) items.push_back(number_text(x));
  return fmt::format("[{}]", fmt::join(items, ", "));
}

// joint_task.sinusoids: one map per joint {offset, amplitudes, cycles, phases}.
void read_sinusoids(MapReader& r, DescriptionConfig& d) {
  if (!r.has("sinusoids")) return;
  std::vector<MapReader> joints = r.maps("sinusoids");
  if (joints.size() != static_cast<std::size_t>(d.joints)) {
    r.fail("sinusoids", fmt::format("expected {} entries (one per joint of the arm), got {}", d.joints, joints.size()));
  }
  d.sinusoids.clear();
  for (MapReader& j : joints) {
    JointSinusoidConfig c;
    c.offset = j.number("offset", 0.0);
    for (const char* key : {"amplitudes", "cycles"}) {
      if (!j.has(key)) j.fail(key, "expected a list: every term has an amplitude (rad) and whole cycles per lap");
    }
    c.cycles = j.integers("cycles", {}, 1, 1000000);
    const std::size_t k = c.cycles.size();
    c.amplitudes = j.numbers("amplitudes", {}, k);
    c.phases = j.numbers("phases", std::vector<double>(k, 0.0), k);
    j.finish();
    d.sinusoids.push_back(std::move(c));
  }
}

std::string sinusoids_text(const DescriptionConfig& d) {
  std::vector<std::string> joints;
  for (const JointSinusoidConfig& c : d.sinusoids) {
    joints.push_back(fmt::format("{{offset: {}, amplitudes: {}, cycles: [{}], phases: {}}}", number_text(c.offset),
                                 numbers_text(c.amplitudes), fmt::join(c.cycles, ", "), numbers_text(c.phases)));
  }
  return fmt::format("[{}]", fmt::join(joints, ", "));
}

// Copies a description into the run directory (read first: the source may be that very copy).
void copy_into(const std::string& from, const std::string& run_dir, const char* name) {
  const std::string text = read_file(from, "robot description");
  write_file_atomically((std::filesystem::path(run_dir) / name).string(), text);
}

}  // namespace

JointTask DescriptionConfig::task(double lap_time) const {
  std::vector<JointSignal> joints_of;
  for (std::size_t i = 0; i < from.size() && sinusoids.empty(); ++i) joints_of.emplace_back(MinJerkCycle{{from[i], to[i]}, dwell});
  for (const JointSinusoidConfig& c : sinusoids) {
    SinusoidSum sum;
    sum.offset = c.offset;
    for (std::size_t k = 0; k < c.cycles.size(); ++k) {
      // c cycles per lap: f = c / T_lap, so every term repeats with the lap.
      sum.terms.push_back(SinusoidTerm{c.amplitudes[k], static_cast<double>(c.cycles[k]) / lap_time, c.phases[k]});
    }
    joints_of.emplace_back(std::move(sum));
  }
  return JointTask(lap_time, std::move(joints_of));
}

void check_joint_task(MapReader& top, MapReader& joint_task, const DescriptionConfig& d, double lap_time) {
  if (!d.sinusoids.empty()) {
    for (const char* key : {"from", "to", "dwell"}) {
      if (joint_task.has(key)) {
        joint_task.fail(key, fmt::format("expected either sinusoids or from/to/dwell, not both: `{}` is the min-jerk swing's", key));
      }
    }
    return;
  }
  for (const char* key : {"from", "to"}) {
    if (!joint_task.has(key)) {
      top.fail("joint_task", fmt::format("expected joint_task.{}: {} joint angles, or joint_task.sinusoids, with arm.description",
                                         key, d.joints));
    }
  }
  const double half_lap = 0.5 * lap_time;
  if (!(d.dwell < half_lap)) {
    joint_task.fail("dwell", fmt::format("expected less than half the lap, 6·task.section_time = {} s, got {} s", half_lap, d.dwell));
  }
}

void copy_descriptions(const DescriptionConfig& d, const std::string& run_dir) {
  if (!d.given()) return;
  copy_into(d.arm, run_dir, kArmDescriptionCopy);
  if (!d.model.empty()) copy_into(d.model, run_dir, kModelDescriptionCopy);
}

const ConfigSection<DescriptionConfig>& arm_description_section() {
  using D = DescriptionConfig;
  static const ConfigSection<D> section = [] {
    ConfigSection<D> s;
    s.custom("description", {"a URDF robot description of the real arm (any serial chain, KDL dynamics); the n-joint pipeline "
                             "runs instead of the two-link closed form, `arm.m1` … `l2` are not used, the task is `joint_task`"},
             "a file path, relative to the config file",
             [](MapReader& r, D& d) { d.joints = read_description(r, d.base, d.arm); },
             [](const D&) { return quoted(kArmDescriptionCopy); })
        .note("the resolved config.yaml names the run directory's copy, `arm_description.urdf`")
        .when([](const D& d) { return d.given(); })
        .default_is("none: the two-link closed form");
    return s;
  }();
  return section;
}

const ConfigSection<DescriptionConfig>& model_description_section() {
  using D = DescriptionConfig;
  static const ConfigSection<D> section = [] {
    ConfigSection<D> s;
    s.custom("description", {"a URDF description of the controller's nominal model (`controller.model: nominal`)"},
             "a file path, relative to the config file; the same joint count as `arm.description`",
             [](MapReader& r, D& d) {
               if (!r.has("description")) return;
               if (!d.given()) r.fail("description", "expected arm.description too: a model description needs an arm description");
               const int n = read_description(r, d.base, d.model);
               if (n != d.joints) {
                 r.fail("description", fmt::format("expected a model of the arm's {} joints, {} has {}", d.joints, d.model, n));
               }
             },
             [](const D&) { return quoted(kModelDescriptionCopy); })
        .note("the resolved config.yaml names the run directory's copy, `model_description.urdf`")
        .when([](const D& d) { return !d.model.empty(); })
        .default_is("`arm.description`");
    return s;
  }();
  return section;
}

const ConfigSection<DescriptionConfig>& joint_task_section() {
  using D = DescriptionConfig;
  static const ConfigSection<D> section = [] {
    ConfigSection<D> s;
    auto angles = [](const char* key, std::vector<double> D::*m) {
      return [key, m](MapReader& r, D& d) {
        const std::size_t n = static_cast<std::size_t>(d.joints);
        d.*m = r.numbers(key, d.*m, n);
      };
    };
    auto list = [](std::vector<double> D::*m) {
      return [m](const D& d) { return fmt::format("[{}]", fmt::join(d.*m, ", ")); };
    };
    s.custom("from", {"joint angles at the start of the lap, one per joint", "rad"}, "one number per joint of `arm.description`",
             angles("from", &D::from), list(&D::from))
        .when([](const D& d) { return d.sinusoids.empty(); })
        .default_is("required with `arm.description` (unless `sinusoids`)");
    s.custom("to", {"joint angles the lap swings to (min-jerk) before swinging back", "rad"}, "one number per joint",
             angles("to", &D::to), list(&D::to))
        .when([](const D& d) { return d.sinusoids.empty(); })
        .default_is("required with `arm.description` (unless `sinusoids`)");
    s.number("dwell", &D::dwell, NumberRange::non_negative(), {"rest at each end of the swing", "s"})
        .when([](const D& d) { return d.sinusoids.empty(); })
        .note("less than half the lap time (12·`task.section_time`)");
    s.custom("sinusoids",
             {"instead of from/to/dwell, per joint `{offset, amplitudes: [A…], cycles: [c…], phases: [φ…]}`: "
              "q_j = offset + Σ A sin(2π c t / T_lap + φ), exact q̇d, q̈d (a persistently exciting reference)",
              "rad, cycles per lap, rad"},
             "one entry per joint; cycles whole, ≥ 1; amplitudes, phases as many as cycles (phases default 0)",
             [](MapReader& r, D& d) { read_sinusoids(r, d); }, [](const D& d) { return sinusoids_text(d); })
        .when([](const D& d) { return !d.sinusoids.empty(); })
        .default_is("none: the min-jerk swing");
    return s;
  }();
  return section;
}

}  // namespace fdcmac
