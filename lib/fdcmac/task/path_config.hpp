// The configured reference path (docs/config.md, `task:`): `task.path` chooses the kind, and the
// keys of that kind sit beside it in `task:` — the square's (SPEC §2) as before, or another
// path's (below) plus the load-time limits (path_check.hpp). Only the chosen kind's keys are
// read (any other is an unknown key) and written, and `path` itself is written only when it is
// not the square, so the resolved config of a square run is what it was before paths existed.
// A path schedule (`task.path_schedule`) switches the path at given laps, like the payload
// schedule: entries {from_iteration, path, <that path's keys>}, in increasing order; a
// `square` entry returns to the square of `task:`.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fdcmac/io/config_schema.hpp"
#include "fdcmac/task/circle_path.hpp"
#include "fdcmac/task/figure_eight_path.hpp"
#include "fdcmac/task/file_path.hpp"
#include "fdcmac/task/joint_sinusoids_path.hpp"
#include "fdcmac/task/path_check.hpp"
#include "fdcmac/task/path_ik.hpp"
#include "fdcmac/task/plane_trajectory.hpp"
#include "fdcmac/task/polygon_path.hpp"
#include "fdcmac/task/random_path.hpp"
#include "fdcmac/task/square_task.hpp"
#include "fdcmac/task/waypoints_path.hpp"

namespace fdcmac {

enum class PathKind { square, circle, figure_eight, polygon, waypoints, file, joint_sinusoids, random };

// One path other than the square: its kind and the parameters of every kind (only the chosen
// kind's are read, written and used).
struct PathConfig {
  PathKind kind = PathKind::square;
  CircleParams circle;
  FigureEightParams figure_eight;
  PolygonParams polygon;
  WaypointsParams waypoints;
  FilePathParams file;
  JointSinusoidsParams joint_sinusoids;
  RandomPathParams random;
  PathLimits limits;
};

// Input bounds (docs/reliability.md "Limits"): validation and memory stay proportional to them.
inline constexpr std::size_t kMaxPathPoints = 10000;          // waypoints or polygon corners
inline constexpr std::size_t kMaxPathScheduleEntries = 1000;  // task.path_schedule entries
// Angles and phases (start_angle, a sinusoid's offset, amplitude and phase) are in
// NumberRange::angle() (kMaxAngleMagnitude, io/yaml_reader.hpp), refused at the key.

// The names of the path files' copies in a run directory: `path_samples.csv` for task.file and
// `path_schedule_K_samples.csv` for entry K of the schedule.
std::string path_file_copy_name(std::size_t schedule_entry);
inline constexpr const char* kPathFileCopy = "path_samples.csv";

struct PathScheduleEntry {
  long long from_iteration = 1;  // first lap (1-based) on this path
  PathConfig path;
};

// The square's keys (task.center, side, accel, section_time, direction).
const ConfigSection<SquareTaskParams>& task_section();

// The name of a kind as in YAML ("figure_eight").
std::string path_kind_name(PathKind kind);

// The arm the paths of `task:` are read for.
struct PathArm {
  ArmParams two_link;      // the two-link arm, which every path is checked on (check_path) unless `described`
  int joints = 2;          // the arm's joint count: joint_sinusoids takes one entry per joint
  bool described = false;  // an arm from a description: only each kind's own checks here (its reference checks
                           // the path on that arm: make_joint_reference, path_placement_config.hpp)
};

// Reads `path` and the chosen kind's keys from the `task:` mapping: the square's into `square`,
// another's into `path` (a file path's CSV is read here, relative to the config file; its errors
// name the file, data row, line and column) and checks that one on `arm` (check_path). The
// caller checks the square and finishes `r`.
void read_path(MapReader& r, PathConfig& path, SquareTaskParams& square, const PathArm& arm);
// Reads `path_schedule`: entries in increasing from_iteration (≥ 2), each path checked on `arm`
// and with the lap time `lap_time` of the first path. A random entry without its own `seed`
// draws with random_seed(K), K its index from 0.
std::vector<PathScheduleEntry> read_path_schedule(MapReader& r, const SquareTaskParams& square, double lap_time,
                                                  const PathArm& arm,
                                                  const std::function<std::uint64_t(std::size_t)>& random_seed);
// The random source name of schedule entry K (io/seed_stream.hpp): "task.path_schedule.K".
std::string path_schedule_source(std::size_t index);
// The YAML lines of `task:` (indent included) for the path, the square and the schedule;
// `described`: of an arm from a description (without the two-link singularity margin).
std::string path_yaml(const PathConfig& path, const SquareTaskParams& square, const std::vector<PathScheduleEntry>& schedule,
                      bool described, const std::string& indent);
// docs/config.md rows: the keys of each kind other than the square, and of a schedule entry.
std::vector<KeyDoc> path_docs(PathKind kind, const std::string& prefix);
std::vector<KeyDoc> path_schedule_docs(const std::string& prefix);

// The lap time of the configured path (the square's 12·section_time).
double path_lap_time(const PathConfig& path, const SquareTaskParams& square);

// Builds the path (a Cartesian kind's trajectory through the two-link IK, TwoLinkIkPath); for a
// kind other than the square also checks it (check_path). Throws std::invalid_argument or
// std::domain_error (the check's message) when it is not trackable.
std::unique_ptr<Path> make_path(const PathConfig& path, const SquareTaskParams& square, const ArmParams& arm);
// The trajectory of a Cartesian kind (not the square, not joint_sinusoids), without an arm; throws
// std::invalid_argument as its make_<kind>_path, or for the square or joint_sinusoids.
std::unique_ptr<PlaneTrajectory> make_trajectory(const PathConfig& path);

}  // namespace fdcmac
