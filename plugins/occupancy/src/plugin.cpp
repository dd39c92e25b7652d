#include "apply_zones_node.hpp"
#include "build_node.hpp"
#include "coverage_node.hpp"
#include "edit_node.hpp"
#include "pad_node.hpp"
#include "read_edits_node.hpp"
#include "write_edits_node.hpp"

CELLMAP_PLUGIN("occupancy", "0.1.0", "OctoMap occupancy: building, padding, voxel edits, allowed-contact zones, coverage") {
  using namespace cellmap::occupancy;
  registry.add<BuildNode>();
  registry.add<PadNode>();
  registry.add<ReadEditsNode>();
  registry.add<WriteEditsNode>();
  registry.add<EditNode>();
  registry.add<ApplyZonesNode>();
  registry.add<CoverageNode>();
}
