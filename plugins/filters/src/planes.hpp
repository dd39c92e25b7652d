#pragma once
#include <cstdint>
#include <vector>

#include "cellmap/sdk.hpp"
#include "cloud_checks.hpp"

namespace cellmap::filters {

struct PlanesOptions {
  int max_planes = 1;
  double distance = 0.01;          // m, RANSAC inlier threshold
  std::size_t min_inliers = 1000;  // a plane with fewer inliers ends the search
  int iterations = 1000;           // RANSAC hypotheses per plane at most
  double probability = 0.99;       // stop early once a better plane is this unlikely (PCL's rule)
  std::size_t sample = 50000;      // hypotheses are scored on this many random points, the best few on all
  double project_distance = 0.01;  // m, points this close to a found plane are projected onto it; 0: none
  std::uint64_t seed = 1;
  int threads = 1;
};

struct Plane {
  Eigen::Vector4d coefficients;  // a b c d, unit normal, a x + b y + c z + d = 0
  std::size_t inliers = 0;
};

// Planes by RANSAC, one after another on the points the earlier planes did not take, largest first. Like PCL's
// SACSegmentation (SACMODEL_PLANE, optimised coefficients) each plane is refitted by least squares to its inliers
// and its inliers re-selected. Normals point to the side of the origin (the sensor), or up when the plane passes
// within 1 mm of it. labels (optional): the plane index of each point, -1 for none.
std::vector<Plane> detect_planes(const std::vector<Eigen::Vector3f>& points, const PlanesOptions& o,
                                 std::vector<std::int32_t>* labels = nullptr);

// Moves each point within project_distance of a plane onto the nearest such plane; returns how many moved.
std::size_t project_onto_planes(PointCloud& cloud, const std::vector<Plane>& planes, double project_distance);

}  // namespace cellmap::filters
