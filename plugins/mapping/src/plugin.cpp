#include "cellmap/plugin.hpp"
#include "nodes.hpp"

CELLMAP_PLUGIN("mapping", "0.1.0", "Mesh sampling, HoloLens/RGB-D depth readers and depth fusion") {
  using namespace cellmap::mapping;
  registry.add<MeshSamplerNode>();
  registry.add<ReadStreamRecorderNode>();
  registry.add<ReadHl2ssNode>();
  registry.add<ReadTumNode>();
  registry.add<ReadDepthFolderNode>();
  registry.add<DepthFuserNode>();
}
