// DescriptionConfig: arm.description, model.description, joint_task (description_config.hpp).
#include "fdcmac/experiment/description_config.hpp"

#include <filesystem>

#include <fmt/format.h>

#include "fdcmac/io/config_error.hpp"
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

}  // namespace

JointTask DescriptionConfig::task(double lap_time) const {
  std::vector<JointSignal> joints_of;
  for (std::size_t i = 0; i < from.size(); ++i) joints_of.emplace_back(MinJerkCycle{{from[i], to[i]}, dwell});
  return JointTask(lap_time, std::move(joints_of));
}

const ConfigSection<DescriptionConfig>& arm_description_section() {
  using D = DescriptionConfig;
  static const ConfigSection<D> section = [] {
    ConfigSection<D> s;
    s.custom("description", {"a URDF robot description of the real arm (any serial chain, KDL dynamics); the n-joint pipeline "
                             "runs instead of the two-link closed form, `arm.m1` … `l2` are not used, the task is `joint_task`"},
             "a file path, relative to the config file",
             [](MapReader& r, D& d) { d.joints = read_description(r, d.base, d.arm); },
             [](const D& d) { return quoted(d.arm); })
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
             [](const D& d) { return quoted(d.model); })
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
        .default_is("required with `arm.description`");
    s.custom("to", {"joint angles the lap swings to (min-jerk) before swinging back", "rad"}, "one number per joint",
             angles("to", &D::to), list(&D::to))
        .default_is("required with `arm.description`");
    s.number("dwell", &D::dwell, NumberRange::non_negative(), {"rest at each end of the swing", "s"})
        .note("less than half the lap time (12·`task.section_time`)");
    return s;
  }();
  return section;
}

}  // namespace fdcmac
