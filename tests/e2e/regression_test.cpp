// Regression: the stored reference results under results/thesis/ (written by scripts/reproduce
// and committed) against a rerun of the same configs by the program just built, compared by
// fdcmac::compare_results with the default tolerance (docs/regression.md).
//
// - Every configs/thesis/*.yaml is rerun into a temp dir (configs/thesis/explain/*.yaml into
//   its explain/, as scripts/reproduce does) with -j 2, and <temp>/<name>/ is compared with
//   results/thesis/<name>/. The comparison walks the stored tree, so it covers the files stored
//   there — iterations.csv, summary.json, config.yaml; sweep.csv and sweep-plan.yaml of the
//   sweeps; trace.csv only where one was stored.
// - Missing stored results FAIL, they never pass silently: run scripts/reproduce and commit
//   results/thesis/. FDCMAC_REGRESSION_EXPECTED=DIR compares with another tree instead.
// - The full rerun takes about 15 s of a Release build on 2 cores. scripts/test runs these tests
//   in its Release pass only (ctest label release_only); run by hand under AddressSanitizer
//   (many times slower) only the cheap part runs: the single computed-torque experiments (no
//   CMAC, no sweep), a few seconds.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "fdcmac/io/result_compare.hpp"
#include "test_util.hpp"
#include "test_paths.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define FDCMAC_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FDCMAC_UNDER_ASAN 1
#endif
#endif
#ifndef FDCMAC_UNDER_ASAN
#define FDCMAC_UNDER_ASAN 0
#endif

using namespace fdcmac;
namespace fs = std::filesystem;

namespace {

const fs::path kSource = fdcmac::test::source_path();

fs::path stored_root() {
  const char* other = std::getenv("FDCMAC_REGRESSION_EXPECTED");
  return other != nullptr && *other != '\0' ? fs::path(other) : kSource / "results" / "thesis";
}

// One experiment file of configs/thesis/ (group "") or configs/thesis/explain/ (group "explain").
struct ThesisConfig {
  fs::path file;
  std::string group;
  std::string name;
  bool sweep = false;
  bool replicated = false;  // its sweep has `seed: {count: N}`: rerun for replicate 0 only
  bool computed_torque = false;
  bool search = false;  // explain/search_*.yaml: the hypothesis search, regressed on a subset
  fs::path relative_dir() const { return group.empty() ? fs::path(name) : fs::path(group) / name; }
};

// The configs of configs/<study>/ (and of its explain/ subdirectory, if any).
std::vector<ThesisConfig> thesis_configs(const std::string& study = "thesis") {
  std::vector<ThesisConfig> out;
  for (const std::string group : {"", "explain"}) {
    const fs::path dir = kSource / "configs" / study / group;
    if (!fs::is_directory(dir)) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      const YAML::Node doc = YAML::LoadFile(f.string());
      ThesisConfig c;
      c.file = f;
      c.group = group;
      c.name = doc["name"] ? doc["name"].as<std::string>() : f.stem().string();
      c.sweep = static_cast<bool>(doc["sweep"]);
      c.search = group == "explain" && f.stem().string().rfind("search", 0) == 0;
      const YAML::Node seed = c.sweep && doc["sweep"].IsMap() ? doc["sweep"]["seed"] : YAML::Node();
      c.replicated = seed.IsDefined() && seed.IsMap() && seed["count"].IsDefined();
      c.computed_torque = doc["controller"] && doc["controller"]["type"] &&
                          doc["controller"]["type"].as<std::string>() == "computed_torque";
      out.push_back(c);
    }
  }
  return out;
}

std::string quoted(const fs::path& p) { return "\"" + p.string() + "\""; }

const char* const kHowToStore =
    "the stored results are written by scripts/reproduce (fdcmac run configs/thesis/*.yaml --out results/thesis) "
    "and committed; see docs/regression.md";

}  // namespace

TEST_CASE("regression: results/thesis holds the stored results of every thesis config", "[regression]") {
  const fs::path stored = stored_root();
  INFO(fmt::format("{} is missing: {}", stored.string(), kHowToStore));
  REQUIRE(fs::is_directory(stored));
  const auto configs = thesis_configs();
  REQUIRE(configs.size() >= 7);  // 5 experiments and 2 sweeps of chapters 5 and 6
  for (const auto& c : configs) {
    const fs::path dir = stored / c.relative_dir();
    const fs::path marker = dir / (c.sweep ? "sweep.csv" : "summary.json");
    INFO(fmt::format("{} (from {}) is missing: {}", marker.string(), c.file.string(), kHowToStore));
    CHECK(fs::is_regular_file(marker));
  }
}

namespace {

// Reruns `configs` into a temp dir and compares each with its stored results under `stored`.
void rerun_and_compare(const std::vector<ThesisConfig>& configs, const fs::path& stored) {
  REQUIRE_FALSE(configs.empty());

  test::TempDir out("regression");
  for (const std::string group : {"", "explain"}) {
    // A replicated sweep (20 replicates of every point) is rerun for replicate 0 of every point,
    // a deterministic subset of the same cost as the sweep before replicates (issue 14); each
    // rerun run directory is compared with its stored one below.
    for (const bool replicated : {false, true}) {
      std::string files;
      for (const auto& c : configs) {
        if (c.group == group && c.replicated == replicated) files += " " + quoted(c.file);
      }
      if (files.empty()) continue;
      const std::string subset = replicated ? " --set sweep.seed.count=1" : "";
      const auto r = test::run_cli("run" + files + subset + " --out " + quoted(out.path() / group) + " -j 2 --quiet", out);
      INFO(r.output);
      REQUIRE(r.status == 0);
    }
  }

  for (const auto& c : configs) {
    const fs::path expected = stored / c.relative_dir();
    const fs::path actual = out.path() / c.relative_dir();
    CAPTURE(c.file.string(), expected.string());
    if (!fs::is_directory(expected)) {
      FAIL_CHECK(fmt::format("{} is missing: {}", expected.string(), kHowToStore));
      continue;
    }
    if (c.replicated) {
      std::size_t runs = 0;
      for (const auto& e : fs::directory_iterator(actual)) {
        if (!e.is_directory()) continue;
        const std::string id = e.path().filename().string();
        CAPTURE(id);
        CHECK(id.size() > 12);
        CHECK(id.compare(id.size() - 12, 12, ",replicate=0") == 0);
        const CompareReport run = compare_results(expected / id, e.path());
        INFO(format_report(run));
        CHECK(run.ok());
        ++runs;
      }
      // Every point of the study: as many as the stored tree has replicate-0 runs, and some.
      std::size_t stored_points = 0;
      for (const auto& e : fs::directory_iterator(expected)) {
        const std::string id = e.path().filename().string();
        if (e.is_directory() && id.size() > 12 && id.compare(id.size() - 12, 12, ",replicate=0") == 0) ++stored_points;
      }
      CHECK(runs == stored_points);
      CHECK(runs >= 2);
      continue;
    }
    const CompareReport report = compare_results(expected, actual);
    INFO(format_report(report));
    CHECK(report.ok());
    // Not vacuous: the stored tree has the small files of every run.
    const auto compared = [&](const std::string& name) {
      return std::count_if(report.files.begin(), report.files.end(),
                           [&](const FileResult& f) { return fs::path(f.file).filename() == name; });
    };
    CHECK(compared("summary.json") >= 1);
    CHECK(compared("iterations.csv") == compared("summary.json"));
    CHECK(compared("config.yaml") == compared("summary.json"));
    if (c.sweep) CHECK(compared("sweep.csv") == 1);
  }
}

}  // namespace

TEST_CASE("regression: rerunning the thesis configs reproduces results/thesis within the default tolerance",
          "[regression]") {
  const fs::path stored = stored_root();
  {
    INFO(fmt::format("{} is missing: {}", stored.string(), kHowToStore));
    REQUIRE(fs::is_directory(stored));
  }
  std::vector<ThesisConfig> configs = thesis_configs();
  // The hypothesis search is rerun on a deterministic subset (the test below).
  configs.erase(std::remove_if(configs.begin(), configs.end(), [](const ThesisConfig& c) { return c.search; }), configs.end());
  if (FDCMAC_UNDER_ASAN) {
    // The heavy part (CMAC runs, the 54-run payload sweep) is left to the Release build.
    configs.erase(std::remove_if(configs.begin(), configs.end(),
                                 [](const ThesisConfig& c) { return c.sweep || !c.computed_torque; }),
                  configs.end());
    WARN("under AddressSanitizer: rerunning only the single computed-torque configs; the Release build reruns all");
  }
  rerun_and_compare(configs, stored);
}

TEST_CASE("regression: a deterministic subset of the hypothesis search reproduces its stored runs", "[regression][search]") {
  // The search's sweeps (configs/thesis/explain/search_*.yaml: 414 runs, about 40 s of CPU on 2
  // cores) are rerun as shard 1 of kShards of each (`--shard`: run i is in shard i mod N + 1),
  // and every rerun run is compared with its stored directory.
  constexpr int kShards = 7;  // prime to every factor's level count (2, 3): every level is among the shard's runs
  if (FDCMAC_UNDER_ASAN) {
    WARN("under AddressSanitizer: the hypothesis search is rerun by the Release build only");
    return;
  }
  const fs::path stored = stored_root();
  std::vector<ThesisConfig> configs = thesis_configs();
  configs.erase(std::remove_if(configs.begin(), configs.end(), [](const ThesisConfig& c) { return !c.search; }), configs.end());
  REQUIRE(configs.size() == 4);  // computed torque, methods 1, 2, 3
  test::TempDir out("search");
  std::string files;
  for (const auto& c : configs) files += " " + quoted(c.file);
  const auto r = test::run_cli(fmt::format("run{} --out {} -j 2 --quiet --shard 1/{}", files, quoted(out.path()), kShards), out);
  INFO(r.output);
  REQUIRE(r.status == 0);
  for (const auto& c : configs) {
    CAPTURE(c.file.string());
    int compared = 0;
    for (const auto& e : fs::directory_iterator(out.path() / c.name)) {
      if (!e.is_directory()) continue;
      const fs::path expected = stored / c.relative_dir() / e.path().filename();
      CAPTURE(expected.string());
      REQUIRE(fs::is_directory(expected));
      const CompareReport report = compare_results(expected, e.path());
      INFO(format_report(report));
      CHECK(report.ok());
      for (const char* name : {"config.yaml", "iterations.csv", "summary.json"}) {  // compared, not vacuous
        CAPTURE(name);
        CHECK(std::count_if(report.files.begin(), report.files.end(),
                            [&](const FileResult& f) { return fs::path(f.file).filename() == name; }) == 1);
      }
      ++compared;
    }
    CHECK(compared >= 3);
  }
}

TEST_CASE("regression: rerunning the beyond-the-thesis studies reproduces results/beyond within the default tolerance",
          "[regression][beyond]") {
  // Five sweeps of about 30 runs each (scripts/beyond writes results/beyond): Release build only.
  if (FDCMAC_UNDER_ASAN) {
    WARN("under AddressSanitizer: the beyond-the-thesis sweeps are rerun by the Release build only");
    return;
  }
  const fs::path stored = kSource / "results" / "beyond";
  INFO(fmt::format("{} is missing: run scripts/beyond and commit results/beyond", stored.string()));
  REQUIRE(fs::is_directory(stored));
  const std::vector<ThesisConfig> configs = thesis_configs("beyond");
  CHECK(configs.size() >= 5);
  rerun_and_compare(configs, stored);
}

TEST_CASE("regression: with every plant option off the stored thesis runs are reproduced bit for bit", "[regression][plant]") {
  // Issue 7 added plant options (friction, disturbance, noise, saturation, gravity, payload
  // schedule); off, they must not change a single bit of a thesis run. The tolerance test above
  // allows for other compilers; this one holds the build that wrote results/thesis to identity.
  const fs::path stored = stored_root();
  std::vector<std::string> names = {"ct_real_k0.5"};
  if (!FDCMAC_UNDER_ASAN) names.push_back("method2");
  test::TempDir out("bitwise");
  for (const auto& name : names) {
    const fs::path config = kSource / "configs" / "thesis" / (name + ".yaml");
    const auto r = test::run_cli("run " + quoted(config) + " --out " + quoted(out.path()) + " --quiet", out);
    INFO(r.output);
    REQUIRE(r.status == 0);
    // Every stored value equal (zero tolerance: the same double), config.yaml line for line; a
    // column added since the run was stored (e.g. the torque measures of issue 16) is accepted,
    // as `fdcmac compare` accepts it.
    CompareOptions exact;
    exact.rtol = exact.atol = 0.0;
    const CompareReport report = compare_results(stored / name, out.path() / name, exact);
    INFO(format_report(report));
    CHECK(report.ok());
    for (const char* file : {"config.yaml", "iterations.csv", "trace.csv"}) {  // compared, not vacuous
      CAPTURE(file);
      REQUIRE(fs::is_regular_file(stored / name / file));
      CHECK(test::read_text((stored / name / file).string()).size() > 100);
      CHECK(std::count_if(report.files.begin(), report.files.end(),
                          [&](const FileResult& f) { return fs::path(f.file).filename() == file; }) == 1);
    }
  }
}
