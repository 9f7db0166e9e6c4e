// Fixed-size Eigen types used throughout fdcmac. SI units, radians.
#pragma once

#include <Eigen/Core>

namespace fdcmac {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;
using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace fdcmac
