#include <octomap/OcTree.h>

#include "formats.hpp"
#include "octomap_files.hpp"
#include "write_octomap_node.hpp"

namespace cellmap::io {

NodeSpec WriteOctomapNode::spec() {
  return NodeSpec("io.write_octomap", "Writes an OctoMap occupancy tree (.bt or .ot)")
      .describe(".bt keeps occupied/free only (what octovis, convert_octree and edit_octree read); .ot keeps "
                "the log-odds. The file appears only when the whole run succeeds.")
      .input(kMap, "the occupancy tree", Role::Workspace);
}

void WriteOctomapNode::params(ParamBinder& b) {
  b.output_path("path", path_).describe("output file")
      .check([this] { return !resolved_format().empty(); }, [this] {
        return "cannot tell the OctoMap format from '" + path_.filename().string() + "' (.bt, .ot); set `format`";
      });
  b.choice("format", format_, "auto", {"auto", "bt", "ot"}).describe("auto: by extension");
}

std::string WriteOctomapNode::resolved_format() const {
  return resolve_format(path_, format_, {"bt", "ot"});
}

void WriteOctomapNode::initialize() { format_ = resolved_format(); }

void WriteOctomapNode::run(Context& ctx) {
  const auto map = ctx.input(kMap);
  if (!map->tree) throw Error("input 'map' holds no tree");
  write_octomap(*map->tree, ctx.stage_file(path_), format_, path_);
  ctx.metric("nodes", static_cast<std::int64_t>(map->tree->size()));
  ctx.metric("leaves", static_cast<std::int64_t>(map->tree->getNumLeafNodes()));
}

}  // namespace cellmap::io
