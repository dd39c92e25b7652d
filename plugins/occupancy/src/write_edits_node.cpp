#include "write_edits_node.hpp"

#include <filesystem>
#include <fstream>

#include "edits.hpp"

namespace cellmap::occupancy {

NodeSpec WriteEditsNode::spec() {
  return NodeSpec("occupancy.write_edits", "Writes voxel edits as YAML or JSON (by the file's extension)")
      .input(kVoxelEdits, "the edits")
      .describe("Reading the file back with occupancy.read_edits gives the same edits, numbers bit-identical.");
}

void WriteEditsNode::params(ParamBinder& b) {
  b.output_path("path", path_, "edits.yaml").describe(".json writes JSON, anything else YAML");
}

void WriteEditsNode::run(Context& ctx) {
  auto set = ctx.input(kVoxelEdits);
  const std::filesystem::path final_path = path_;
  const std::filesystem::path tmp = ctx.stage_file(final_path);
  // The format follows the final name, not the staging name.
  const bool json = final_path.extension() == ".json";
  std::ofstream f(tmp);
  if (!f) throw Error(tmp.string() + ": cannot open for writing");
  f << edits_to_text(*set, json);
  if (!f.flush()) throw Error(final_path.string() + ": write failed");
  ctx.metric("edits", std::int64_t(set->edits.size()));
}

}  // namespace cellmap::occupancy
