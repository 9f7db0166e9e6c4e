// The `plant:` section of an experiment config (docs/config.md): gravity and the PlantOptions.
// Read strictly like every other section; written back only when something in it is on, so the
// resolved config of a thesis run is unchanged.
#pragma once

#include <string>

#include "fdcmac/model/plant_options.hpp"
#include "fdcmac/io/yaml_reader.hpp"

namespace fdcmac {

struct PlantConfig {
  double gravity = 0.0;  // m/s², applied to the real arm and to the controller's model alike
  PlantOptions options;
  bool any() const { return gravity != 0.0 || options.any(); }
};

// A per-joint value: one number (both joints) or a list [joint 1, joint 2], each in `range`.
Vec2 read_joint_pair(MapReader& r, const std::string& key, const Vec2& fallback, const NumberRange& range);

// Reads the keys of `plant` (a MapReader on the section) into `out`; calls plant.finish().
void read_plant_section(MapReader& plant, PlantConfig& out);

// The section as resolved YAML ("plant:\n  ..."), or "" when every option is off.
std::string plant_section_yaml(const PlantConfig& plant);

}  // namespace fdcmac
