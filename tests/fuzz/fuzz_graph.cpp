// The graph loader and validator on a graph and one file it may include: the input is the graph, then (after a
// line "#--- inc.yaml") the included file. The io and mapping nodes are registered so parameters are converted
// and nodes constructed against real specs.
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

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace cellmap;
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const std::string_view mark = "\n#--- inc.yaml\n";
  const std::size_t cut = all.find(mark);
  const std::string_view graph = all.substr(0, cut);
  const std::string_view inc = cut == std::string_view::npos ? std::string_view() : all.substr(cut + mark.size());
  const auto dir = fuzz::scratch() / "graph";
  fuzz::write_file(dir / "inc.yaml", inc.data(), inc.size());
  const auto file = fuzz::write_file(dir / "graph.yaml", graph.data(), graph.size());
  fuzz::refused_or_read([&] {
    engine::Diagnostics diag;
    engine::Graph g = engine::load_graph(file, {}, diag);
    if (diag.empty()) engine::make_plan(std::move(g), registry(), {dir / "out", true}, diag);
  });
  return 0;
}
