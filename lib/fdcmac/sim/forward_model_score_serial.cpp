// ForwardModelScoreT on a serial chain (ArmDynamics).
#include "fdcmac/sim/forward_model_score_impl.hpp"

namespace fdcmac {
template class ForwardModelScoreT<ArmDynamics>;
}  // namespace fdcmac
