// An experiment on an n-joint arm from a robot description (issue 15): `arm.description` (a
// URDF file, path relative to the config file; the resolved config names the run directory's
// copy, see write_referenced_files), optionally `model.description` (the
// controller's model, for deliberate model error; default: the arm's file without the payload)
// and `joint_task:` (the joint-space reference, read only with a description). Each key is
// declared once here (reading, resolved YAML, docs/config.md); nothing is written for a config
// without a description, so the two-link configs' resolved YAML is unchanged.
// Gravity (`plant.gravity`, m/s², model/plant_config.hpp) is a base-frame vector, or a number g
// along the base's −z (the URDF convention, z up: a planar arm in the x–y plane is then
// horizontal, as the thesis's).
#pragma once

#include <string>
#include <vector>

#include <memory>

#include <Eigen/Core>

#include "fdcmac/io/config_schema.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/task/joint_task.hpp"

namespace fdcmac {

// The names of the descriptions' copies in a run directory (experiment.hpp, write_referenced_files): the
// resolved config.yaml names the copy, relative to itself, so it reruns where it lies and moves
// with its run directory; the copy also keeps the exact robot a stored result was computed with.
inline constexpr const char* kArmDescriptionCopy = "arm_description.urdf";
inline constexpr const char* kModelDescriptionCopy = "model_description.urdf";

struct DescriptionConfig {
  std::string arm;    // absolute path of arm.description; empty: the two-link closed form
  std::string model;  // absolute path of model.description; empty: `arm`
  // The descriptions' bytes, read once when the config is read (validation, the run and the
  // run directory's copy all use these; issue 25).
  std::string arm_text, model_text;
  // arm.base / arm.tip / arm.lump_past_tip, and the same keys of model: (with model.description).
  UrdfChainSelection arm_chain, model_chain;
  std::string base;   // directory relative paths are resolved against (the config file's)
  int joints = 0;     // of the arm's description, once read
  // joint_task, min-jerk: every joint moves from `from` to `to` and back in one lap, resting
  // `dwell` s at each end.
  std::vector<double> from, to;  // rad, one per joint
  double dwell = 0.5;            // s

  bool given() const { return !arm.empty(); }
  // The arm's and the controller model's UrdfArm from the bytes read (the model defaults to the
  // arm's description and chain). `gravity`: m/s², base frame.
  std::unique_ptr<UrdfArm> load_arm(const Eigen::Vector3d& gravity) const;
  std::unique_ptr<UrdfArm> load_model(const Eigen::Vector3d& gravity) const;
  // The reference for a lap of `lap_time` s.
  JointTask task(double lap_time) const;
};

// `description` in `arm:` and in `model:` (bound to the same struct: the model's check needs
// the arm's joint count).
const ConfigSection<DescriptionConfig>& arm_description_section();
const ConfigSection<DescriptionConfig>& model_description_section();
// The keys of `joint_task:`.
const ConfigSection<DescriptionConfig>& joint_task_section();
// After joint_task_section().read with a description: from and to given, the dwell below half
// the lap. Fails at the key (or at `top`'s joint_task).
void check_joint_task(MapReader& top, MapReader& joint_task, const DescriptionConfig& d, double lap_time);

// The reference against the description's position limits (issue 28 item 3), sampled every
// `dt` s over one lap (at most 100 000 samples): the first sample of a joint outside its
// [lower, upper] fails at `key` of `r`, naming the joint, the time and the value. Continuous
// joints and joints without <limit> are not checked.
void check_position_limits(const UrdfArm& arm, const JointReferenceSource& reference, double dt, MapReader& r, const std::string& key);
// The same for joint_task: a min-jerk swing's `from` or `to` outside a limit fails at that key
// (the swing stays between its end points, so they are its extremes).
void check_joint_task_limits(const UrdfArm& arm, const DescriptionConfig& d, MapReader& joint_task);

}  // namespace fdcmac
