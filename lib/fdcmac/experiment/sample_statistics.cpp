#include "fdcmac/experiment/sample_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/math/distributions/students_t.hpp>

namespace fdcmac {

double student_t_975(std::size_t dof) {
  const boost::math::students_t t(static_cast<double>(dof));
  return boost::math::quantile(t, 0.975);
}

SampleStats sample_stats(const std::vector<double>& values) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SampleStats s{values.size(), nan, nan, nan, nan, nan, nan};
  if (values.empty()) return s;
  const double n = static_cast<double>(values.size());
  // Shifted by the first value, x̄ = x₀ + Σ(x − x₀)/n: replicates that are all equal (a source
  // that does not act at this setting) give exactly their value and a std of exactly 0.
  double shifted = 0.0;
  for (double v : values) shifted += v - values.front();
  s.mean = values.front() + shifted / n;
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  if (values.size() < 2) return s;
  double squares = 0.0;  // two-pass: Σ(x − x̄)², no cancellation
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.std_dev = std::sqrt(squares / (n - 1.0));
  const double half = student_t_975(values.size() - 1) * s.std_dev / std::sqrt(n);
  s.ci95_lo = s.mean - half;
  s.ci95_hi = s.mean + half;
  return s;
}

}  // namespace fdcmac
