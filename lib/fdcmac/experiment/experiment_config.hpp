// An experiment as configured: every key of docs/config.md, with SPEC defaults in the member
// initialisers. Each key is declared once (io/config_schema.hpp): the sections below, the plant
// options (model/plant_config) and each controller's own keys (control/<type>_config). From
// those declarations parse_experiment() reads and validates a YamlDocument strictly (unknown
// keys, types, ranges, cross-key rules and the limits, each error naming file:line:column and
// key), to_yaml() writes the fully resolved config, which parses back to the same struct, and
// config_docs renders the key tables of docs/config.md.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_perturbation.hpp"
#include "fdcmac/control/controller_registry.hpp"
#include "fdcmac/experiment/description_config.hpp"
#include "fdcmac/model/plant_config.hpp"
#include "fdcmac/task/path_config.hpp"
#include "fdcmac/task/path_placement_config.hpp"
#include "fdcmac/task/square_task.hpp"
#include "fdcmac/model/types.hpp"
#include "fdcmac/io/config_schema.hpp"

namespace fdcmac {

struct TabulatedCartesianReference;  // experiment/cartesian_reference.hpp

struct SimConfig {
  double dt = 1e-3;               // s
  double control_period = 1e-3;   // s, a whole multiple of dt
  double max_joint_speed = 50.0;  // rad/s, divergence bound
  double max_torque = 1e4;        // N·m, divergence bound
  double fail_error = 0.0;        // m, tracking-failure bound; 0: half the arm's reach (tracking_failure.hpp)
};

struct OutputConfig {
  std::vector<long long> trace_iterations{1, -1};  // 1-based laps; negative counts from the end
  long long trace_stride = 10;                     // plant steps between trace rows
};

// The arm kinds. Each holds the keys of its own kind only, so a key of the other kind has no
// member to be read into (parse_experiment refuses it at its file:line:column) and none to be
// read by mistake: consumers take the kind with std::visit or closed_form() / described().
// The closed-form two-link arm of the thesis (SPEC §1): its point masses and lengths.
struct ClosedFormArmSetup {
  ArmParams arm;    // the real plant without payload
  ArmParams model;  // the controller's nominal model; defaults to `arm`
};

// An arm from a robot description: arm.description, model.description and joint_task; or,
// with task.path, that path placed by task.placement and its reference tabulated at load.
struct DescribedArmSetup {
  DescriptionConfig description;
  CartesianTaskConfig cartesian;
  // That Cartesian reference as tabulated when the config was read (its load-time check), with
  // the arm whose kinematics it holds; the run follows this one, so a lap is tabulated once per
  // run (the redundant IK integrates up to 30 laps to build it). Set by parse_experiment only:
  // a config changed after parsing must be parsed again.
  std::shared_ptr<const TabulatedCartesianReference> cartesian_reference;
};

using ArmSetup = std::variant<ClosedFormArmSetup, DescribedArmSetup>;

struct ExperimentConfig {
  std::string name = "experiment";
  long long iterations = 50;
  // Every random source's seed is seed_stream(seed, replicate, its key path) (io/seed_stream.hpp)
  // unless the source's own `seed` key pins it.
  std::uint64_t seed = 1;
  long long replicate = 0;  // 0-based; a sweep's `seed: {count: N}` sets it
  ArmSetup arm_setup;       // the arm kind and its own keys
  double payload = 0.0;     // kg at the tool: added to the closed-form plant's m2 [E6], or to a described arm's tip
  ArmPerturbation perturbation;  // random factors on the controller's model or on the plant (off by default)
  PlantConfig plant_config;  // gravity and plant options
  SquareTaskParams task;     // the square's keys of `task:` (SPEC §2); with joint_task only section_time
  PathConfig path;           // task.path and, when not the square, that path's keys
  std::vector<PathScheduleEntry> path_schedule;  // task.path_schedule
  SimConfig sim;
  ControllerSection controller;  // controller.type and every registered controller's config
  OutputConfig output;

  bool described() const { return std::holds_alternative<DescribedArmSetup>(arm_setup); }
  // The arm kind's own part: throws std::bad_variant_access on the other kind.
  const ClosedFormArmSetup& closed_form() const { return std::get<ClosedFormArmSetup>(arm_setup); }
  ClosedFormArmSetup& closed_form() { return std::get<ClosedFormArmSetup>(arm_setup); }
  const DescribedArmSetup& described_arm() const { return std::get<DescribedArmSetup>(arm_setup); }
  DescribedArmSetup& described_arm() { return std::get<DescribedArmSetup>(arm_setup); }

  // The closed-form arm's (bad_variant_access on a described arm):
  ArmParams plant() const;                  // arm (perturbed, if so configured) with payload added to m2
  ArmParams nominal_model() const;          // model (perturbed, if so configured): what the controller knows
  ControllerSetting controller_setting() const;  // what the controller factory needs

  int joints() const;                       // the arm's joint count: 2, or the description's
  double lap_time() const;                  // s: of task.path (every scheduled path has the same), or joint_task's
  int control_every() const;                // control_period / dt
  std::vector<int> traced_iterations() const;  // resolved, 1-based, sorted, unique
};

// The declarations of the section keys (reading, resolved YAML, docs/config.md): the top-level
// keys, the arm of `arm:` (or, `nominal`, of `model:`), `arm.payload`, `sim:` and
// `output:` (bound to the whole config: its ranges depend on `iterations` and the lap).
const ConfigSection<ExperimentConfig>& top_section();
const ConfigSection<ExperimentConfig>& output_section();
const ConfigSection<ArmParams>& arm_section(bool nominal);
const ConfigSection<ExperimentConfig>& payload_section();
const ConfigSection<SimConfig>& sim_section();

// Keys of one arm kind, refused on the other (never read and ignored): the closed-form arm's
// masses and lengths in `arm:` and `model:`, refused with arm.description; the square's shape in
// `task:` (its lap, section_time, stays), refused with joint_task.
inline constexpr std::array<const char*, 4> kClosedFormArmKeys{"m1", "m2", "l1", "l2"};
inline constexpr std::array<const char*, 4> kSquareShapeKeys{"center", "side", "accel", "direction"};

// Replicates of one config at most (a sweep's `seed: {count: N}`; as kMaxSweepRuns).
inline constexpr long long kMaxReplicates = 1000000;

// Limits on what one run may ask for (docs/config.md "Limits"), refused when the config is read.
// The run directory <out>/<name>/ must be a valid file name: NAME_MAX (255 on Linux) bytes.
inline constexpr std::size_t kMaxNameLength = 255;
// Plant steps in one lap (the lap time / sim.dt; the square's is 12·task.section_time): a bound on one lap, the unit of every
// per-lap metric (the reference is tabulated up to 2^17 steps, evaluated beyond: no memory).
inline constexpr double kMaxLapSteps = 2e7;
// Plant steps in one run (iterations × steps per lap): about 10 minutes at 0.4 µs per step.
inline constexpr double kMaxRunSteps = 1e9;
// Rows of trace.csv in one run (traced laps × steps per lap / trace_stride): about 4 GB of CSV.
inline constexpr double kMaxTraceRows = 1e7;

// `default_name` is used when the file has no `name` key (the CLI passes the file's stem).
ExperimentConfig parse_experiment(const YamlDocument& doc, const std::string& default_name);
std::string to_yaml(const ExperimentConfig& config);

// Loads a file, applies `overrides` (each "key.path=value", as --set) and parses it.
ExperimentConfig load_experiment(const std::string& path, const std::vector<std::string>& overrides = {});

// Letters, digits and . _ - only, so a name is a safe directory name.
bool is_safe_name(const std::string& name);

}  // namespace fdcmac
