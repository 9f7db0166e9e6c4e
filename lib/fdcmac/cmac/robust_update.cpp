#include "fdcmac/cmac/robust_update.hpp"

#include <cstddef>

namespace fdcmac {

void smoothing_increments(const Cmac& net, const CmacActivation& a, int j, double s, double* inc,
                          double* dev) {
  double w[kCmacMaxLayers];
  net.active_weights(a, j, w);  // every target from the weights before this step
  const int Q = a.count;
  for (int l = 0; l < Q; ++l) {
    const double prev = w[l == 0 ? Q - 1 : l - 1];
    const double next = w[l == Q - 1 ? 0 : l + 1];
    dev[l] = w[l] - 0.5 * (prev + next);  // ŵ_l − w̄_l
    inc[l] = -s * dev[l];
  }
}

double per_layer_output_change(const CmacActivation& a, const double* inc) {
  double change = 0.0;
  if (!a.shared_rows) {
    for (int l = 0; l < a.count; ++l) change += a.phi[static_cast<std::size_t>(l)] * inc[l];
    return change;
  }
  for (int l = 0; l < a.count; ++l) {
    double on_row = 0.0;  // what row_l receives in total
    for (int e = 0; e < a.count; ++e)
      if (a.row[static_cast<std::size_t>(e)] == a.row[static_cast<std::size_t>(l)]) on_row += inc[e];
    change += a.phi[static_cast<std::size_t>(l)] * on_row;
  }
  return change;
}

}  // namespace fdcmac
