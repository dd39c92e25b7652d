#include "translate_node.hpp"
#include "zone_boxes_node.hpp"

CELLMAP_PLUGIN("example", "1.0.0", "An out-of-tree example plugin") {
  registry.add<example::TranslateNode>();
  registry.add<example::ZoneBoxesNode>();
}
