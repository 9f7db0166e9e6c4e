// Eigen types used throughout fdcmac: fixed sizes for the two-link arm, dynamic for a chain. SI units, radians.
#pragma once

#include <Eigen/Core>

namespace fdcmac {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;
using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;
// Dynamic sizes, for an arm whose joint count only the instance knows (model/arm_dynamics.hpp).
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace fdcmac
