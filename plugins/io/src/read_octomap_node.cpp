#include <octomap/OcTree.h>

#include "formats.hpp"
#include "nodes.hpp"
#include "octomap_files.hpp"

namespace cellmap::io {

NodeSpec ReadOctomap::spec() {
  return NodeSpec("io.read_octomap", "Reads an OctoMap occupancy tree (.bt or .ot)")
      .describe(".bt: the binary (maximum-likelihood) format of OcTree::writeBinary; .ot: the full-probability "
                "format of AbstractOcTree::write. Only octomap::OcTree is accepted.")
      .output<OccupancyMap>("map", "the occupancy tree")
      .param(ParamSpec::input_path("path").describe("OctoMap file"))
      .param(ParamSpec::choice("format", "auto", {"auto", "bt", "ot"}).describe("auto: by extension"))
      .param(ParamSpec::string("frame", "base_link").describe("frame the map is in"));
}

ReadOctomap::ReadOctomap(const Params& p)
    : path_(p.get<std::filesystem::path>("path")),
      format_(p.get<std::string>("format")),
      frame_(p.get<std::string>("frame")) {}

void ReadOctomap::run(Context& ctx) {
  auto map = std::make_shared<OccupancyMap>();
  std::shared_ptr<octomap::OcTree> tree = read_octomap(path_, format_);
  ctx.metric("nodes", static_cast<std::int64_t>(tree->size()));
  ctx.metric("leaves", static_cast<std::int64_t>(tree->getNumLeafNodes()));
  ctx.metric("resolution", tree->getResolution());
  map->tree = std::move(tree);
  map->frame = frame_;
  ctx.output("map", std::move(map));
}

NodeSpec WriteOctomap::spec() {
  return NodeSpec("io.write_octomap", "Writes an OctoMap occupancy tree (.bt or .ot)")
      .describe(".bt keeps occupied/free only (what octovis, convert_octree and edit_octree read); .ot keeps "
                "the log-odds. The file appears only when the whole run succeeds.")
      .input<OccupancyMap>("map", "the occupancy tree")
      .param(ParamSpec::output_path("path").describe("output file"))
      .param(ParamSpec::choice("format", "auto", {"auto", "bt", "ot"}).describe("auto: by extension"));
}

WriteOctomap::WriteOctomap(const Params& p)
    : path_(p.get<std::filesystem::path>("path")), format_(p.get<std::string>("format")) {
  const std::string f = format_ == "auto" ? extension_of(path_) : format_;
  if (f != "bt" && f != "ot")
    throw ParamError("path", "cannot tell the OctoMap format from '" + path_.filename().string() + "' (.bt, .ot); set `format`");
  format_ = f;
}

void WriteOctomap::run(Context& ctx) {
  const auto map = ctx.input<OccupancyMap>("map");
  if (!map->tree) throw Error("input 'map' holds no tree");
  write_octomap(*map->tree, ctx.stage_file(path_), format_, path_);
  ctx.metric("nodes", static_cast<std::int64_t>(map->tree->size()));
  ctx.metric("leaves", static_cast<std::int64_t>(map->tree->getNumLeafNodes()));
}

}  // namespace cellmap::io
