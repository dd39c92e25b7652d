#pragma once
#include <Eigen/Geometry>
#include <filesystem>

namespace cellmap::eval {

struct TransformError {
  double translation_mm = 0;
  double rotation_deg = 0;
  Eigen::Vector3d translation_xyz_mm = Eigen::Vector3d::Zero();  // estimate - truth, in the target frame
};

// How far `estimate` is from `truth` (both p_target = T p_source): translation difference and the angle of
// truth^-1 * estimate's rotation.
TransformError transform_error(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth);

}  // namespace cellmap::eval
