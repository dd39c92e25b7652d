#pragma once
// What is left occupied after the robot's volume is freed, touching it and held by nothing else: a tool on the
// flange, a part in the gripper, a dress pack the URDF does not hold. Such a blob moves with the robot, so left in
// the map it is an obstacle where the tool happened to be during the walk (robot.clear_self's `attached`).
#include <octomap/OcTree.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "cellmap/types/robot.hpp"

namespace cellmap::robot {

struct AttachedPart {
  std::vector<octomap::OcTreeKey> keys;  // finest-resolution voxels
  Eigen::AlignedBox3d box;               // their extent, base frame
  std::string link;                      // a link whose freed voxels it adjoins
};

// The 26-connected sets of occupied voxels (tree after clearing, finest resolution, pruned leaves split) that
// adjoin a voxel of `freed` and stay within `max_extent` on every axis without reaching a link held to the base
// (RobotLink::on_base) grown by `base_margin`: a thing on the base is a mount or a neighbour, not a tool.
std::vector<AttachedPart> attached_parts(const octomap::OcTree& tree, const std::vector<octomap::OcTreeKey>& freed,
                                         const RobotModel& robot, double padding, double max_extent,
                                         double base_margin);

// One sentence for the log: how many voxels, at which links, how large.
std::string attached_summary(const std::vector<AttachedPart>& parts, double resolution);

}  // namespace cellmap::robot
