#include "translate_node.hpp"

CELLMAP_PLUGIN("example", "1.0.0", "An out-of-tree example plugin") { registry.add<example::TranslateNode>(); }
