#include "cellmap/sdk.hpp"
#include "model_node.hpp"
#include "register_node.hpp"
#include "seed_node.hpp"
#include "self_filter_node.hpp"
#include "write_pose_node.hpp"
#include "clear_self_node.hpp"

CELLMAP_PLUGIN("robot", "0.1.0", "Robot model from URDF, seed pose, registration into the map, self-filter") {
  registry.add<cellmap::robot::ModelNode>();
  registry.add<cellmap::robot::SeedNode>();
  registry.add<cellmap::robot::RegisterNode>();
  registry.add<cellmap::robot::SelfFilterNode>();
  registry.add<cellmap::robot::WritePoseNode>();
  registry.add<cellmap::robot::ClearSelfNode>();
}
