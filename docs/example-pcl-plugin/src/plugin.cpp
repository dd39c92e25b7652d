#include "condition_node.hpp"

CELLMAP_PLUGIN("example_pcl", "1.0.0", "An out-of-tree example plugin wrapping a PCL filter") {
  registry.add<example_pcl::ConditionNode>();
}
