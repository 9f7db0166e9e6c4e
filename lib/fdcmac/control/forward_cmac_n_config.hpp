// `controller.type: forward_cmac` on an n-joint arm (issue 15): the same keys as on the two-link
// arm (forward_cmac_config.hpp) — a user writes `{type: forward_cmac, method: 3, gain: 1}` for
// any arm — mapped onto ForwardCmacN. Joint signals and their defaults come from the joint count
// the config was read with (ControllerConfig::set_joints). Where a two-link key has no n-joint
// meaning the n-joint rules below refuse it at its key:
//   g1, g2        a number s (s·I); a 2×2 matrix only on two joints
//   lyapunov_q    a number s (s·I of 2n×2n); a 4×4 matrix only on two joints
//   beta, nu, gamma  one value for all of C_M's columns (entries 1–3) and one for C_F's (4, 5);
//                 on two joints the five columns as they are
// The resolved config.yaml writes g1, g2 and lyapunov_q as that number s on n ≠ 2 joints. Every
// other key means on n joints what it means on two (projection, cmac_f_supervision,
// cmac_m_prior, cmac_f_prior, learning_until, trained_fraction, leakage, the networks' keys).
#pragma once

#include <memory>

#include "fdcmac/control/controller_registry.hpp"
#include "fdcmac/control/forward_cmac_config.hpp"
#include "fdcmac/control/forward_cmac_n.hpp"
#include "fdcmac/io/yaml_reader.hpp"

namespace fdcmac {

// The checks of an n-joint arm (c.joints), each failing at its key (file:line:column).
void check_forward_cmac_n(MapReader& r, const ForwardCmacConfig& c);
// The parameters of ForwardCmacN for c.joints joints. Assumes check_forward_cmac_n passed.
ForwardCmacNParams forward_cmac_n_params(const ForwardCmacConfig& c, double control_period);
std::unique_ptr<ControllerN> make_forward_cmac_n(const ForwardCmacConfig& c, const ControllerSettingN& s);

}  // namespace fdcmac
