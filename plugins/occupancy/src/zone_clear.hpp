#pragma once
// Clearing the voxels of allowed-contact zones, so the planner lets the robot touch those surfaces.
#include <set>
#include <string>
#include <vector>

#include <octomap/OcTree.h>

#include "cellmap/types/zones.hpp"

namespace cellmap::occupancy {

// p in the zone's frame (the set's frame). Cylinders and boxes are centred on the pose, cylinders along z,
// as MoveIt's shapes are.
bool zone_contains(const Zone& z, const Eigen::Vector3d& p);

struct ClearStats {
  std::size_t zones = 0;   // zones applied
  std::size_t cleared = 0; // finest-resolution cells set free
};

// The occupied finest cells whose centres lie in a zone of one of `kinds`. Throws Error when a zone's frame is
// not `frame`.
std::vector<octomap::OcTreeKey> zone_cells(const octomap::OcTree& tree, const ZoneSet& zones, const std::string& frame,
                                           const std::set<Zone::Kind>& kinds, ClearStats* stats = nullptr);
// Sets those cells free (clamping minimum) and prunes.
void clear_cells(octomap::OcTree& tree, const std::vector<octomap::OcTreeKey>& cells);
// Both: every occupied cell whose centre lies in such a zone becomes free.
void clear_zones(octomap::OcTree& tree, const ZoneSet& zones, const std::string& frame,
                 const std::set<Zone::Kind>& kinds, ClearStats* stats = nullptr);

}  // namespace cellmap::occupancy
