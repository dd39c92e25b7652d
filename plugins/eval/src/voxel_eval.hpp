#pragma once
#include <string>
#include <vector>

#include "objects.hpp"

namespace octomap {
class OcTree;
}

namespace cellmap::eval {

struct VoxelParams {
  std::vector<std::string> evaluate;  // objects to count; empty: every object but floor and walls
  double margin = 0.1;                // m: an occupied voxel this close to an object's box is that object's FP
  int samples = 4;                    // per axis, to estimate how much of a voxel an object fills
  double min_overlap = 0.0;           // fraction of a voxel an object must fill to make it truly occupied (> this)
};

struct VoxelCounts {
  std::string name;
  std::size_t truth = 0;         // voxels the object truly occupies
  std::size_t fp = 0;            // occupied in the map, free in truth, nearest to this object
  std::size_t fn = 0;            // truly occupied, not occupied in the map
  std::size_t fn_hidden = 0;     // ... that no path through space free in the map and in truth reaches
  std::size_t fn_reachable = 0;
  std::size_t fn_unknown = 0;    // ... of them never observed (unknown in the map) rather than free
};

struct VoxelReport {
  std::vector<VoxelCounts> objects;
  VoxelCounts total;
  std::size_t fp_elsewhere = 0;  // occupied, free in truth, farther than margin from every evaluated object
  double resolution = 0;
};

// Counts on the map's finest voxel grid inside the evaluated objects' boxes grown by margin. A false negative is
// reachable when one of its six neighbours is connected to the region's boundary through voxels that are free in
// the map and in truth; the rest are hidden (behind occupied voxels, inside the object, under the table top).
VoxelReport evaluate_voxels(const octomap::OcTree& map, const std::vector<GtObject>& objects, const VoxelParams& p);

}  // namespace cellmap::eval
