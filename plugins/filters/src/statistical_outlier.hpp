#pragma once
#include <cstdint>
#include <vector>

#include "cellmap/sdk.hpp"
#include "cloud_checks.hpp"

namespace cellmap::filters {

struct StatisticalOutlierOptions {
  int mean_k = 50;       // neighbours averaged
  double std_mul = 1.0;  // threshold = mean + std_mul * stddev of the per-point mean distances
  int threads = 1;
};

struct StatisticalOutlierResult {
  std::vector<std::uint8_t> keep;  // 1: kept
  std::vector<float> mean_distance;  // per point, m
  double threshold = 0;              // m
};

// pcl::StatisticalOutlierRemoval's rule, computed the same way (exact k nearest neighbours with FLANN's float
// distances, float per-point means, double statistics), so it keeps the same points. The k-NN search walks
// shells of a hashed grid sized to the cloud's density. Needs more than mean_k points.
StatisticalOutlierResult statistical_outlier(const std::vector<Eigen::Vector3f>& points,
                                             const StatisticalOutlierOptions& o);

}  // namespace cellmap::filters
