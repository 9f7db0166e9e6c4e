// An experiment on an n-joint arm from a robot description (issue 15): `arm.description` (a
// URDF file, path relative to the config file), optionally `model.description` (the
// controller's model, for deliberate model error; default: the arm's file without the payload)
// and `joint_task:` (the joint-space reference, read only with a description). Each key is
// declared once here (reading, resolved YAML, docs/config.md); nothing is written for a config
// without a description, so the two-link configs' resolved YAML is unchanged.
// Gravity (`plant.gravity`, m/s²) acts along the base's −z (the URDF convention, z up): a
// planar arm in the x–y plane is then horizontal, as the thesis's.
#pragma once

#include <string>
#include <vector>

#include "fdcmac/io/config_schema.hpp"
#include "fdcmac/task/joint_task.hpp"

namespace fdcmac {

struct DescriptionConfig {
  std::string arm;    // absolute path of arm.description; empty: the two-link closed form
  std::string model;  // absolute path of model.description; empty: `arm`
  std::string base;   // directory relative paths are resolved against (the config file's)
  int joints = 0;     // of the arm's description, once read
  // joint_task: every joint moves from `from` to `to` and back in one lap (min-jerk), resting
  // `dwell` s at each end.
  std::vector<double> from, to;  // rad, one per joint
  double dwell = 0.5;            // s

  bool given() const { return !arm.empty(); }
  // The reference for a lap of `lap_time` s.
  JointTask task(double lap_time) const;
};

// `description` in `arm:` and in `model:` (bound to the same struct: the model's check needs
// the arm's joint count).
const ConfigSection<DescriptionConfig>& arm_description_section();
const ConfigSection<DescriptionConfig>& model_description_section();
// The keys of `joint_task:`.
const ConfigSection<DescriptionConfig>& joint_task_section();

}  // namespace fdcmac
