// The configured path: the keys of each kind, the schedule, the factory (path_config.hpp).
#include "fdcmac/task/path_config.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/io/file_reader.hpp"

namespace fdcmac {
namespace {

const NumberRange kPositive = NumberRange::positive();

const std::vector<std::pair<std::string, PathKind>>& kind_names() {
  static const std::vector<std::pair<std::string, PathKind>> names{
      {"square", PathKind::square},   {"circle", PathKind::circle},   {"figure_eight", PathKind::figure_eight},
      {"polygon", PathKind::polygon}, {"waypoints", PathKind::waypoints}, {"file", PathKind::file},
      {"joint_sinusoids", PathKind::joint_sinusoids}, {"random", PathKind::random}};
  return names;
}

const std::vector<std::pair<std::string, LapTiming>> kTimings{{"rest_to_rest", LapTiming::rest_to_rest},
                                                              {"constant_speed", LapTiming::constant_speed}};
const std::vector<std::pair<std::string, WaypointsProfile>> kProfiles{{"spline", WaypointsProfile::spline},
                                                                     {"stop", WaypointsProfile::stop}};
const std::vector<std::pair<std::string, bool>> kDirections{{"ccw", true}, {"cw", false}};
const char* kTimingDoc = "`rest_to_rest`: the angle follows the minimum-jerk quintic over the lap, so each lap starts and ends "
                         "at rest (C², starts smoothly from the arm's rest); `constant_speed`: constant angular rate";

std::string points_text(const std::vector<Vec2>& points) {
  std::vector<std::string> items;
  for (const Vec2& p : points) items.push_back(fmt::format("[{}, {}]", number_text(p(0)), number_text(p(1))));
  return fmt::format("[{}]", fmt::join(items, ", "));
}

std::vector<Vec2> read_points(MapReader& r, const char* key, const std::vector<Vec2>& fallback) {
  std::vector<std::vector<double>> rows;
  for (const Vec2& p : fallback) rows.push_back({p(0), p(1)});
  std::vector<Vec2> out;
  for (const auto& row : r.number_rows(key, rows, 2, 3)) out.emplace_back(row[0], row[1]);
  if (out.size() > kMaxPathPoints) {
    r.fail(key, fmt::format("expected at most {} points, got {}", kMaxPathPoints, out.size()));
  }
  return out;
}

template <class P>
void period_key(ConfigSection<P>& s, const char* meaning = "duration of one lap (one iteration)") {
  s.number("period", &P::period, kPositive, {meaning, "s"});
}

template <class P>
void angle_curve_keys(ConfigSection<P>& s) {
  s.number("start_angle", &P::start_angle, NumberRange::angle(),
           {"angle θ at the start of each lap", "rad"});
  s.choice("direction", &P::counter_clockwise, kDirections, {"`ccw` (θ increasing) or `cw`"});
  s.choice("timing", &P::timing, kTimings, {kTimingDoc});
}

const ConfigSection<CircleParams>& circle_section() {
  static const ConfigSection<CircleParams> section([](ConfigSection<CircleParams>& s) {
    s.point("center", &CircleParams::center, {"centre of the circle `[x, y]`", "m"});
    s.number("radius", &CircleParams::radius, kPositive, {"radius", "m"});
    period_key(s);
    angle_curve_keys(s);
  });
  return section;
}

const ConfigSection<FigureEightParams>& figure_eight_section() {
  static const ConfigSection<FigureEightParams> section([](ConfigSection<FigureEightParams>& s) {
    s.point("center", &FigureEightParams::center, {"crossing point of the lemniscate of Gerono `[x, y]`", "m"});
    s.number("half_width", &FigureEightParams::half_width, kPositive,
             {"a: the curve c + a [sin θ, sin θ cos θ] spans ±a in x, ±a/2 in y", "m"});
    period_key(s);
    angle_curve_keys(s);
  });
  return section;
}

const ConfigSection<PolygonParams>& polygon_section() {
  static const ConfigSection<PolygonParams> section([](ConfigSection<PolygonParams>& s) {
    s.custom("corners", {"corner points `[[x, y], …]` in the order visited, back to the first", "m"}, "at least 3 points",
             [](MapReader& r, PolygonParams& p) { p.corners = read_points(r, "corners", p.corners); },
             [](const PolygonParams& p) { return points_text(p.corners); })
        .default_is("— (required)");
    s.number("section_time", &PolygonParams::section_time, kPositive,
             {"each side: accelerate, cruise, decelerate for this long each (the square's profile); lap = 3 × corners × this", "s"});
  });
  return section;
}

const ConfigSection<WaypointsParams>& waypoints_section() {
  static const ConfigSection<WaypointsParams> section([](ConfigSection<WaypointsParams>& s) {
    s.custom("points", {"waypoints `[[x, y], …]`, visited in order and back to the first (see `profile`)", "m"},
             "at least 3 points",
             [](MapReader& r, WaypointsParams& p) {
               p.points = read_points(r, "points", p.points);
             },
             [](const WaypointsParams& p) { return points_text(p.points); })
        .default_is("— (required)");
    period_key(s);
    s.custom("times", {"time of each point in the lap; the first is 0", "s"}, "increasing, below `period`",
             [](MapReader& r, WaypointsParams& p) {
               if (!r.has("times")) {
                 p.times = equal_times(p.points.size(), p.period);
                 return;
               }
               p.times = r.numbers("times", p.times, p.points.size(), NumberRange::non_negative());
             },
             [](const WaypointsParams& p) { return fmt::format("[{}]", fmt::join(p.times, ", ")); })
        .default_is("equally spaced over `period`");
    s.choice("profile", &WaypointsParams::profile, kProfiles,
             {"`spline`: the periodic minimum-jerk interpolant (min ∫‖p⃛‖² dt through the points at their times: a "
              "C⁴ piecewise quintic, not stopping); `stop`: a rest-to-rest minimum-jerk quintic per segment (C², at rest at "
              "every point)"});
  });
  return section;
}

const ConfigSection<FilePathParams>& file_section() {
  static const ConfigSection<FilePathParams> section([](ConfigSection<FilePathParams>& s) {
    s.custom("file", {"CSV of samples `t,x,y` or `t,x,y,dx,dy,ddx,ddy` (s, m, m/s, m/s²), relative to the config file; "
                      "interpolated by a periodic C² spline whose derivatives are the reference's"},
             "0 ≤ t strictly increasing, below `period`; at least 3 rows",
             [](MapReader& r, FilePathParams& p) {
               p.file = r.text("file", p.file);
               if (p.file.empty()) r.fail("file", "expected the path of a CSV file of samples t,x,y");
               namespace fs = std::filesystem;
               fs::path where(p.file);
               if (where.is_relative()) where = fs::path(r.source_name()).parent_path() / where;
               try {
                 p.text = read_file_once(where.string(), "path samples", kMaxPathFileBytes);
                 p.samples = parse_path_samples(p.text, p.file);
               } catch (const std::exception& e) {
                 r.fail("file", e.what());
               }
               p.copy = kPathFileCopy;  // a schedule entry renames its copy (read_path_schedule)
             },
             [](const FilePathParams& p) { return yaml_quoted(p.copy.empty() ? p.file : p.copy); })
        .note("the resolved config.yaml names the run directory's copy, `path_samples.csv` "
              "(`path_schedule_K_samples.csv` for entry K of a schedule)")
        .default_is("— (required)");
    period_key(s, "duration of one lap; the samples' times lie in [0, period)");
  });
  return section;
}

std::string sinusoid_sum_text(const SinusoidSum& sum) {
  std::vector<std::string> terms;
  for (const SinusoidTerm& t : sum.terms) {
    terms.push_back(fmt::format("{{amplitude: {}, frequency: {}, phase: {}}}", number_text(t.amplitude), number_text(t.frequency),
                                number_text(t.phase)));
  }
  return fmt::format("{{offset: {}, terms: [{}]}}", number_text(sum.offset), fmt::join(terms, ", "));
}

const ConfigSection<JointSinusoidsParams>& joint_sinusoids_section() {
  static const ConfigSection<JointSinusoidsParams> section([](ConfigSection<JointSinusoidsParams>& s) {
    s.custom("joints", {"per joint `{offset, terms: [{amplitude, frequency, phase}, …]}`: q_j = offset + Σ A sin(2π f t + φ) "
                        "(rad, Hz, rad)"},
             fmt::format("one entry per joint of the arm (two on the two-link arm; on an arm from a description its joint "
                         "count, each joint within its position limits); every f·period a whole number; offset, "
                         "amplitude, phase each in {}",
                         range_text(NumberRange::angle())),
             [](MapReader& r, JointSinusoidsParams& p) {
               // As many entries as the arm has joints: the caller sizes the defaults (PathArm::joints).
               const std::size_t n = p.joints.size();
               if (!r.has("joints")) r.fail("joints", fmt::format("expected the {} joints' sinusoids (this path has no default)", n));
               std::vector<MapReader> joints = r.maps("joints");
               if (joints.size() != n) {
                 r.fail("joints", fmt::format("expected {} entries (one per joint of the {}-joint arm), got {}", n, n, joints.size()));
               }
               for (std::size_t j = 0; j < n; ++j) {
                 MapReader& joint = joints[j];
                 SinusoidSum& sum = p.joints[j];
                 sum.offset = joint.number("offset", 0.0, NumberRange::angle());
                 sum.terms.clear();
                 for (MapReader& term : joint.maps("terms")) {
                   SinusoidTerm t;
                   t.amplitude = term.number("amplitude", 0.0, NumberRange::angle());
                   t.frequency = term.number("frequency", 0.0, NumberRange::non_negative());
                   t.phase = term.number("phase", 0.0, NumberRange::angle());
                   term.finish();
                   sum.terms.push_back(t);
                 }
                 joint.finish();
               }
             },
             [](const JointSinusoidsParams& p) {
               std::vector<std::string> joints;
               for (const SinusoidSum& sum : p.joints) joints.push_back(sinusoid_sum_text(sum));
               return fmt::format("[{}]", fmt::join(joints, ", "));
             })
        .default_is("— (required)");
    period_key(s, "duration of one lap: every term's frequency × period must be whole");
  });
  return section;
}

const ConfigSection<RandomPathParams>& random_section() {
  static const ConfigSection<RandomPathParams> section([](ConfigSection<RandomPathParams>& s) {
    s.point("center", &RandomPathParams::center, {"centre of the disk the points are drawn in `[x, y]`", "m"});
    s.number("radius", &RandomPathParams::radius, kPositive, {"radius of that disk", "m"});
    s.integer("count", &RandomPathParams::count, 3, 1000,
              {"points drawn uniformly in the disk, visited in order of angle at equal times (rest-to-rest minimum jerk)"});
    period_key(s);
    s.integer("seed", &RandomPathParams::seed, 0, 1LL << 62, {"seed of the draw (SplitMix64)"});
    s.default_is("its stream of the top-level `seed` and `replicate` (docs/seeds.md): `task.path`, or `task.path_schedule.K` for entry K from 0");
    s.custom("start", {"a first point `[x, y]` before the drawn ones (e.g. where a scheduled path's predecessor stops); "
                       "the drawn points follow in order of angle from it", "m"},
             "any", [](MapReader& r, RandomPathParams& p) {
               if (!r.has("start")) return;
               const std::vector<double> v = r.numbers("start", {0.0, 0.0}, 2);
               p.has_start = true;
               p.start = Vec2(v[0], v[1]);
             },
             [](const RandomPathParams& p) { return fmt::format("[{}, {}]", number_text(p.start(0)), number_text(p.start(1))); })
        .when([](const RandomPathParams& p) { return p.has_start; })
        .default_is("none");
  });
  return section;
}

const ConfigSection<PathLimits>& limits_section() {
  static const ConfigSection<PathLimits> section([](ConfigSection<PathLimits>& s) {
    s.number("max_speed", &PathLimits::max_speed, kPositive, {"largest end-effector speed allowed on the path", "m/s"});
    s.number("max_accel", &PathLimits::max_accel, kPositive, {"largest end-effector acceleration allowed on the path", "m/s²"});
    s.number("min_abs_sin_q2", &PathLimits::min_abs_sin_q2, NumberRange::closed(0.0, 1.0),
             {"singularity margin: smallest |sin q2| allowed on the path (0.05: q2 at least 2.9° from stretched or folded); "
              "the closed-form two-link arm only (refused with `arm.description`: `task.placement.min_singular_value`)"});
  });
  return section;
}

// The key a constructor's std::invalid_argument is blamed on.
const char* blamed_key(PathKind kind) {
  switch (kind) {
    case PathKind::circle: return "radius";
    case PathKind::figure_eight: return "half_width";
    case PathKind::polygon: return "corners";
    case PathKind::waypoints: return "times";
    case PathKind::file: return "file";
    case PathKind::joint_sinusoids: return "joints";
    case PathKind::random: return "count";
    case PathKind::square: break;
  }
  return "path";
}

// Calls f with the chosen kind's section and parameters.
template <class C, class F>
void with_kind(C& path, F&& f) {
  switch (path.kind) {
    case PathKind::circle: f(circle_section(), path.circle); break;
    case PathKind::figure_eight: f(figure_eight_section(), path.figure_eight); break;
    case PathKind::polygon: f(polygon_section(), path.polygon); break;
    case PathKind::waypoints: f(waypoints_section(), path.waypoints); break;
    case PathKind::file: f(file_section(), path.file); break;
    case PathKind::joint_sinusoids: f(joint_sinusoids_section(), path.joint_sinusoids); break;
    case PathKind::random: f(random_section(), path.random); break;
    case PathKind::square: break;
  }
}

// Reads `path` and the chosen kind's keys (the square's into *square when given), then builds
// the path on `arm` and checks it: a constructor's complaint is blamed on the kind's main key,
// check_path's (reach, singularity, limits) on `path`.
void read_kind(MapReader& r, PathConfig& path, SquareTaskParams* square, const PathArm& arm) {
  std::vector<std::string> allowed;
  for (const auto& n : kind_names()) allowed.push_back(n.first);
  const std::string name = r.choice("path", path_kind_name(path.kind), allowed);
  for (const auto& n : kind_names()) {
    if (n.first == name) path.kind = n.second;
  }
  if (path.kind == PathKind::square) {
    if (square != nullptr) task_section().read(r, *square);
    return;  // the square checks itself (experiment_config: check_trackable)
  }
  path.joint_sinusoids.joints.resize(static_cast<std::size_t>(arm.joints));
  with_kind(path, [&](const auto& section, auto& params) { section.read(r, params); });
  if (arm.described && r.has("min_abs_sin_q2")) {
    r.fail("min_abs_sin_q2", "expected no min_abs_sin_q2 with arm.description: it is the closed-form two-link arm's singularity "
                             "margin (|sin q2|); an arm from a description keeps the path away from its singularities by "
                             "task.placement.min_singular_value");
  }
  limits_section().read(r, path.limits);
  if (path.kind == PathKind::waypoints && path.waypoints.profile == WaypointsProfile::spline &&
      path.waypoints.points.size() > WaypointsPath::kMaxSplinePoints) {  // blamed on the points, not on their times
    r.fail("points", fmt::format("expected at most {} points for the spline profile (its solve is dense), got {}; use "
                                 "`profile: stop` for more", WaypointsPath::kMaxSplinePoints, path.waypoints.points.size()));
  }
  try {
    if (!arm.described) {
      make_path(path, SquareTaskParams{}, arm.two_link);
    } else if (path.kind == PathKind::joint_sinusoids) {
      check_joint_sinusoids(path.joint_sinusoids);
    } else {
      make_trajectory(path);
    }
  } catch (const std::invalid_argument& e) {
    r.fail(blamed_key(path.kind), e.what());
  } catch (const std::domain_error& e) {
    r.fail("path", fmt::format("the {} path is not trackable {}", name, e.what()));
  }
}

}  // namespace

// side = 2·accel·T² (accelerate T, cruise T, decelerate T): any one follows from the others.
const ConfigSection<SquareTaskParams>& task_section() {
  using P = SquareTaskParams;
  static const ConfigSection<P> section([](ConfigSection<P>& s) {
    s.point("center", &P::center, {"centre of the square `[x, y]`", "m"})
        .default_is("`[0, 1.2]` [E11]")
        .range_is("the whole path must be reachable on the branch q1 ∈ [0, π], q2 ∈ [−π, 0], away from the singularity");
    s.number("side", &P::side, kPositive, {"side length", "m"});
    s.number("accel", &P::accel, kPositive, {"magnitude of the acceleration and deceleration sections", "m/s²"});
    s.number("section_time", &P::section_time, kPositive,
             {"duration of each of the three sections of a side (accelerate, cruise, decelerate)", "s"})
        .then([](MapReader& r, P& task) {
          const bool has_side = r.has("side");
          const bool has_accel = r.has("accel");
          const double T2 = task.section_time * task.section_time;
          if (has_side && !has_accel) task.accel = task.side / (2.0 * T2);
          if (!has_side) task.side = 2.0 * task.accel * T2;
          if (std::abs(task.side - 2.0 * task.accel * T2) > 1e-9 * task.side) {
            r.fail("side", fmt::format("a side of {} m does not match accel = {} m/s² and section_time = {} s, which cover "
                                       "2·accel·section_time² = {} m; give two of the three", task.side, task.accel,
                                       task.section_time, 2.0 * task.accel * T2));
          }
        });
    s.choice("direction", &P::counter_clockwise, kDirections,
             {"`ccw` (first side +x) or `cw` (first side +y), from the corner centre − (side/2, side/2)"});
  });
  return section;
}

std::string path_kind_name(PathKind kind) {
  for (const auto& n : kind_names()) {
    if (n.second == kind) return n.first;
  }
  return "?";
}

void read_path(MapReader& r, PathConfig& path, SquareTaskParams& square, const PathArm& arm) {
  read_kind(r, path, &square, arm);
}

std::string path_file_copy_name(std::size_t schedule_entry) {
  return fmt::format("path_schedule_{}_samples.csv", schedule_entry);
}

std::string path_schedule_source(std::size_t index) { return fmt::format("task.path_schedule.{}", index); }

std::vector<PathScheduleEntry> read_path_schedule(MapReader& r, const SquareTaskParams& square, double lap_time,
                                                  const PathArm& arm,
                                                  const std::function<std::uint64_t(std::size_t)>& random_seed) {
  std::vector<PathScheduleEntry> schedule;
  long long last = 1;
  std::vector<MapReader> entries = r.maps("path_schedule");
  if (entries.size() > kMaxPathScheduleEntries) {
    r.fail("path_schedule", fmt::format("expected at most {} entries, got {}", kMaxPathScheduleEntries, entries.size()));
  }
  // The entries' path files together within one file's limits, so a schedule's memory has a
  // fixed bound whatever its entries (docs/reliability.md "Limits").
  std::size_t file_bytes = 0, file_rows = 0;
  for (MapReader& e : entries) {
    PathScheduleEntry entry;
    entry.path.random.seed = random_seed(schedule.size());  // unless the entry gives `seed`
    if (!e.has("from_iteration")) e.fail("from_iteration", "expected the first lap of this path (a schedule entry needs it)");
    // Beyond `iterations` an entry never runs (as a shortened run, --set iterations=1, needs).
    entry.from_iteration = e.integer("from_iteration", 1, 2, 100000);
    if (entry.from_iteration <= last) {
      e.fail("from_iteration", fmt::format("expected entries in increasing order of from_iteration, after lap {}: got {} "
                                           "(entries must not overlap or go backwards)", last, entry.from_iteration));
    }
    last = entry.from_iteration;
    if (!e.has("path")) e.fail("path", "expected the path this entry switches to");
    read_kind(e, entry.path, nullptr, arm);
    if (entry.path.kind == PathKind::file) {
      entry.path.file.copy = path_file_copy_name(schedule.size());
      file_bytes += entry.path.file.text.size();
      file_rows += entry.path.file.samples.t.size();
      if (file_bytes > kMaxPathFileBytes || file_rows > kMaxPathFileRows) {
        e.fail("file", fmt::format("expected the path files of task.path_schedule to hold at most {} bytes and {} rows in all "
                                   "(one file's limits), got {} bytes and {} rows up to this entry",
                                   kMaxPathFileBytes, kMaxPathFileRows, file_bytes, file_rows));
      }
    }
    const double entry_lap = path_lap_time(entry.path, square);
    if (std::abs(entry_lap - lap_time) > 1e-12 * lap_time) {
      e.fail("path", fmt::format("expected a lap of {} s like the first path (a lap is the unit of every per-lap column), "
                                 "got {} s", lap_time, entry_lap));
    }
    e.finish();
    schedule.push_back(std::move(entry));
  }
  return schedule;
}

namespace {
void write_kind(const PathConfig& path, bool described, const std::string& indent, std::string& out) {
  out += fmt::format("{}path: {}\n", indent, path_kind_name(path.kind));
  if (path.kind == PathKind::square) return;
  with_kind(path, [&](const auto& section, const auto& params) { section.write(params, indent, out); });
  limits_section().write(path.limits, indent, out, [described](const std::string& key) { return !described || key != "min_abs_sin_q2"; });
}
}  // namespace

std::string path_yaml(const PathConfig& path, const SquareTaskParams& square, const std::vector<PathScheduleEntry>& schedule,
                      bool described, const std::string& indent) {
  std::string out;
  if (path.kind == PathKind::square) {
    task_section().write(square, indent, out);  // as before paths existed: no `path` line
  } else {
    write_kind(path, described, indent, out);
  }
  if (!schedule.empty()) {
    out += indent + "path_schedule:\n";
    for (const PathScheduleEntry& e : schedule) {
      out += fmt::format("{}  - from_iteration: {}\n", indent, e.from_iteration);
      write_kind(e.path, described, indent + "    ", out);
    }
  }
  return out;
}

std::vector<KeyDoc> path_docs(PathKind kind, const std::string& prefix) {
  PathConfig defaults;
  defaults.kind = kind;
  std::vector<KeyDoc> rows;
  with_kind(defaults, [&](const auto& section, const auto& params) { rows = section.docs(prefix, params); });
  for (auto& row : limits_section().docs(prefix, PathLimits{})) rows.push_back(std::move(row));
  return rows;
}

std::vector<KeyDoc> path_schedule_docs(const std::string& prefix) {
  std::vector<std::string> names;
  for (const auto& n : kind_names()) names.push_back("`" + n.first + "`");
  return {{prefix + "path", "the reference path: the keys of the chosen kind sit beside it (sections below)", "—", "`square`",
           fmt::format("{}", fmt::join(names, ", "))},
          {prefix + "path_schedule", "switch the path at given laps without resetting anything: a list of "
                                     "`{from_iteration, path, <that path's keys>}`; a `square` entry returns to the square of `task:`; "
                                     "on an arm from a description (with `task.path`) each entry is placed by `task.placement` and "
                                     "checked on the arm at load, as `task.path`",
           "—", "none", "from_iteration increasing, in 2 … 100000 (beyond `iterations`: never reached); every path with the "
           "same lap time"}};
}

double path_lap_time(const PathConfig& path, const SquareTaskParams& square) {
  switch (path.kind) {
    case PathKind::square: return 12.0 * square.section_time;  // 4 sides × 3 sections
    case PathKind::circle: return path.circle.period;
    case PathKind::figure_eight: return path.figure_eight.period;
    case PathKind::polygon: return 3.0 * path.polygon.section_time * static_cast<double>(path.polygon.corners.size());
    case PathKind::waypoints: return path.waypoints.period;
    case PathKind::file: return path.file.period;
    case PathKind::joint_sinusoids: return path.joint_sinusoids.period;
    case PathKind::random: return path.random.period;
  }
  return 0.0;
}

std::unique_ptr<PlaneTrajectory> make_trajectory(const PathConfig& path) {
  switch (path.kind) {
    case PathKind::circle: return make_circle_path(path.circle);
    case PathKind::figure_eight: return make_figure_eight_path(path.figure_eight);
    case PathKind::polygon: return make_polygon_path(path.polygon);
    case PathKind::waypoints: return std::make_unique<WaypointsPath>(path.waypoints);
    case PathKind::file: return std::make_unique<FilePath>(path.file);
    case PathKind::random: return std::make_unique<WaypointsPath>(random_waypoints(path.random));
    case PathKind::joint_sinusoids: throw std::invalid_argument("make_trajectory: joint_sinusoids is a joint-space path");
    case PathKind::square: break;
  }
  throw std::invalid_argument("make_trajectory: the square checks itself (SquareTask)");
}

std::unique_ptr<Path> make_path(const PathConfig& path, const SquareTaskParams& square, const ArmParams& arm) {
  if (path.kind == PathKind::square) return std::make_unique<SquareTask>(square, arm);  // checks itself
  std::unique_ptr<Path> out;
  if (path.kind == PathKind::joint_sinusoids) {
    out = make_joint_sinusoids_path(path.joint_sinusoids, arm);
  } else {
    out = std::make_unique<TwoLinkIkPath>(make_trajectory(path), arm);
  }
  check_path(*out, path.limits);
  return out;
}

}  // namespace fdcmac
