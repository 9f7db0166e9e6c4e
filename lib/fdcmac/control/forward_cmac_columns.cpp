#include "fdcmac/control/forward_cmac_columns.hpp"

#include <cmath>

#include "fdcmac/control/trained_cells.hpp"

namespace fdcmac {

namespace {

// The terms in ŵ̇ = β(η − νŵ + γφ(g − φᵀŵ)) (SPEC §6), as ŵ̇/β with β a pure number: φ is a pure
// number, so a weight has its network output's unit and the terms that unit per second
// (C_M: M⁻¹'s entries, 1/(kg·m²) between revolute joints; C_F: joint accelerations, rad/s²).
constexpr const char* kCmTermUnit = "1/(kg·m²·s), as ŵ̇/β";
constexpr const char* kCfTermUnit = "rad/s³, as ŵ̇/β";

}  // namespace

ForwardCmacTermNorms forward_cmac_term_norms(const ForwardCmacTraceTerms& t) {
  const int m = t.cm_columns, n = t.columns;
  return {eta_term_norm(t.phi_m_sq, t.epsilon, 0, m), learning_term_norm(t.phi_m_sq, t.gamma, t.g, t.y, 0, m),
          eta_term_norm(t.phi_f_sq, t.epsilon, m, n), learning_term_norm(t.phi_f_sq, t.gamma, t.g, t.y, m, n)};
}

void forward_cmac_trace_columns(ColumnSink& out, const ForwardCmacTraceTerms& t) {
  const ForwardCmacTermNorms n = forward_cmac_term_norms(t);
  out.put("eta_norm_cm", kCmTermUnit, "‖η‖ = ‖φ‖·‖ε‖ of C_M's state-error term (its columns: M⁻¹'s upper triangle)", n.eta_m);
  out.put("learning_norm_cm", kCmTermUnit, "‖γφ(g − φᵀŵ)‖ of C_M's learning term", n.learning_m);
  out.put("eta_norm_cf", kCfTermUnit, "‖η‖ of C_F's state-error term (its columns: −M⁻¹(V + G))", n.eta_f);
  out.put("learning_norm_cf", kCfTermUnit, "‖γφ(g − φᵀŵ)‖ of C_F's learning term (g: its supervision target)", n.learning_f);
  out.put("projection_rejected", "—", "1 if this step's C_M update was rejected", t.rejected ? 1.0 : 0.0);
}

namespace {

// Input components both networks clamped so far.
std::uint64_t clamped_inputs(const CmacNetwork& cm, const CmacNetwork& cf) {
  return cm.cmac().statistics().clamped_inputs + cf.cmac().statistics().clamped_inputs;
}

}  // namespace

void ForwardCmacCounts::start_lap(CmacNetwork& cm, CmacNetwork& cf) {
  rejections_lap = 0;
  clamped_lap_start = clamped_inputs(cm, cf);
  control_steps_lap = 0;
  cm.start_lap();
  cf.start_lap();
}

void forward_cmac_lap_columns(ColumnSink& out, const CmacNetwork& cm, const CmacNetwork& cf, const ForwardCmacCounts& counts) {
  const CmacStatistics sm = cm.cmac().statistics(), sf = cf.cmac().statistics();
  out.put("projection_rejections", "count", "C_M updates rejected by the projection in this lap",
          static_cast<double>(counts.rejections_lap));
  out.put("clamped_inputs", "count", "network input components clamped to their domain in this lap (both networks)",
          static_cast<double>(clamped_inputs(cm, cf) - counts.clamped_lap_start));
  out.put("cells_touched", "count", "distinct table rows addressed so far (both networks, cumulative)",
          static_cast<double>(sm.touched_rows + sf.touched_rows));
  out.put("collisions", "count", "distinct lattice cells that hashed onto a row owned by another cell, so far (both networks)",
          static_cast<double>(sm.collisions + sf.collisions));
  const double steps = static_cast<double>(counts.control_steps_lap);
  cm.lap_columns(out, steps);
  cf.lap_columns(out, steps);
}

void forward_cmac_term_mean_columns(ColumnSink& out, const ForwardCmacCounts& counts, double eta_norm_cm_sum,
                                    double learning_norm_cm_sum, const TrainedCells* trained_m) {
  const double steps = static_cast<double>(counts.control_steps_lap);
  out.put("mean_eta_norm_cm", kCmTermUnit, "mean over the lap's control steps of trace.csv's eta_norm_cm (Fig 5.3)",
          steps > 0.0 ? eta_norm_cm_sum / steps : 0.0);
  out.put("mean_learning_norm_cm", kCmTermUnit, "mean over the lap's control steps of trace.csv's learning_norm_cm (Fig 5.3)",
          steps > 0.0 ? learning_norm_cm_sum / steps : 0.0);
  if (trained_m != nullptr) {
    out.put("cmac_m_trained_fraction", "—",
            "of this lap's active C_M rows (over control steps and layers), the fraction updated in an earlier lap "
            "(with `trained_fraction`)",
            trained_m->fraction());
  }
}

}  // namespace fdcmac
