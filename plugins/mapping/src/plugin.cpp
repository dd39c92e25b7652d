#include "cellmap/plugin.hpp"
#include "depth_fuser_node.hpp"
#include "mesh_sampler_node.hpp"
#include "read_depth_folder_node.hpp"
#include "read_hl2ss_node.hpp"
#include "read_stream_recorder_node.hpp"
#include "read_tum_node.hpp"
#include "take_frames_node.hpp"

CELLMAP_PLUGIN("mapping", "0.1.0", "Mesh sampling, HoloLens/RGB-D depth readers and depth fusion") {
  using namespace cellmap::mapping;
  registry.add<MeshSamplerNode>();
  registry.add<ReadStreamRecorderNode>();
  registry.add<ReadHl2ssNode>();
  registry.add<ReadTumNode>();
  registry.add<ReadDepthFolderNode>();
  registry.add<DepthFuserNode>();
  registry.add<TakeFramesNode>();
}
