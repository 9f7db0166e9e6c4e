#include "fdcmac/experiment/experiment_config.hpp"

#include "fdcmac/cmac/cmac.hpp"
#include "fdcmac/control/forward_cmac.hpp"
#include "fdcmac/control/lyapunov.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <fmt/format.h>

namespace fdcmac {
namespace {

const NumberRange kPositive = NumberRange::positive();

ArmParams read_arm(MapReader& r, const ArmParams& fallback) {
  ArmParams p;
  p.m1 = r.number("m1", fallback.m1, kPositive);
  p.m2 = r.number("m2", fallback.m2, kPositive);
  p.l1 = r.number("l1", fallback.l1, kPositive);
  p.l2 = r.number("l2", fallback.l2, kPositive);
  return p;
}

// side = 2·accel·T² (accelerate T, cruise T, decelerate T): any one follows from the others.
void read_task(MapReader& r, SquareTaskParams& task) {
  const std::vector<double> c = r.numbers("center", {task.center(0), task.center(1)}, 2);
  task.center = Vec2(c[0], c[1]);
  task.section_time = r.number("section_time", task.section_time, kPositive);
  const bool has_side = r.has("side");
  const bool has_accel = r.has("accel");
  const double T2 = task.section_time * task.section_time;
  task.side = r.number("side", task.side, kPositive);
  task.accel = r.number("accel", task.accel, kPositive);
  if (has_side && !has_accel) task.accel = task.side / (2.0 * T2);
  if (!has_side) task.side = 2.0 * task.accel * T2;
  if (std::abs(task.side - 2.0 * task.accel * T2) > 1e-9 * task.side) {
    r.fail("side", fmt::format("a side of {} m does not match accel = {} m/s² and section_time = {} s, which cover "
                               "2·accel·section_time² = {} m; give two of the three", task.side, task.accel,
                               task.section_time, 2.0 * task.accel * T2));
  }
  task.counter_clockwise = r.choice("direction", task.counter_clockwise ? "ccw" : "cw", {"ccw", "cw"}) == "ccw";
}

std::string num(double v) { return fmt::format("{}", v); }

// A scalar s (meaning s·I) or a rows×cols list of lists.
Eigen::MatrixXd read_matrix(MapReader& r, const std::string& key, const Eigen::MatrixXd& fallback) {
  const YAML::Node node = r.raw(key);
  if (!node.IsDefined() || node.IsNull()) return fallback;
  const auto rows = fallback.rows(), cols = fallback.cols();
  const std::string expected = fmt::format("a number s (for s·I) or a {}×{} list of lists of numbers", rows, cols);
  double v = 0.0;
  if (node.IsScalar()) {
    if (!YAML::convert<double>::decode(node, v) || !std::isfinite(v)) r.fail(key, fmt::format("expected {}, got '{}'", expected, node.Scalar()));
    return v * Eigen::MatrixXd::Identity(rows, cols);
  }
  Eigen::MatrixXd m(rows, cols);
  bool ok = node.IsSequence() && static_cast<Eigen::Index>(node.size()) == rows;
  for (Eigen::Index i = 0; ok && i < rows; ++i) {
    const YAML::Node row = node[static_cast<std::size_t>(i)];
    ok = row.IsSequence() && static_cast<Eigen::Index>(row.size()) == cols;
    for (Eigen::Index j = 0; ok && j < cols; ++j) {
      ok = row[static_cast<std::size_t>(j)].IsScalar() && YAML::convert<double>::decode(row[static_cast<std::size_t>(j)], v) && std::isfinite(v);
      m(i, j) = v;
    }
  }
  if (!ok) r.fail(key, "expected " + expected);
  return m;
}

// A number for all five or a list of five, each >= 0 (β, ν, γ of Table 4.1; Γ of the adaptive baselines).
std::array<double, 5> read_five(MapReader& r, const std::string& key, const std::array<double, 5>& fallback,
                                const char* one_means = "for all five columns") {
  const std::vector<double> v = r.numbers_or_one(key, {fallback.begin(), fallback.end()}, 5, NumberRange::non_negative(), one_means);
  std::array<double, 5> out{};
  std::copy(v.begin(), v.end(), out.begin());
  return out;
}

// `tc_beta_max`: the largest control_period·β over the network's columns (for the smoothing).
CmacNetworkConfig read_network(MapReader& parent, const std::string& key, double tc_beta_max) {
  MapReader r = parent.child(key);
  CmacNetworkConfig n;
  n.layers = kDefaultLayers;
  n.table_size = kDefaultTableSize;
  const YAML::Node inputs = r.raw("inputs");
  if (!inputs.IsDefined() || inputs.IsNull()) {
    n.inputs = all_signal_names();
  } else {
    const std::string expected = fmt::format("a non-empty list of distinct signal names from {}", fmt::join(all_signal_names(), ", "));
    if (!inputs.IsSequence() || inputs.size() == 0 || inputs.size() > static_cast<std::size_t>(kCmacMaxInputs)) r.fail("inputs", "expected " + expected);
    for (const auto& item : inputs) {
      CmacSignal s{};
      const std::string name = item.IsScalar() ? item.Scalar() : std::string("<not a name>");
      if (!signal_from_name(name, s)) r.fail("inputs", fmt::format("expected {}, got '{}'{}", expected, name, did_you_mean(name, all_signal_names())));
      if (std::find(n.inputs.begin(), n.inputs.end(), name) != n.inputs.end()) r.fail("inputs", fmt::format("'{}' is listed twice", name));
      n.inputs.push_back(name);
    }
  }
  // domain: {signal: [lo, hi]} overrides the SPEC default of each listed signal.
  MapReader domain = r.child("domain");
  for (const auto& name : n.inputs) {
    CmacSignal s{};
    signal_from_name(name, s);
    const auto d = default_signal_domain(s);
    const std::vector<double> v = domain.numbers(name, {d.first, d.second}, 2);
    if (!(v[0] < v[1])) domain.fail(name, fmt::format("expected [lo, hi] with lo < hi, got [{}, {}]", v[0], v[1]));
    n.domain.emplace_back(v[0], v[1]);
  }
  domain.finish();
  // cells: one number for every input, or {signal: cells}.
  const YAML::Node cells = r.raw("cells");
  if (cells.IsMap()) {
    MapReader cell_map = r.child("cells");
    for (const auto& name : n.inputs) n.cells.push_back(cell_map.integer(name, kDefaultCells, 1, kCmacMaxCells));
    cell_map.finish();
  } else {
    const long long every = r.integer("cells", kDefaultCells, 1, kCmacMaxCells);
    n.cells.assign(n.inputs.size(), every);
  }
  n.layers = r.integer("layers", n.layers, 1, kCmacMaxLayers);
  n.table_size = r.integer("table_size", n.table_size, 1, 1LL << 26);
  n.hashed = r.boolean("hashed", n.hashed);
  n.e_modification = r.number("e_modification", n.e_modification, NumberRange::non_negative());
  n.deadzone = r.number("deadzone", n.deadzone, NumberRange::non_negative());
  n.smoothing = r.number("smoothing", n.smoothing, NumberRange::non_negative());
  if (tc_beta_max * n.smoothing > 0.5) {
    r.fail("smoothing", fmt::format("expected control_period·beta·smoothing <= 0.5 for every column of the network "
                                    "(larger steps flip the sign of a layer-alternating weight pattern), got {}",
                                    tc_beta_max * n.smoothing));
  }
  r.finish();
  return n;
}

}  // namespace

CmacNetworkConfig default_cmac_network() {
  CmacNetworkConfig n;
  n.inputs = all_signal_names();  // ch. 7.1: all ten signals
  for (const auto& name : n.inputs) {
    CmacSignal s{};
    signal_from_name(name, s);
    n.domain.push_back(default_signal_domain(s));
    n.cells.push_back(kDefaultCells);
  }
  n.layers = kDefaultLayers;
  n.table_size = kDefaultTableSize;
  return n;
}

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

ArmParams ExperimentConfig::plant() const {
  ArmParams p = arm;
  p.m2 += payload;
  return p;
}

int ExperimentConfig::control_every() const {
  return static_cast<int>(std::lround(sim.control_period / sim.dt));
}

std::vector<int> ExperimentConfig::traced_iterations() const {
  std::vector<int> out;
  for (long long i : output.trace_iterations) out.push_back(static_cast<int>(i < 0 ? iterations + 1 + i : i));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool is_safe_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  return std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '-';
  });
}

ExperimentConfig parse_experiment(const YamlDocument& doc, const std::string& default_name) {
  ExperimentConfig cfg;
  MapReader top(doc, doc.root(), "");
  cfg.name = top.text("name", default_name);
  if (!is_safe_name(cfg.name)) {
    top.fail("name", fmt::format("expected letters, digits, '.', '_' or '-' only (it names the output directory), got '{}'", cfg.name));
  }
  cfg.iterations = top.integer("iterations", cfg.iterations, 1, 100000);

  MapReader arm = top.child("arm");
  cfg.arm = read_arm(arm, cfg.arm);
  cfg.payload = arm.number("payload", cfg.payload, NumberRange::non_negative());
  arm.finish();

  MapReader model = top.child("model");
  cfg.model = read_arm(model, cfg.arm);
  model.finish();

  MapReader task = top.child("task");
  read_task(task, cfg.task);
  try {
    SquareTask check(cfg.task, cfg.plant());
  } catch (const std::exception& e) {
    task.fail("center", e.what());
  }
  task.finish();

  MapReader plant = top.child("plant");
  read_plant_section(plant, cfg.plant_config);
  cfg.arm.gravity = cfg.model.gravity = cfg.plant_config.gravity;  // one world for plant and model

  MapReader sim = top.child("sim");
  cfg.sim.dt = sim.number("dt", cfg.sim.dt, NumberRange{0.0, 1.0, true, false});
  cfg.sim.control_period = sim.number("control_period", cfg.sim.dt, NumberRange{0.0, 10.0, true, false});
  const double ratio = cfg.sim.control_period / cfg.sim.dt;
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
    sim.fail("control_period", fmt::format("expected a whole multiple of sim.dt = {} s, got {} s ({} steps)",
                                           cfg.sim.dt, cfg.sim.control_period, ratio));
  }
  const double lap_time = 12.0 * cfg.task.section_time;  // 4 sides × 3 sections
  const double lap_steps = lap_time / cfg.sim.dt;
  if (std::abs(lap_steps - std::round(lap_steps)) > 1e-9 * lap_steps) {
    sim.fail("dt", fmt::format("expected a step that divides the lap time {} s into whole steps, got {} s ({} steps)",
                               lap_time, cfg.sim.dt, lap_steps));
  }
  cfg.sim.max_joint_speed = sim.number("max_joint_speed", cfg.sim.max_joint_speed, kPositive);
  cfg.sim.max_torque = sim.number("max_torque", cfg.sim.max_torque, kPositive);
  sim.finish();

  MapReader ctl = top.child("controller");
  ControllerConfig& cc = cfg.controller;
  cc.type = ctl.choice("type", cc.type, {"computed_torque", "forward_cmac", "pd", "slotine_li", "adaptive_ct"});
  cc.gain = ctl.number("gain", cc.gain, kPositive);
  cc.model = ctl.choice("model", cc.model, {"real", "nominal"});
  cc.feedforward = ctl.boolean("feedforward", cc.feedforward);
  // forward_cmac keys are accepted for every type, so a sweep may vary controller.type.
  cc.method = ctl.integer("method", cc.method, 1, 3);
  const ForwardCmacGains preset = method_preset(static_cast<int>(cc.method));
  cc.beta = read_five(ctl, "beta", preset.beta);
  cc.nu = read_five(ctl, "nu", preset.nu);
  cc.gamma = read_five(ctl, "gamma", preset.gamma);
  cc.g1 = read_matrix(ctl, "g1", cc.gain * Eigen::MatrixXd::Identity(2, 2));
  cc.g2 = read_matrix(ctl, "g2", cc.gain * Eigen::MatrixXd::Identity(2, 2));
  cc.alpha = ctl.number("alpha", cc.alpha, NumberRange::non_negative());
  cc.lyapunov_q = read_matrix(ctl, "lyapunov_q", Eigen::MatrixXd::Identity(4, 4));
  if (!cc.lyapunov_q.isApprox(cc.lyapunov_q.transpose(), 1e-12) || cc.lyapunov_q.llt().info() != Eigen::Success) {
    ctl.fail("lyapunov_q", "expected a symmetric positive definite 4×4 matrix");
  }
  cc.pd_floor = ctl.number("pd_floor", cc.pd_floor, kPositive);
  cc.leakage = ctl.choice("leakage", cc.leakage, {"whole", "active"});
  cc.cmac_f_prior = ctl.choice("cmac_f_prior", cc.cmac_f_prior, {"none", "model"});
  const double tc = cfg.sim.control_period;
  cc.cmac_m = read_network(ctl, "cmac_m", tc * std::max({cc.beta[0], cc.beta[1], cc.beta[2]}));
  cc.cmac_f = read_network(ctl, "cmac_f", tc * std::max(cc.beta[3], cc.beta[4]));
  for (int i = 0; i < 5; ++i) {
    if (cfg.sim.control_period * cc.beta[i] * cc.nu[i] >= 1.0) {
      ctl.fail("nu", fmt::format("expected control_period·beta·nu < 1 for every column (the Euler leakage step), column {} has {}",
                                 i + 1, cfg.sim.control_period * cc.beta[i] * cc.nu[i]));
    }
  }
  // Baseline keys (pd, slotine_li, adaptive_ct), likewise accepted for every type.
  cc.kp = read_joint_pair(ctl, "kp", cc.kp, kPositive);
  cc.kv = read_joint_pair(ctl, "kv", cc.kv, kPositive);
  cc.lambda = ctl.number("lambda", cc.lambda, kPositive);
  cc.kd = read_joint_pair(ctl, "kd", cc.kd, kPositive);
  cc.adaptation = read_five(ctl, "adaptation", cc.adaptation, "Γ of all five parameters p1..p5");
  cc.psi = ctl.number("psi", cc.psi, kPositive);
  cc.param_floor = ctl.number("param_floor", cc.param_floor, NumberRange{0.0, 1.0, true, true});
  if (cc.type == "adaptive_ct" && !(cc.psi < cc.gain)) {
    // (s + ψ)/(s² + k s + k) is strictly positive real only for ψ < Kv = k.
    ctl.fail(ctl.has("psi") ? "psi" : "gain", fmt::format("expected psi < gain (Craig's SPR condition, Kv = gain), got psi = {} and gain = {}", cc.psi, cc.gain));
  }
  if (cc.type == "forward_cmac") {
    const Mat4 A = error_dynamics_matrix(cc.g1, cc.g2);
    const Eigen::EigenSolver<Mat4> eig(A);
    if (eig.eigenvalues().real().maxCoeff() >= 0.0) {
      ctl.fail(ctl.has("g1") ? "g1" : "gain", "expected gains G1, G2 that make A = [[0, I], [-G1, -G2]] Hurwitz [E1]");
    }
    // The hashed table or dense lattice must fit (the CMAC checks and explains).
    for (const auto* key : {"cmac_m", "cmac_f"}) {
      try {
        Cmac probe(to_cmac_params(key == std::string("cmac_m") ? cc.cmac_m : cc.cmac_f, 1));
      } catch (const std::invalid_argument& e) {
        ctl.fail(key, e.what());
      }
    }
  }
  ctl.finish();

  MapReader out = top.child("output");
  cfg.output.trace_iterations = out.integers("trace_iterations", cfg.output.trace_iterations, -cfg.iterations, cfg.iterations);
  if (std::find(cfg.output.trace_iterations.begin(), cfg.output.trace_iterations.end(), 0LL) != cfg.output.trace_iterations.end()) {
    out.fail("trace_iterations", "expected laps numbered from 1 (or from -1 = the last), got 0");
  }
  cfg.output.trace_stride = out.integer("trace_stride", cfg.output.trace_stride, 1, 1000000);
  out.finish();

  top.finish();
  return cfg;
}

std::string to_yaml(const ExperimentConfig& c) {
  std::string s;
  auto line = [&s](const std::string& text) { s += text; s += '\n'; };
  auto arm = [&](const char* key, const ArmParams& p, bool with_payload) {
    line(fmt::format("{}:", key));
    line(fmt::format("  m1: {}", num(p.m1)));
    line(fmt::format("  m2: {}", num(p.m2)));
    line(fmt::format("  l1: {}", num(p.l1)));
    line(fmt::format("  l2: {}", num(p.l2)));
    if (with_payload) line(fmt::format("  payload: {}", num(c.payload)));
  };
  line("# fdcmac resolved experiment config: every key with the value used (docs/config.md)");
  line(fmt::format("name: \"{}\"", c.name));
  line(fmt::format("iterations: {}", c.iterations));
  arm("arm", c.arm, true);
  arm("model", c.model, false);
  line("task:");
  line(fmt::format("  center: [{}, {}]", num(c.task.center(0)), num(c.task.center(1))));
  line(fmt::format("  side: {}", num(c.task.side)));
  line(fmt::format("  accel: {}", num(c.task.accel)));
  line(fmt::format("  section_time: {}", num(c.task.section_time)));
  line(fmt::format("  direction: {}", c.task.counter_clockwise ? "ccw" : "cw"));
  s += plant_section_yaml(c.plant_config);
  line("sim:");
  line(fmt::format("  dt: {}", num(c.sim.dt)));
  line(fmt::format("  control_period: {}", num(c.sim.control_period)));
  line(fmt::format("  max_joint_speed: {}", num(c.sim.max_joint_speed)));
  line(fmt::format("  max_torque: {}", num(c.sim.max_torque)));
  line("controller:");
  line(fmt::format("  type: {}", c.controller.type));
  line(fmt::format("  gain: {}", num(c.controller.gain)));
  line(fmt::format("  model: {}", c.controller.model));
  line(fmt::format("  feedforward: {}", c.controller.feedforward ? "true" : "false"));
  if (c.controller.type == "forward_cmac") {
    const ControllerConfig& k = c.controller;
    auto five = [](const std::array<double, 5>& a) { return fmt::format("[{}]", fmt::join(a, ", ")); };
    auto matrix = [](const Eigen::MatrixXd& m) {
      std::vector<std::string> rows;
      for (Eigen::Index i = 0; i < m.rows(); ++i) {
        std::vector<double> row;
        for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
        rows.push_back(fmt::format("[{}]", fmt::join(row, ", ")));
      }
      return fmt::format("[{}]", fmt::join(rows, ", "));
    };
    auto network = [&](const char* key, const CmacNetworkConfig& n) {
      line(fmt::format("  {}:", key));
      line(fmt::format("    inputs: [{}]", fmt::join(n.inputs, ", ")));
      std::vector<std::string> domains, cells;
      for (std::size_t i = 0; i < n.inputs.size(); ++i) {
        domains.push_back(fmt::format("{}: [{}, {}]", n.inputs[i], num(n.domain[i].first), num(n.domain[i].second)));
        cells.push_back(fmt::format("{}: {}", n.inputs[i], n.cells[i]));
      }
      line(fmt::format("    domain: {{{}}}", fmt::join(domains, ", ")));
      line(fmt::format("    cells: {{{}}}", fmt::join(cells, ", ")));
      line(fmt::format("    layers: {}", n.layers));
      line(fmt::format("    table_size: {}", n.table_size));
      line(fmt::format("    hashed: {}", n.hashed ? "true" : "false"));
      // Beyond the thesis: only when on, so the thesis configs stay byte-identical.
      if (n.e_modification != 0.0) line(fmt::format("    e_modification: {}", num(n.e_modification)));
      if (n.deadzone != 0.0) line(fmt::format("    deadzone: {}", num(n.deadzone)));
      if (n.smoothing != 0.0) line(fmt::format("    smoothing: {}", num(n.smoothing)));
    };
    line(fmt::format("  method: {}", k.method));
    line(fmt::format("  g1: {}", matrix(k.g1)));
    line(fmt::format("  g2: {}", matrix(k.g2)));
    line(fmt::format("  alpha: {}", num(k.alpha)));
    line(fmt::format("  beta: {}", five(k.beta)));
    line(fmt::format("  nu: {}", five(k.nu)));
    line(fmt::format("  gamma: {}", five(k.gamma)));
    line(fmt::format("  lyapunov_q: {}", matrix(k.lyapunov_q)));
    line(fmt::format("  pd_floor: {}", num(k.pd_floor)));
    line(fmt::format("  leakage: {}", k.leakage));
    if (k.cmac_f_prior != "none") line(fmt::format("  cmac_f_prior: {}", k.cmac_f_prior));
    network("cmac_m", k.cmac_m);
    network("cmac_f", k.cmac_f);
  }
  {
    const ControllerConfig& k = c.controller;
    const std::string& type = k.type;
    auto gains = [](const Vec2& g) { return g(0) == g(1) ? num(g(0)) : fmt::format("[{}, {}]", num(g(0)), num(g(1))); };
    if (type == "pd") {
      line(fmt::format("  kp: {}", gains(k.kp)));
      line(fmt::format("  kv: {}", gains(k.kv)));
    }
    if (type == "slotine_li") {
      line(fmt::format("  lambda: {}", num(k.lambda)));
      line(fmt::format("  kd: {}", gains(k.kd)));
    }
    if (type == "adaptive_ct") line(fmt::format("  psi: {}", num(k.psi)));
    if (type == "slotine_li" || type == "adaptive_ct") {
      line(fmt::format("  adaptation: [{}]", fmt::join(k.adaptation, ", ")));
      line(fmt::format("  param_floor: {}", num(k.param_floor)));
    }
  }
  line("output:");
  line(fmt::format("  trace_iterations: [{}]", fmt::join(c.output.trace_iterations, ", ")));
  line(fmt::format("  trace_stride: {}", c.output.trace_stride));
  return s;
}

ExperimentConfig load_experiment(const std::string& path, const std::vector<std::string>& overrides) {
  YamlDocument doc = YamlDocument::from_file(path);
  for (const auto& o : overrides) doc.apply_override(o);
  return parse_experiment(doc, default_config_name(path));
}

}  // namespace fdcmac
