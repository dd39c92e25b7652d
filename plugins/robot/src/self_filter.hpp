#pragma once
#include <Eigen/Geometry>
#include <vector>

#include "cellmap/types/cloud.hpp"
#include "cellmap/types/robot.hpp"

namespace cellmap::robot {

// keep[i] == 0 for map points within `distance` of the robot cloud (base frame), the map taken into the base
// frame by base_from_map.
std::vector<char> keep_far_from_cloud(const PointCloud& map, const PointCloud& robot_cloud,
                                      const Eigen::Isometry3d& base_from_map, double distance, int threads);

// keep[i] == 0 for map points inside any link shape inflated by padding and scale.
std::vector<char> keep_outside_shapes(const PointCloud& map, const RobotModel& robot,
                                      const Eigen::Isometry3d& base_from_map, double padding, double scale,
                                      int threads);

}  // namespace cellmap::robot
