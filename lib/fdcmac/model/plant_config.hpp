// The `plant:` section of an experiment config (docs/config.md): gravity and the PlantOptions,
// each key declared once (plant_section) for reading, the resolved config and the docs. Written
// back only when something in it is on, so the resolved config of a thesis run is unchanged.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fdcmac/model/plant_options.hpp"
#include "fdcmac/io/config_schema.hpp"

namespace fdcmac {

// `plant.gravity` is a number g (m/s²) or, on an arm from a description, a vector in its base
// frame. The number keeps one meaning per arm: along −y of the plane for the two-link closed
// form (G(q) = [p4 c1 + p5 c12, p5 c12]), along the base's −z for a description (the URDF
// convention, z up), i.e. the vector (0, 0, −g), bit for bit. A described arm's resolved config
// always says its gravity as that vector, even 0, so no reader has to know the convention.
struct PlantConfig {
  double gravity = 0.0;                           // m/s², the number form
  std::optional<Eigen::Vector3d> gravity_vector;  // m/s², base frame: the vector form (arm.description)
  bool described = false;  // set before reading: arm.description is given (the vector form is allowed)
  // Set before reading on a described arm: its joints' effort limits (0: none given), for
  // `torque_limit: description`; called only when that is asked for.
  struct EffortLimit {
    std::string joint;
    double effort = 0.0;
  };
  std::function<std::vector<EffortLimit>()> effort_limits;
  // One entry per joint of the arm the config is read for (PlantOptionsT<VecX>::resized_to before
  // reading; two by default); the two-link plant takes plant_options_as<Vec2>.
  PlantOptionsT<VecX> options;
  bool any() const { return gravity != 0.0 || gravity_vector.has_value() || options.any(); }
  // The gravity vector of a described arm, base frame: the vector, or (0, 0, −g) for a number.
  Eigen::Vector3d gravity_in_base() const {
    return gravity_vector ? *gravity_vector : Eigen::Vector3d(0.0, 0.0, gravity == 0.0 ? 0.0 : -gravity);
  }
};

// The declarations of every `plant:` key (reading, resolved YAML, docs/config.md).
const ConfigSection<PlantConfig>& plant_section();

// Reads the keys of `plant` (a MapReader on the section) into `out`; calls plant.finish().
void read_plant_section(MapReader& plant, PlantConfig& out);

// The section as resolved YAML ("plant:\n  ..."), or "" when every option is off (and the arm
// is not described: a described arm's gravity is always written).
std::string plant_section_yaml(const PlantConfig& plant);

}  // namespace fdcmac
