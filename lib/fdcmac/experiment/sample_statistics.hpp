// Statistics of a sample of n values (one metric over the replicates of a sweep point):
//   mean  x̄ = Σx / n
//   std   s = √(Σ(x − x̄)² / (n − 1))            (sample standard deviation, n ≥ 2)
//   95 % confidence interval of the mean: x̄ ± t₀.₉₇₅,ₙ₋₁ · s / √n   (Student t, n ≥ 2)
// where t₀.₉₇₅,ₙ₋₁ is the 0.975 quantile of Student's t with n − 1 degrees of freedom (Boost.Math).
// Undefined values (std and CI for n < 2, everything for n = 0) are NaN.
#pragma once

#include <cstddef>
#include <vector>

namespace fdcmac {

struct SampleStats {
  std::size_t n = 0;
  double mean, std_dev, min, max, ci95_lo, ci95_hi;
};

SampleStats sample_stats(const std::vector<double>& values);

// The 0.975 quantile of Student's t with `dof` ≥ 1 degrees of freedom (t₀.₉₇₅,₁ = 12.706…).
double student_t_975(std::size_t dof);

}  // namespace fdcmac
