// JointColumnNames (lib/fdcmac/sim/joint_metrics.hpp).
#include "fdcmac/sim/joint_metrics.hpp"

namespace fdcmac {

JointColumnNames::JointColumnNames(int n) : joints(n) {
  for (int i = 1; i <= n; ++i) {
    q.push_back(fmt::format("q_{}_rad", i));
    dq.push_back(fmt::format("dq_{}_rad_s", i));
    q_des.push_back(fmt::format("q_des_{}_rad", i));
    dq_des.push_back(fmt::format("dq_des_{}_rad_s", i));
    ddq_des.push_back(fmt::format("ddq_des_{}_rad_s2", i));
    tau.push_back(fmt::format("tau_{}_Nm", i));
    rms_q_err.push_back(fmt::format("rms_q_err_{}_rad", i));
    rms_dq_err.push_back(fmt::format("rms_dq_err_{}_rad_s", i));
    rms_tau.push_back(fmt::format("rms_tau_{}_Nm", i));
    max_tau.push_back(fmt::format("max_tau_{}_Nm", i));
  }
}

}  // namespace fdcmac
