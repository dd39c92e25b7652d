#pragma once
// Editor roles: what a node's parameter, port or metric is to `cellmap serve` and the other runner commands.
// The runner finds a cell's files and the pieces of its scene by role, never by a plugin's node type, port,
// parameter or metric name, so a node of any plugin that declares a role is edited and shown the same way.
// A parameter takes one with ParamBinding::role, a port with the third argument of NodeSpec::input/output,
// a metric with NodeSpec::figure, doubt or metric_role. docs/plugins.md ("Editor roles") says what each means.
#include <string>
#include <string_view>
#include <vector>

namespace cellmap {

enum class Role {
  // input_path parameters: a file the editor rewrites, in the format docs/editor.md gives
  EditsFile,     // voxel edits
  ZonesFile,     // safety zones
  SeedFile,      // the seed pose of the robot's base in the map
  // input ports
  Map,           // cloud: the map the robot is referenced in
  RobotSurface,  // cloud: the robot's sampled surface, in its base frame
  Robot,         // robot: the posed robot
  Seed,          // transform: the seed the referencing starts from (base -> map)
  Workspace,     // occupancy: the finished workspace a node saves (edited, padded, zones applied)
  Unpadded,      // occupancy: the workspace before padding; its leaf is the grid edits snap to
  // output ports
  MapToBase,     // transform: the referencing's result, map -> robot base
  // metrics
  Figure,        // a figure of the node's result that a person reads, with its label and unit
  Doubt,         // such a figure that is a standard deviation of the result, with the limit above which it is uncertain
  FreeSpace,     // a count of free cells: above 0, the map knows free space (it was ray-cast)
  // coverage (occupancy.coverage): what of the robot's reach the walk has not seen yet
  Unseen,        // output cloud: the unseen surface cells' centres, robot base frame
  Standpoints,   // output cloud: where to stand (points) and which way to look (normals, unit), base frame
  UnseenShare,   // metric: the share of the reachable surface still unseen; under its limit the cell is done
  UnseenCells,   // metric: the unseen surface cells within reach
  ReachableCells,  // metric: the surface cells within reach, seen and unseen
  RangeCalibration,  // metric (text): which range bias the map is fused with (given, estimated on the floor, none)
};

enum class RoleTarget { Parameter, Input, Output, Metric };

// One row of the role table: what a role attaches to, the data type it carries, and whether a graph has one.
struct RoleInfo {
  Role role;
  const char* name;       // as `cellmap describe` and the page name it: "edits_file"
  RoleTarget target;
  std::string_view data_type;  // a port's data type ("cloud"); "" for a parameter (always input_path) or a metric
  bool single;            // the editor uses one per graph (docs/editor.md: when several nodes declare it)
  const char* doc;
};
const std::vector<RoleInfo>& role_table();
const RoleInfo& role_info(Role r);

// A metric with a role. A figure or a doubt is shown as `label`: the metric times `scale`, in `unit`, with
// `decimals` decimals; several figures with one label share a row ("seed offset 0.04 m, 1.2°").
struct MetricRole {
  Role role = Role::Figure;
  std::string metric;
  std::string label;
  std::string unit;
  double scale = 1;
  int decimals = 3;
  double limit = 0;  // Doubt: above this (in `unit`) the result is uncertain; UnseenShare: under this the cell is done
};

}  // namespace cellmap
