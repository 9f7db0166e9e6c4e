#include "fdcmac/experiment_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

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

}  // namespace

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
  cfg.controller.type = ctl.choice("type", cfg.controller.type, {"computed_torque"});
  cfg.controller.gain = ctl.number("gain", cfg.controller.gain, kPositive);
  cfg.controller.model = ctl.choice("model", cfg.controller.model, {"real", "nominal"});
  cfg.controller.feedforward = ctl.boolean("feedforward", cfg.controller.feedforward);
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
  line("output:");
  line(fmt::format("  trace_iterations: [{}]", fmt::join(c.output.trace_iterations, ", ")));
  line(fmt::format("  trace_stride: {}", c.output.trace_stride));
  return s;
}

ExperimentConfig load_experiment(const std::string& path, const std::vector<std::string>& overrides) {
  YamlDocument doc = YamlDocument::from_file(path);
  for (const auto& o : overrides) doc.apply_override(o);
  return parse_experiment(doc, std::filesystem::path(path).stem().string());
}

}  // namespace fdcmac
