#include "export_moveit_node.hpp"
#include "read_node.hpp"
#include "write_node.hpp"

CELLMAP_PLUGIN("zones", "0.1.0", "Safety zones: zone files, MoveIt scene and controller export") {
  using namespace cellmap::zones;
  registry.add<ReadNode>();
  registry.add<WriteNode>();
  registry.add<ExportMoveitNode>();
}
