#pragma once
// What is left occupied after the robot's volume is freed, touching its arm and held by nothing else: the rest of
// a leaf that held one of the robot's own points the self filter missed, a tool on the flange, a part in the
// gripper, a dress pack the URDF does not hold. It moves with the robot, so left in the map it is an obstacle where
// the arm happened to be during the walk (robot.clear_self's `attached`).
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

// What holds a set of voxels in place, so that it is the cell's and stays.
struct AttachedLimits {
  double padding = 0.02;     // robot.clear_self's: a freed voxel met a link grown by this
  double max_extent = 0.5;   // a set whose box's diagonal is longer
  double base_margin = 0.1;  // a set within this of the links held to the base (RobotLink::on_base)
  double reach = 0;          // a set reaching this far from the base's origin, the map's crop (0: none)
  // A set meeting one of these: what the user's edits added (an `add` or `fill_box`), which no sensor saw.
  std::vector<Eigen::AlignedBox3d> user;
  // The map as the sensors made it, before edits and zones (optional): a set next to a voxel it holds that is free
  // now was cut off something by a `clear_box`, a `remove` or an allowed-contact zone, and stays.
  const octomap::OcTree* sensed = nullptr;
};

// The 26-connected sets of occupied voxels (tree after clearing, finest resolution, pruned leaves split) that
// adjoin a voxel `freed` for a link not held to the base, and that nothing in `limits` holds.
std::vector<AttachedPart> attached_parts(const octomap::OcTree& tree, const std::vector<octomap::OcTreeKey>& freed,
                                         const RobotModel& robot, const AttachedLimits& limits);

// One sentence for the log: how many voxels, at which links, how large.
std::string attached_summary(const std::vector<AttachedPart>& parts, double resolution);

}  // namespace cellmap::robot
