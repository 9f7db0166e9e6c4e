// PlantT<Arm>: the two-link plant's one instantiation (model/plant_impl.hpp). Compiled alone,
// outside unity batches (lib/CMakeLists.txt): the RK4 step inlines Arm::state_derivative.
#include "fdcmac/model/plant_impl.hpp"

namespace fdcmac {

Vec4 PlantModel<Arm>::autonomous_step(const Arm& a, const Vec4& x, double dt, const Vec2& tau) {
  const double p1 = a.p1(), p2 = a.p2(), p3 = a.p3();
  const bool gravity = a.has_gravity();
  const SinCos t0 = sincos_memo(x(1));
  // ẋ at the stage state s: [q̇; M⁻¹(τ − V − G)] as Arm::state_derivative computes it.
  const auto derivative = [&](const double* s, double* k) {
    const SinCos t2 = sincos_near(s[1], x(1), t0);
    const double dq0 = s[2], dq1 = s[3];
    const double h = -p3 * t2.sin;
    double b0 = h * dq1 * (2.0 * dq0 + dq1);
    double b1 = -h * dq0 * dq0;
    if (gravity) {
      const Vec2 g = a.gravity_vector(Vec2(s[0], s[1]));
      b0 += g(0);
      b1 += g(1);
    }
    const double r0 = tau(0) - b0, r1 = tau(1) - b1;
    const double m11 = p1 + p2 + 2.0 * p3 * t2.cos;
    const double m12 = p2 + p3 * t2.cos;
    const double inv_det = 1.0 / (p1 * p2 - p3 * p3 * t2.cos * t2.cos);
    const double i00 = p2 * inv_det, i01 = -m12 * inv_det, i11 = m11 * inv_det;
    k[0] = dq0;
    k[1] = dq1;
    k[2] = i00 * r0 + i01 * r1;
    k[3] = i01 * r0 + i11 * r1;
  };
  const double half = 0.5 * dt;
  const double x0[4] = {x(0), x(1), x(2), x(3)};
  double k1[4], k2[4], k3[4], k4[4], s[4];
  derivative(x0, k1);
  for (int i = 0; i < 4; ++i) s[i] = x0[i] + half * k1[i];
  derivative(s, k2);
  for (int i = 0; i < 4; ++i) s[i] = x0[i] + half * k2[i];
  derivative(s, k3);
  for (int i = 0; i < 4; ++i) s[i] = x0[i] + dt * k3[i];
  derivative(s, k4);
  const double sixth = dt / 6.0;
  Vec4 next;
  for (int i = 0; i < 4; ++i) next(i) = x0[i] + sixth * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  return next;
}

template class PlantT<Arm>;

}  // namespace fdcmac
