#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

#include "cellmap/data.hpp"

namespace cellmap {

// One user correction of the occupancy map. Positions are metres in the set's frame; they are snapped to the
// voxel grid when applied.
struct VoxelEdit {
  enum class Op { Add, Remove, Move, FillBox, ClearBox };
  Op op = Op::Add;
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  // add/remove: position; move: from; boxes: min corner
  Eigen::Vector3d b = Eigen::Vector3d::Zero();  // move: to; boxes: max corner
  std::string source;                           // "file:line" it came from
};

struct VoxelEditSet final : Data {
  CELLMAP_DATA_TYPE("voxel_edits")

  std::vector<VoxelEdit> edits;
  std::string frame;  // the robot's base frame, as the data that made it names it

  std::size_t bytes() const override { return edits.size() * sizeof(VoxelEdit); }
  std::string summary() const override;
};

std::string_view to_string(VoxelEdit::Op op);

}  // namespace cellmap
