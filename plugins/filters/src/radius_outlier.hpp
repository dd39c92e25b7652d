#pragma once
#include <cstdint>
#include <vector>

#include "cellmap/sdk.hpp"
#include "cloud_checks.hpp"

namespace cellmap::filters {

struct RadiusOutlierOptions {
  double radius = 0.05;   // m
  int min_neighbors = 9;  // other points within radius needed to stay
  int threads = 1;
};

// 1 for each point with at least min_neighbors other points within radius, else 0. "Within" is PCL's test
// exactly (squared distance summed in float, x then y then z, compared with radius*radius in double), so the
// kept set equals pcl::RadiusOutlierRemoval's. A hashed grid of cells radius/2 wide answers most points from
// their own cell (every pair in it is closer than radius) and the rest from the 5x5x5 cells around, stopping at
// the (min_neighbors+1)-th point.
std::vector<std::uint8_t> radius_outlier_keep(const std::vector<Eigen::Vector3f>& points, const RadiusOutlierOptions& o);

}  // namespace cellmap::filters
