#pragma once
// occupancy.coverage's grid frame: the robot's base frame, or for a robot mounted off level (hanging from a
// ceiling, on a wall's face, on a tilted plate) the base frame turned so that its z is the map's up. A person
// stands on level ground whatever the robot hangs from, so the standpoints' rings, their eye height and the
// column a body fills are taken along the map's up, not the base's z.
#include <Eigen/Geometry>

#include "cellmap/types/scans.hpp"

namespace cellmap::occupancy {

struct GridFrame {
  Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();  // base -> grid (a rotation about the base's origin)
  double turn_deg = 0;                                 // the angle between the base's z and the map's up
  double eye = 0;     // a standpoint's eye along the grid's z [m]
  double floor = 0;   // the ground a person stands on along the grid's z: eye - head_height [m]
};

// Within this of the map's up the base's own z stands for it: an upright robot's grid, standpoints and figures
// are the base frame's, bit for bit, and a registration's few hundredths of a degree of tilt do not move them.
constexpr double kLevelDeg = 10;

// `map_to_base` is robot.register's transform of a z-up map; without one (scans in the base frame) the base is
// taken as level. A level base's eye is head_height above its xy plane, as a robot on the floor is seen; a
// turned one's is the walk's own: the median height of the scans' origins, which are in `map_to_base`'s source
// frame.
GridFrame grid_frame(const Eigen::Isometry3d* map_to_base, const ScanSet& scans, double head_height);

}  // namespace cellmap::occupancy
