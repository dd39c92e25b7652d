#include "nodes.hpp"

CELLMAP_PLUGIN("io", "0.1.0", "File readers and writers: PCD, PLY, XYZ, OBJ, STL, OctoMap") {
  using namespace cellmap::io;
  registry.add<ReadCloud>();
  registry.add<WriteCloud>();
  registry.add<ReadMesh>();
  registry.add<WriteMesh>();
  registry.add<ReadOctomap>();
  registry.add<WriteOctomap>();
  registry.add<CloudStatsNode>();
}
