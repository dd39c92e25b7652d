#pragma once
// occupancy.coverage's grid frame: the robot's base frame, or for a robot mounted off level (hanging from a
// ceiling, on a wall's face, on a tilted plate) the base frame turned so that its z is the map's up. A person
// stands on the floor whatever the robot stands on, so the standpoints' rings, their eye height and the column a
// body fills are taken along the map's up, from the walk's own eye height: not the base's z, nor head_height
// above the base (a robot on a table had its standpoints 2.35 m up).
#include <Eigen/Geometry>

#include "cellmap/types/scans.hpp"

namespace cellmap::occupancy {

struct GridFrame {
  Eigen::Matrix3d turn = Eigen::Matrix3d::Identity();  // base -> grid (a rotation about the base's origin)
  double turn_deg = 0;                                 // the angle between the base's z and the map's up
  double eye = 0;    // a standpoint's eye along the grid's z [m]
  double floor = 0;  // the ground a person stands on along the grid's z: eye - head_height [m]
};

// Within this of the map's up the base's own z stands for it: an upright robot's grid is the base frame, and a
// registration's few hundredths of a degree of tilt do not turn it.
constexpr double kLevelDeg = 10;

// `map_to_base` is robot.register's transform of a z-up map; without one the scans are in the base frame, taken
// as level. The eye is the median height of the scans' origins (where the walk's head was) along the grid's z,
// the floor head_height below it; a walk without scans has its eye head_height above the base's plane.
GridFrame grid_frame(const Eigen::Isometry3d* map_to_base, const ScanSet& scans, double head_height);

}  // namespace cellmap::occupancy
