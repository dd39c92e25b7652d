#pragma once
#include <memory>
#include <string>

#include "cellmap/data.hpp"

namespace octomap {
class OcTree;
}

namespace cellmap {

// An OctoMap occupancy tree. The tree is shared read-only: a node that edits it copies it first.
struct OccupancyMap final : Data {
  CELLMAP_DATA_TYPE("occupancy")

  std::shared_ptr<const octomap::OcTree> tree;
  std::string frame;  // the robot's base frame, as the data that made it names it

  std::size_t bytes() const override;
  std::string summary() const override;
};

}  // namespace cellmap
