#include "referencing.hpp"

#include <algorithm>
#include <cmath>

namespace cellmap::eval {

TransformError transform_error(const Eigen::Isometry3d& est, const Eigen::Isometry3d& truth) {
  TransformError e;
  e.translation_xyz_mm = (est.translation() - truth.translation()) * 1000.0;
  e.translation_mm = e.translation_xyz_mm.norm();
  const Eigen::Matrix3d d = truth.linear().transpose() * est.linear();
  e.rotation_deg = std::acos(std::clamp((d.trace() - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / M_PI;
  return e;
}

}  // namespace cellmap::eval
