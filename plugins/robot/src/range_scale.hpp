#pragma once
#include <Eigen/Geometry>
#include <cstddef>

#include "cellmap/sdk.hpp"

namespace cellmap::robot {

// The range scale the robot's own shape reads in the depth frames. A range read too long by a share s of itself
// (a time-of-flight camera's modulation clock) puts every point s (p - o) beyond where it is, o the frame's
// origin: a level floor stays a level floor, and a walk that keeps its distance from the robot sees it at one
// range, so neither the floor nor the frames' agreement tells it. The robot is the one object of known size in the
// cell: scaled about each frame's origin it stands larger than its model. So the frames' points on the fitted
// robot are fitted once more, linearly, with the pose, a surface inset along the normals, and s free.
struct RangeScale {
  std::size_t points = 0;  // scan points on the robot's surface that entered the estimate
  double scale = 0;        // s: the share by which the ranges read too long; 0 without points
  double sigma = -1;       // s's 1 sigma, from the residuals; negative: not determined
};

// `robot`: the surface samples with normals in the base frame; `base_to_map` poses them in the scans' frame.
RangeScale range_scale(const PointCloud& robot, const Eigen::Isometry3d& base_to_map, const ScanSet& scans,
                       int threads);

}  // namespace cellmap::robot
