#pragma once
#include <Eigen/Geometry>
#include <cstddef>

#include "cellmap/sdk.hpp"

namespace cellmap::robot {

// What the depth frames say about a registered robot: a surface sample a ray passed through, on its way to a
// point well beyond it, and that no map point lies near, is a place where the sensor saw past the robot's model. A right pose of the right robot
// leaves few (silhouettes, flying pixels); the model of a robot standing otherwise (joint values that are not
// the robot's, another robot's URDF, a wrong fit) stands where the frames saw the room behind it.
struct SeenThrough {
  std::size_t samples = 0;       // the robot cloud's points
  std::size_t seen_through = 0;  // of them, crossed by a ray that ends beyond them, with no map point near
  std::size_t rays = 0;          // rays tested (every scan's points, thinned to a bound a scan)
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // the seen-through samples' mean, in the robot's base frame
  double share() const { return samples == 0 ? 0.0 : static_cast<double>(seen_through) / static_cast<double>(samples); }
};

// `robot`: the surface samples with normals in the base frame; `base_to_map` poses them in the frame of the
// scans and the map.
SeenThrough seen_through(const PointCloud& robot, const Eigen::Isometry3d& base_to_map, const ScanSet& scans,
                         const PointCloud& map, int threads);

}  // namespace cellmap::robot
