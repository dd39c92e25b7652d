#include "cellmap/roles.hpp"

#include "cellmap/types/cloud.hpp"
#include "cellmap/types/occupancy.hpp"
#include "cellmap/types/robot.hpp"
#include "cellmap/types/transform.hpp"

namespace cellmap {

const std::vector<RoleInfo>& role_table() {
  using T = RoleTarget;
  static const std::vector<RoleInfo> table = {
      {Role::EditsFile, "edits_file", T::Parameter, "", true, "the voxel edits file the editor rewrites"},
      {Role::ZonesFile, "zones_file", T::Parameter, "", true, "the safety zones file the editor rewrites"},
      {Role::SeedFile, "seed_file", T::Parameter, "", true, "the seed pose file the editor rewrites"},
      {Role::Map, "map", T::Input, PointCloud::kType, true, "the map the robot is referenced in, drawn in the base frame"},
      {Role::RobotSurface, "robot_surface", T::Input, PointCloud::kType, true, "the robot's sampled surface, base frame"},
      {Role::Robot, "robot", T::Input, RobotModel::kType, true, "the posed robot"},
      {Role::Seed, "seed", T::Input, RigidTransform::kType, true, "the seed the referencing starts from, base -> map"},
      {Role::Workspace, "workspace", T::Input, OccupancyMap::kType, false, "the finished workspace this node saves"},
      {Role::Unpadded, "unpadded", T::Input, OccupancyMap::kType, true, "the workspace before padding (the edit grid)"},
      {Role::MapToBase, "map_to_base", T::Output, RigidTransform::kType, true, "the referencing's result, map -> base"},
      {Role::Figure, "figure", T::Metric, "", false, "a figure of the result a person reads"},
      {Role::Doubt, "doubt", T::Metric, "", false, "a standard deviation of the result, uncertain above its limit"},
      {Role::FreeSpace, "free_space", T::Metric, "", false, "free cells: above 0, the map knows free space"},
      {Role::Unseen, "unseen", T::Output, PointCloud::kType, true, "the unseen surface cells within reach, base frame"},
      {Role::Standpoints, "standpoints", T::Output, PointCloud::kType, true,
       "where to stand to see the largest unseen patches (normals: the way to look), base frame"},
      {Role::UnseenShare, "unseen_share", T::Metric, "", true, "the share of the reachable surface unseen; done under its limit"},
      {Role::UnseenCells, "unseen_cells", T::Metric, "", true, "the unseen surface cells within reach"},
      {Role::ReachableCells, "reachable_cells", T::Metric, "", true, "the surface cells within reach, seen and unseen"},
      {Role::RangeCalibration, "range_calibration", T::Metric, "", true,
       "which range bias the map is fused with: given, estimated on the floor, or none (a live walk's page says which)"},
  };
  return table;
}

// The table is in the enum's order (test_engine's Roles.TableInEnumOrder holds it there).
const RoleInfo& role_info(Role r) { return role_table().at(static_cast<std::size_t>(r)); }

}  // namespace cellmap
