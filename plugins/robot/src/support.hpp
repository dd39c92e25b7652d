#pragma once
#include <Eigen/Geometry>
#include <vector>

namespace cellmap::robot {

// The surface the robot stands on (a table top, a stand, the floor) under the seed: n·p = offset in the map,
// n pointing up. On a spatial mesh this is what the map can vouch for best: a large flat patch, many triangles,
// while the robot itself is a few coarse ones.
struct SupportPlane {
  bool found = false;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0;
  double rms = 0;          // m, of the plane's inliers
  std::size_t points = 0;  // inliers
  std::size_t cells = 0;   // distinct correlation cells the inliers fall in (for its uncertainty)
};

struct SupportOptions {
  double search_height = 0.05;  // m: the plane is looked for this far above or below the seed's foot
  double radius = 0.6;          // m: horizontally around the seed's foot
  double max_tilt = 0.17;       // rad: steeper planes are not a support
  std::size_t min_points = 200;
  double cell = 0.05;           // m: correlation cell
};

// `foot` is where the seed puts the lowest point of the robot (the base's underside), in the map.
SupportPlane find_support(const std::vector<Eigen::Vector3f>& crop, const Eigen::Vector3d& foot,
                          const SupportOptions& opt);

// Number of distinct cubic cells of side `cell` the points fall in: residuals of one cell share the map's
// local error (a mesh triangle, one frame's pose), so they are one observation, not many.
std::size_t distinct_cells(const std::vector<Eigen::Vector3d>& pts, double cell);

}  // namespace cellmap::robot
