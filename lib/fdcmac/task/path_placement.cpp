// PathPlacement (lib/fdcmac/task/path_placement.hpp).
#include "fdcmac/task/path_placement.hpp"

#include "fdcmac/task/arm_ik.hpp"

namespace fdcmac {

PlacedPoint place(const PathPlacement& placement, const CartesianReference& c) {
  const Eigen::Matrix3d R = rpy_rotation(placement.rotation);
  // Only the first two columns of R_plane act: the path has no z.
  const Eigen::Matrix<double, 3, 2> E = R.leftCols<2>();
  return PlacedPoint{placement.origin + E * c.p, E * c.dp, E * c.ddp};
}

}  // namespace fdcmac
