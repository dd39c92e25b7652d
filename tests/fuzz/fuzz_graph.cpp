// The graph loader and validator on a graph and the files it may include: the input is the graph, then each
// included file after a line "#--- NAME.yaml" (NAME: up to 16 of a-z, 0-9, _), so includes nest (inc.yaml
// including inc2.yaml, which may include inc.yaml again: a cycle); the seeds also hold anchors and aliases,
// nested ("billion laughs") and plain. The io and mapping nodes are registered so parameters are converted and
// nodes constructed against real specs.
#include <algorithm>
#include <string>
#include <string_view>

#include "../../framework/engine/src/graph.hpp"
#include "../../framework/engine/src/plan.hpp"
#include "../../plugins/io/src/cloud_stats_node.hpp"
#include "../../plugins/io/src/read_cloud_node.hpp"
#include "../../plugins/io/src/read_mesh_node.hpp"
#include "../../plugins/io/src/read_octomap_node.hpp"
#include "../../plugins/io/src/write_cloud_node.hpp"
#include "../../plugins/io/src/write_mesh_node.hpp"
#include "../../plugins/io/src/write_octomap_node.hpp"
#include "../../plugins/mapping/src/depth_fuser_node.hpp"
#include "../../plugins/mapping/src/mesh_sampler_node.hpp"
#include "../../plugins/mapping/src/read_depth_folder_node.hpp"
#include "../../plugins/mapping/src/read_hl2ss_node.hpp"
#include "../../plugins/mapping/src/read_stream_recorder_node.hpp"
#include "../../plugins/mapping/src/read_tum_node.hpp"
#include "fuzz_input.hpp"

namespace {
const cellmap::engine::EngineRegistry& registry() {
  static const cellmap::engine::EngineRegistry* reg = [] {
    auto* rp = new cellmap::engine::EngineRegistry;
    auto& r = *rp;
    using namespace cellmap;
    r.add<io::ReadCloudNode>();
    r.add<io::WriteCloudNode>();
    r.add<io::ReadMeshNode>();
    r.add<io::WriteMeshNode>();
    r.add<io::ReadOctomapNode>();
    r.add<io::WriteOctomapNode>();
    r.add<io::CloudStatsNode>();
    r.add<mapping::MeshSamplerNode>();
    r.add<mapping::ReadStreamRecorderNode>();
    r.add<mapping::ReadHl2ssNode>();
    r.add<mapping::ReadTumNode>();
    r.add<mapping::ReadDepthFolderNode>();
    r.add<mapping::DepthFuserNode>();
    return rp;
  }();
  return *reg;
}
}  // namespace

namespace {

// A "#--- NAME.yaml" line's name, or empty when the line is not one.
std::string_view file_mark(std::string_view line) {
  const std::string_view lead = "#--- ";
  if (line.substr(0, lead.size()) != lead) return {};
  const std::string_view name = line.substr(lead.size());
  if (name.size() < 6 || name.size() > 21 || name.substr(name.size() - 5) != ".yaml") return {};
  for (char c : name.substr(0, name.size() - 5))
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return {};
  return name;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cellmap;
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const auto dir = fuzz::scratch() / "graph";
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  std::string_view name = "graph.yaml";
  std::size_t start = 0, at = 0;
  const auto flush = [&](std::size_t end) {
    const std::string_view text = all.substr(start, end - start);
    fuzz::write_file(dir / std::string(name), text.data(), text.size());
  };
  while (at < all.size()) {
    const std::size_t eol = std::min(all.find('\n', at), all.size());
    if (const auto next = file_mark(all.substr(at, eol - at)); !next.empty()) {
      flush(at);
      name = next;
      start = std::min(eol + 1, all.size());
    }
    at = eol + 1;
  }
  flush(all.size());
  const auto file = dir / "graph.yaml";
  if (!std::filesystem::exists(file)) return 0;
  fuzz::refused_or_read([&] {
    engine::Diagnostics diag;
    engine::Graph g = engine::load_graph(file, {}, diag);
    if (diag.empty()) engine::make_plan(std::move(g), registry(), {dir / "out", true}, diag);
  });
  return 0;
}
