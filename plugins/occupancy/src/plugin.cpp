#include "nodes.hpp"

CELLMAP_PLUGIN("occupancy", "0.1.0", "OctoMap occupancy: building, padding, voxel edits, allowed-contact zones") {
  using namespace cellmap::occupancy;
  registry.add<BuildNode>();
  registry.add<PadNode>();
  registry.add<ReadEditsNode>();
  registry.add<WriteEditsNode>();
  registry.add<EditNode>();
  registry.add<ApplyZonesNode>();
}
