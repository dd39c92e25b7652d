#include "cellmap/sdk.hpp"
#include "crop.hpp"
#include "merge.hpp"
#include "mls.hpp"
#include "planes.hpp"
#include "radius_outlier.hpp"
#include "statistical_outlier.hpp"
#include "transform.hpp"
#include "voxel_grid.hpp"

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
