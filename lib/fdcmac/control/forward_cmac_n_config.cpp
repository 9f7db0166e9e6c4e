#include "fdcmac/control/forward_cmac_n_config.hpp"

#include <fmt/format.h>

namespace fdcmac {
namespace {

bool multiple_of_identity(const Eigen::MatrixXd& m) { return m == m(0, 0) * Eigen::MatrixXd::Identity(m.rows(), m.cols()); }

// The n-joint value of C_M's (first = 0, count = 3) or C_F's (3, 2) entries of a five-list, if
// they are equal.
bool uniform(const std::array<double, 5>& v, std::size_t first, std::size_t count) {
  for (std::size_t i = first + 1; i < first + count; ++i) {
    if (v[i] != v[first]) return false;
  }
  return true;
}

std::vector<double> columns(const std::array<double, 5>& v, int joints) {
  if (joints == 2) return {v.begin(), v.end()};
  std::vector<double> out(static_cast<std::size_t>(cmac_m_outputs(joints)), v[0]);
  out.resize(out.size() + static_cast<std::size_t>(joints), v[3]);
  return out;
}

CmacNetworkParamsN network_params_n(const CmacNetworkConfig& n, int outputs) {
  CmacNetworkParamsN net;
  for (const auto& name : n.inputs) net.inputs.push_back(*parse_joint_signal(name));  // checked when read
  net.cmac = to_cmac_params(n, outputs);
  net.robust = RobustUpdateParams{n.e_modification, n.deadzone, n.smoothing};
  return net;
}

}  // namespace

void check_forward_cmac_n(MapReader& r, const ForwardCmacConfig& c) {
  const int n = c.joints;
  if (n < 1 || n > kForwardCmacMaxJoints) {
    r.fail("type", fmt::format("forward_cmac runs on arms of 1 … {} joints (C_M's n(n+1)/2 outputs in one CMAC), this arm has {}",
                               kForwardCmacMaxJoints, n));
  }
  if (n == 2) return;
  for (const char* key : {"g1", "g2"}) {
    const Mat2& g = key == std::string("g1") ? c.g1 : c.g2;
    if (!multiple_of_identity(g)) {
      r.fail(key, fmt::format("expected a number s (s·I) on a {}-joint arm; a 2×2 matrix is for the two-link arm", n));
    }
  }
  if (!multiple_of_identity(c.lyapunov_q)) {
    r.fail("lyapunov_q", fmt::format("expected a number s (s·I, 2n×2n) on a {}-joint arm; a 4×4 matrix is for the two-link arm", n));
  }
  const std::pair<const char*, const std::array<double, 5>*> lists[] = {{"beta", &c.beta}, {"nu", &c.nu}, {"gamma", &c.gamma}};
  for (const auto& [key, v] : lists) {
    if (!uniform(*v, 0, 3) || !uniform(*v, 3, 2)) {
      r.fail(key, fmt::format("expected one value for C_M's columns (entries 1–3) and one for C_F's (4, 5) on a {}-joint arm, "
                              "got [{}]", n, fmt::join(*v, ", ")));
    }
  }
  const auto dense = [&](const char* key, const CmacNetworkConfig& net, int outputs) {
    if (net.hashed) return;
    double lattice = static_cast<double>(net.layers);
    for (long long cells : net.cells) lattice *= static_cast<double>(cells + 1);
    if (lattice > static_cast<double>(cmac_max_rows(outputs))) {
      r.fail(key, fmt::format("dense addressing (hashed: false) needs {} rows, more than the limit {} for {} outputs", lattice,
                              cmac_max_rows(outputs), outputs));
    }
  };
  dense("cmac_m", c.cmac_m, cmac_m_outputs(n));
  dense("cmac_f", c.cmac_f, n);
  if (static_cast<std::uint64_t>(c.cmac_m.table_size) > cmac_max_rows(cmac_m_outputs(n))) {
    r.child("cmac_m").fail("table_size", fmt::format("expected at most {} rows for C_M's {} outputs on a {}-joint arm",
                                                     cmac_max_rows(cmac_m_outputs(n)), cmac_m_outputs(n), n));
  }
}

ForwardCmacNParams forward_cmac_n_params(const ForwardCmacConfig& c, double control_period) {
  const int n = c.joints;
  ForwardCmacNParams p;
  p.joints = n;
  if (n == 2) {
    p.G1 = c.g1;
    p.G2 = c.g2;
    p.lyapunov_q = c.lyapunov_q;
  } else {
    p.G1 = c.g1(0, 0) * MatX::Identity(n, n);
    p.G2 = c.g2(0, 0) * MatX::Identity(n, n);
    p.lyapunov_q = c.lyapunov_q(0, 0) * MatX::Identity(2 * n, 2 * n);
  }
  p.alpha = c.alpha;
  p.gains.beta = columns(c.beta, n);
  p.gains.nu = columns(c.nu, n);
  p.gains.gamma = columns(c.gamma, n);
  p.pd_floor = c.pd_floor;
  p.leakage_active_only = c.leakage == Leakage::active;
  p.cmac_f_model_prior = c.cmac_f_prior == CmacFPrior::model;
  p.cmac_m_model_prior = c.cmac_m_prior == CmacMPrior::model;
  p.projection = c.projection;
  p.cmac_f_supervision = c.cmac_f_supervision;
  p.learning_until = c.learning_until;
  p.trained_fraction = c.trained_fraction;
  p.feedforward = c.feedforward;
  p.control_period = control_period;
  p.cmac_m = network_params_n(c.cmac_m, cmac_m_outputs(n));
  p.cmac_f = network_params_n(c.cmac_f, n);
  return p;
}

std::unique_ptr<ControllerN> make_forward_cmac_n(const ForwardCmacConfig& c, const ControllerSettingN& s) {
  // The model estimate g: nominal model (ch. 6.2) or the plant's ("real", ch. 6.1).
  // Its own copy of the model (the solvers keep workspaces).
  return std::make_unique<ForwardCmacN>(model_dynamics(c.model, s), forward_cmac_n_params(c, s.control_period));
}

}  // namespace fdcmac
