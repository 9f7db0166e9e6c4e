#include "fdcmac/control/forward_cmac_config.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <fmt/format.h>

#include "fdcmac/control/cmac_signal.hpp"
#include "fdcmac/control/hurwitz.hpp"
#include "fdcmac/control/lyapunov.hpp"

namespace fdcmac {
namespace {

CmacParams to_cmac_params(const CmacNetworkConfig& n, int outputs) {
  CmacParams p;
  for (std::size_t i = 0; i < n.inputs.size(); ++i) {
    p.inputs.push_back(CmacInputDomain{n.domain[i].first, n.domain[i].second, static_cast<int>(n.cells[i])});
  }
  p.outputs = outputs;
  p.layers = static_cast<int>(n.layers);
  p.table_size = static_cast<std::size_t>(n.table_size);
  p.hashed = n.hashed;
  return p;
}

// The signal `name` on an arm of `joints` joints, if it has one (cmac_signal.hpp; for two
// joints the ten signals of ch. 7.1).
std::optional<CmacSignal> joint_signal_of(const std::string& name, int joints) {
  const std::optional<CmacSignal> s = parse_joint_signal(name);
  if (!s || s->joint > joints) return std::nullopt;
  return s;
}

void read_inputs(MapReader& r, CmacNetworkConfig& n) {
  const YAML::Node inputs = r.raw("inputs");
  n.inputs.clear();
  if (!inputs.IsDefined() || inputs.IsNull()) {
    n.inputs = default_joint_signal_names(n.joints);
    return;
  }
  const std::vector<std::string> names = all_joint_signal_names(n.joints);
  const std::string expected = fmt::format("a non-empty list of distinct signal names from {}", fmt::join(names, ", "));
  if (!inputs.IsSequence() || inputs.size() == 0 || inputs.size() > static_cast<std::size_t>(kCmacMaxInputs)) r.fail("inputs", "expected " + expected);
  for (const auto& item : inputs) {
    const std::string name = item.IsScalar() ? item.Scalar() : std::string("<not a name>");
    if (!joint_signal_of(name, n.joints)) r.fail("inputs", fmt::format("expected {}, got '{}'{}", expected, name, did_you_mean(name, names)));
    if (std::find(n.inputs.begin(), n.inputs.end(), name) != n.inputs.end()) r.fail("inputs", fmt::format("'{}' is listed twice", name));
    n.inputs.push_back(name);
  }
}

// domain: {signal: [lo, hi]} overrides the default of each listed signal.
void read_domain(MapReader& r, CmacNetworkConfig& n) {
  MapReader domain = r.child("domain");
  n.domain.clear();
  n.domain_given.clear();
  for (const auto& name : n.inputs) {
    n.domain_given.push_back(domain.has(name));
    const auto d = default_joint_signal_domain(*joint_signal_of(name, n.joints), n.joints);
    const std::vector<double> v = domain.numbers(name, {d.first, d.second}, 2);
    if (!(v[0] < v[1])) domain.fail(name, fmt::format("expected [lo, hi] with lo < hi, got [{}, {}]", v[0], v[1]));
    n.domain.emplace_back(v[0], v[1]);
  }
  domain.finish();
}

// cells: one number for every input, or {signal: cells}.
void read_cells(MapReader& r, CmacNetworkConfig& n) {
  n.cells.clear();
  if (r.raw("cells").IsMap()) {
    MapReader cell_map = r.child("cells");
    for (const auto& name : n.inputs) n.cells.push_back(cell_map.integer(name, kDefaultCells, 1, kCmacMaxCells));
    cell_map.finish();
  } else {
    n.cells.assign(n.inputs.size(), r.integer("cells", kDefaultCells, 1, kCmacMaxCells));
  }
}

std::string per_input(const CmacNetworkConfig& n, const std::function<std::string(std::size_t)>& value) {
  std::vector<std::string> items;
  for (std::size_t i = 0; i < n.inputs.size(); ++i) items.push_back(fmt::format("{}: {}", n.inputs[i], value(i)));
  return fmt::format("{{{}}}", fmt::join(items, ", "));
}

ConfigSection<CmacNetworkConfig> network_section(int outputs) {
  using N = CmacNetworkConfig;
  const auto max_rows = static_cast<long long>(cmac_max_rows(outputs));  // the CMAC's own limit
  const auto off = [](double N::*m) { return [m](const N& n) { return n.*m != 0.0; }; };
  ConfigSection<N> s;
  s.custom("inputs", {"the input signals, in order, from `q1 q2 dq1 dq2 q1d q2d dq1d dq2d ddq1d ddq2d`; on an n-joint arm "
                       "`q<k> dq<k> q<k>d dq<k>d ddq<k>d` for joints k = 1 … n"},
           fmt::format("distinct, 1 … {}", kCmacMaxInputs), &read_inputs,
           [](const N& n) { return fmt::format("[{}]", fmt::join(n.inputs, ", ")); })
      .default_is(fmt::format("all ten; n joints: all 5n if 5n ≤ {}, else q1 … qn, dq1 … dqn", kCmacMaxInputs));
  s.custom("domain", {"`{signal: [lo, hi]}` per input; inputs outside are clamped and counted", "the signal's (rad, rad/s, rad/s²)"},
           "lo < hi", &read_domain,
           [](const N& n) {
             return per_input(n, [&n](std::size_t i) { return fmt::format("[{}, {}]", number_text(n.domain[i].first), number_text(n.domain[i].second)); });
           })
      .default_is("q1, q1d: [0, π]; q2, q2d: [−π, 0]; rates: [−1, 1]; n ≠ 2 joints: angles [−π, π]; an arm from a "
                  "description: also the reference's range over a lap, widened by 25 % and 0.1 (rad, rad/s, rad/s²), angles "
                  "cut to the joint's position limits ([below](#cmac-input-domains-on-an-arm-from-a-description))");
  s.custom("cells", {"cells per layer: one number for every input, or `{signal: cells}`"}, fmt::format("1 … {}", kCmacMaxCells),
           &read_cells, [](const N& n) { return per_input(n, [&n](std::size_t i) { return fmt::format("{}", n.cells[i]); }); })
      .default_is(fmt::format("`{}` ([cmac-sizing.md](cmac-sizing.md))", kDefaultCells));
  s.integer("layers", &N::layers, 1, kCmacMaxLayers, {"Q, layers offset by 1/Q of a cell"});
  // The CMAC's own row limit for this many outputs (cmac_max_rows), checked here with the key.
  s.integer("table_size", &N::table_size, 1, max_rows, {"rows of the hashed weight table"})
      .range_is(fmt::format("1 … {} for C_M (3 outputs), 1 … {} for C_F (2 outputs): 2^27 doubles of table",
                            cmac_max_rows(kCmacMOutputs), cmac_max_rows(kCmacFOutputs)));
  s.boolean("hashed", &N::hashed, {"`false`: dense addressing, one row per lattice cell, layers × Π(cells + 1) rows"})
      .note("dense: the same row limit as `table_size`");
  const NumberRange non_negative = NumberRange::non_negative();
  s.number("e_modification", &N::e_modification, non_negative,
           {"ν_e: e-modification, an extra leakage −ν_e‖z‖ŵ on this network's columns, on the rows `leakage` says "
            "([cmac.md §8](cmac.md)); beyond the thesis", "— (as ν)"})
      .when(off(&N::e_modification))
      .default_is("`0` (off)");
  s.number("deadzone", &N::deadzone, non_negative,
           {"d0: while ‖z‖ < d0 this network's state-error term φε and e-modification are off; the learning term γ and "
            "leakage ν stay on", "‖z‖, z = [e1; e2] (rad and rad/s)"})
      .when(off(&N::deadzone))
      .default_is("`0` (off)");
  s.number("smoothing", &N::smoothing, non_negative,
           {"ν_s: weight smoothing, each active weight leaks toward the mean of the active weights of its two adjacent "
            "layers at rate β·ν_s", "— (as ν)"})
      .when(off(&N::smoothing))
      .default_is("`0` (off)")
      .note("control_period·β·ν_s ≤ ½ for the network's columns");
  return s;
}

// The YAML text of a G1, G2 or Q: the matrix on two joints, the number s of s·I on another
// joint count (the only form an n-joint arm reads; check_joint_count).
template <int N>
std::string gain_matrix_text(const Eigen::Matrix<double, N, N>& m, int joints) {
  if (joints != 2) return number_text(m(0, 0));
  std::vector<std::string> rows;
  for (int i = 0; i < N; ++i) {
    std::vector<double> row;
    for (int j = 0; j < N; ++j) row.push_back(m(i, j));
    rows.push_back(fmt::format("[{}]", fmt::join(row, ", ")));
  }
  return fmt::format("[{}]", fmt::join(rows, ", "));
}

bool multiple_of_identity(const Eigen::MatrixXd& m) { return m == m(0, 0) * Eigen::MatrixXd::Identity(m.rows(), m.cols()); }

// Whether C_M's (first = 0, count = 3) or C_F's (3, 2) entries of a five-list are equal.
bool uniform(const std::array<double, 5>& v, std::size_t first, std::size_t count) {
  for (std::size_t i = first + 1; i < first + count; ++i) {
    if (v[i] != v[first]) return false;
  }
  return true;
}

// The checks of the arm's joint count (c.joints), each failing at its key (file:line:column).
// Where a two-link key has no n-joint meaning these rules refuse it:
//   g1, g2        a number s (s·I); a 2×2 matrix only on two joints
//   lyapunov_q    a number s (s·I of 2n×2n); a 4×4 matrix only on two joints
//   beta, nu, gamma  one value for all of C_M's columns (entries 1–3) and one for C_F's (4, 5);
//                 on two joints the five columns as they are
// The resolved config.yaml writes g1, g2 and lyapunov_q as that number s on n ≠ 2 joints. Every
// other key means on n joints what it means on two.
void check_joint_count(MapReader& r, const ForwardCmacConfig& c) {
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

// Checks that hold for any type (a sweep may vary controller.type), and with `active` those
// that hold only when forward_cmac runs.
void check(MapReader& r, const ForwardCmacConfig& c, double tc, bool active) {
  auto smoothing = [&](const char* key, const CmacNetworkConfig& n, double beta_max) {
    if (tc * beta_max * n.smoothing > 0.5) {
      r.child(key).fail("smoothing", fmt::format("expected control_period·beta·smoothing <= 0.5 for every column of the network "
                                                 "(larger steps flip the sign of a layer-alternating weight pattern), got {}",
                                                 tc * beta_max * n.smoothing));
    }
  };
  smoothing("cmac_m", c.cmac_m, std::max({c.beta[0], c.beta[1], c.beta[2]}));
  smoothing("cmac_f", c.cmac_f, std::max(c.beta[3], c.beta[4]));
  // Dense addressing: one row per lattice cell, against the CMAC's row limit (cmac_max_rows).
  auto dense = [&](const char* key, const CmacNetworkConfig& n, int outputs) {
    if (n.hashed) return;
    double lattice = static_cast<double>(n.layers);
    for (long long cells : n.cells) lattice *= static_cast<double>(cells + 1);
    if (lattice > static_cast<double>(cmac_max_rows(outputs))) {
      r.fail(key, fmt::format("dense addressing (hashed: false) needs {} rows (layers × Π(cells + 1)), more than the limit {} "
                              "for {} outputs; use hashing or fewer cells", lattice, cmac_max_rows(outputs), outputs));
    }
  };
  dense("cmac_m", c.cmac_m, kCmacMOutputs);
  dense("cmac_f", c.cmac_f, kCmacFOutputs);
  for (int i = 0; i < 5; ++i) {
    if (tc * c.beta[i] * c.nu[i] >= 1.0) {
      r.fail("nu", fmt::format("expected control_period·beta·nu < 1 for every column (the Euler leakage step), column {} has {}",
                               i + 1, tc * c.beta[i] * c.nu[i]));
    }
  }
  if (!active) return;
  check_joint_count(r, c);  // nothing on two joints
  if (!is_hurwitz(error_dynamics_matrix(c.g1, c.g2))) {
    r.fail(r.has("g1") ? "g1" : "gain", "expected gains G1, G2 that make A = [[0, I], [-G1, -G2]] Hurwitz [E1]");
  }
  // The rest of what the CMAC checks (domains, the 2^62 lattice) it explains; the row limits
  // were checked with their keys, so the probe has a one-row hashed table and allocates little.
  for (const auto* key : {"cmac_m", "cmac_f"}) {
    const bool m = key == std::string("cmac_m");
    CmacParams probe_params = to_cmac_params(m ? c.cmac_m : c.cmac_f, m ? kCmacMOutputs : kCmacFOutputs);
    probe_params.hashed = true;
    probe_params.table_size = 1;
    try {
      Cmac probe(probe_params);
    } catch (const std::invalid_argument& e) {
      r.fail(key, e.what());
    }
  }
}

CmacNetworkParams network_params(const CmacNetworkConfig& n, int outputs) {
  CmacNetworkParams net;
  for (const auto& name : n.inputs) net.inputs.push_back(*parse_joint_signal(name));  // checked when read
  net.cmac = to_cmac_params(n, outputs);
  net.robust = RobustUpdateParams{n.e_modification, n.deadzone, n.smoothing};
  return net;
}

// The columns of a five-list on `joints` joints: the five on two joints, else C_M's value
// (entry 1) on its n(n+1)/2 columns and C_F's (entry 4) on its n (check_joint_count).
std::vector<double> columns(const std::array<double, 5>& v, int joints) {
  if (joints == 2) return {v.begin(), v.end()};
  std::vector<double> out(static_cast<std::size_t>(cmac_m_outputs(joints)), v[0]);
  out.resize(out.size() + static_cast<std::size_t>(joints), v[3]);
  return out;
}

// G1, G2 or Q as the controller takes it: the matrix on the two-link arm; on a chain the
// matrix on two joints, else s·I (check_joint_count).
template <int N>
Eigen::Matrix<double, N, N> gain_param(const Eigen::Matrix<double, N, N>& m, int /*joints*/,
                                       const Eigen::Matrix<double, N, N>* /*type*/) {
  return m;
}
template <int N>
MatX gain_param(const Eigen::Matrix<double, N, N>& m, int joints, const MatX* /*type*/) {
  if (joints == 2) return m;
  const int size = N / 2 * joints;
  return m(0, 0) * MatX::Identity(size, size);
}

}  // namespace

template <class Model>
ForwardCmacParamsT<Model> forward_cmac_params(const ForwardCmacConfig& c, double control_period) {
  using P = ForwardCmacParamsT<Model>;
  const int n = c.joints;
  P p;
  p.joints = n;
  p.G1 = gain_param(c.g1, n, static_cast<const typename P::Mat*>(nullptr));
  p.G2 = gain_param(c.g2, n, static_cast<const typename P::Mat*>(nullptr));
  p.alpha = c.alpha;
  p.lyapunov_q = gain_param(c.lyapunov_q, n, static_cast<const typename P::StateMat*>(nullptr));
  p.gains.beta = columns(c.beta, n);
  p.gains.nu = columns(c.nu, n);
  p.gains.gamma = columns(c.gamma, n);
  p.pd_floor = c.pd_floor;
  p.projection = c.projection;
  p.cmac_f_supervision = c.cmac_f_supervision;
  p.leakage_active_only = c.leakage == Leakage::active;
  p.cmac_f_model_prior = c.cmac_f_prior == CmacFPrior::model;
  p.cmac_m_model_prior = c.cmac_m_prior == CmacMPrior::model;
  p.feedforward = c.feedforward;
  p.control_period = control_period;
  p.learning_until = c.learning_until;
  p.trained_fraction = c.trained_fraction;
  p.cmac_m = network_params(c.cmac_m, cmac_m_outputs(n));
  p.cmac_f = network_params(c.cmac_f, n);
  return p;
}
template ForwardCmacParamsT<Arm> forward_cmac_params<Arm>(const ForwardCmacConfig&, double);
template ForwardCmacParamsT<ArmDynamics> forward_cmac_params<ArmDynamics>(const ForwardCmacConfig&, double);

namespace {

// The nominal model of the estimate g (ch. 6.2, [E6]) or the plant's ("real", ch. 6.1).
template <class Model>
std::unique_ptr<ControllerT<Model>> make(const ForwardCmacConfig& c, const ControllerSettingT<Model>& s) {
  return std::make_unique<ForwardCmacT<Model>>(controller_model(c.model, s), forward_cmac_params<Model>(c, s.control_period));
}

void declare(ConfigSection<ForwardCmacConfig>& s) {
  using F = ForwardCmacConfig;
  const NumberRange non_negative = NumberRange::non_negative();
  s.number("gain", &F::gain, NumberRange::positive(), {"G1 = G2 = gain·I (unless `g1`, `g2` are given)", "1/s², 1/s"})
      .then([](MapReader&, F& c) { c.g1 = c.g2 = c.gain * Mat2::Identity(); });
  declare_model_key(s, &F::model, "Used for the model estimate g.");
  s.boolean("feedforward", &F::feedforward, {"include q̈d in u_w (SPEC §7)"});
  s.integer("method", &F::method, 1, 3, {"Table 4.1 preset of β, ν, γ: 1 state error, 2 model estimate, 3 proposed"})
      .then([](MapReader&, F& c) {
        const ForwardCmacGains preset = method_preset(static_cast<int>(c.method));
        c.beta = five_columns(preset.beta);
        c.nu = five_columns(preset.nu);
        c.gamma = five_columns(preset.gamma);
      });
  s.matrix<2>("g1", &F::g1, {"G1: a number s (s·I) or `[[a, b], [c, d]]`", "1/s²"})
      .default_is("`gain`·I")
      .note("A = [[0, I], [−G1, −G2]] Hurwitz [E1]")
      .writes_as([](const F& c) { return gain_matrix_text(c.g1, c.joints); });
  s.matrix<2>("g2", &F::g2, {"G2, likewise", "1/s"})
      .default_is("`gain`·I")
      .note("A Hurwitz [E1]")
      .writes_as([](const F& c) { return gain_matrix_text(c.g2, c.joints); });
  s.number("alpha", &F::alpha, non_negative, {"α of the nonlinear damping u_ND = −α‖u_w‖² BᵀPz"});
  s.five("beta", &F::beta, non_negative, "for all five columns", {"β1…β5: a number (all five) or a list of five"})
      .default_is("from `method`");
  s.five("nu", &F::nu, non_negative, "for all five columns", {"ν1…ν5 leakage"}).default_is("from `method`").note("Tc·β·ν < 1");
  s.five("gamma", &F::gamma, non_negative, "for all five columns", {"γ1…γ5 learning-term weight"}).default_is("from `method`");
  s.matrix<4>("lyapunov_q", &F::lyapunov_q, {"Q of AᵀP + PA = −Q: a number (s·I) or a 4×4 list"})
      .default_is("I")
      .range_is("symmetric positive definite")
      .writes_as([](const F& c) { return gain_matrix_text(c.lyapunov_q, c.joints); })
      .then([](MapReader& r, F& c) {
        if (!c.lyapunov_q.isApprox(c.lyapunov_q.transpose(), 1e-12) || c.lyapunov_q.llt().info() != Eigen::Success) {
          r.fail("lyapunov_q", "expected a symmetric positive definite 4×4 matrix");
        }
      });
  s.number("pd_floor", &F::pd_floor, NumberRange::positive(), {"projection [E8]: least eigenvalue Ĉ_M may take", "1/(kg·m²)"});
  s.choice("projection", &F::projection,
           {{"pd", CmacMProjection::positive_definite}, {"invertible", CmacMProjection::invertible}, {"none", CmacMProjection::none}},
           {"which C_M steps are applied: `pd` those that keep Ĉ_M at the input symmetric positive definite with λ_min ≥ "
            "`pd_floor` ([E8], this project's strengthening); `invertible` those that keep det Ĉ_M ≥ `pd_floor`² in absolute value "
            "(ch. 4.1 as printed: \"only updated if the result is not a singular matrix\"); `none` every step (ch. 4.3, 5 "
            "state no projection). Recorded only when not `pd`"})
      .when([](const F& c) { return c.projection != CmacMProjection::positive_definite; });
  s.choice("cmac_f_supervision", &F::cmac_f_supervision,
           {{"corrected", CmacFSupervision::corrected}, {"printed_sign", CmacFSupervision::printed_sign},
            {"printed_target", CmacFSupervision::printed_target}},
           {"C_F's learning term (γ4,5) [E3]: `corrected` +γφ(g − φᵀŵ) with g = −M̂⁻¹V, the form of every column; "
            "`printed_sign` −γφ(g − φᵀŵ), the sign eq. 5.2.0.4–5 print, with the same g; `printed_target` "
            "+γφ(M̂⁻¹V − φᵀŵ), the g eq. 5.2.0.4–5 name, so C_F learns +M̂⁻¹V and −Ĉ_F adds V instead of cancelling it "
            "(§5.2: C_F \"could act as a large disturbance\"). Recorded only when not `corrected`"})
      .when([](const F& c) { return c.cmac_f_supervision != CmacFSupervision::corrected; });
  s.choice("leakage", &F::leakage, {{"whole", Leakage::whole}, {"active", Leakage::active}},
           {"`whole`: −νŵ decays every row of the table (SPEC §6); `active`: only the Q active rows"});
  s.choice("cmac_f_prior", &F::cmac_f_prior, {{"none", CmacFPrior::none}, {"model", CmacFPrior::model}},
           {"beyond the thesis: `model` makes Ĉ_F = g4,5 + C_F's output, so C_F starts from the model estimate "
            "−M̂⁻¹(V̂ + Ĝ) and learns only its residual (the update law is unchanged: ∂Ĉ_F/∂ŵ is the same); `none` is "
            "the thesis's Ĉ_F = C_F's output. Recorded only when `model`"})
      .when([](const F& c) { return c.cmac_f_prior != CmacFPrior::none; });
  s.choice("cmac_m_prior", &F::cmac_m_prior, {{"none", CmacMPrior::none}, {"model", CmacMPrior::model}},
           {"beyond the thesis: `model` makes Ĉ_M = M̂⁻¹ (g1–3, the model estimate's upper triangle) + C_M's output, which "
            "starts at 0, so Ĉ_M starts from the model instead of I and C_M learns only its residual; the update law is "
            "unchanged and the projection and the learning term γ(g − Ĉ_M) act on the sum; `none` is the thesis's "
            "Ĉ_M = C_M's output. Recorded only when `model`"})
      .when([](const F& c) { return c.cmac_m_prior != CmacMPrior::none; });
  s.integer("learning_until", &F::learning_until, 0, 100000,
            {"beyond the thesis: learn in laps 1 … N only, then freeze both networks (no weight step, leakage or "
             "projection), e.g. to test a learned model on a new path (`task.path_schedule`); 0 learns throughout. "
             "Recorded only when not 0"})
      .when([](const F& c) { return c.learning_until != 0; });
  s.boolean("trained_fraction", &F::trained_fraction,
            {"beyond the thesis: add the per-lap column `cmac_m_trained_fraction` (of the lap's active C_M rows, the "
             "fraction trained in an earlier lap: how much of a new path the old one trained). Recorded only when true"})
      .when([](const F& c) { return c.trained_fraction; });
  s.section("cmac_m", &F::cmac_m, cmac_network_section(kCmacMOutputs), {"the network C_M, 3 outputs (M⁻¹) [E4]"}, false);
  s.section("cmac_f", &F::cmac_f, cmac_network_section(kCmacFOutputs), {"the network C_F, 2 outputs (−M⁻¹V) [E4]"}, false);
}

}  // namespace

CmacNetworkConfig default_cmac_network(int joints) {
  CmacNetworkConfig n;
  n.joints = joints;
  n.inputs = default_joint_signal_names(joints);  // ch. 7.1: all ten signals for two joints
  for (const auto& name : n.inputs) {
    n.domain.push_back(default_joint_signal_domain(*joint_signal_of(name, joints), joints));
    n.domain_given.push_back(false);
    n.cells.push_back(kDefaultCells);
  }
  return n;
}

void ForwardCmacConfig::set_joints(int n) {
  if (n == joints) return;
  ControllerConfig::set_joints(n);
  cmac_m = default_cmac_network(n);
  cmac_f = default_cmac_network(n);
}

const ConfigSection<CmacNetworkConfig>& cmac_network_section(int outputs) {
  static const ConfigSection<CmacNetworkConfig> m = network_section(kCmacMOutputs);
  static const ConfigSection<CmacNetworkConfig> f = network_section(kCmacFOutputs);
  if (outputs == kCmacMOutputs) return m;
  if (outputs == kCmacFOutputs) return f;
  throw std::invalid_argument(fmt::format("cmac_network_section: a forward_cmac network has {} or {} outputs, got {}",
                                          kCmacMOutputs, kCmacFOutputs, outputs));
}

ControllerEntry forward_cmac_controller() {
  return controller_entry<ForwardCmacConfig>(
      "The thesis's neural-adaptive controller (SPEC §6): two CMACs learn the forward dynamics, C_M ≈ M⁻¹ and "
      "C_F ≈ −M⁻¹V, from the model estimate g (`model`) and the state error.",
      &declare, &check, &make<Arm>, &make<ArmDynamics>);
}

}  // namespace fdcmac
