#pragma once
#include <cstdint>
#include <memory>

#include "cellmap/types/cloud.hpp"
#include "cellmap/types/robot.hpp"

namespace cellmap::robot {

struct SampleStats {
  double area = 0;            // m², every shape's surface
  std::size_t triangles = 0;  // mesh triangles
  std::size_t shapes = 0;
};

// Points on every shape of every link, in the robot's base frame, with outward normals. Each triangle (or
// primitive face) gets floor(area * density + u) points, u uniform in [0,1): area-weighted and stratified, so
// no large face is left bare; `seed` makes it repeatable.
std::shared_ptr<PointCloud> sample_robot(const RobotModel& robot, double density, std::uint64_t seed,
                                         SampleStats* stats = nullptr);

}  // namespace cellmap::robot
