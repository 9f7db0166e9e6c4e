// Fixed-size Eigen types used throughout fdcmac. SI units, radians.
#pragma once

#include <Eigen/Core>

namespace fdcmac {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;
using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;

}  // namespace fdcmac
