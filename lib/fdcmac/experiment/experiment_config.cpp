#include "fdcmac/experiment/experiment_config.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/experiment/cmac_domain_defaults.hpp"
#include "fdcmac/experiment/cartesian_reference.hpp"
#include "fdcmac/io/seed_stream.hpp"
#include "fdcmac/model/urdf_arm.hpp"

namespace fdcmac {
namespace {

// Every random source with a `seed` key of its own, named by the key path of its section (the
// name its stream is derived from): f(name, enabled, seed).
template <class Config, class F>
void for_each_random_source(Config& c, F f) {
  auto& o = c.plant_config.options;
  f("plant.disturbance", o.disturbance.type == DisturbanceParams::Type::random, o.disturbance.seed);
  f("plant.sensor_noise", o.sensor_noise.enabled(), o.sensor_noise.seed);
  f("perturbation", c.perturbation.enabled(), c.perturbation.seed);
  f("task.path", c.path.kind == PathKind::random, c.path.random.seed);
  for (std::size_t i = 0; i < c.path_schedule.size(); ++i) {
    auto& path = c.path_schedule[i].path;
    f(path_schedule_source(i), path.kind == PathKind::random, path.random.seed);
  }
}

// `seed` and `replicate` are written when they are not the defaults or when a random source in
// use draws from them (its seed is the derived one), so configs without a random element, or
// whose every source pins its seed, keep the resolved text they had before these keys existed.
bool seed_written(const ExperimentConfig& c) {
  const ExperimentConfig defaults;
  bool derived = false;
  for_each_random_source(c, [&](const std::string& name, bool enabled, std::uint64_t seed) {
    derived = derived || (enabled && seed == seed_stream(c.seed, static_cast<std::uint64_t>(c.replicate), name));
  });
  return derived || c.seed != defaults.seed || c.replicate != defaults.replicate;
}

const NumberRange kPositive = NumberRange::positive();

// Refuses, at its key, each of `keys` that `r` has: `why` says which arm kind it belongs to.
template <std::size_t N>
void refuse_keys(MapReader& r, const std::array<const char*, N>& keys, const std::string& why) {
  for (const char* key : keys) {
    if (r.has(key)) r.fail(key, fmt::format("expected no `{}` {}", key, why));
  }
}

ConfigSection<ArmParams> make_arm_section(bool nominal) {
  ConfigSection<ArmParams> s;
  auto length_or_mass = [&](const char* key, double ArmParams::*m, const std::string& meaning, const char* unit) {
    s.number(key, m, kPositive,
             {(nominal ? "nominal " : "") + meaning + "; the closed-form two-link arm only (refused with `arm.description`)", unit});
    if (nominal) s.default_is("the `arm` value (without payload)");
  };
  length_or_mass("m1", &ArmParams::m1, "point mass at the end of link 1", "kg");
  length_or_mass("m2", &ArmParams::m2, "point mass at the end of link 2", "kg");
  length_or_mass("l1", &ArmParams::l1, "length of link 1", "m");
  length_or_mass("l2", &ArmParams::l2, "length of link 2", "m");
  return s;
}

}  // namespace

const ConfigSection<ExperimentConfig>& top_section() {
  using E = ExperimentConfig;
  static const ConfigSection<E> section([](ConfigSection<E>& s) {
    s.custom("name", {"run name: the output directory `<out>/<name>/`"},
             fmt::format("letters, digits, `.`, `_`, `-`; at most {} characters", kMaxNameLength),
             [](MapReader& r, E& c) {
               c.name = r.text("name", c.name);
               if (!is_safe_name(c.name)) {
                 r.fail("name", fmt::format("expected letters, digits, '.', '_' or '-' only (it names the output directory), got '{}'", c.name));
               }
               if (c.name.size() > kMaxNameLength) {
                 r.fail("name", fmt::format("expected at most {} characters (NAME_MAX: it names the output directory), got {}",
                                            kMaxNameLength, c.name.size()));
               }
             },
             [](const E& c) { return fmt::format("\"{}\"", c.name); })
        .default_is("the file name without extension");
    s.integer("iterations", &E::iterations, 1, 100000, {"laps of the square (thesis: 50), run back to back without reset"});
    s.integer("seed", &E::seed, 0, 1LL << 62,
              {"the run's seed: each random source (`plant.disturbance`, `plant.sensor_noise`, `perturbation`) draws "
               "from seed_stream(seed, replicate, its key path), splitmix64 over the three (docs/seeds.md), unless its "
               "own `seed` key pins it"})
        .when(seed_written);
    s.integer("replicate", &E::replicate, 0, kMaxReplicates - 1,
              {"replicate index, 0-based: a sweep's `seed: {count: N}` runs replicates 0 … N−1 of every point, each "
               "with its own streams and the same ones for every controller (common random numbers)"})
        .when(seed_written);
  });
  return section;
}

const ConfigSection<ExperimentConfig>& output_section() {
  using E = ExperimentConfig;
  static const ConfigSection<E> section([](ConfigSection<E>& s) {
    s.custom("trace_iterations", {"laps written to `trace.csv`; negative counts from the end (−1 = last)"},
             "non-zero, within ±`iterations`",
             [](MapReader& r, E& c) {
               auto& laps = c.output.trace_iterations;
               laps = r.integers("trace_iterations", laps, -c.iterations, c.iterations);
               if (std::find(laps.begin(), laps.end(), 0LL) != laps.end()) {
                 r.fail("trace_iterations", "expected laps numbered from 1 (or from -1 = the last), got 0");
               }
             },
             [](const E& c) { return fmt::format("[{}]", fmt::join(c.output.trace_iterations, ", ")); });
    s.custom("trace_stride", {"keep every k-th plant step of a traced lap"}, "1 … 1000000",
             [](MapReader& r, E& c) { c.output.trace_stride = r.integer("trace_stride", c.output.trace_stride, 1, 1000000); },
             [](const E& c) { return fmt::format("{}", c.output.trace_stride); })
        .note(fmt::format("at most {:.0f} rows of trace.csv per run ([limits](#limits))", kMaxTraceRows))
        .then([](MapReader& r, E& c) {
          const double lap_steps = std::round(c.lap_time() / c.sim.dt);
          const std::size_t laps = c.traced_iterations().size();
          const double rows = static_cast<double>(laps) * std::ceil(lap_steps / static_cast<double>(c.output.trace_stride));
          if (rows > kMaxTraceRows) {
            r.fail("trace_stride", fmt::format("{} traced laps of {} plant steps, every {}th kept, make {} rows of trace.csv, "
                                               "more than the limit {} per run; trace fewer laps or raise trace_stride",
                                               laps, lap_steps, c.output.trace_stride, rows, kMaxTraceRows));
          }
        });
  });
  return section;
}

const ConfigSection<ArmParams>& arm_section(bool nominal) {
  static const ConfigSection<ArmParams> real = make_arm_section(false);
  static const ConfigSection<ArmParams> model = make_arm_section(true);
  return nominal ? model : real;
}

const ConfigSection<ExperimentConfig>& payload_section() {
  static const ConfigSection<ExperimentConfig> section([](ConfigSection<ExperimentConfig>& s) {
    s.number("payload", &ExperimentConfig::payload, NumberRange::non_negative(), {"mass added to the real plant's m2 only [E6]", "kg"});
  });
  return section;
}

const ConfigSection<SimConfig>& sim_section() {
  static const ConfigSection<SimConfig> section([](ConfigSection<SimConfig>& s) {
    s.number("dt", &SimConfig::dt, NumberRange{0.0, 1.0, true, false}, {"RK4 step of the plant", "s"})
        .note("the lap time must be a whole number of steps, within the [limits](#limits)")
        .then([](MapReader&, SimConfig& c) { c.control_period = c.dt; });  // the default period is one step
    s.number("control_period", &SimConfig::control_period, NumberRange{0.0, 10.0, true, false},
             {"controller sampling period Tc (zero-order hold); also the Euler step of the CMAC weights", "s"})
        .default_is("`sim.dt`")
        .note("a whole multiple of `sim.dt`")
        .then([](MapReader& r, SimConfig& c) {
          const double ratio = c.control_period / c.dt;
          if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
            r.fail("control_period", fmt::format("expected a whole multiple of sim.dt = {} s, got {} s ({} steps)",
                                                 c.dt, c.control_period, ratio));
          }
        });
    s.number("max_joint_speed", &SimConfig::max_joint_speed, kPositive, {"divergence bound on \\|q̇\\|", "rad/s"});
    s.number("max_torque", &SimConfig::max_torque, kPositive, {"divergence bound on \\|τ\\|", "N·m"});
    s.number("fail_error", &SimConfig::fail_error, kPositive,
             {"tracking-failure bound: a run that does not diverge but whose last lap's RMS position error "
              "`rms_pos_err_m` exceeds it ends with status `failed` ([Status](outputs.md#status))", "m"})
        .when([](const SimConfig& c) { return c.fail_error > 0.0; })
        .default_is("half the arm's reach (1 m on the thesis's arm)");
  });
  return section;
}

namespace {

// SquareTask refuses a path the arm cannot track. Blame the one given key (arm lengths, task
// keys) whose default would make it trackable, so `--set arm.l1=1e308` is blamed on arm.l1;
// otherwise the centre, as before.
void check_trackable(const ExperimentConfig& cfg, MapReader& arm, MapReader& perturbation, MapReader& task) {
  auto failure = [](const SquareTaskParams& t, const ArmParams& a) -> std::string {
    try {
      SquareTask check(t, a);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  };
  const std::string why = failure(cfg.task, cfg.plant());
  if (why.empty()) return;
  // The real arm's perturbed lengths place the square: blamed on the perturbation when the
  // unperturbed arm tracks it.
  if (cfg.perturbation.enabled() && cfg.perturbation.target == ArmPerturbation::Target::plant) {
    ArmParams unperturbed = cfg.closed_form().arm;
    unperturbed.m2 += cfg.payload;
    if (failure(cfg.task, unperturbed).empty()) {
      const std::array<double, 4> f = perturbation_factors(cfg.perturbation);
      perturbation.fail("fraction", fmt::format("{}; the plant's perturbed lengths (factors l1 × {:.6g}, l2 × {:.6g} from "
                                                "perturbation.seed = {}) make it so: the unperturbed arm tracks the square",
                                                why, f[2], f[3], cfg.perturbation.seed));
    }
  }
  const SquareTaskParams default_task;
  const ArmParams default_arm;
  struct Suspect {
    MapReader* reader;
    const char* key;
    SquareTaskParams task;
    ArmParams arm;
  };
  std::vector<Suspect> suspects;
  auto with_task = [&](const char* key, auto set) {
    SquareTaskParams t = cfg.task;
    set(t);
    suspects.push_back({&task, key, t, cfg.plant()});
  };
  auto with_arm = [&](const char* key, double ArmParams::*length) {
    ArmParams a = cfg.plant();
    a.*length = default_arm.*length;
    suspects.push_back({&arm, key, cfg.task, a});
  };
  with_task("center", [&](SquareTaskParams& t) { t.center = default_task.center; });
  // side = 2·accel·T²: the default of one key rederives the other from it.
  with_task("accel", [&](SquareTaskParams& t) { t.accel = default_task.accel; t.side = 2.0 * t.accel * t.section_time * t.section_time; });
  with_task("side", [&](SquareTaskParams& t) { t.side = default_task.side; t.accel = t.side / (2.0 * t.section_time * t.section_time); });
  with_task("section_time", [&](SquareTaskParams& t) { t.section_time = default_task.section_time; t.side = 2.0 * t.accel; });
  with_arm("l1", &ArmParams::l1);
  with_arm("l2", &ArmParams::l2);
  for (const Suspect& s : suspects) {
    if (s.reader->has(s.key) && failure(s.task, s.arm).empty()) {
      s.reader->fail(s.key, fmt::format("{}; the default of this key makes it trackable", why));
    }
  }
  task.fail("center", why);
}

// The steps and rows a config implies, against the documented limits (12·section_time per lap).
// A lap that is too long, too short or not whole is blamed on the key of the lap time —
// task.section_time (the square) or task.period (another path) — when that was given and sim.dt
// was not (or the lap is shorter than a step), else on sim.dt.
void check_run_size(const ExperimentConfig& cfg, MapReader& top, MapReader& task, MapReader& sim) {
  const double lap_time = cfg.lap_time();
  const double lap_steps = lap_time / cfg.sim.dt;
  const bool square = cfg.path.kind == PathKind::square;
  const char* lap_key = square ? "section_time" : "period";
  const bool blame_section = task.has(lap_key) && (!sim.has("dt") || lap_steps < 1.0);
  auto fail = [&](const std::string& message) {
    if (blame_section) task.fail(lap_key, message);
    sim.fail("dt", message);
  };
  const std::string steps = square ? fmt::format("a lap of 12·task.section_time = {} s in steps of sim.dt = {} s", lap_time, cfg.sim.dt)
                                   : fmt::format("a lap of {} s (task.path: {}) in steps of sim.dt = {} s", lap_time,
                                                 path_kind_name(cfg.path.kind), cfg.sim.dt);
  if (lap_steps < 1.0) fail(fmt::format("expected a lap of at least one plant step, got {} ({} steps)", steps, lap_steps));
  if (lap_steps > kMaxLapSteps) {
    fail(fmt::format("{} is {} plant steps per lap, more than the limit {} (the reference is sampled once per lap step, "
                     "96 bytes each: {:.3g} bytes)", steps, lap_steps, kMaxLapSteps, 96.0 * lap_steps));
  }
  if (std::abs(lap_steps - std::round(lap_steps)) > 1e-9 * lap_steps) {
    if (blame_section) fail(fmt::format("expected a lap that is a whole number of plant steps, got {} ({} steps)", steps, lap_steps));
    sim.fail("dt", fmt::format("expected a step that divides the lap time {} s into whole steps, got {} s ({} steps)",
                               lap_time, cfg.sim.dt, lap_steps));
  }
  const double run_steps = static_cast<double>(cfg.iterations) * std::round(lap_steps);
  if (run_steps > kMaxRunSteps) {
    const std::string message = fmt::format("{} laps × {} plant steps per lap ({}) is {} plant steps, more than the limit {} per run",
                                            cfg.iterations, std::round(lap_steps), steps, run_steps, kMaxRunSteps);
    if (top.has("iterations")) top.fail("iterations", message);
    fail(message);
  }
}

// With arm.description, `task.path` selects the Cartesian reference (task.placement's keys);
// without it the n-joint arm follows joint_task and task.placement is refused.
void read_cartesian_task(ExperimentConfig& cfg, MapReader& task) {
  if (!cfg.described()) {
    if (task.has("placement")) task.fail("placement", "expected arm.description too: task.placement places a path for an arm from a description");
    return;
  }
  CartesianTaskConfig& cartesian = cfg.described_arm().cartesian;
  cartesian.given = task.has("path");
  cartesian.joints = cfg.described_arm().description.joints;
  if (!cartesian.given) {
    if (task.has("placement")) task.fail("placement", "expected task.path too: task.placement places that path (without it the arm follows joint_task)");
    return;
  }
  // task.placement places the Cartesian paths; joint sinusoids alone have nothing to place.
  cartesian.placed = needs_placement(cfg.path.kind);
  for (const PathScheduleEntry& e : cfg.path_schedule) cartesian.placed = cartesian.placed || needs_placement(e.path.kind);
  if (!cartesian.placed) {
    if (task.has("placement")) task.fail("placement", "expected no task.placement: joint_sinusoids is a joint-space path, nothing is placed");
    return;
  }
  MapReader placement = task.child("placement");
  placement_section().read(placement, cartesian);
  placement.finish();
}

// The Cartesian reference built once at load on the arm's kinematics, as the run will: its first
// unreachable, unconverged or near-singular sample, or one beyond a joint's position limits, is
// blamed on task.path, a placement the arm's IK cannot take on task.placement — or, when a
// --set or sweep value changed a task key (the path or its placement), on the latest such value:
// the file's lines held before it. The reference is kept in the config for the run
// (DescribedArmSetup::cartesian_reference), and in the process's cache (cartesian_reference.hpp):
// a config with the same inputs takes that table, which passed these checks.
void check_cartesian_task(ExperimentConfig& cfg, DescribedArmSetup& described, MapReader& task) {
  if ((described.cartesian_reference = find_tabulated_reference(cfg))) return;
  const std::string given = task.latest_override();
  auto blamed = [&](const char* file_key) { return given.empty() ? std::string(file_key) : given; };
  auto tabulated = std::make_shared<TabulatedCartesianReference>();
  tabulated->arm = described.description.load_arm(Eigen::Vector3d::Zero());
  std::vector<MapReader> entries = cfg.path_schedule.empty() ? std::vector<MapReader>{} : task.maps("path_schedule");
  // task.path, then each schedule entry, blamed on its own lines.
  for (std::size_t i = 0; i <= cfg.path_schedule.size(); ++i) {
    MapReader& r = i == 0 ? task : entries[i - 1];
    const PathConfig& path = i == 0 ? cfg.path : cfg.path_schedule[i - 1].path;
    const char* path_key = path.kind == PathKind::joint_sinusoids ? "joints" : "path";
    try {
      std::unique_ptr<JointReferenceSource> reference = make_reference(cfg, *tabulated->arm, path);
      check_position_limits(*tabulated->arm, *reference, cfg.sim.dt, r, blamed(path_key));
      if (i == 0) {
        tabulated->reference = std::move(reference);
      } else if (cfg.path_schedule[i - 1].from_iteration <= cfg.iterations) {  // an entry never reached is not kept
        tabulated->schedule.push_back({cfg.path_schedule[i - 1].from_iteration, std::move(reference)});
      }
    } catch (const std::invalid_argument& e) {
      if (needs_placement(path.kind)) task.fail(blamed("placement"), e.what());
      r.fail(blamed(path_key), e.what());
    } catch (const std::domain_error& e) {
      r.fail(blamed("path"), fmt::format("the {} path is not trackable by {}: {}", path_kind_name(path.kind),
                                         tabulated->arm->source(), e.what()));
    }
  }
  described.cartesian_reference = keep_tabulated_reference(cfg, std::move(tabulated));
}

}  // namespace

ArmParams ExperimentConfig::plant() const {
  const ArmParams& arm = closed_form().arm;
  ArmParams p = perturbation.target == ArmPerturbation::Target::plant ? perturbed(arm, perturbation) : arm;
  p.m2 += payload;
  return p;
}

ArmParams ExperimentConfig::nominal_model() const {
  const ArmParams& model = closed_form().model;
  return perturbation.target == ArmPerturbation::Target::model ? perturbed(model, perturbation) : model;
}

int ExperimentConfig::joints() const { return described() ? described_arm().description.joints : 2; }

double ExperimentConfig::lap_time() const { return path_lap_time(path, task); }

ControllerSetting ExperimentConfig::controller_setting() const {
  return ControllerSetting{plant(), nominal_model(), sim.control_period};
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
  cfg.name = default_name;
  top_section().read(top, cfg);
  // A source's seed key defaults to its stream of (seed, replicate); given, it pins the source.
  for_each_random_source(cfg, [&](const std::string& name, bool, std::uint64_t& seed) {
    seed = seed_stream(cfg.seed, static_cast<std::uint64_t>(cfg.replicate), name);
  });

  // The arm kind: the closed-form two-link arm, or an arm from arm.description, whose own
  // description gives masses and lengths, so the closed form's keys are refused, not ignored.
  MapReader arm = top.child("arm");
  const bool described = arm.has("description");
  ClosedFormArmSetup closed_form;
  DescriptionConfig description;
  if (described) {
    refuse_keys(arm, kClosedFormArmKeys,
                "with arm.description: the description gives the arm's masses and lengths (the key is the closed-form "
                "two-link arm's)");
  } else {
    arm_section(false).read(arm, closed_form.arm);
  }
  payload_section().read(arm, cfg);
  description.base = std::filesystem::path(doc.source_name()).parent_path().string();
  arm_description_section().read(arm, description);  // without arm.description: only its refusals
  arm.finish();

  MapReader model = top.child("model");
  if (described) {
    refuse_keys(model, kClosedFormArmKeys,
                "with arm.description: the model is model.description, or the arm's own description (the key is the "
                "closed-form two-link arm's)");
  } else {
    closed_form.model = closed_form.arm;  // the nominal model defaults to the real arm (without payload)
    arm_section(true).read(model, closed_form.model);
  }
  model_description_section().read(model, description);
  model.finish();
  if (described) {
    cfg.arm_setup = DescribedArmSetup{std::move(description), {}, nullptr};
  } else {
    cfg.arm_setup = closed_form;
  }

  MapReader perturbation = top.child("perturbation");
  perturbation_section().read(perturbation, cfg.perturbation);
  perturbation.finish();

  MapReader task = top.child("task");
  // An arm from a description checks its path on its own kinematics (check_cartesian_task).
  // Without task.path it follows joint_task, whose lap is 12·task.section_time: the square's shape is not used.
  if (described && !task.has("path")) {
    refuse_keys(task, kSquareShapeKeys,
                "with joint_task (arm.description without task.path): the arm follows joint_task, whose lap is "
                "12·task.section_time; the key shapes the square");
  }
  if (described && task.has("path_schedule") && !task.has("path")) {
    task.fail("path_schedule", "expected task.path too: a schedule on an arm from a description switches from task.path "
                               "(joint_task is a reference of its own)");
  }
  const PathArm on_arm{described ? ArmParams{} : cfg.plant(), cfg.joints(), described};
  read_path(task, cfg.path, cfg.task, on_arm);
  cfg.path_schedule = read_path_schedule(task, cfg.task, cfg.lap_time(), on_arm, [&](std::size_t i) {
    return seed_stream(cfg.seed, static_cast<std::uint64_t>(cfg.replicate), path_schedule_source(i));
  });
  bool uses_square = cfg.path.kind == PathKind::square;
  for (const PathScheduleEntry& e : cfg.path_schedule) uses_square = uses_square || e.path.kind == PathKind::square;
  if (uses_square && !described) check_trackable(cfg, arm, perturbation, task);
  read_cartesian_task(cfg, task);
  task.finish();

  MapReader plant = top.child("plant");
  cfg.plant_config.described = described;  // which forms plant.gravity takes
  // The per-joint options have one entry per joint of the arm (the seeds set above are kept).
  if (described) {
    cfg.plant_config.options = cfg.plant_config.options.resized_to(cfg.joints());
    cfg.plant_config.effort_limits = [&cfg] {
      const std::unique_ptr<UrdfArm> arm = cfg.described_arm().description.load_arm(Eigen::Vector3d::Zero());
      std::vector<PlantConfig::EffortLimit> out;
      for (std::size_t j = 0; j < arm->joint_limits().size(); ++j) out.push_back({arm->joint_names()[j], arm->joint_limits()[j].effort});
      return out;
    };
  }
  read_plant_section(plant, cfg.plant_config);
  cfg.plant_config.effort_limits = nullptr;  // it refers to cfg, which is returned by value
  if (!described) cfg.closed_form().arm.gravity = cfg.closed_form().model.gravity = cfg.plant_config.gravity;  // one world for plant and model

  DescribedArmSetup* on_description = std::get_if<DescribedArmSetup>(&cfg.arm_setup);
  const bool follows_joint_task = on_description && !on_description->cartesian.given;
  MapReader joint_task = top.child("joint_task");
  if (on_description && on_description->cartesian.given && top.has("joint_task")) {
    top.fail("joint_task", "expected no joint_task with task.path: the reference is that path, placed by task.placement");
  }
  if (follows_joint_task) {
    joint_task_section().read(joint_task, on_description->description);
    check_joint_task(top, joint_task, on_description->description, 12.0 * cfg.task.section_time);
  } else if (top.has("joint_task")) {
    top.fail("joint_task", "expected arm.description too: joint_task is the reference of an arm from a robot description");
  }
  joint_task.finish();

  MapReader sim = top.child("sim");
  sim_section().read(sim, cfg.sim);
  check_run_size(cfg, top, task, sim);
  sim.finish();
  if (on_description && on_description->cartesian.given) check_cartesian_task(cfg, *on_description, task);
  if (follows_joint_task) {
    const DescriptionConfig& d = on_description->description;
    check_joint_task_limits(*d.load_arm(Eigen::Vector3d::Zero()), d, joint_task);
  }

  MapReader ctl = top.child("controller");
  // The joint count decides which CMAC input signals exist and their defaults (forward_cmac).
  cfg.controller.read(ctl, cfg.sim.control_period, cfg.joints(), described);
  ctl.finish();
  default_cmac_domains(cfg);  // an arm from a description: the CMAC domains not given, from its reference

  MapReader out = top.child("output");
  output_section().read(out, cfg);
  out.finish();

  top.finish();
  return cfg;
}

std::string to_yaml(const ExperimentConfig& c) {
  std::string s;
  auto line = [&s](const std::string& text) { s += text; s += '\n'; };
  line("# fdcmac resolved experiment config: every key with the value used (docs/config.md)");
  top_section().write(c, "", s);
  // An arm from a description: only the keys that apply to it (no m1 … l2; no `model:` without
  // model.description; of the square only its lap with joint_task).
  const DescribedArmSetup* described = std::get_if<DescribedArmSetup>(&c.arm_setup);
  const ClosedFormArmSetup* closed_form = std::get_if<ClosedFormArmSetup>(&c.arm_setup);
  line("arm:");
  if (closed_form) arm_section(false).write(closed_form->arm, "  ", s);
  payload_section().write(c, "  ", s);
  if (described) arm_description_section().write(described->description, "  ", s);
  std::string model;
  if (closed_form) arm_section(true).write(closed_form->model, "  ", model);
  if (described) model_description_section().write(described->description, "  ", model);
  if (!model.empty()) s += "model:\n" + model;
  if (c.perturbation.enabled()) {
    line("perturbation:");
    perturbation_section().write(c.perturbation, "  ", s);
  }
  line("task:");
  const bool cartesian = described && described->cartesian.given;
  if (cartesian && c.path.kind == PathKind::square) line("  path: square");  // it selects the reference
  if (described && !cartesian) {
    task_section().write(c.task, "  ", s, [](const std::string& key) { return key == "section_time"; });
  } else {
    s += path_yaml(c.path, c.task, c.path_schedule, described != nullptr, "  ");
  }
  if (cartesian && described->cartesian.placed) {
    line("  placement:");
    placement_section().write(described->cartesian, "    ", s);
  }
  if (described && !cartesian) {  // nothing for the two-link configs: their resolved YAML is unchanged
    line("joint_task:");
    joint_task_section().write(described->description, "  ", s);
  }
  s += plant_section_yaml(c.plant_config);
  line("sim:");
  sim_section().write(c.sim, "  ", s);
  c.controller.write(s);
  line("output:");
  output_section().write(c, "  ", s);
  return s;
}

ExperimentConfig load_experiment(const std::string& path, const std::vector<std::string>& overrides) {
  YamlDocument doc = YamlDocument::from_file(path);
  for (const auto& o : overrides) doc.apply_override(o);
  return parse_experiment(doc, default_config_name(path));
}

}  // namespace fdcmac
