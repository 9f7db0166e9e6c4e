// `controller.type: forward_cmac` (SPEC §6): its config — gains, Table 4.1 method presets and
// the two networks C_M, C_F — its key declarations and its factory.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "fdcmac/cmac/cmac.hpp"
#include "fdcmac/control/controller_registry.hpp"
#include "fdcmac/control/forward_cmac.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

// One CMAC of the forward_cmac controller (SPEC §5): its input signals, and per input the
// domain and cells per layer (resolved: one entry per input).
// Defaults: this project's choice, the thesis gives none (docs/cmac-sizing.md).
inline constexpr long long kDefaultCells = 8;
inline constexpr long long kDefaultLayers = 16;
inline constexpr long long kDefaultTableSize = 1 << 16;
// Outputs of the two networks (SPEC §5, [E4]): C_M estimates M⁻¹ (3 entries), C_F −M⁻¹V (2).
inline constexpr int kCmacMOutputs = 3;
inline constexpr int kCmacFOutputs = 2;

struct CmacNetworkConfig {
  int joints = 2;  // the arm's joint count: context for reading (which signals exist), not a key
  std::vector<std::string> inputs;                // signal names (docs/config.md)
  std::vector<std::pair<double, double>> domain;  // per input, in the signal's unit
  // Per input: its domain was given (`domain.<signal>`), not a default; an arm from a description
  // replaces the defaults by its own (experiment/cmac_domain_defaults.hpp) and keeps these.
  std::vector<bool> domain_given;
  std::vector<long long> cells;                   // per input
  long long layers = kDefaultLayers;
  long long table_size = kDefaultTableSize;
  bool hashed = true;
  // Robust weight-update modifications of this network (beyond the thesis; 0 = off).
  double e_modification = 0.0;  // ν_e
  double deadzone = 0.0;        // d0, units of ‖z‖
  double smoothing = 0.0;       // ν_s
};
// The default inputs of an arm of `joints` joints (two: all ten signals with their SPEC §5
// domains; cmac_signal.hpp) and the default sizes.
CmacNetworkConfig default_cmac_network(int joints = 2);
// The declarations of a network's keys, for a network of `outputs` outputs (its row limit).
const ConfigSection<CmacNetworkConfig>& cmac_network_section(int outputs);

// The five columns of a two-joint gain list (method_preset(m, 2)).
inline std::array<double, 5> five_columns(const std::vector<double>& v) { return {v.at(0), v.at(1), v.at(2), v.at(3), v.at(4)}; }

enum class Leakage { whole, active };  // −νŵ on every row of the table, or on the Q active rows
enum class CmacFPrior { none, model };  // Ĉ_F = C_F's output, or g4,5 + C_F's output
enum class CmacMPrior { none, model };  // Ĉ_M = C_M's output, or M̂⁻¹ (g1–3) + C_M's output

struct ForwardCmacConfig final : ControllerConfigBase<ForwardCmacConfig> {
  double gain = 0.5;                      // G1 = G2 = gain·I unless g1, g2 are given
  ModelChoice model = ModelChoice::real;  // the masses of the model estimate g
  bool feedforward = true;                // include q̈d (SPEC §7)
  long long method = 3;                   // Table 4.1 preset of beta, nu, gamma
  Mat2 g1 = 0.5 * Mat2::Identity();
  Mat2 g2 = 0.5 * Mat2::Identity();
  double alpha = 0.01;
  std::array<double, 5> beta = five_columns(method_preset(3).beta);
  std::array<double, 5> nu = five_columns(method_preset(3).nu);
  std::array<double, 5> gamma = five_columns(method_preset(3).gamma);
  Mat4 lyapunov_q = Mat4::Identity();
  double pd_floor = 1e-2;  // 1/(kg·m²)
  CmacMProjection projection = CmacMProjection::positive_definite;      // [E8]
  CmacFSupervision cmac_f_supervision = CmacFSupervision::corrected;    // [E3]
  Leakage leakage = Leakage::whole;
  CmacFPrior cmac_f_prior = CmacFPrior::none;  // beyond the thesis
  CmacMPrior cmac_m_prior = CmacMPrior::none;  // beyond the thesis
  long long learning_until = 0;                // beyond the thesis: freeze learning after this lap; 0 never
  bool trained_fraction = false;               // beyond the thesis: the cmac_m_trained_fraction column
  CmacNetworkConfig cmac_m = default_cmac_network();
  CmacNetworkConfig cmac_f = default_cmac_network();
  // On another joint count the networks' defaults are that arm's (default_cmac_network(n)).
  void set_joints(int n) override;
};

// The controller's parameters on the config's arm (c.joints joints): on a chain a g1, g2 or Q
// number s is s·I and a five-list's C_M and C_F values fill their n(n+1)/2 and n columns.
// Assumes the config's checks passed.
template <class Model>
ForwardCmacParamsT<Model> forward_cmac_params(const ForwardCmacConfig& config, double control_period);
extern template ForwardCmacParamsT<Arm> forward_cmac_params<Arm>(const ForwardCmacConfig&, double);
extern template ForwardCmacParamsT<ArmDynamics> forward_cmac_params<ArmDynamics>(const ForwardCmacConfig&, double);

}  // namespace fdcmac
