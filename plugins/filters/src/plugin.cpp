#include "cellmap/sdk.hpp"
#include "crop_node.hpp"
#include "merge_node.hpp"
#include "mls_node.hpp"
#include "planes_node.hpp"
#include "radius_outlier_node.hpp"
#include "statistical_outlier_node.hpp"
#include "transform_node.hpp"
#include "voxel_grid_node.hpp"

using namespace cellmap::filters;

CELLMAP_PLUGIN("filters", "0.1.0", "Point-cloud cleaning: voxel grid, outlier removal, MLS, planes, crop, transform, merge") {
  registry.add<VoxelGridNode>();
  registry.add<RadiusOutlierNode>();
  registry.add<StatisticalOutlierNode>();
  registry.add<MlsNode>();
  registry.add<PlanesNode>();
  registry.add<CropNode>();
  registry.add<TransformNode>();
  registry.add<MergeNode>();
}
