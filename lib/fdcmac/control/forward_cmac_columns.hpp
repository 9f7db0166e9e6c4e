// The diagnostic columns of a forward CMAC controller, for any joint count (ForwardCmacT<ArmDynamics>; the
// two-link ForwardCmac writes the same names): the trace's Fig 5.3 norms and the lap's
// projection and addressing counts, then each network's robust-option columns.
#pragma once

#include <cmath>
#include <cstdint>

#include "fdcmac/control/cmac_network.hpp"
#include "fdcmac/io/column_sink.hpp"

namespace fdcmac {

// One control step's terms, per column: C_M's `cm_columns` first, then C_F's, `columns` in all.
struct ForwardCmacTraceTerms {
  const double* epsilon;  // ε
  const double* g;        // model estimate
  const double* y;        // outputs before the update
  const double* gamma;    // γ
  int cm_columns, columns;
  double phi_m_sq, phi_f_sq;  // Σφ² of each network
  bool rejected;              // the projection rejected C_M's step
};

// Fig 5.3: ‖η‖ = ‖φ‖·‖ε‖ (state-error term) and ‖γφ(g − φᵀŵ)‖ (learning term) of each
// network's step, as ŵ̇/β (the output's unit per second).
struct ForwardCmacTermNorms {
  double eta_m, learning_m, eta_f, learning_f;
};
ForwardCmacTermNorms forward_cmac_term_norms(const ForwardCmacTraceTerms& t);
// The two halves of one network's norms, over columns first … last − 1 (sums in column order),
// inline so the controller's per-step lap sums take only what they use:
//   ‖φ‖·‖ε‖ = √(Σφ²)·√(Σ ε_i²)   and   ‖φ‖·‖γ(g − y)‖ = √(Σφ²)·√(Σ (γ_i(g_i − y_i))²).
inline double eta_term_norm(double phi_sq, const double* epsilon, int first, int last) {
  double sum = 0.0;
  for (int i = first; i < last; ++i) sum += epsilon[i] * epsilon[i];
  return std::sqrt(phi_sq) * std::sqrt(sum);
}
inline double learning_term_norm(double phi_sq, const double* gamma, const double* g, const double* y, int first, int last) {
  double sum = 0.0;
  for (int i = first; i < last; ++i) sum += std::pow(gamma[i] * (g[i] - y[i]), 2);
  return std::sqrt(phi_sq) * std::sqrt(sum);
}

// The four norms and the projection flag.
void forward_cmac_trace_columns(ColumnSink& out, const ForwardCmacTraceTerms& t);

// A forward CMAC controller's step and projection counts, per lap and in all.
struct ForwardCmacCounts {
  std::uint64_t rejections_total = 0, rejections_lap = 0;
  std::uint64_t clamped_lap_start = 0;  // both networks' clamped inputs when the lap started
  std::uint64_t control_steps_lap = 0;
  void count_step(bool rejected) {
    ++control_steps_lap;
    rejections_lap += rejected ? 1 : 0;
    rejections_total += rejected ? 1 : 0;
  }
  // Zeroes the lap's counts and starts both networks' laps.
  void start_lap(CmacNetwork& cm, CmacNetwork& cf);
};

void forward_cmac_lap_columns(ColumnSink& out, const CmacNetwork& cm, const CmacNetwork& cf, const ForwardCmacCounts& counts);

class TrainedCells;
// The columns that follow forward_cmac_lap_columns in both controllers: the lap means of
// Fig 5.3's C_M terms (from their sums over the lap's control steps) and, with
// `trained_fraction` (`trained_m` not null), C_M's trained fraction.
void forward_cmac_term_mean_columns(ColumnSink& out, const ForwardCmacCounts& counts, double eta_norm_cm_sum,
                                    double learning_norm_cm_sum, const TrainedCells* trained_m);

}  // namespace fdcmac
