#pragma once
#include <Eigen/Core>
#include <cstddef>

#include "cellmap/types/cloud.hpp"

namespace cellmap::io {

struct CloudStats {
  std::size_t points = 0;
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  bool has_normals = false, has_colors = false;
};

// One pass over the points, split over `threads`; min/max/centroid are zero for an empty cloud.
CloudStats compute_stats(const PointCloud& cloud, int threads = 1);

}  // namespace cellmap::io
