#pragma once
#include <memory>
#include <string>

#include <octomap/OcTree.h>

#include "cellmap/sdk.hpp"

namespace cellmap::occupancy {

// Publishes a tree to the node's `port` with the figures every node that makes a map reports.
void publish_map(Context& ctx, const Output<OccupancyMap>& port, std::shared_ptr<const octomap::OcTree> tree,
                 const std::string& frame);

}  // namespace cellmap::occupancy
