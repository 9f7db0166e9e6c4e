#include "fdcmac/control/forward_cmac.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace fdcmac {

ForwardCmacGains method_preset(int method, int joints) {
  if (joints < 1 || joints > kForwardCmacMaxJoints) {
    throw std::invalid_argument(fmt::format("ForwardCmac: joints must be 1 … {}, got {}", kForwardCmacMaxJoints, joints));
  }
  // Table 4.1: one value for C_M's columns, one for C_F's.
  double beta_m, beta_f, nu_m, nu_f, gamma_m, gamma_f;
  switch (method) {
    case 1:
      beta_m = 0.5, beta_f = 1.0, nu_m = 0.5, nu_f = 0.5, gamma_m = 0.0, gamma_f = 0.0;
      break;
    case 2:
      beta_m = 0.05, beta_f = 0.05, nu_m = 0.0, nu_f = 0.0, gamma_m = 1000.0, gamma_f = 1000.0;
      break;
    case 3:
      beta_m = 0.05, beta_f = 5.0, nu_m = 0.0, nu_f = 0.01, gamma_m = 1000.0, gamma_f = 0.0;  // ν4,5 [E10]
      break;
    default:
      throw std::invalid_argument(fmt::format("method_preset: method must be 1, 2 or 3, got {}", method));
  }
  const auto m = static_cast<std::size_t>(cmac_m_outputs(joints)), f = static_cast<std::size_t>(joints);
  ForwardCmacGains g;
  g.beta.assign(m, beta_m);
  g.beta.resize(m + f, beta_f);
  g.nu.assign(m, nu_m);
  g.nu.resize(m + f, nu_f);
  g.gamma.assign(m, gamma_m);
  g.gamma.resize(m + f, gamma_f);
  return g;
}

}  // namespace fdcmac
