// An experiment as configured: every key of docs/config.md, with SPEC defaults in the member
// initialisers. parse_experiment() reads and validates a YamlDocument strictly (unknown keys,
// types, ranges and cross-key rules, each error naming file:line:column and key);
// to_yaml() writes the fully resolved config, which parses back to the same struct.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "fdcmac/model/arm.hpp"
#include "fdcmac/cmac/cmac.hpp"
#include "fdcmac/control/forward_cmac.hpp"
#include "fdcmac/model/plant_config.hpp"
#include "fdcmac/task/square_task.hpp"
#include "fdcmac/model/types.hpp"
#include "fdcmac/io/yaml_reader.hpp"

namespace fdcmac {

struct SimConfig {
  double dt = 1e-3;               // s
  double control_period = 1e-3;   // s, a whole multiple of dt
  double max_joint_speed = 50.0;  // rad/s, divergence bound
  double max_torque = 1e4;        // N·m, divergence bound
};

// One CMAC of the forward_cmac controller (SPEC §5): its input signals, and per input the
// domain and cells per layer (resolved: one entry per input).
// Defaults: this project's choice, the thesis gives none (docs/cmac-sizing.md).
inline constexpr long long kDefaultCells = 8;
inline constexpr long long kDefaultLayers = 16;
inline constexpr long long kDefaultTableSize = 1 << 16;

struct CmacNetworkConfig {
  std::vector<std::string> inputs;                   // signal names (docs/config.md)
  std::vector<std::pair<double, double>> domain;     // per input, in the signal's unit
  std::vector<long long> cells;                      // per input
  long long layers = kDefaultLayers;
  long long table_size = kDefaultTableSize;
  bool hashed = true;
  // Robust weight-update modifications of this network (beyond the thesis; 0 = off).
  double e_modification = 0.0;  // ν_e
  double deadzone = 0.0;        // d0, units of ‖z‖
  double smoothing = 0.0;       // ν_s
};
// All ten signals with their SPEC §5 domains and the default sizes.
CmacNetworkConfig default_cmac_network();
CmacParams to_cmac_params(const CmacNetworkConfig& network, int outputs);

// Γ of the adaptive baselines: p1..p3 in (kg·m²)²/(N·m·s) … see docs/config.md for the choice.
inline constexpr std::array<double, 5> kDefaultAdaptation{1000.0, 1000.0, 1000.0, 10.0, 10.0};

struct ControllerConfig {
  std::string type = "computed_torque";  // computed_torque | forward_cmac | pd | slotine_li | adaptive_ct
  double gain = 0.5;                     // computed torque: Kp = Kv = gain·I; forward_cmac: G1 = G2 = gain·I
  std::string model = "real";            // real | nominal: the masses of M̂, F̂ (CT) or of the estimate g (forward_cmac)
  bool feedforward = true;               // include q̈d (SPEC §7)

  // forward_cmac only (SPEC §6); resolved from `method` (Table 4.1) and the overrides.
  long long method = 3;
  Mat2 g1 = 0.5 * Mat2::Identity();
  Mat2 g2 = 0.5 * Mat2::Identity();
  double alpha = 0.01;
  std::array<double, 5> beta = method_preset(3).beta;
  std::array<double, 5> nu = method_preset(3).nu;
  std::array<double, 5> gamma = method_preset(3).gamma;
  Mat4 lyapunov_q = Mat4::Identity();
  double pd_floor = 1e-2;                // 1/(kg·m²)
  std::string leakage = "whole";         // whole | active
  std::string cmac_f_prior = "none";     // none | model: Ĉ_F = g4,5 + C_F (beyond the thesis)
  CmacNetworkConfig cmac_m = default_cmac_network();
  CmacNetworkConfig cmac_f = default_cmac_network();

  // Baselines (docs/config.md): pd, slotine_li, adaptive_ct.
  Vec2 kp = Vec2(100.0, 100.0);          // pd: Kp diagonal, N·m/rad
  Vec2 kv = Vec2(20.0, 20.0);            // pd: Kv diagonal, N·m·s/rad
  double lambda = 5.0;                   // slotine_li: Λ = lambda·I, 1/s
  Vec2 kd = Vec2(20.0, 20.0);            // slotine_li: K_D diagonal, N·m·s/rad
  std::array<double, 5> adaptation = kDefaultAdaptation;  // slotine_li, adaptive_ct: Γ diagonal (p1..p5)
  double psi = 0.25;                     // adaptive_ct: E1 = e2 + psi·e1, 1/s, 0 < psi < gain
  double param_floor = 0.2;              // slotine_li, adaptive_ct: θ̂ ∈ [f θ0, θ0/f]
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
  PlantConfig plant_config;  // gravity (copied into arm.gravity and model.gravity) and plant options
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
