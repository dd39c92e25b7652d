#include <octomap/OcTree.h>

#include "cellmap/kit/base_frame.hpp"
#include "formats.hpp"
#include "read_octomap_node.hpp"
#include "octomap_files.hpp"

namespace cellmap::io {

NodeSpec ReadOctomapNode::spec() {
  return NodeSpec("io.read_octomap", "Reads an OctoMap occupancy tree (.bt or .ot)")
      .describe(".bt: the binary (maximum-likelihood) format of OcTree::writeBinary; .ot: the full-probability "
                "format of AbstractOcTree::write. Only octomap::OcTree is accepted.")
      .output(kMap, "the occupancy tree");
}

void ReadOctomapNode::params(ParamBinder& b) {
  b.input_path("path", path_).describe("OctoMap file");
  b.choice("format", format_, "auto", {"auto", "bt", "ot"}).describe("auto: by extension");
  b.string("frame", frame_, "").make_optional()
      .describe("frame the map is in (the robot's base frame; a .bt or .ot carries none); or give pose")
      .when([this] { return pose_.empty(); }, "cannot be set together with pose");
  b.input_path("pose", pose_).make_optional()
      .describe("the robot_pose.yaml (or .json) robot.write_pose wrote beside the map: its frames.base is the "
                "map's frame")
      .check([this] { return frame_ || !pose_.empty(); },
             "set frame or pose: an OctoMap file does not say which frame it is in");
}

void ReadOctomapNode::run(Context& ctx) {
  auto map = std::make_shared<OccupancyMap>();
  std::shared_ptr<octomap::OcTree> tree = read_octomap(path_, format_);
  ctx.metric("nodes", static_cast<std::int64_t>(tree->size()));
  ctx.metric("leaves", static_cast<std::int64_t>(tree->getNumLeafNodes()));
  ctx.metric("resolution", tree->getResolution());
  map->tree = std::move(tree);
  map->frame = frame_ ? *frame_ : kit::pose_file_base_frame(pose_);
  ctx.output(kMap, std::move(map));
}

}  // namespace cellmap::io
