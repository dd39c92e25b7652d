#pragma once
#include <Eigen/Geometry>
#include <string>

#include "cellmap/data.hpp"

namespace cellmap {

// p_target = transform * p_source.
struct RigidTransform final : Data {
  CELLMAP_DATA_TYPE("transform")

  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  std::string source_frame = "map";
  std::string target_frame = "map";

  std::string summary() const override;
};

// Throws Error naming `what` when m is not a rigid transform (orthonormal rotation, last row 0 0 0 1).
Eigen::Isometry3d checked_rigid(const Eigen::Matrix4d& m, const std::string& what, double tolerance = 1e-4);

}  // namespace cellmap
