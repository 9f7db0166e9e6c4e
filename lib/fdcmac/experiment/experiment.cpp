#include "fdcmac/experiment/experiment.hpp"

#include <chrono>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/io/atomic_file.hpp"
#include "fdcmac/experiment/experiment_arm.hpp"
#include "fdcmac/experiment/run_directory.hpp"
#include "fdcmac/io/csv.hpp"
#include "fdcmac/io/json.hpp"

namespace fdcmac {

ConfiguredPaths make_paths(const ExperimentConfig& config) {
  ConfiguredPaths out;
  out.owned.push_back(make_path(config.path, config.task, config.plant()));
  out.schedule.push_back({1, out.owned.back().get()});
  for (const PathScheduleEntry& e : config.path_schedule) {
    // An entry after the last lap never runs: it is validated, but neither built nor tabulated,
    // so a run's memory grows with the entries it reaches (docs/reliability.md "Limits").
    if (e.from_iteration > config.iterations) break;
    out.owned.push_back(make_path(e.path, config.task, config.plant()));
    out.schedule.push_back({static_cast<int>(e.from_iteration), out.owned.back().get()});
  }
  return out;
}

SimulationOptions simulation_options(const ExperimentConfig& config) {
  SimulationOptions options;
  options.dt = config.sim.dt;
  options.control_every = config.control_every();
  options.iterations = static_cast<int>(config.iterations);
  options.max_joint_speed = config.sim.max_joint_speed;
  options.max_torque = config.sim.max_torque;
  options.recorder.trace_iterations = config.traced_iterations();
  options.recorder.trace_stride = static_cast<int>(config.output.trace_stride);
  return options;
}

template <class Model>
ExperimentResult run_experiment(const ExperimentConfig& config, bool record_trace) {
  const auto start = std::chrono::steady_clock::now();
  const std::string started_utc = utc_now_text();
  ExperimentArm<Model> arm(config);
  const std::unique_ptr<ControllerT<Model>> controller = config.controller.make(arm.setting(config));
  SimulationOptions options = simulation_options(config);
  if (!record_trace) options.recorder.trace_iterations.clear();
  ExperimentResult result;
  result.simulation = simulate(arm.plant, arm.reference(), *controller, options);
  result.failure = tracking_failure(result.simulation, fail_error_bound(config.sim.fail_error, arm.reach(config)));
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.started_utc = started_utc;
  result.trace_recorded = record_trace;
  return result;
}
template ExperimentResult run_experiment<Arm>(const ExperimentConfig& config, bool record_trace);
template ExperimentResult run_experiment<ArmDynamics>(const ExperimentConfig& config, bool record_trace);

ExperimentResult run_experiment(const ExperimentConfig& config, bool record_trace) {
  return config.described() ? run_experiment<ArmDynamics>(config, record_trace) : run_experiment<Arm>(config, record_trace);
}

std::vector<ReferencedFile> referenced_files(const ExperimentConfig& config) {
  std::vector<ReferencedFile> files;
  // The descriptions' bytes as read with the config (read once: a FIFO or pipe is not read again).
  if (const auto* described = std::get_if<DescribedArmSetup>(&config.arm_setup)) {
    const DescriptionConfig& d = described->description;
    files.push_back({kArmDescriptionCopy, d.arm_text});
    if (!d.model.empty()) files.push_back({kModelDescriptionCopy, d.model_text});
  }
  if (config.path.kind == PathKind::file) files.push_back({config.path.file.copy, config.path.file.text});
  for (const PathScheduleEntry& e : config.path_schedule) {
    if (e.path.kind == PathKind::file) files.push_back({e.path.file.copy, e.path.file.text});
  }
  return files;
}

void write_referenced_files(const ExperimentConfig& config, const std::string& run_dir) {
  for (const ReferencedFile& f : referenced_files(config)) {
    write_file_atomically((std::filesystem::path(run_dir) / f.copy).string(), f.bytes);
  }
}

std::string config_hash(const ExperimentConfig& config) {
  std::vector<std::string> contents;
  for (ReferencedFile& f : referenced_files(config)) contents.push_back(std::move(f.bytes));
  return config_content_hash(to_yaml(config), contents);
}

namespace {

std::string summary_json(const ExperimentConfig& config, const ExperimentResult& result) {
  const SimulationResult& sim = result.simulation;
  const RunStatus& st = sim.status;
  Json s;
  s["fdcmac_version"] = FDCMAC_VERSION;
  s["name"] = config.name;
  s["config_hash"] = config_hash(config);
  s["status"] = status_name(st, result.failure);
  s["divergence"] = nullptr;
  if (st.diverged) s["divergence"] = Json{{"iteration", st.iteration}, {"t_s", st.t}, {"reason", st.reason}};
  // Only a failed run has the key, so the summaries of the other runs are as before.
  if (result.failure) {
    const TrackingFailure& f = *result.failure;
    s["failure"] = Json{{"iteration", f.iteration}, {"rms_pos_err_m", f.rms_pos_err}, {"fail_error_m", f.bound}};
  }
  s["iterations_recorded"] = sim.iterations.rows();
  s["plant_steps"] = sim.plant_steps;
  s["control_steps"] = sim.control_steps;
  Json& final_iteration = s["final_iteration"] = Json::object();
  const Table& it = sim.iterations;
  if (it.rows() > 0) {
    for (std::size_t c = 0; c < it.columns.size(); ++c) final_iteration[it.columns[c]] = it.at(it.rows() - 1, c);
  }
  // The only field that differs between two runs of the same config on the same build.
  s["wall_time_s"] = result.wall_time_s;
  return to_json_text(s, {"divergence", "failure"});
}

}  // namespace

void write_run(const std::string& run_dir, const ExperimentConfig& config, const ExperimentResult& result,
               const Invocation& invocation) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(run_dir, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create directory {}: {}", run_dir, ec.message()));
  const fs::path dir(run_dir);
  // A stale summary from an earlier run must not vouch for files being replaced.
  fs::remove(dir / kSummaryFile, ec);
  write_referenced_files(config, run_dir);  // the files config.yaml names
  write_file_atomically((dir / kConfigFile).string(), to_yaml(config));
  write_file_atomically((dir / kIterationsFile).string(), to_csv(result.simulation.iterations));
  if (result.trace_recorded) {
    write_file_atomically((dir / kTraceFile).string(), to_csv(result.simulation.trace));
  } else if (fs::remove(dir / kTraceFile, ec); ec) {  // an earlier run's trace is not this run's
    throw std::runtime_error(fmt::format("cannot remove {}: {}", (dir / kTraceFile).string(), ec.message()));
  }
  write_file_atomically((dir / kProvenanceFile).string(),
                        run_provenance_json(invocation, result.started_utc, result.wall_time_s, result.trace_recorded));
  write_file_atomically((dir / kSummaryFile).string(), summary_json(config, result));
}

}  // namespace fdcmac
