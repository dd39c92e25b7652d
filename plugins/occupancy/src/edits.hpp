#pragma once
// Voxel edit files (what the headset sends back) and applying them to a map.
#include <map>
#include <optional>
#include <string>

#include <octomap/OcTree.h>

#include "cellmap/types/edits.hpp"

namespace cellmap::occupancy {

// YAML or JSON (by content; yaml-cpp reads both):
//   frame: panda_link0     # the robot's base frame; optional, then it is the robot's base
//   edits:
//     - {op: add, at: [x, y, z]}
//     - {op: remove, at: [x, y, z]}
//     - {op: move, from: [x, y, z], to: [x, y, z]}
//     - {op: fill_box, min: [x, y, z], max: [x, y, z]}
//     - {op: clear_box, min: [x, y, z], max: [x, y, z]}
// Errors are `file:line:col: edit N: ...`. robot_base: the robot's base frame, when known: a file naming another
// frame is refused, one naming none is in it (without robot_base, a file must name its frame).
VoxelEditSet read_edits(const std::string& path, const std::optional<std::string>& robot_base = std::nullopt);
// .json writes JSON, anything else YAML; numbers are written so they read back bit-identical.
void write_edits(const VoxelEditSet& edits, const std::string& path);
std::string edits_to_text(const VoxelEditSet& edits, bool json);

struct EditStats {
  std::map<std::string, std::int64_t> edits;   // per op: how many edits
  std::map<std::string, std::int64_t> voxels;  // per op: how many voxels it set
  std::int64_t skipped = 0;                    // remove/move of a voxel that was not occupied (strict = false)
};

// Positions snap to the voxel of the tree's grid that contains them. Added voxels get the clamping maximum,
// removed ones the clamping minimum (known free, so a planner treats them as free and a later ray-cast
// does not have to re-learn them). strict: removing or moving from a voxel that is not occupied is an
// error naming the edit's source line.
void apply_edits(octomap::OcTree& tree, const VoxelEditSet& edits, bool strict, EditStats* stats = nullptr);

}  // namespace cellmap::occupancy
