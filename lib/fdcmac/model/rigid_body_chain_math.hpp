// The 3-vectors and 3×3 matrices of the chain recursions (model/rigid_body_chain.cpp,
// model/urdf_arm_regressor.cpp): plain doubles, which GCC keeps in registers as scalars, where
// Eigen's fixed-size 3-vectors were packed and unpacked into SSE2 pairs. Private to the model
// folder.
#pragma once

#include <Eigen/Core>

namespace fdcmac {
namespace chain3 {

struct V3 {
  double x, y, z;
};
inline V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(double s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline V3& operator+=(V3& a, const V3& b) { return a = a + b; }
inline double dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(const V3& a, const V3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

// Row-major: m[3 r + c].
struct M3 {
  double m[9];
};
inline V3 operator*(const M3& r, const V3& a) {
  return {r.m[0] * a.x + r.m[1] * a.y + r.m[2] * a.z, r.m[3] * a.x + r.m[4] * a.y + r.m[5] * a.z,
          r.m[6] * a.x + r.m[7] * a.y + r.m[8] * a.z};
}
inline M3 operator*(const M3& a, const M3& b) {
  M3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.m[3 * i + j] = a.m[3 * i] * b.m[j] + a.m[3 * i + 1] * b.m[3 + j] + a.m[3 * i + 2] * b.m[6 + j];
  }
  return r;
}
// Rᵀ a.
inline V3 transpose_times(const M3& r, const V3& a) {
  return {r.m[0] * a.x + r.m[3] * a.y + r.m[6] * a.z, r.m[1] * a.x + r.m[4] * a.y + r.m[7] * a.z,
          r.m[2] * a.x + r.m[5] * a.y + r.m[8] * a.z};
}

inline V3 v3(const Eigen::Vector3d& a) { return {a(0), a(1), a(2)}; }
inline M3 m3(const Eigen::Matrix3d& a) {
  M3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.m[3 * i + j] = a(i, j);
  }
  return r;
}

}  // namespace chain3

}  // namespace fdcmac
