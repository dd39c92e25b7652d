#include "cloud_stats_node.hpp"
#include "read_cloud_node.hpp"
#include "read_mesh_node.hpp"
#include "read_octomap_node.hpp"
#include "write_cloud_node.hpp"
#include "write_mesh_node.hpp"
#include "write_octomap_node.hpp"

CELLMAP_PLUGIN("io", "0.1.0", "File readers and writers: PCD, PLY, XYZ, E57, OBJ, STL, OctoMap") {
  using namespace cellmap::io;
  registry.add<ReadCloudNode>();
  registry.add<WriteCloudNode>();
  registry.add<ReadMeshNode>();
  registry.add<WriteMeshNode>();
  registry.add<ReadOctomapNode>();
  registry.add<WriteOctomapNode>();
  registry.add<CloudStatsNode>();
}
