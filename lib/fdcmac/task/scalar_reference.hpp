// ScalarReference: one scalar reference signal at one instant, with its first two time
// derivatives — the building block of joint-space references and path-parameter profiles.
#pragma once

namespace fdcmac {

struct ScalarReference {
  double s = 0;    // value
  double ds = 0;   // first derivative (per unit of the argument)
  double dds = 0;  // second derivative
};

}  // namespace fdcmac
