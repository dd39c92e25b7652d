#pragma once
#include <octomap/OcTree.h>

#include <vector>

#include "cellmap/types/robot.hpp"

namespace cellmap::robot {

// Occupied voxels (at the tree's finest resolution, pruned leaves split) that meet the robot's shapes grown by
// `padding`. Each voxel is tested at samples³ points spread over it, corners and faces included. `conservative`
// grows the shapes by a further half diagonal of the sample spacing, so every voxel that meets the grown shapes
// anywhere is found (and a few that come within that distance); without it the count is what the samples see.
std::vector<octomap::OcTreeKey> voxels_in_robot(const octomap::OcTree& tree, const RobotModel& robot, double padding,
                                                int samples, bool conservative);

}  // namespace cellmap::robot
