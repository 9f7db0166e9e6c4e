// PeriodicSpline: a C² periodic interpolant of samples (t_i, y_i), i = 0 … n−1, with
// 0 ≤ t_0 < … < t_{n−1} < t_0 + T, of period T (the closing interval runs from t_{n−1} to
// t_0 + T, back to y_0).
//  - Values only: the periodic cubic spline. Its second derivatives M_i solve the cyclic
//    tridiagonal system h_{i−1} M_{i−1} + 2(h_{i−1} + h_i) M_i + h_i M_{i+1}
//    = 6[(y_{i+1} − y_i)/h_i − (y_i − y_{i−1})/h_{i−1}] (indices mod n; Sherman–Morrison on
//    the Thomas algorithm, O(n)); on [t_i, t_{i+1}], A = (t_{i+1} − t)/h, B = 1 − A:
//      y = A y_i + B y_{i+1} + ((A³ − A) M_i + (B³ − B) M_{i+1}) h²/6,  ẏ, ÿ its derivatives
//    (ÿ is piecewise linear: the derivatives are the spline's, not the sampled curve's).
//  - Values, first and second derivatives: the quintic Hermite interpolant on each interval,
//    which matches all three at both ends (C², exact at the samples).
#pragma once

#include <vector>

#include "fdcmac/task/scalar_reference.hpp"

namespace fdcmac {

class PeriodicSpline {
 public:
  // Throws std::invalid_argument for n < 3, times not strictly increasing within one period,
  // or derivative vectors given that are not of length n (both or neither).
  PeriodicSpline(std::vector<double> t, std::vector<double> y, double period, std::vector<double> dy = {},
                 std::vector<double> ddy = {});

  // Value and derivatives at t (any finite t: reduced modulo the period).
  ScalarReference at(double t) const;

 private:
  std::vector<double> t_, y_, dy_, ddy_;
  std::vector<double> m_;  // cubic: second derivatives at the knots
  double period_;
  bool hermite_;
};

}  // namespace fdcmac
