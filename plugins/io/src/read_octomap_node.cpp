#include <octomap/OcTree.h>

#include "formats.hpp"
#include "read_octomap_node.hpp"
#include "octomap_files.hpp"

namespace cellmap::io {

NodeSpec ReadOctomapNode::spec() {
  return NodeSpec("io.read_octomap", "Reads an OctoMap occupancy tree (.bt or .ot)")
      .describe(".bt: the binary (maximum-likelihood) format of OcTree::writeBinary; .ot: the full-probability "
                "format of AbstractOcTree::write. Only octomap::OcTree is accepted.")
      .output<OccupancyMap>("map", "the occupancy tree");
}

void ReadOctomapNode::params(ParamBinder& b) {
  b.input_path("path", path_).describe("OctoMap file");
  b.choice("format", format_, "auto", {"auto", "bt", "ot"}).describe("auto: by extension");
  b.string("frame", frame_, "base_link").describe("frame the map is in");
}

void ReadOctomapNode::run(Context& ctx) {
  auto map = std::make_shared<OccupancyMap>();
  std::shared_ptr<octomap::OcTree> tree = read_octomap(path_, format_);
  ctx.metric("nodes", static_cast<std::int64_t>(tree->size()));
  ctx.metric("leaves", static_cast<std::int64_t>(tree->getNumLeafNodes()));
  ctx.metric("resolution", tree->getResolution());
  map->tree = std::move(tree);
  map->frame = frame_;
  ctx.output("map", std::move(map));
}

}  // namespace cellmap::io
