// DescriptionConfig: arm.description, model.description, joint_task (description_config.hpp).
#include "fdcmac/experiment/description_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <new>

#include <fmt/format.h>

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

// Reads `description` (bounded; once per command: read_file_once), loads it with the chain's keys to check it;
// returns its joint count (0 when absent). Every exception the loader can throw becomes an
// error at the key: at `base` or `tip` for a chain that cannot be taken, else at `description`.
int read_description(MapReader& r, const std::string& base, std::string& path, std::string& text,
                     const UrdfChainSelection& chain) {
  if (!r.has("description")) return 0;
  const std::string given = r.text("description", "");
  if (given.empty()) r.fail("description", "expected the path of a URDF robot description file, got an empty string");
  try {
    path = resolve(given, base);
    text = read_file_once(path, "robot description", kMaxDescriptionBytes);
    return UrdfArm::from_string(text, path, Eigen::Vector3d::Zero(), chain)->joints();
  } catch (const UrdfChainError& e) {
    r.fail(r.has(e.key()) ? e.key() : "description", e.what());
  } catch (const ConfigError& e) {
    r.fail("description", e.what());
  } catch (const FileReadError& e) {
    r.fail("description", e.what());
  } catch (const std::bad_alloc&) {
    r.fail("description", fmt::format("{}: out of memory while loading the robot description", path.empty() ? given : path));
  } catch (const std::exception& e) {
    r.fail("description", fmt::format("{}: cannot load the robot description: {}", path.empty() ? given : path, e.what()));
  }
}

// base, tip, lump_past_tip of `arm:` or `model:`, bound to one of the two selections.
void chain_keys(ConfigSection<DescriptionConfig>& s, UrdfChainSelection DescriptionConfig::*m, const char* whose) {
  using D = DescriptionConfig;
  auto name_key = [&](const char* key, std::string UrdfChainSelection::*field, const std::string& what, const char* fallback) {
    s.custom(key, {what}, "a link name of the description",
             [key, m, field](MapReader& r, D& d) {
               if (!r.has(key)) return;
               (d.*m).*field = r.text(key, "");
               if (((d.*m).*field).empty()) r.fail(key, "expected a link name, got an empty string");
             },
             [m, field](const D& d) { return fmt::format("\"{}\"", (d.*m).*field); })
        .when([m, field](const D& d) { return !((d.*m).*field).empty(); })
        .default_is(fallback);
  };
  name_key("base", &UrdfChainSelection::base,
           fmt::format("the link the {} chain starts from, fixed in the world (as KDL's Tree::getChain); links above it are "
                       "not part of the arm, its own inertia is carried by the world", whose),
           "the description's root link");
  name_key("tip", &UrdfChainSelection::tip,
           fmt::format("the link the {} chain ends at, the tool frame; links below it (fingers) and links off the chain are "
                       "ignored", whose),
           "the one leaf below `base` after every movable joint (several or none: an error listing the candidate tips)");
  s.custom("lump_past_tip",
           {fmt::format("lump the links hanging below `tip` (fingers, at their zero position) into the tip body of the {} "
                        "chain as one rigid inertia, instead of ignoring them", whose)},
           "`true`, `false`",
           [m](MapReader& r, D& d) { (d.*m).lump_past_tip = r.boolean("lump_past_tip", (d.*m).lump_past_tip); },
           [m](const D& d) { return std::string((d.*m).lump_past_tip ? "true" : "false"); })
      .when([m](const D& d) { return (d.*m).lump_past_tip; })
      .default_is("`false`");
}

// base, tip and lump_past_tip choose a description's chain: without a description, refused with `reason`.
void refuse_chain_keys(MapReader& r, const char* reason) {
  if (r.has("description")) return;
  for (const char* key : {"base", "tip", "lump_past_tip"}) {
    if (r.has(key)) r.fail(key, reason);
  }
}

}  // namespace

std::unique_ptr<UrdfArm> DescriptionConfig::load_arm(const Eigen::Vector3d& gravity) const {
  return UrdfArm::from_string(arm_text, arm, gravity, arm_chain);
}

std::unique_ptr<UrdfArm> DescriptionConfig::load_model(const Eigen::Vector3d& gravity) const {
  if (model.empty()) return load_arm(gravity);
  return UrdfArm::from_string(model_text, model, gravity, model_chain);
}

JointTask DescriptionConfig::task(double lap_time) const {
  std::vector<JointSignal> joints_of;
  for (std::size_t i = 0; i < from.size(); ++i) joints_of.emplace_back(MinJerkCycle{{from[i], to[i]}, dwell});
  return JointTask(lap_time, std::move(joints_of));
}

void check_joint_task(MapReader& top, MapReader& joint_task, const DescriptionConfig& d, double lap_time) {
  if (joint_task.has("sinusoids")) {
    joint_task.fail("sinusoids", "expected task.path: joint_sinusoids for joint sinusoids (task.joints: per joint {offset, terms: "
                                 "[{amplitude, frequency, phase}]}); joint_task is the min-jerk swing: from, to, dwell");
  }
  for (const char* key : {"from", "to"}) {
    if (!joint_task.has(key)) {
      top.fail("joint_task", fmt::format("expected joint_task.{}: {} joint angles, with arm.description (or task.path, e.g. joint_sinusoids)",
                                         key, d.joints));
    }
  }
  const double half_lap = 0.5 * lap_time;
  if (!(d.dwell < half_lap)) {
    joint_task.fail("dwell", fmt::format("expected less than half the lap, 6·task.section_time = {:.6g} s, got {} s", half_lap, d.dwell));
  }
}

void check_position_limits(const UrdfArm& arm, const JointReferenceSource& reference, double dt, MapReader& r, const std::string& key) {
  const double lap = reference.lap_time();
  const long long samples = std::min<long long>(100000, static_cast<long long>(std::ceil(lap / dt)));
  const auto& limits = arm.joint_limits();
  for (long long k = 0; k <= samples; ++k) {
    const double t = lap * static_cast<double>(k) / static_cast<double>(samples);
    const Eigen::VectorXd q = reference.at(t).q;
    for (std::size_t j = 0; j < limits.size(); ++j) {
      const UrdfArm::JointLimit& l = limits[j];
      const double v = q(static_cast<Eigen::Index>(j));
      if (l.position && !(v >= l.lower && v <= l.upper)) {
        r.fail(key, fmt::format("the reference leaves joint {} ('{}')'s position limits [{}, {}] of {}: q_d = {} at t = {} s",
                                j + 1, arm.joint_names()[j], number_text(l.lower), number_text(l.upper), arm.source(),
                                number_text(v), number_text(t)));
      }
    }
  }
}

void check_joint_task_limits(const UrdfArm& arm, const DescriptionConfig& d, MapReader& joint_task) {
  const auto& limits = arm.joint_limits();
  for (const auto& [key, angles] : {std::pair<const char*, const std::vector<double>*>{"from", &d.from}, {"to", &d.to}}) {
    for (std::size_t j = 0; j < angles->size() && j < limits.size(); ++j) {
      const UrdfArm::JointLimit& l = limits[j];
      const double v = (*angles)[j];
      if (l.position && !(v >= l.lower && v <= l.upper)) {
        joint_task.fail(key, fmt::format("entry {} = {} rad is outside joint {} ('{}')'s position limits [{}, {}] of {}", j + 1,
                                         number_text(v), j + 1, arm.joint_names()[j], number_text(l.lower),
                                         number_text(l.upper), arm.source()));
      }
    }
  }
}

const ConfigSection<DescriptionConfig>& arm_description_section() {
  using D = DescriptionConfig;
  static const ConfigSection<D> section([](ConfigSection<D>& s) {
    chain_keys(s, &D::arm_chain, "arm's");
    s.custom("description", {"a URDF robot description of the real arm (a serial chain out of the description's tree: "
                             "`arm.base` to `arm.tip`; KDL dynamics) instead of the closed-form two-link arm: `arm.m1` … `l2` "
                             "and `model.m1` … `l2` are refused, the reference is `joint_task` (or `task.path` placed by "
                             "`task.placement`)"},
             "a file path, relative to the config file",
             [](MapReader& r, D& d) {
               d.joints = read_description(r, d.base, d.arm, d.arm_text, d.arm_chain);
               refuse_chain_keys(r, "expected arm.description too: it chooses the chain of a robot description");
             },
             [](const D&) { return fmt::format("\"{}\"", kArmDescriptionCopy); })
        .note("the resolved config.yaml names the run directory's copy, `arm_description.urdf`")
        .when([](const D& d) { return d.given(); })
        .default_is("none: the two-link closed form");
  });
  return section;
}

const ConfigSection<DescriptionConfig>& model_description_section() {
  using D = DescriptionConfig;
  static const ConfigSection<D> section([](ConfigSection<D>& s) {
    chain_keys(s, &D::model_chain, "model's");
    s.custom("description", {"a URDF description of the controller's nominal model (`controller.model: nominal`)"},
             "a file path, relative to the config file; the same joint count as `arm.description`",
             [](MapReader& r, D& d) {
               refuse_chain_keys(r, "expected model.description too: without it the model is the arm's description and chain");
               if (!r.has("description")) return;
               if (!d.given()) r.fail("description", "expected arm.description too: a model description needs an arm description");
               const int n = read_description(r, d.base, d.model, d.model_text, d.model_chain);
               if (n != d.joints) {
                 r.fail("description", fmt::format("expected a model of the arm's {} joints, {} has {}", d.joints, d.model, n));
               }
             },
             [](const D&) { return fmt::format("\"{}\"", kModelDescriptionCopy); })
        .note("the resolved config.yaml names the run directory's copy, `model_description.urdf`")
        .when([](const D& d) { return !d.model.empty(); })
        .default_is("`arm.description`");
  });
  return section;
}

const ConfigSection<DescriptionConfig>& joint_task_section() {
  using D = DescriptionConfig;
  static const ConfigSection<D> section([](ConfigSection<D>& s) {
    auto angles = [](const char* key, std::vector<double> D::*m) {
      return [key, m](MapReader& r, D& d) {
        const std::size_t n = static_cast<std::size_t>(d.joints);
        d.*m = r.numbers(key, d.*m, n, NumberRange::angle());
      };
    };
    auto list = [](std::vector<double> D::*m) {
      return [m](const D& d) { return fmt::format("[{}]", fmt::join(d.*m, ", ")); };
    };
    s.custom("from", {"joint angles at the start of the lap, one per joint", "rad"},
             fmt::format("one number per joint of `arm.description`, each in {}", range_text(NumberRange::angle())),
             angles("from", &D::from), list(&D::from))
        .default_is("required with `arm.description` (without `task.path`)");
    s.custom("to", {"joint angles the lap swings to (min-jerk) before swinging back", "rad"},
             fmt::format("one number per joint, each in {}", range_text(NumberRange::angle())),
             angles("to", &D::to), list(&D::to))
        .default_is("required with `arm.description` (without `task.path`)");
    s.number("dwell", &D::dwell, NumberRange::non_negative(), {"rest at each end of the swing", "s"})
        .note("less than half the lap time (12·`task.section_time`)");
  });
  return section;
}

}  // namespace fdcmac
