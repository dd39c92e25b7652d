#include "cell_node.hpp"
#include "cellmap/sdk.hpp"

CELLMAP_PLUGIN("sim", "0.1.0", "Synthetic HoloLens 2 work cells with ground truth") {
  registry.add<cellmap::sim::CellNode>();
}
