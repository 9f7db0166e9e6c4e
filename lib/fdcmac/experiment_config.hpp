// An experiment as configured: every key of docs/config.md, with SPEC defaults in the member
// initialisers. parse_experiment() reads and validates a YamlDocument strictly (unknown keys,
// types, ranges and cross-key rules, each error naming file:line:column and key);
// to_yaml() writes the fully resolved config, which parses back to the same struct.
#pragma once

#include <string>
#include <vector>

#include "fdcmac/arm.hpp"
#include "fdcmac/square_task.hpp"
#include "fdcmac/yaml_reader.hpp"

namespace fdcmac {

struct SimConfig {
  double dt = 1e-3;               // s
  double control_period = 1e-3;   // s, a whole multiple of dt
  double max_joint_speed = 50.0;  // rad/s, divergence bound
  double max_torque = 1e4;        // N·m, divergence bound
};

struct ComputedTorqueConfig {};

struct ControllerConfig {
  std::string type = "computed_torque";  // computed_torque | forward_cmac
  double gain = 0.5;                     // Kp = Kv = gain·I
  std::string model = "real";            // real | nominal (computed torque)
  bool feedforward = true;               // include q̈d (SPEC §7)
};

struct OutputConfig {
  std::vector<long long> trace_iterations{1, -1};  // 1-based laps; negative counts from the end
  long long trace_stride = 10;                     // plant steps between trace rows
};

struct ExperimentConfig {
  std::string name = "experiment";
  long long iterations = 50;
  ArmParams arm;            // the real plant without payload
  double payload = 0.0;     // kg added to the real plant's m2 only [E6]
  ArmParams model;          // the controller's nominal model; defaults to `arm`
  SquareTaskParams task;
  SimConfig sim;
  ControllerConfig controller;
  OutputConfig output;

  ArmParams plant() const;                  // arm with payload added to m2
  int control_every() const;                // control_period / dt
  std::vector<int> traced_iterations() const;  // resolved, 1-based, sorted, unique
};

// `default_name` is used when the file has no `name` key (the CLI passes the file's stem).
ExperimentConfig parse_experiment(const YamlDocument& doc, const std::string& default_name);
std::string to_yaml(const ExperimentConfig& config);

// Loads a file, applies `overrides` (each "key.path=value", as --set) and parses it.
ExperimentConfig load_experiment(const std::string& path, const std::vector<std::string>& overrides = {});

// Letters, digits and . _ - only, so a name is a safe directory name.
bool is_safe_name(const std::string& name);

}  // namespace fdcmac
