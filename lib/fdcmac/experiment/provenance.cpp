#include "fdcmac/experiment/provenance.hpp"

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <thread>

#include <fmt/format.h>
#include <sys/utsname.h>
#include <unistd.h>

#include "fdcmac/io/build_info.hpp"
#include "fdcmac/io/json.hpp"

namespace fdcmac {
namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  }
  return "unknown";
}

// The Slurm job this process runs in (docs/cluster.md), from the variables Slurm sets in a job:
// empty outside one. The ids are kept as the text Slurm gave; an array task also has its array's.
Json scheduler_json() {
  const char* job = std::getenv("SLURM_JOB_ID");
  if (job == nullptr || *job == '\0') return Json::object();
  Json s{{"name", "slurm"}, {"job_id", job}};
  for (const auto& [key, variable] : {std::pair{"array_job_id", "SLURM_ARRAY_JOB_ID"},
                                      std::pair{"array_task_id", "SLURM_ARRAY_TASK_ID"}}) {
    const char* value = std::getenv(variable);
    if (value != nullptr && *value != '\0') s[key] = value;
  }
  return s;
}

Json common_json(const Invocation& invocation) {
  const BuildInfo& b = build_info();
  Json j;
  j["fdcmac_version"] = FDCMAC_VERSION;
  const std::string dirty = b.dirty;
  j["build"] = Json{{"revision", b.revision},
                    {"dirty", dirty == "unknown" ? Json("unknown") : Json(dirty == "true")},
                    {"compiler", b.compiler},
                    {"build_type", b.build_type},
                    {"flags", b.flags}};
  utsname u{};
  const bool has_uname = ::uname(&u) == 0;
  char host[256] = {};
  const bool has_host = ::gethostname(host, sizeof host - 1) == 0;
  j["machine"] = Json{{"cpu", cpu_model()},
                      {"cores", std::thread::hardware_concurrency()},
                      {"os", has_uname ? fmt::format("{} {} {} {}", u.sysname, u.release, u.version, u.machine) : "unknown"},
                      {"host", has_host ? std::string(host) : "unknown"}};
  j["invocation"] = Json{{"command_line", invocation.command_line},
                         {"overrides", invocation.overrides},
                         {"started_utc", invocation.started_utc}};
  if (Json s = scheduler_json(); !s.empty()) j["scheduler"] = std::move(s);
  return j;
}

}  // namespace

std::string utc_now_text() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}.{:03}Z", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday, tm.tm_hour,
                     tm.tm_min, tm.tm_sec, ms);
}

std::string run_provenance_json(const Invocation& invocation, const std::string& started_utc, double wall_time_s,
                                bool trace_recorded) {
  Json j = common_json(invocation);
  j["run"] = Json{{"started_utc", started_utc}, {"wall_time_s", wall_time_s}, {"trace_recorded", trace_recorded}};
  return to_json_text(j, {"command_line", "overrides"});
}

std::string sweep_provenance_json(const Invocation& invocation, double wall_time_s, const std::vector<std::string>& runs_run,
                                  const std::vector<std::string>& runs_resumed) {
  Json j = common_json(invocation);
  j["sweep"] = Json{{"wall_time_s", wall_time_s}, {"runs_run", runs_run}, {"runs_resumed", runs_resumed}};
  return to_json_text(j, {"command_line", "overrides"});
}

}  // namespace fdcmac
