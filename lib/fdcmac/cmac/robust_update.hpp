// Robust modifications of the forward_cmac weight update, per network (issue 7, beyond the
// thesis; docs/cmac.md §8). All off (0) by default, and then the update is the thesis's,
// bit for bit. With z = [e1; e2] and s_i = Tc·β_i, the Euler step of column i becomes
//
//   ŵ_i ← (1 − s_i(ν_i + ν_e‖z‖)) ŵ_i + φ s_i(ε_i + γ_i(g_i − φᵀŵ_i)) − s_i ν_s (ŵ_i − w̄_i)
//
//   e-modification (Narendra & Annaswamy 1987): the extra leakage −ν_e‖z‖ŵ_i, on the same rows
//     as the plain leakage (the whole column, or the active rows with `leakage: active`).
//   deadzone d0: when ‖z‖ < d0 the z-driven terms (φε and the e-modification) are off; the
//     learning term γφ(g − φᵀŵ), the leakage ν and the smoothing, which do not use z, stay on.
//   smoothing ν_s (Macnab): the last term acts on the active rows only, w̄_{i,l} being the mean
//     of the active weights of the adjacent layers l − 1 and l + 1 (cyclic in l).
#pragma once

#include "fdcmac/cmac/cmac.hpp"

namespace fdcmac {

struct RobustUpdateParams {
  double e_modification = 0.0;  // ν_e ≥ 0
  double deadzone = 0.0;        // d0 ≥ 0, in the units of ‖z‖ (rad and rad/s mixed, as z)
  double smoothing = 0.0;       // ν_s ≥ 0; Tc·β·ν_s ≤ ½ for every column of the network
  bool any() const { return e_modification != 0.0 || deadzone != 0.0 || smoothing != 0.0; }
};

// The smoothing increments of column j at activation a, from the network's current (decayed)
// weights w_l of the Q active rows, all computed before any is applied (so layer order cannot
// matter): inc[l] = −s·(w_l − ½(w_{l−1} + w_{l+1})), indices mod Q, s = Tc·β_j·ν_s.
// dev[l] = w_l − ½(w_{l−1} + w_{l+1}) is returned too (diagnostics). Q = 1 gives 0.
void smoothing_increments(const Cmac& net, const CmacActivation& a, int j, double s, double* inc,
                          double* dev);

// The change of the output at a when row_l receives inc[l] for every layer l: Σ_l φ_l·W'[row_l]
// − Σ_l φ_l·W[row_l] = Σ_l φ_l·Σ_{l' on row_l} inc[l'] (a row shared by layers receives the sum
// of their increments, as Cmac::add_per_layer does).
double per_layer_output_change(const CmacActivation& a, const double* inc);

}  // namespace fdcmac
