#include "self_filter_node.hpp"

#include "frames.hpp"
#include "self_filter.hpp"
#include "cellmap/kit/keep_points.hpp"

namespace cellmap::robot {

NodeSpec SelfFilterNode::spec() {
  return NodeSpec("robot.self_filter", "Remove the robot's own points from the map")
      .describe(
          "method=distance removes map points within `distance` of the robot's sampled cloud (nearest "
          "neighbour, needs `robot_cloud`); method=shapes removes map points inside the link shapes grown by "
          "`scale` then `padding` as robot_body_filter grows them (needs `robot`). `transform` places the robot "
          "in the map: robot.register's output (map -> base) or its inverse.")
      .input(kCloud, "the map cloud")
      .input(kTransform, "map -> robot base (robot.register)")
      .input(kRobot, "the posed robot (robot.model), for method=shapes")
      .input(kRobotCloud, "the robot's sampled cloud (robot.model), for method=distance")
      .input(kScans, "scans (mapping.depth_fuser) to take the robot out of as well, for ray "
                     "casting: the robot's own points must not become obstacles")
      .output(kCloudOut, "the map without the robot")
      .output(kRemoved, "the points taken out")
      .output(kScansOut, "the scans without the robot's points (empty when no scans are wired)")
;
}

void SelfFilterNode::params(ParamBinder& b) {
  b.choice("method", shapes_, "distance", {{"distance", false}, {"shapes", true}}).describe("see the node doc");
  b.real("distance", distance_, 0.02).range(0, 1).with_unit("m")
      .describe("method=distance: removal radius around each robot-cloud point")
      .when([this] { return !shapes_; });
  b.real("padding", padding_, 0.02).range(0, 1).with_unit("m")
      .describe("method=shapes: added to every link shape after scaling")
      .when([this] { return shapes_; });
  b.real("scale", scale_, 1.0).range(0.1, 10).describe("method=shapes: shape size multiplier")
      .when([this] { return shapes_; });
}

void SelfFilterNode::run(Context& ctx) {
  auto map = ctx.input(kCloud);
  map->check_consistent("input 'cloud'");
  const Eigen::Isometry3d T = base_from_map(*ctx.input(kTransform), map->frame, kTransform.name());
  auto robot = ctx.input(kRobot);
  auto rc = ctx.input(kRobotCloud);
  if (shapes_ && !robot) throw Error("robot.self_filter: method=shapes needs the 'robot' input wired");
  if (!shapes_ && !rc) throw Error("robot.self_filter: method=distance needs the 'robot_cloud' input wired");
  if (!shapes_ && rc->empty()) throw Error("input 'robot_cloud': cloud is empty");
  auto keep_of = [&](const PointCloud& c, const Eigen::Isometry3d& base_from) {
    return shapes_ ? keep_outside_shapes(c, *robot, base_from, padding_, scale_, ctx.threads())
                   : keep_far_from_cloud(c, *rc, base_from, distance_, ctx.threads());
  };
  const std::vector<char> keep = keep_of(*map, T);
  auto scans = std::make_shared<ScanSet>();
  if (auto in = ctx.input(kScans)) {
    if (!in->cloud) throw Error("input 'scans': no cloud holding the scans' points");
    // The fuser's scans are often the very cloud filtered above; then its flags serve both.
    const std::vector<char> scan_keep =
        in->cloud.get() == map.get()
            ? keep
            : keep_of(*in->cloud, base_from_map(*ctx.input(kTransform), in->frame, kTransform.name()));
    *scans = in->subset(scan_keep);
    ctx.metric("scan_points_removed", static_cast<std::int64_t>(in->points() - scans->points()));
  }
  std::vector<char> drop(keep.size());
  for (std::size_t i = 0; i < keep.size(); ++i) drop[i] = !keep[i];
  auto out = std::make_shared<PointCloud>(kit::keep_points(*map, keep));
  auto removed = std::make_shared<PointCloud>(kit::keep_points(*map, drop));
  ctx.metric("points_in", static_cast<std::int64_t>(map->size()));
  ctx.metric("points_removed", static_cast<std::int64_t>(removed->size()));
  ctx.metric("points_out", static_cast<std::int64_t>(out->size()));
  ctx.output(kCloudOut, std::move(out));
  ctx.output(kRemoved, std::move(removed));
  ctx.output(kScansOut, std::move(scans));
}

}  // namespace cellmap::robot
