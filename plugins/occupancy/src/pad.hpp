#pragma once
// The paper's padding (Fig. 6): each level wraps the occupied surface in voxels half the size of the
// previous level's, so a thin object standing diagonally leaves no gap between voxels that only touch at an
// edge or a corner. The result is one OcTree at the finest resolution with the coarse voxels kept as
// pruned inner nodes.
#include <memory>
#include <vector>

#include <octomap/OcTree.h>

namespace cellmap::occupancy {

struct PadStats {
  std::vector<std::size_t> added;  // voxels added per level, level 1 first
};

// levels >= 0; 0 returns a copy. Throws Error when the refined map would leave OctoMap's key range.
std::unique_ptr<octomap::OcTree> pad(const octomap::OcTree& in, int levels, PadStats* stats = nullptr);

}  // namespace cellmap::occupancy
