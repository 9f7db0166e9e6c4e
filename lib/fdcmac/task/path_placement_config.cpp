// `task.placement:` and the reference of a configured path on an arm from a description
// (path_placement_config.hpp).
#include "fdcmac/task/path_placement_config.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/task/cartesian_joint_reference.hpp"
#include "fdcmac/task/joint_sinusoids_path.hpp"
#include "fdcmac/task/polygon_path.hpp"

namespace fdcmac {
namespace {

using C = CartesianTaskConfig;

std::string vector_text(const double* v, std::size_t n) {
  std::vector<std::string> items;
  for (std::size_t i = 0; i < n; ++i) items.push_back(number_text(v[i]));
  return fmt::format("[{}]", fmt::join(items, ", "));
}

// A 3-vector key of the placement: a position (any) or roll, pitch, yaw (NumberRange::angle()).
template <class F>
auto triple_reader(const char* key, F member, const NumberRange& range = NumberRange::any()) {
  return [key, member, range](MapReader& r, C& c) {
    Eigen::Vector3d& v = member(c.placement);
    const std::vector<double> read = r.numbers(key, {v(0), v(1), v(2)}, 3, range);
    v = Eigen::Vector3d(read[0], read[1], read[2]);
  };
}

bool planar_count(const C& c) { return c.joints == 2 || c.joints == 3; }

// What the IKs take, for the messages of keys given on an arm that has no use for them.
constexpr const char* kSupported = "the analytic IK of planar arms of 2 or 3 joints takes `elbow`, the numerical IK of arms of "
                                   "6 joints or more takes `start`, and beyond 6 joints `posture`";

}  // namespace

const ConfigSection<CartesianTaskConfig>& placement_section() {
  static const ConfigSection<C> section([](ConfigSection<C>& s) {
    s.custom("origin", {"where the path's plane origin (its point [0, 0]) lies in the arm's base frame `[x, y, z]`", "m"}, "any",
             triple_reader("origin", [](PathPlacement& p) -> Eigen::Vector3d& { return p.origin; }),
             [](const C& c) { return vector_text(c.placement.origin.data(), 3); });
    s.custom("rotation", {"orientation of the path's plane in the base frame `[roll, pitch, yaw]`, R = Rz(yaw) Ry(pitch) "
                          "Rx(roll): a path point [x, y] is at origin + R [x, y, 0]", "rad"}, range_text(NumberRange::angle()),
             triple_reader("rotation", [](PathPlacement& p) -> Eigen::Vector3d& { return p.rotation; }, NumberRange::angle()),
             [](const C& c) { return vector_text(c.placement.rotation.data(), 3); });
    s.custom("tool_orientation", {"the fixed orientation of the tool frame in the base frame along the whole path "
                                  "`[roll, pitch, yaw]` (as `rotation`); a planar three-joint arm holds `[0, 0, yaw]` only", "rad"},
             fmt::format("{}; 3 or 6 joints (a two-joint arm cannot hold one)", range_text(NumberRange::angle())),
             [](MapReader& r, C& c) {
               if (c.joints == 2 && r.has("tool_orientation")) {
                 r.fail("tool_orientation", "expected no tool_orientation on a two-joint arm: the point alone fixes its pose");
               }
               triple_reader("tool_orientation", [](PathPlacement& p) -> Eigen::Vector3d& { return p.tool_orientation; },
                             NumberRange::angle())(r, c);
             },
             [](const C& c) { return vector_text(c.placement.tool_orientation.data(), 3); })
        .when([](const C& c) { return c.joints != 2; });
    s.custom("elbow", {"planar arms (analytic IK): the sign of the elbow angle between links 1 and 2 (q2 on an arm "
                       "without offsets); `negative` is the thesis's branch q2 ∈ [−π, 0]"},
             "`negative`, `positive`; 2 or 3 joints",
             [](MapReader& r, C& c) {
               if (!planar_count(c) && r.has("elbow")) {
                 r.fail("elbow", fmt::format("expected no elbow on a {}-joint arm: {}", c.joints, kSupported));
               }
               c.placement.elbow_positive = r.choice("elbow", c.placement.elbow_positive ? "positive" : "negative",
                                                     {"negative", "positive"}) == "positive";
             },
             [](const C& c) { return std::string(c.placement.elbow_positive ? "positive" : "negative"); })
        .when(planar_count);
    s.custom("start", {"arms of 6 joints or more (numerical IK): the joint angles the damped-least-squares IK starts from at "
                       "the first point; the lap is solved from there along the path, so this picks the branch (the lap's "
                       "first sample must lie within π/4 of it per joint)", "rad"},
             fmt::format("one number per joint, each in {}; 6 joints or more", range_text(NumberRange::angle())),
             [](MapReader& r, C& c) {
               if (c.joints < 6) {
                 if (r.has("start")) r.fail("start", fmt::format("expected no start on a {}-joint arm: {}", c.joints, kSupported));
                 return;
               }
               if (!r.has("start")) {
                 r.fail("start", fmt::format("expected the IK's start guess: {} joint angles (it picks the branch)", c.joints));
               }
               c.placement.start = r.numbers("start", {}, static_cast<std::size_t>(c.joints), NumberRange::angle());
             },
             [](const C& c) { return vector_text(c.placement.start.data(), c.placement.start.size()); })
        .when([](const C& c) { return c.joints >= 6; })
        .default_is("required with 6 joints or more");
    s.custom("posture", {"arms of 7 joints or more: the joint angles the self-motion is pulled toward (the null-space term of "
                         "the redundant IK, task/cartesian_joint_reference.hpp); a lap that repeats is found from `start`", "rad"},
             fmt::format("one number per joint, each in {}; 7 joints or more", range_text(NumberRange::angle())),
             [](MapReader& r, C& c) {
               if (c.joints < 7) {
                 if (r.has("posture")) {
                   r.fail("posture", fmt::format("expected no posture on a {}-joint arm: it has no self-motion ({})", c.joints, kSupported));
                 }
                 return;
               }
               c.placement.posture = r.numbers("posture", c.placement.start, static_cast<std::size_t>(c.joints), NumberRange::angle());
             },
             [](const C& c) { return vector_text(c.placement.posture.data(), c.placement.posture.size()); })
        .when([](const C& c) { return c.joints >= 7; })
        .default_is("`start`");
    s.custom("ik_tolerance", {"every sample's tool pose error after the IK: position (m) and orientation (rad) each at most this"},
             "(0, 1e-3]",
             [](MapReader& r, C& c) {
               c.placement.ik_tolerance = r.number("ik_tolerance", c.placement.ik_tolerance, NumberRange::closed(0.0, 1e-3));
               if (!(c.placement.ik_tolerance > 0.0)) r.fail("ik_tolerance", "expected a tolerance > 0");
             },
             [](const C& c) { return number_text(c.placement.ik_tolerance); });
    s.custom("min_singular_value", {"singularity margin: the smallest singular value of the task Jacobian (rows vx vy; vx vy ωz; "
                                    "all six) allowed anywhere on the path (m/rad, or 1 for the ω rows)"},
             "≥ 0",
             [](MapReader& r, C& c) {
               c.placement.min_singular_value =
                   r.number("min_singular_value", c.placement.min_singular_value, NumberRange::non_negative());
             },
             [](const C& c) { return number_text(c.placement.min_singular_value); });
  });
  return section;
}

std::unique_ptr<PlaneTrajectory> make_plane_path(const PathConfig& path, const SquareTaskParams& square) {
  if (path.kind == PathKind::joint_sinusoids) {
    throw std::invalid_argument("make_plane_path: joint_sinusoids is a joint-space path (joint_sinusoids_task)");
  }
  if (path.kind != PathKind::square) return make_trajectory(path);
  // The square (square_task.cpp): from centre − (side/2, side/2), sides +x +y −x −y (ccw) or
  // +y +x −y −x (cw); as a polygon, each side has a = side / (2T²) = accel.
  const double h = 0.5 * square.side;
  const Vec2 c = square.center;
  PolygonParams polygon;
  polygon.section_time = square.section_time;
  polygon.corners = square.counter_clockwise
                        ? std::vector<Vec2>{c + Vec2(-h, -h), c + Vec2(h, -h), c + Vec2(h, h), c + Vec2(-h, h)}
                        : std::vector<Vec2>{c + Vec2(-h, -h), c + Vec2(-h, h), c + Vec2(h, h), c + Vec2(h, -h)};
  return make_polygon_path(polygon);
}

std::unique_ptr<JointReferenceSource> make_joint_reference(const ArmDynamics& arm, const PathConfig& path,
                                                           const SquareTaskParams& square, const PathPlacement& placement,
                                                           double sample_period) {
  if (path.kind == PathKind::joint_sinusoids) {
    if (path.joint_sinusoids.joints.size() != static_cast<std::size_t>(arm.joints())) {
      throw std::invalid_argument(fmt::format("joint_sinusoids: {} joints' sinusoids for the {}-joint arm {}",
                                              path.joint_sinusoids.joints.size(), arm.joints(), arm.source()));
    }
    return std::make_unique<JointTask>(joint_sinusoids_task(path.joint_sinusoids));
  }
  return std::make_unique<CartesianJointReference>(arm, make_plane_path(path, square), placement, path.limits, sample_period);
}

bool needs_placement(PathKind kind) { return kind != PathKind::joint_sinusoids; }

}  // namespace fdcmac
