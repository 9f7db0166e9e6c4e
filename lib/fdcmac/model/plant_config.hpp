// The `plant:` section of an experiment config (docs/config.md): gravity and the PlantOptions,
// each key declared once (plant_section) for reading, the resolved config and the docs. Written
// back only when something in it is on, so the resolved config of a thesis run is unchanged.
#pragma once

#include <string>

#include "fdcmac/model/plant_options.hpp"
#include "fdcmac/io/config_schema.hpp"

namespace fdcmac {

struct PlantConfig {
  double gravity = 0.0;  // m/s², applied to the real arm and to the controller's model alike
  PlantOptions options;
  bool any() const { return gravity != 0.0 || options.any(); }
};

// The declarations of every `plant:` key (reading, resolved YAML, docs/config.md).
const ConfigSection<PlantConfig>& plant_section();

// Reads the keys of `plant` (a MapReader on the section) into `out`; calls plant.finish().
void read_plant_section(MapReader& plant, PlantConfig& out);

// The section as resolved YAML ("plant:\n  ..."), or "" when every option is off.
std::string plant_section_yaml(const PlantConfig& plant);

}  // namespace fdcmac
