#include "cellmap/sdk.hpp"
#include "cloud_distance_node.hpp"
#include "map_agreement.hpp"
#include "referencing_node.hpp"
#include "report_node.hpp"
#include "voxels_node.hpp"

CELLMAP_PLUGIN("eval", "0.1.0", "Map quality metrics: cloud distances, voxel errors, referencing error, map agreement") {
  registry.add<cellmap::eval::CloudDistanceNode>();
  registry.add<cellmap::eval::VoxelsNode>();
  registry.add<cellmap::eval::ReferencingNode>();
  registry.add<cellmap::eval::ReportNode>();
  registry.add<cellmap::eval::MapAgreementNode>();
}
