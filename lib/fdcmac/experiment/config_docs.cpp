#include "fdcmac/experiment/config_docs.hpp"

#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "fdcmac/control/controller_registry.hpp"
#include "fdcmac/control/forward_cmac_config.hpp"
#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/model/plant_config.hpp"

namespace fdcmac {
namespace {

std::string controller_blocks() {
  std::vector<std::string> names;
  for (const auto& e : controller_registry()) names.push_back("`" + e.name + "`");
  std::string s = key_table({{"controller.type", "the control law, one of the sections below", "—",
                              "`" + controller_registry().front().name + "`", fmt::format("{}", fmt::join(names, ", "))}});
  for (const auto& e : controller_registry()) {
    s += fmt::format("\n### `controller.type: {}`\n\n{}\n\n{}", e.name, e.doc, key_table(e.docs()));
  }
  return s;
}

// The square's keys and the path keys, then one table per other kind of path.
std::string task_blocks() {
  std::vector<KeyDoc> rows = path_schedule_docs("task.");
  for (auto& row : task_section().docs("task.", SquareTaskParams{})) {
    for (const char* key : kSquareShapeKeys) {
      if (row.key == std::string("task.") + key) row.meaning += "; not with `joint_task` (refused there: its lap is 12·`section_time`)";
    }
    rows.insert(rows.end() - 1, row);
  }
  std::string s = key_table(rows);
  for (PathKind kind : {PathKind::circle, PathKind::figure_eight, PathKind::polygon, PathKind::waypoints, PathKind::file,
                        PathKind::joint_sinusoids, PathKind::random}) {
    s += fmt::format("\n### `task.path: {}`\n\n{}", path_kind_name(kind), key_table(path_docs(kind, "task.")));
  }
  return s;
}

std::string limits_table() {
  std::string s = "| limit | value | keys |\n|---|---|---|\n";
  s += fmt::format("| run name | {} characters (NAME_MAX: it names the run directory) | `name` |\n", kMaxNameLength);
  s += fmt::format("| plant steps per lap, the lap time (the square's 12·`task.section_time`) / `sim.dt` | {:.0f} (the reference is sampled once per lap "
                   "step, 96 bytes each) | `sim.dt`, `task.section_time`, `task.period` |\n", kMaxLapSteps);
  s += fmt::format("| plant steps per run, `iterations` × steps per lap | {:.0f} | `iterations`, `sim.dt` |\n", kMaxRunSteps);
  s += fmt::format("| rows of trace.csv per run, traced laps × steps per lap / `trace_stride` | {:.0f} | `output.trace_stride` |\n",
                   kMaxTraceRows);
  s += fmt::format("| rows of a CMAC table, hashed (`table_size`) or dense (`hashed: false`: layers × Π(cells + 1)): 2^27 "
                   "doubles over the outputs rounded up to a power of two | {} for C_M (3 outputs), {} for C_F (2 outputs) | "
                   "`controller.cmac_m.*`, `controller.cmac_f.*` |\n",
                   cmac_max_rows(kCmacMOutputs), cmac_max_rows(kCmacFOutputs));
  return s;
}

std::string begin_marker(const std::string& name) {
  return fmt::format("<!-- generated: {} (from the key declarations; FDCMAC_WRITE_DOCS=1 to rewrite) -->\n", name);
}
std::string end_marker(const std::string& name) { return fmt::format("<!-- end generated: {} -->\n", name); }

// (NAME, Markdown) of every generated block, in file order.
std::vector<std::pair<std::string, std::string>> config_docs_blocks() {
  std::vector<KeyDoc> arm = arm_section(false).docs("arm.", ArmParams{});
  for (auto& row : payload_section().docs("arm.", ExperimentConfig{})) arm.push_back(row);
  for (auto& row : arm_description_section().docs("arm.", DescriptionConfig{})) arm.push_back(row);
  std::vector<KeyDoc> model = arm_section(true).docs("model.", ArmParams{});
  for (auto& row : model_description_section().docs("model.", DescriptionConfig{})) model.push_back(row);
  return {
      {"top", key_table(top_section().docs("", ExperimentConfig{}))},
      {"arm", key_table(arm)},
      {"model", key_table(model)},
      {"perturbation", key_table(perturbation_section().docs("perturbation.", ArmPerturbation{}))},
      {"task", task_blocks()},
      {"joint_task", key_table(joint_task_section().docs("joint_task.", DescriptionConfig{}))},
      {"task_placement", key_table(placement_section().docs("task.placement.", CartesianTaskConfig{}))},
      {"plant", key_table(plant_section().docs("plant.", PlantConfig{}))},
      {"sim", key_table(sim_section().docs("sim.", SimConfig{}))},
      {"controllers", controller_blocks()},
      {"cmac_network", key_table(cmac_network_section(kCmacMOutputs).docs("", default_cmac_network()))},
      {"output", key_table(output_section().docs("output.", ExperimentConfig{}))},
      {"limits", limits_table()},
  };
}

}  // namespace

std::string render_config_docs(const std::string& text) {
  std::string out = text;
  std::size_t from = 0;
  for (const auto& [name, body] : config_docs_blocks()) {
    const std::string begin = begin_marker(name), end = end_marker(name);
    const std::size_t b = out.find(begin, from);
    const std::size_t e = b == std::string::npos ? std::string::npos : out.find(end, b);
    if (e == std::string::npos) {
      throw std::invalid_argument(fmt::format("docs/config.md: expected the lines\n{}…\n{}in this order", begin, end));
    }
    const std::size_t body_at = b + begin.size();
    out.replace(body_at, e - body_at, body);
    from = body_at + body.size() + end.size();
  }
  return out;
}

}  // namespace fdcmac
