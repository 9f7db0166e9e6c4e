// SinusoidSum: a sum of sinusoids with exact derivatives, the classic persistently exciting
// reference of adaptive control (Slotine & Li, ch. 8):
//   s(t)  = offset + Σ_k A_k sin(ω_k t + φ_k),            ω_k = 2π f_k
//   ṡ(t)  =          Σ_k A_k ω_k cos(ω_k t + φ_k)
//   s̈(t)  =        − Σ_k A_k ω_k² sin(ω_k t + φ_k)
#pragma once

#include <vector>

#include "fdcmac/task/scalar_reference.hpp"

namespace fdcmac {

struct SinusoidTerm {
  double amplitude = 0;  // same unit as the signal
  double frequency = 0;  // Hz
  double phase = 0;      // rad
};

struct SinusoidSum {
  double offset = 0;
  std::vector<SinusoidTerm> terms;

  // Value and exact first and second time derivatives at time t (s). Any finite t is valid.
  ScalarReference at(double t) const;
};

}  // namespace fdcmac
