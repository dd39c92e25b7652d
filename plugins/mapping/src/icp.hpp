#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "voxel_map.hpp"

namespace cellmap::mapping {

struct IcpOptions {
  double max_distance = 0.05;  // correspondence gate, metres (at most the map's voxel size)
  int iterations = 20;
  double huber = 0.01;          // metres: residuals beyond this are down-weighted
  std::size_t min_correspondences = 50;
};

struct IcpResult {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // refined camera_to_world
  std::size_t correspondences = 0;
  int iterations = 0;
  bool registered = false;  // false: too few correspondences, `pose` is the initial guess
};

// Point-to-plane ICP of camera-frame points against the map, starting from `initial` (the device pose).
// The sums are kit::accumulate's, so the result does not depend on the thread count.
IcpResult point_to_plane_icp(const std::vector<Eigen::Vector3f>& source, const Eigen::Isometry3d& initial,
                             const VoxelMap& map, const IcpOptions& options, int threads);

}  // namespace cellmap::mapping
