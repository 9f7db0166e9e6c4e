// ForwardModelScoreT on the two-link arm: scored every control step of a forward CMAC run, so
// this unit compiles alone (lib/CMakeLists.txt), outside the unity batches.
#include "fdcmac/sim/forward_model_score_impl.hpp"

namespace fdcmac {
template class ForwardModelScoreT<Arm>;
}  // namespace fdcmac
