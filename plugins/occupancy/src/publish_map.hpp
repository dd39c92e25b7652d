#pragma once
#include <memory>
#include <string>

#include <octomap/OcTree.h>

#include "cellmap/sdk.hpp"

namespace cellmap::occupancy {

// Publishes a tree with the figures every node that makes a map reports.
void publish_map(Context& ctx, std::shared_ptr<const octomap::OcTree> tree, const std::string& frame);

}  // namespace cellmap::occupancy
