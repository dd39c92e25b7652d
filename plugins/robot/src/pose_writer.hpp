#pragma once
#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "cellmap/types/metrics.hpp"

namespace cellmap::robot {

// What robot.write_pose writes: the base's pose in the map and the map -> base transform, each as a 4x4 matrix,
// xyz + quaternion (x y z w) and xyz + rpy (URDF: fixed axes X, Y, Z), a URDF <origin> line, and the
// registration's quality figures (covariance, fitness, rmse, scores, margin) when given.
struct PoseRecord {
  Eigen::Isometry3d base_in_map = Eigen::Isometry3d::Identity();  // p_map = base_in_map * p_base
  std::string map_frame, base_frame;  // as the registration names them (the map cloud's, the robot's base)
  std::vector<std::pair<std::string, MetricValue>> quality;
};

// roll, pitch, yaw with R = Rz(yaw) Ry(pitch) Rx(roll), as URDF's rpy.
Eigen::Vector3d urdf_rpy(const Eigen::Matrix3d& R);

std::string pose_yaml(const PoseRecord& r);
std::string pose_json(const PoseRecord& r);

}  // namespace cellmap::robot
